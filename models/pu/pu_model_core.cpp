#include "pu/pu_model_core.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "golden/arch.h"

namespace stereovp::pu {

namespace {
constexpr int kPipe = 4;  // stereo_pu.v PIPE: linebuf column, window, key, disparity registers
}

PuModelCore::PuModelCore(int arch) : arch_(arch) {
  if (arch < 1 || arch > 5) throw std::invalid_argument("PU arch must be 1..5, got " + std::to_string(arch));
  const auto& a = golden::arch_spec(arch);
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
  for (int x = x1; x >= x0; --x) w = (w << 8) | matcher_->disparity(x, y);
  return w;
}

// The edges of a settled run go by in stretches that end where something happens: an input
// word's last pixel (rinc), an output word's last pixel (winc on the next edge), the end of the
// pipeline lead, or the run's limit. Inside a stretch every edge takes one input pixel and packs
// one output pixel (or counts the lead down), so a stretch is a few additions. The input pixels
// go to the matcher in one call at the end, before the packed words are read from it: each was
// final when the RTL packed it (checked against the pixels in by then), and later pixels do not
// change it.
void PuModelCore::run_settled(SettledRun& s) {
  if (!busy() || s.max_reads == 0 || s.max_writes == 0)
    throw std::logic_error("PuModelCore: settled run outside a frame or with nothing settled");
  in_.rst = in_.start = in_.l_empty = in_.r_empty = in_.o_full = false;
  s.edges = 0;
  s.read_edges.clear();
  s.write_edges.clear();
  s.write_words.clear();
  s.frame_ended = false;
  // Every pixel taken belongs to a word read in the run (at its last pixel), or to the word
  // at the head when the run stops.
  const size_t max_pixels = 4 * size_t(std::min<uint64_t>(s.max_reads, s.max_edges) + 1);
  if (run_left_.size() < max_pixels) run_left_.resize(max_pixels), run_right_.resize(max_pixels);
  size_t pixels = 0;
  run_packed_.clear();
  const uint64_t pushed0 = matcher_->pushed();
  const bool carried = pend_;  // a word packed before the run, written at its first edge
  const uint32_t carried_word = wdata_;
  uint64_t e = 0;
  while (e < s.max_edges) {
    bool stop = false;
    if (pend_) {  // winc at edge e
      pend_ = false;
      s.write_edges.push_back(e);
      if (!stepping_) {  // the frame's last word
        done_ = true;
        ++frames_;
        ++e;
        s.frame_ended = true;
        break;
      }
      stop = s.write_edges.size() == s.max_writes;
    }
    // stepping_ (busy, and the last pixel not packed yet): edges e .. e + len - 1 all step.
    uint64_t len = stop ? 1 : s.max_edges - e;
    if (in_act_) len = std::min(len, uint64_t(word_end(xi_) - xi_ + 1));
    len = std::min(len, out_act_ ? uint64_t(word_end(xo_) - xo_ + 1) : uint64_t(lead_ + 1));
    const int n = int(len);
    if (in_act_) {
      const size_t word = s.read_edges.size();
      const int sh = 8 * (xi_ & 3);
      for (int i = 0; i < n; ++i) {
        run_left_[pixels] = uint8_t(s.l_words[word] >> (sh + 8 * i));
        run_right_[pixels++] = uint8_t(s.r_words[word] >> (sh + 8 * i));
      }
      const int last = xi_ + n - 1;
      if (last == word_end(xi_)) {  // rinc at the stretch's last edge
        s.read_edges.push_back(e + len - 1);
        stop = stop || s.read_edges.size() == s.max_reads;
      }
      if (last == wm1_ && yi_ == hm1_) in_act_ = false;
      if (last == wm1_) {
        xi_ = 0;
        ++yi_;
      } else {
        xi_ = last + 1;
      }
    }
    if (out_act_) {
      const int last = xo_ + n - 1;
      run_packed_.push_back({yo_, xo_ & ~3, last, pushed0 + pixels});
      if (last == word_end(xo_)) pend_ = true;  // word_out: winc on the next edge
      if (last == wm1_ && yo_ == hm1_) stepping_ = out_act_ = false;
      if (last == wm1_) {
        xo_ = 0;
        ++yo_;
      } else {
        xo_ = last + 1;
      }
    } else {
      if (int64_t(len) == lead_ + 1) out_act_ = true;
      lead_ -= int64_t(len);
    }
    e += len;
    if (stop) break;
  }
  s.edges = e;
  matcher_->push(run_left_.data(), run_right_.data(), pixels);  // the matcher once per run
  if (carried) s.write_words.push_back(carried_word);
  fill_packed_words(s);
}

// The words packed during a settled run, from the matcher: stretches of one output word merge
// (the last one holds all its pixels so far); every complete word was written in the run or is
// pending for the next edge.
void PuModelCore::fill_packed_words(SettledRun& s) {
  for (size_t i = 0; i < run_packed_.size(); ++i) {
    const PackedWord& p = run_packed_[i];
    check_inputs_arrived(p.x1, p.y, p.pushed);
    const bool complete = p.x1 == word_end(p.x0);
    const bool last = i + 1 == run_packed_.size();
    if (!complete && !last) continue;  // the next stretch continues this word
    const uint32_t w = packed_word(p.y, p.x0, p.x1);
    if (last) acc_ = w & 0xFFFFFF;
    if (!complete) continue;
    wdata_ = w;
    if (s.write_words.size() < s.write_edges.size()) s.write_words.push_back(w);  // else pending: the next edge's
  }
}

std::unique_ptr<PuCore> make_pu_core(int arch, const std::string& core) {
  if (core == "rtl") return make_pu_core(arch);
  if (core == "model") return std::make_unique<PuModelCore>(arch);
  throw std::invalid_argument("PU core must be 'rtl' or 'model', got '" + core + "'");
}

}  // namespace stereovp::pu
