#include "pu/pu_model_core.h"

#include <stdexcept>
#include <string>

namespace stereovp::pu {

namespace {
constexpr int kPipe = 4;  // stereo_pu.v PIPE: linebuf column, window, key, disparity registers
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
  if (!border) {
    const uint64_t need = uint64_t(yo_ + r_) * uint64_t(width_) + uint64_t(xo_ + r_) + 1;
    if (matcher_->pushed() < need) throw std::logic_error("PuModelCore: output pixel packed before its input arrived");
  }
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

}  // namespace stereovp::pu
