#pragma once
// Interface between PixelStreamMatcher and its per-instruction-set inner loops
// (stream_kernel.inc), chosen at run time like SadMatcher's (same select_kernel() switch).
#include <cstdint>

namespace stereovp::golden {

// One column's sums for every candidate d live in `stride` 16-bit lanes (the range padded to a
// whole number of vectors; lanes d > c hold garbage that no selected candidate reads). Columns of
// one row are `stride` apart. 16 bits hold a window sum for w <= 15 (kMaxStreamWindow16).
struct StreamRow {
  const uint8_t* left;    // the frame's left pixels, `width` per row
  const uint8_t* mirror;  // each right row reversed (+ stride bytes of slack after the last row)
  int width, window, range, threshold, stride;
  int row;                          // the row being pushed, >= window - 1
  uint16_t *col_sad, *col_sim;      // [width][stride]: sums over rows row-w+1 .. row, per column
  uint16_t *win_sad, *win_sim;      // [stride]: the running window sums of the last column done
  uint8_t* out;                     // output row row - r
};

struct StreamKernel {
  const char* name;  // as SadMatcher::kernel_name()
  int lanes;  // candidates per vector step; the stride is a multiple of it
  // Pixels c0 .. c1-1 of the row are in (c0 == 0 or c0 - 1 was done by an earlier call): for each
  // column c, its sums get diff(row, d) = |left - right(c - d)| (and diff < T) added and those of
  // row - w subtracted (on the first full row, row == w - 1: summed from scratch); the running
  // window sums along the row add column c and drop column c - w; from c = w - 1 on, output pixel
  // c - r is the minimum packed (SAD, w*w - SIM, d) over the valid candidates d <= c - w + 1.
  void (*run)(const StreamRow& row, int c0, int c1);
};

constexpr int kMaxStreamWindow16 = 15;

namespace generic { extern const StreamKernel kStreamKernel; }
namespace avx2 { extern const StreamKernel kStreamKernel; }
namespace avx512 { extern const StreamKernel kStreamKernel; }

}  // namespace stereovp::golden
