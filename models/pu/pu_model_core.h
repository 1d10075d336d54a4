#pragma once
// The processing unit's fast core: the golden matcher behind the same pins as the Verilated RTL.
// The control of rtl/pu/stereo_pu.v (start/busy/done, the global step enable, rinc/winc, word
// packing, the pipeline lead of r*W + r + 4 steps, the stall counter) is re-stated here register
// for register, and the datapath is golden::PixelStreamMatcher: each output pixel is taken from
// it at the step the RTL packs it, when the pixel (x + r, y + r) it depends on has always been
// consumed. So for any pattern of empty/full inputs, the pins -- and hence timing, stalls and
// images -- are identical to the RTL's (tests/pu/test_pu_model_core.cpp checks that cycle by
// cycle), at a fraction of the cost. Needs neither Verilator nor SystemC (target stereovp_pu_model);
// its window and range come from golden's architecture table.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "golden/pixel_stream_matcher.h"
#include "pu/pu_core.h"

namespace stereovp::pu {

class PuModelCore final : public PuCore {
 public:
  explicit PuModelCore(int arch);  // throws std::invalid_argument outside 1..5

  void set_inputs(const PuInputs& in) override { in_ = in; }
  PuOutputs outputs() const override;
  void clock() override;
  PuOutputs step(const PuInputs& in) override;  // the same, with outputs() and clock() inlined
  int arch() const override { return arch_; }
  void open_waveform(const WaveformRequest&) override {  // nothing to dump: no RTL
    throw std::runtime_error("the model core has no RTL signals to dump (a waveform needs the rtl core)");
  }
  // Not busy and no start: clock() changes no register (the stall count needs stepping or pend).
  bool idle_edges_are_noops() const override { return true; }

  // PuCore::run_settled as counters: the run's length in closed form, rinc/winc per word, the
  // matcher called once per run instead of a push per edge.
  void run_settled(SettledRun& run) override;

 private:
  void check_inputs_arrived(int x_last, int y, uint64_t pushed) const;
  static constexpr uint64_t kNone = ~uint64_t(0);
  uint64_t nth_word_end(int x, uint64_t n, uint64_t left) const;
  uint64_t take_inputs(SettledRun& s, uint64_t n);
  int word_end(int x) const { return std::min(x | 3, wm1_); }  // the last pixel of x's word
  uint32_t packed_word(int y, int x0, int x1) const;
  bool busy() const { return stepping_ || pend_; }
  bool enable() const;
  void edge();
  int arch_, window_, range_, r_;
  PuInputs in_;
  // The RTL's registers.
  bool stepping_ = false, pend_ = false, done_ = false, in_act_ = false, out_act_ = false;
  uint32_t frames_ = 0, stalls_ = 0;
  int wm1_ = 0, wmr_ = 0, hm1_ = 0, hmr_ = 0, threshold_ = 0;
  int xi_ = 0, yi_ = 0, xo_ = 0, yo_ = 0;
  int64_t lead_ = 0;
  uint32_t acc_ = 0, wdata_ = 0;
  int width_ = 0, height_ = 0;
  std::unique_ptr<golden::PixelStreamMatcher> matcher_;
  int matcher_width_ = -1, matcher_height_ = -1, matcher_threshold_ = -1;
  // Scratch of run_settled(), kept to avoid allocations.
  std::vector<uint8_t> run_left_, run_right_;
};

}  // namespace stereovp::pu
