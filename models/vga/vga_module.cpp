#include "vga/vga_module.h"

#include <stdexcept>
#include <string>

#include "golden/errors.h"
#include "time/sc_now.h"

namespace stereovp::vga {

void VgaModule::validate(const VgaModuleConfig& c) {
  if (c.wake_lines < 1 || c.wake_lines > VgaTiming::kVTotal)
    throw InputError("vga: wake_lines = " + std::to_string(c.wake_lines) + " out of range (1..525)");
  // Between two wake-ups the horizon stays put while time moves on by wake_lines; and whoever asks
  // the FIFO when the next read comes (the controller's idle jump when the FIFO is full) may have
  // to look across a whole vertical blanking (45 lines) to the next frame's first line.
  const unsigned min_ahead = c.wake_lines + kMinLookaheadBeyondWake;
  if (c.lookahead_lines < min_ahead)
    throw InputError("vga: lookahead_lines = " + std::to_string(c.lookahead_lines) + " must be >= wake_lines + " +
                     std::to_string(kMinLookaheadBeyondWake) + " = " + std::to_string(min_ahead) +
                     " (the next read can lie a whole vertical blanking ahead)");
}

VgaModule::VgaModule(sc_core::sc_module_name name, const VgaModuleConfig& cfg)
    : sc_core::sc_module(name), cfg_(cfg), scanout_((validate(cfg), cfg.scanout)) {
  if (sc_core::sc_get_time_resolution() != sc_core::sc_time(1, sc_core::SC_PS))
    throw std::logic_error("vga: the pixel-clock edges need SystemC's time resolution of 1 ps (timing::now_ps)");
  // Declared from the start, so a producer or controller running first at time 0 finds a horizon.
  scanout_.declare_through_line(cfg_.lookahead_lines);
  SC_THREAD(run);
}

void VgaModule::attach(mem::AsyncFifo& fifo) {
  scanout_.attach_to(fifo);
  fifo_ = &fifo;
}

void VgaModule::run() {
  run_keeping_input_errors([this] { run_body(); });
}

void VgaModule::run_body() {
  const VgaTiming& t = scanout_.timing();
  const timing::Clock& clk = t.clock();
  const std::uint64_t s = t.config().start_edge;
  constexpr std::uint64_t kL = VgaTiming::kHTotal, kF = VgaTiming::kVTotal, kEnd = VgaTiming::kVActive;
  auto line_time = [&](std::uint64_t n) { return clk.edge(s + n * kL); };  // start of absolute line n
  for (;;) {
    const ps_t now = timing::now_ps();
    ++wakes_;
    const std::uint64_t k = clk.at_or_after(now);
    std::uint64_t line = k <= s ? 0 : (k - s) / kL;  // absolute line holding edge k
    scanout_.declare_through_line(line + cfg_.lookahead_lines);
    if (fifo_ && cfg_.flush) fifo_->advance_attached_to(now);
    // Frames may also have been completed by the controller's flag queries, possibly ahead of
    // SystemC time; signal those whose last read edge has passed.
    bool signal = false;
    while (signalled_ < scanout_.frames_shown() && scanout_.frame_complete_time(signalled_) <= now) {
      ++signalled_;
      signal = true;
    }
    if (signal) frame_event_.notify(sc_core::SC_ZERO_TIME);
    if (scanout_.done()) return;
    const std::uint64_t frames = scanout_.config().frames;
    if (frames != 0 && (!fifo_ || !cfg_.flush) && now >= scanout_.frame_complete_time(frames - 1)) return;
    // Next wake-up: the first line start after now that is a multiple of wake_lines or the end of a
    // frame's active video (line 480, just after its last read edge).
    while (line_time(line) <= now) ++line;
    const std::uint64_t w = cfg_.wake_lines;
    const std::uint64_t a = (line + w - 1) / w * w;
    std::uint64_t b = line / kF * kF + kEnd;
    if (b < line) b += kF;
    const ps_t next = line_time(std::min(a, b));
    wait(timing::sc_ps(next - now));
  }
}

}  // namespace stereovp::vga
