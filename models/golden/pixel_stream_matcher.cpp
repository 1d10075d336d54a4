#include "pixel_stream_matcher.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "errors.h"
#include "matcher.h"

namespace stereovp::golden {

PixelStreamMatcher::PixelStreamMatcher(int width, int height, const MatchParams& params)
    : width_(width), height_(height), p_(params), r_((params.window - 1) / 2) {
  validate(params);
  if (width < params.window || height < params.window)
    throw InputError("image " + std::to_string(width) + "x" + std::to_string(height) + " is smaller than the " +
                     std::to_string(params.window) + "x" + std::to_string(params.window) + " window");
  const size_t n = size_t(width) * size_t(height);
  left_.assign(n, 0);
  out_.assign(n, 0);
  if (params.window <= kMaxStreamWindow16) {
    // The instruction set SadMatcher chose (or a test forced with select_kernel()).
    const std::string isa = SadMatcher::kernel_name();
    for (const StreamKernel* k : {&generic::kStreamKernel, &avx2::kStreamKernel, &avx512::kStreamKernel})
      if (isa == k->name) kernel_ = k;
    if (!kernel_) throw std::logic_error("PixelStreamMatcher: no stream kernel for instruction set '" + isa + "'");
    stride_ = (params.range + kernel_->lanes - 1) / kernel_->lanes * kernel_->lanes;
    col16_sad_.assign(size_t(width) * size_t(stride_), 0);
    col16_sim_.assign(size_t(width) * size_t(stride_), 0);
    win16_sad_.assign(size_t(stride_), 0);
    win16_sim_.assign(size_t(stride_), 0);
    // The kernel reads whole vectors of mirrored right pixels: up to stride_ bytes past a row.
    right_mirror_.assign(n + size_t(stride_), 0);
    return;
  }
  right_.assign(n, 0);  // the scalar path's first window reads the rows in their own order
  right_mirror_.assign(n, 0);
  col_sad_.assign(size_t(width) * size_t(params.range), 0);
  col_sim_.assign(size_t(width) * size_t(params.range), 0);
  sum_sad_.assign(size_t(params.range), 0);
  sum_sim_.assign(size_t(params.range), 0);
}

// The vector path: pixels c0 .. c1-1 of row y_ are in; their columns for every d and (from
// column w - 1 on) output pixels c - r of row y_ - r.
void PixelStreamMatcher::run16(int c0, int c1) {
  const StreamRow row{left_.data(),      right_mirror_.data(), width_,            p_.window,
                      p_.range,          p_.threshold,         stride_,           y_,
                      col16_sad_.data(), col16_sim_.data(),    win16_sad_.data(), win16_sim_.data(),
                      &out_[size_t(y_ - r_) * size_t(width_)]};
  kernel_->run(row, c0, c1);
}

void PixelStreamMatcher::reset() {
  pushed_ = 0;
  x_ = y_ = 0;
  std::fill(out_.begin(), out_.end(), 0);
}

// The scalar path (w > 15). Column sums at column c over rows row-w+1 .. row, for every candidate d with c - d >= 0:
// from scratch on the first full window, then incrementally (add the entering row, subtract
// the leaving one), exactly like the row-major golden matcher.
void PixelStreamMatcher::column(int c, int row) {
  const int w = p_.window, D = p_.range, W = width_;
  const int dmax = std::min(D - 1, c);
  uint32_t* cs = &col_sad_[size_t(c) * size_t(D)];
  uint32_t* cm = &col_sim_[size_t(c) * size_t(D)];
  const int T = p_.threshold;
  auto diff = [&](int y, int d) {
    return std::abs(int(left_[size_t(y) * size_t(W) + size_t(c)]) - int(right_[size_t(y) * size_t(W) + size_t(c - d)]));
  };
  if (row == w - 1) {
    for (int d = 0; d <= dmax; ++d) {
      uint32_t s = 0, m = 0;
      for (int y = 0; y < w; ++y) {
        const int a = diff(y, d);
        s += uint32_t(a);
        m += a < T;
      }
      cs[d] = s;
      cm[d] = m;
    }
  } else {
    // diff(row, d) and diff(leave, d) with the right pixels c - d read forward from the mirrored
    // rows (rn[d] == right(row, c - d)): a contiguous loop over d that vectorizes.
    const int leave = row - w;
    const int ln = left_[size_t(row) * size_t(W) + size_t(c)], lo = left_[size_t(leave) * size_t(W) + size_t(c)];
    const uint8_t* __restrict rn = &right_mirror_[size_t(row) * size_t(W) + size_t(W - 1 - c)];
    const uint8_t* __restrict ro = &right_mirror_[size_t(leave) * size_t(W) + size_t(W - 1 - c)];
    uint32_t* __restrict s = cs;
    uint32_t* __restrict m = cm;
    for (int d = 0; d <= dmax; ++d) {
      const int an = std::abs(ln - int(rn[d])), ao = std::abs(lo - int(ro[d]));
      s[d] = uint32_t(int(s[d]) + an - ao);
      m[d] = uint32_t(int(m[d]) + (an < T) - (ao < T));
    }
  }
}

// Output pixel (c - r, row - r): minimum of packed keys, smallest SAD, then largest SIM, then d.
// The window sums run along the row (add the entering column, subtract the leaving one); a
// candidate that becomes valid at this column (d = x - r) is summed in full. Loops run over d
// (contiguous) so that they vectorize.
void PixelStreamMatcher::select(int c, int row) {
  const int w = p_.window, D = p_.range;
  const int x = c - r_, y = row - r_;
  const int n = std::min(D - 1, x - r_) + 1;  // candidates 0 .. n-1
  uint32_t* s = sum_sad_.data();
  uint32_t* m = sum_sim_.data();
  const int running = c == w - 1 ? 0 : std::min(n, c - w + 1);  // d <= c - w: column c - w is valid
  if (running > 0) {
    const uint32_t* cs_in = &col_sad_[size_t(c) * size_t(D)];
    const uint32_t* cm_in = &col_sim_[size_t(c) * size_t(D)];
    const uint32_t* cs_out = &col_sad_[size_t(c - w) * size_t(D)];
    const uint32_t* cm_out = &col_sim_[size_t(c - w) * size_t(D)];
    for (int d = 0; d < running; ++d) {
      s[d] = s[d] + cs_in[d] - cs_out[d];
      m[d] = m[d] + cm_in[d] - cm_out[d];
    }
  }
  for (int d = running; d < n; ++d) {
    uint32_t ss = 0, mm = 0;
    for (int j = c - w + 1; j <= c; ++j) {
      ss += col_sad_[size_t(j) * size_t(D) + size_t(d)];
      mm += col_sim_[size_t(j) * size_t(D) + size_t(d)];
    }
    s[d] = ss;
    m[d] = mm;
  }
  const uint64_t sim_max = uint64_t(w) * uint64_t(w);
  uint64_t best = ~uint64_t(0);
  for (int d = 0; d < n; ++d) best = std::min(best, (uint64_t(s[d]) << 24) | ((sim_max - m[d]) << 8) | uint64_t(d));
  out_[size_t(y) * size_t(width_) + size_t(x)] = uint8_t(best & 0xFF);
}

void PixelStreamMatcher::push(const uint8_t* left, const uint8_t* right, size_t n) {
  while (n > 0 && y_ < height_) {  // past the frame: ignored until reset()
    // The rest of this row, or of the pixels given.
    const int run = int(std::min(n, size_t(width_ - x_)));
    const size_t row = size_t(y_) * size_t(width_);
    std::copy(left, left + run, &left_[row + size_t(x_)]);
    std::reverse_copy(right, right + run, &right_mirror_[row + size_t(width_ - x_ - run)]);
    if (!kernel_) std::copy(right, right + run, &right_[row + size_t(x_)]);
    if (y_ >= p_.window - 1) {
      if (kernel_) {
        run16(x_, x_ + run);
      } else {
        for (int c = x_; c < x_ + run; ++c) {
          column(c, y_);
          if (c >= p_.window - 1) select(c, y_);
        }
      }
    }
    left += run;
    right += run;
    n -= size_t(run);
    pushed_ += uint64_t(run);
    x_ += run;
    if (x_ == width_) {
      x_ = 0;
      ++y_;
    }
  }
}

}  // namespace stereovp::golden
