#pragma once
// Interface between the matcher and its per-instruction-set inner loops (sad_kernel.inc).
#include <cstddef>
#include <cstdint>

namespace stereovp::golden {

struct KernelGeometry {
  int width;
  int window;
  int range;
  int threshold;
  uint8_t threshold_u8;
  std::size_t col_stride;  // elements between the column-sum rows of consecutive d
};

// The row entering the window and, once the window is full, the row leaving it.
struct KernelRows {
  const uint8_t* left_new;
  const uint8_t* right_new;
  const uint8_t* left_old;  // nullptr while the window is filling
  const uint8_t* right_old;
};

template <typename Acc>
struct KernelScratch {
  Acc* best_sad;
  Acc* best_sim;
  Acc* best_d;
  Acc* tmp_sad;
  Acc* tmp_sim;
};

#define SVP_DECLARE_KERNEL(isa)                                                                        \
  namespace isa {                                                                                      \
  void update_columns(const KernelRows&, const KernelGeometry&, uint16_t*, uint16_t*);                \
  void update_columns(const KernelRows&, const KernelGeometry&, uint32_t*, uint32_t*);                \
  void select_row(const KernelGeometry&, const uint16_t*, const uint16_t*, KernelScratch<uint16_t>&,  \
                  uint8_t*);                                                                           \
  void select_row(const KernelGeometry&, const uint32_t*, const uint32_t*, KernelScratch<uint32_t>&,  \
                  uint8_t*);                                                                           \
  }

SVP_DECLARE_KERNEL(generic)
SVP_DECLARE_KERNEL(avx2)
SVP_DECLARE_KERNEL(avx512)

}  // namespace stereovp::golden
