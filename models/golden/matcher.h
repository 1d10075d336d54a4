#pragma once
// The golden SAD/SIM disparity matcher (docs/algorithm.md is the specification).
//
// Row-streaming so that it can sit behind the processing unit's FIFO interface as the platform's
// fast core: push input rows one at a time; once w rows are in, every push yields one output row.
// Column sums are updated per row (add the new row, subtract the row leaving the window) and
// summed across the window per pixel, in 16-bit lanes over contiguous rows.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "arch.h"

namespace stereovp::golden {

class SadMatcher {
 public:
  // Throws InputError when the parameters are invalid or width < window.
  SadMatcher(int width, const MatchParams& params);
  ~SadMatcher();
  SadMatcher(const SadMatcher&) = delete;
  SadMatcher& operator=(const SadMatcher&) = delete;

  // Starts a new frame (forgets every pushed row).
  void reset();

  // Pushes input row number rows_pushed() of both images (width bytes each). When w rows have been
  // pushed, writes output row (rows_pushed() - 1 - r) into out_row (width bytes, border columns 0)
  // and returns true. Output rows 0..r-1 and H-r..H-1 are border rows: all 0, never produced here.
  bool push(const uint8_t* left_row, const uint8_t* right_row, uint8_t* out_row);

  int rows_pushed() const { return rows_pushed_; }
  int width() const { return width_; }
  const MatchParams& params() const { return params_; }

  // Name of the instruction-set variant chosen at run time ("avx512", "avx2" or "generic").
  static const char* kernel_name();
  // The variants this CPU can run, and a way to force one (tests check that all agree; the
  // benchmark compares them). Not thread-safe: call before matching starts.
  static std::vector<std::string> available_kernels();
  static void select_kernel(const std::string& name);

 private:
  struct Kernel;
  int width_;
  MatchParams params_;
  int rows_pushed_ = 0;
  std::unique_ptr<Kernel> kernel_;
};

// Whole-frame convenience: left/right/out are width x height, rows `stride` bytes apart.
// Throws InputError when the image is smaller than the window.
void match(const uint8_t* left, const uint8_t* right, int width, int height, std::ptrdiff_t stride,
           const MatchParams& params, uint8_t* out, std::ptrdiff_t out_stride);

std::vector<uint8_t> match(const std::vector<uint8_t>& left, const std::vector<uint8_t>& right, int width,
                           int height, const MatchParams& params);

}  // namespace stereovp::golden
