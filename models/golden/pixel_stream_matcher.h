#pragma once
// The same matching spec (docs/algorithm.md) in pixel-streaming order, for the processing unit's
// fast core: input pixels arrive one pair at a time in raster order, as the hardware consumes
// them, and disparity (x, y) is final as soon as pixel (x + r, y + r) is in -- which is what lets
// the model core emit each output pixel at the same clock as the RTL (its pipeline latency is
// r*W + r + 4 steps, so that pixel has always arrived). Per pixel it updates the column sums of
// SAD and SIM for every d (the golden matcher's row-major loop turned column-major), moves the
// running window sums along the row (add the new column, drop the one w back) and takes the
// minimum of packed (SAD, w*w - SIM, d) keys, so the tie rule is exact. For w <= 15 that runs
// over d in 16-bit vector lanes, one kernel call per run of pixels within a row (stream_kernel.inc,
// the instruction set SadMatcher::kernel_name() names at construction); wider windows use the
// scalar 32-bit loops.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "arch.h"
#include "stream_kernel.h"

namespace stereovp::golden {

class PixelStreamMatcher {
 public:
  // Throws InputError for invalid parameters or an image smaller than the window.
  PixelStreamMatcher(int width, int height, const MatchParams& params);

  void reset();  // a new frame
  void push(uint8_t left, uint8_t right) { push(&left, &right, 1); }
  // The next n pixel pairs in raster order (the processing unit's batch: one call, not n).
  void push(const uint8_t* left, const uint8_t* right, size_t n);
  uint64_t pushed() const { return pushed_; }

  // The output frame (W x H, border pixels 0); pixel (x, y) is final once pixel
  // (min(x + r, W - 1), min(y + r, H - 1)) was pushed.
  uint8_t disparity(int x, int y) const { return out_[size_t(y) * size_t(width_) + size_t(x)]; }
  const std::vector<uint8_t>& output() const { return out_; }
  // The inner loops in use: "generic", "avx2" or "avx512" (w <= 15), "scalar" otherwise.
  const char* kernel_name() const { return kernel_ ? kernel_->name : "scalar"; }

 private:
  void run16(int c0, int c1);
  void column(int c, int row);
  void select(int c, int row);
  int width_, height_;
  MatchParams p_;
  int r_;
  uint64_t pushed_ = 0;
  int x_ = 0, y_ = 0;
  std::vector<uint8_t> left_, right_, out_;  // right_: the scalar path (w > 15) only
  std::vector<uint8_t> right_mirror_;  // each row of the right image reversed: loops over d read forward
  std::vector<uint32_t> col_sad_, col_sim_;  // [column][d]: sums over the w rows ending at the current row
  std::vector<uint32_t> sum_sad_, sum_sim_;  // per d, window sums of the pixel being selected
  // The vector path (w <= 15): kernel_ is null for wider windows.
  const StreamKernel* kernel_ = nullptr;
  int stride_ = 0;                              // lanes per column: the range padded to whole vectors
  std::vector<uint16_t> col16_sad_, col16_sim_;  // [column][stride]
  std::vector<uint16_t> win16_sad_, win16_sim_;  // [stride]: running window sums along the row
};

}  // namespace stereovp::golden
