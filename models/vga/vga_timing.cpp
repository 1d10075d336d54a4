#include "vga/vga_timing.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "golden/errors.h"

namespace stereovp::vga {

VgaTiming::VgaTiming(const TimingConfig& cfg) : cfg_(cfg) {
  if (cfg.pixel_hz == 0) throw InputError("vga: pixel clock must be > 0 Hz");
  if (cfg.pixel_hz > kMaxPixelHz)
    throw InputError("vga: pixel clock " + std::to_string(cfg.pixel_hz) + " Hz out of range (at most 1000 MHz)");
  clk_.hz = cfg.pixel_hz;
  clk_.phase_ps = cfg.phase_ps;
}

TimingConfig VgaTiming::config_mhz(double f_mhz, ps_t phase_ps, std::uint64_t start_edge) {
  if (!std::isfinite(f_mhz) || f_mhz <= 0.0 || f_mhz > double(kMaxPixelHz) / 1e6) {
    std::ostringstream os;
    os << "vga: pixel clock " << f_mhz << " MHz out of range (0, 1000]";
    throw InputError(os.str());
  }
  TimingConfig c;
  c.pixel_hz = static_cast<std::uint64_t>(std::llround(f_mhz * 1e6));
  if (c.pixel_hz == 0) throw InputError("vga: pixel clock rounds to 0 Hz");
  c.phase_ps = phase_ps;
  c.start_edge = start_edge;
  return c;
}

std::uint64_t VgaTiming::edge(std::uint64_t f, unsigned l, unsigned p) const {
  if (l >= kVTotal || p >= kHTotal)
    throw std::out_of_range("vga: line " + std::to_string(l) + " / pixel " + std::to_string(p) + " out of range");
  return cfg_.start_edge + f * kFrameClocks + std::uint64_t(l) * kHTotal + p;
}

PixelPos VgaTiming::position(std::uint64_t e) const {
  if (e < cfg_.start_edge)
    throw std::out_of_range("vga: edge " + std::to_string(e) + " is before the first frame");
  const std::uint64_t rel = e - cfg_.start_edge;
  const std::uint64_t r = rel % kFrameClocks;
  return PixelPos{rel / kFrameClocks, static_cast<unsigned>(r / kHTotal), static_cast<unsigned>(r % kHTotal)};
}

std::uint64_t VgaTiming::word_edge(std::uint64_t f, unsigned l, unsigned w) const {
  if (l >= kVActive || w >= kWordsPerLine)
    throw std::out_of_range("vga: word " + std::to_string(w) + " of line " + std::to_string(l) + " is not active video");
  return edge(f, l, w * kPixelsPerWord);
}

std::uint64_t VgaTiming::slot_edge(std::uint64_t n) const {
  const std::uint64_t f = n / kWordsPerFrame, r = n % kWordsPerFrame;
  return word_edge(f, static_cast<unsigned>(r / kWordsPerLine), static_cast<unsigned>(r % kWordsPerLine));
}

std::uint64_t VgaTiming::next_word_edge(std::uint64_t e) const {
  if (e <= cfg_.start_edge) return cfg_.start_edge;
  // position(e), and the edges relative to e: edge(f, l, 0) = e - pixel, edge(f + 1, 0, 0) =
  // e - r + kFrameClocks (asked once per read request: no range-checked edge() calls).
  const std::uint64_t r = (e - cfg_.start_edge) % kFrameClocks;
  const unsigned line = static_cast<unsigned>(r / kHTotal), pixel = static_cast<unsigned>(r % kHTotal);
  if (line < kVActive) {
    const unsigned x = (pixel + kPixelsPerWord - 1) / kPixelsPerWord * kPixelsPerWord;
    if (x < kHActive) return e - pixel + x;
    if (line + 1 < kVActive) return e - pixel + kHTotal;
  }
  return e - r + kFrameClocks;
}

Interval VgaTiming::frame(std::uint64_t f) const { return {time(f, 0, 0), time(f + 1, 0, 0)}; }

Interval VgaTiming::line(std::uint64_t f, unsigned l) const {
  const ps_t b = time(f, l, 0);
  return {b, l + 1 < kVTotal ? time(f, l + 1, 0) : time(f + 1, 0, 0)};
}

Interval VgaTiming::active(std::uint64_t f, unsigned l) const {
  if (l >= kVActive) throw std::out_of_range("vga: line " + std::to_string(l) + " has no active video");
  return {time(f, l, 0), time(f, l, kHActive)};
}

Interval VgaTiming::hblank(std::uint64_t f, unsigned l) const { return {time(f, l, kHActive), line(f, l).end_ps}; }

Interval VgaTiming::hsync(std::uint64_t f, unsigned l) const { return {time(f, l, kHSyncBegin), time(f, l, kHSyncEnd)}; }

Interval VgaTiming::vactive(std::uint64_t f) const { return {time(f, 0, 0), time(f, kVActive, 0)}; }

Interval VgaTiming::vblank(std::uint64_t f) const { return {time(f, kVActive, 0), time(f + 1, 0, 0)}; }

Interval VgaTiming::vsync(std::uint64_t f) const { return {time(f, kVSyncBegin, 0), time(f, kVSyncEnd, 0)}; }

ps_t VgaTiming::frame_period_ps(std::uint64_t f) const { return time(f + 1, 0, 0) - time(f, 0, 0); }

}  // namespace stereovp::vga
