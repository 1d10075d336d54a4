#pragma once
// Interface between PixelStreamMatcher and its per-instruction-set inner loops
// (stream_kernel.inc), chosen at run time like SadMatcher's (same select_kernel() switch).
#include <cstdint>

namespace stereovp::golden {

// One column's sums for every candidate d live in `stride` 16-bit lanes (the range padded to a
// whole number of vectors; lanes d > c hold garbage that no selected candidate reads). Columns of
// one row are `stride` apart. 16 bits hold a window sum for w <= 15 (kMaxStreamWindow16).
struct StreamKernel {
  const char* name;  // as SadMatcher::kernel_name()
  int lanes;  // candidates per vector step; the stride is a multiple of it
  // Adds diff(row, d) = |l_new - r_new[d]| (and diff < T) to the column sums and, when r_old is
  // not null, subtracts those of the row leaving the window.
  void (*column)(int l_new, const uint8_t* r_new, int l_old, const uint8_t* r_old, int threshold, int stride,
                 uint16_t* col_sad, uint16_t* col_sim);
  // The minimum packed (SAD, w*w - SIM, d) over d < n of the window whose first column sums are
  // at col_sad/col_sim: the disparity.
  uint8_t (*select)(const uint16_t* col_sad, const uint16_t* col_sim, int window, int stride, int n);
};

constexpr int kMaxStreamWindow16 = 15;

namespace generic { extern const StreamKernel kStreamKernel; }
namespace avx2 { extern const StreamKernel kStreamKernel; }
namespace avx512 { extern const StreamKernel kStreamKernel; }

}  // namespace stereovp::golden
