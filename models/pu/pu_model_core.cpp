#include "pu/pu_model_core.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace stereovp::pu {

namespace {
constexpr int kPipe = 4;  // stereo_pu.v PIPE: linebuf column, window, key, disparity registers
// Words and pixel bytes are copied as they lie in memory: pixel x in byte x mod 4.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "PuModelCore::run_settled assumes a little-endian host");
}

PuModelCore::PuModelCore(int arch) : arch_(arch) {
  const golden::ArchSpec& a = pu_arch_spec(arch);
  window_ = a.window;
  range_ = a.range;
  r_ = (window_ - 1) / 2;
}

bool PuModelCore::enable() const {
  const bool in_ok = !in_act_ || (!in_.l_empty && !in_.r_empty);
  const bool out_ok = !(pend_ && in_.o_full);
  return stepping_ && in_ok && out_ok;
}

PuOutputs PuModelCore::outputs() const {
  PuOutputs o;
  o.busy = busy();
  o.done = done_;
  o.frame_count = frames_;
  o.stall_count = stalls_;
  const bool word_in = ((xi_ & 3) == 3) || (xi_ == wm1_);
  o.l_rinc = enable() && in_act_ && word_in;
  o.r_rinc = o.l_rinc;
  o.o_winc = pend_ && !in_.o_full;
  o.o_wdata = wdata_;
  return o;
}

PuOutputs PuModelCore::step(const PuInputs& in) {
  in_ = in;
  const PuOutputs o = outputs();
  edge();
  return o;
}

void PuModelCore::clock() { edge(); }

// The rising edge: clock() and, inlined, step().
[[gnu::always_inline]] inline void PuModelCore::edge() {
  if (in_.rst) {
    stepping_ = pend_ = done_ = false;
    frames_ = stalls_ = 0;
    in_act_ = out_act_ = false;
    return;
  }
  if (in_.start && !busy()) {  // init
    width_ = in_.width;
    height_ = in_.height;
    threshold_ = in_.threshold;
    stepping_ = true;
    done_ = false;
    stalls_ = 0;
    wm1_ = width_ - 1;
    wmr_ = width_ - r_;
    hm1_ = height_ - 1;
    hmr_ = height_ - r_;
    xi_ = yi_ = xo_ = yo_ = 0;
    in_act_ = true;
    out_act_ = false;
    lead_ = int64_t(r_) * width_ + r_ + kPipe - 1;
    // The matcher holds W, H and T: a frame with other values needs a new one.
    if (!matcher_ || matcher_width_ != width_ || matcher_height_ != height_ || matcher_threshold_ != threshold_) {
      matcher_ = std::make_unique<golden::PixelStreamMatcher>(width_, height_,
                                                              golden::MatchParams{window_, range_, threshold_});
      matcher_width_ = width_;
      matcher_height_ = height_;
      matcher_threshold_ = threshold_;
    } else {
      matcher_->reset();
    }
    return;
  }
  const bool en = enable();
  const bool winc = pend_ && !in_.o_full;
  if ((stepping_ && !en) || (!stepping_ && pend_ && in_.o_full)) ++stalls_;
  if (winc) {
    pend_ = false;
    if (!stepping_) {
      done_ = true;
      ++frames_;
    }
  }
  if (!en) return;
  if (in_act_) {
    const int sh = 8 * (xi_ & 3);
    matcher_->push(uint8_t(in_.l_rdata >> sh), uint8_t(in_.r_rdata >> sh));
    if (xi_ == wm1_ && yi_ == hm1_) in_act_ = false;
    if (xi_ == wm1_) {
      xi_ = 0;
      ++yi_;
    } else {
      ++xi_;
    }
  }
  if (!out_act_) {
    if (lead_ == 0) out_act_ = true;
    --lead_;
    return;
  }
  // The pixel the RTL packs now; the matcher must already have its (x + r, y + r).
  const bool border = xo_ < r_ || xo_ >= wmr_ || yo_ < r_ || yo_ >= hmr_;
  if (!border) check_inputs_arrived(xo_, yo_, matcher_->pushed());
  const uint32_t v = border ? 0 : matcher_->disparity(xo_, yo_);
  uint32_t word_cur;
  switch (xo_ & 3) {
    case 0: word_cur = v; break;
    case 1: word_cur = (v << 8) | (acc_ & 0xFF); break;
    case 2: word_cur = (v << 16) | (acc_ & 0xFFFF); break;
    default: word_cur = (v << 24) | (acc_ & 0xFFFFFF); break;
  }
  const bool word_out = ((xo_ & 3) == 3) || (xo_ == wm1_);
  if (word_out) {
    wdata_ = word_cur;
    pend_ = true;
  }
  acc_ = word_cur & 0xFFFFFF;
  if (xo_ == wm1_ && yo_ == hm1_) {
    stepping_ = false;
    out_act_ = false;
  }
  if (xo_ == wm1_) {
    xo_ = 0;
    ++yo_;
  } else {
    ++xo_;
  }
}

// The non-border pixels of row y up to x_last need pixel (x + r, y + r) in the matcher.
void PuModelCore::check_inputs_arrived(int x_last, int y, uint64_t pushed) const {
  const int x = std::min(x_last, wmr_ - 1);
  if (y < r_ || y >= hmr_ || x < r_) return;  // only border pixels
  const uint64_t need = uint64_t(y + r_) * uint64_t(width_) + uint64_t(x + r_) + 1;
  if (pushed < need) throw std::logic_error("PuModelCore: output pixel packed before its input arrived");
}

// Pixels x0 .. x1 of output row y as the RTL packs them (pixel x in byte x mod 4; the matcher's
// border pixels are 0 as the RTL's).
uint32_t PuModelCore::packed_word(int y, int x0, int x1) const {
  uint32_t w = 0;
  std::memcpy(&w, &matcher_->output()[size_t(y) * size_t(width_) + size_t(x0)], size_t(x1 - x0 + 1));
  return w;
}

// Offset, in pixels from (x, y), of the last pixel of the n-th word (n >= 1) from there on, or
// kNone if that word lies beyond the `left` pixels remaining in the frame.
uint64_t PuModelCore::nth_word_end(int x, uint64_t n, uint64_t left) const {
  uint64_t offset = 0;
  for (;;) {
    const int end = word_end(x);
    const uint64_t at = offset + uint64_t(end - x);
    if (at >= left) return kNone;
    if (--n == 0) return at;
    offset = at + 1;
    x = end == wm1_ ? 0 : end + 1;
  }
}

// A settled run in counters. Every edge takes one input pixel while any are left (rinc at each
// word's last pixel) and counts the pipeline lead down or packs one output pixel (winc on the
// edge after each word's last pixel); so the run's length is the first of: its limit, the edge
// after the max_reads-th read or the max_writes-th write, the edge after the frame's last write.
// Then the input words are taken in one pass, the matcher is called once, and the output words
// are read from it in a second pass: each was final when the RTL packed it (checked against the
// pixels in by then), and later pixels do not change it.
void PuModelCore::run_settled(SettledRun& s) {
  if (!busy() || s.max_reads == 0 || s.max_writes == 0)
    throw std::logic_error("PuModelCore: settled run outside a frame or with nothing settled");
  in_.rst = in_.start = in_.l_empty = in_.r_empty = in_.o_full = false;
  s.read_edges.clear();
  s.write_edges.clear();
  s.write_words.clear();
  const uint64_t W = uint64_t(width_);
  const uint64_t lead_edges = stepping_ && !out_act_ ? uint64_t(lead_ + 1) : 0;
  const uint64_t in_left = in_act_ ? uint64_t(hm1_ - yi_) * W + uint64_t(width_ - xi_) : 0;
  const uint64_t out_left = stepping_ ? uint64_t(hm1_ - yo_) * W + uint64_t(width_ - xo_) : 0;
  const uint64_t carried = pend_ ? 1 : 0;  // a word packed before the run, written at its first edge
  // The last word's write: the edge after its last pixel is packed (or the carried one).
  const uint64_t frame_end = stepping_ ? lead_edges + out_left : 0;
  uint64_t edges = std::min(s.max_edges, frame_end + 1);
  const uint64_t read = nth_word_end(xi_, s.max_reads, in_left);
  if (read != kNone) edges = std::min(edges, read + 1);
  if (carried == s.max_writes) {
    edges = 1;
  } else if (stepping_) {
    const uint64_t packed = nth_word_end(xo_, s.max_writes - carried, out_left);
    if (packed != kNone) edges = std::min(edges, lead_edges + packed + 2);
  }
  s.edges = edges;
  const uint64_t taken = take_inputs(s, std::min(edges, in_left));
  // Outputs: the carried word, the lead, then one pixel per edge.
  if (carried) s.write_edges.push_back(0), s.write_words.push_back(wdata_);
  pend_ = false;
  const uint64_t lead = std::min(edges, lead_edges);
  lead_ -= int64_t(lead);
  if (lead_edges && lead == lead_edges) out_act_ = true;
  const uint64_t pack = stepping_ ? std::min(edges - lead, out_left) : 0;
  const uint64_t pushed0 = matcher_->pushed() - taken;
  for (uint64_t done = 0; done < pack;) {
    const int end = word_end(xo_);
    const int n = int(std::min(uint64_t(end - xo_ + 1), pack - done));
    const int last = xo_ + n - 1;
    const uint64_t e = lead + done + uint64_t(n) - 1;  // the edge packing `last`
    check_inputs_arrived(last, yo_, pushed0 + std::min(e + 1, taken));
    const uint32_t w = packed_word(yo_, xo_ & ~3, last);
    acc_ = w & 0xFFFFFF;
    if (last == end) {  // word_out: winc on the next edge, in this run or pending
      wdata_ = w;
      if (e + 1 < edges) s.write_edges.push_back(e + 1), s.write_words.push_back(w);
      else pend_ = true;
    }
    if (last == wm1_ && yo_ == hm1_) stepping_ = out_act_ = false;
    if (last == wm1_) {
      xo_ = 0;
      ++yo_;
    } else {
      xo_ = last + 1;
    }
    done += uint64_t(n);
  }
  s.frame_ended = !stepping_ && !pend_;  // the last word written at the run's last edge
  if (s.frame_ended) {
    done_ = true;
    ++frames_;
  }
}

// The first n input pixels from the head words (one per edge, rinc at each word's last pixel),
// into the matcher in one call; returns n.
uint64_t PuModelCore::take_inputs(SettledRun& s, uint64_t n) {
  if (run_left_.size() < n + 4) run_left_.resize(n + 4), run_right_.resize(n + 4);  // + a word's stores
  size_t word = 0;
  for (uint64_t done = 0; done < n;) {
    const int end = word_end(xi_);
    const int k = int(std::min(uint64_t(end - xi_ + 1), n - done));
    // Pixel x of a line in byte x mod 4 (docs/rtl.md): a word's bytes from x on, as they lie.
    const uint32_t l = s.l_words[word] >> (8 * (xi_ & 3)), r = s.r_words[word] >> (8 * (xi_ & 3));
    std::memcpy(&run_left_[done], &l, 4);
    std::memcpy(&run_right_[done], &r, 4);
    const int last = xi_ + k - 1;
    if (last == end) s.read_edges.push_back(done + uint64_t(k) - 1), ++word;
    if (last == wm1_ && yi_ == hm1_) in_act_ = false;
    if (last == wm1_) {
      xi_ = 0;
      ++yi_;
    } else {
      xi_ = last + 1;
    }
    done += uint64_t(k);
  }
  matcher_->push(run_left_.data(), run_right_.data(), n);
  return n;
}

}  // namespace stereovp::pu
