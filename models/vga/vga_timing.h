#pragma once
// VGA 640x480 @ 60 Hz timing (docs/vga.md, "Timing") on an exact integer-picosecond pixel clock.
//
// Coordinates: frame f, line l (0..524), pixel p (0..799). A line starts with its 640 active
// pixels, then 16 front porch, 96 HSYNC, 48 back porch; a frame starts with its 480 active lines,
// then 10 front porch, 2 VSYNC, 33 back porch lines. Pixel (f, l, p) is output during the
// pixel-clock period that begins at edge
//
//     edge(f, l, p) = start_edge + f * 420000 + l * 800 + p
//
// so the frame period is exactly 800 x 525 = 420000 pixel clocks. Syncs, blanking and active
// video are intervals of time computed from these edges; nothing here is evaluated per pixel.
#include <cstdint>

#include "time/time.h"

namespace stereovp::vga {

using timing::ps_t;

// Half-open time interval [begin_ps, end_ps).
struct Interval {
  ps_t begin_ps = 0, end_ps = 0;
  ps_t duration_ps() const { return end_ps - begin_ps; }
  bool contains(ps_t t) const { return t >= begin_ps && t < end_ps; }
};

struct PixelPos {
  std::uint64_t frame = 0;
  unsigned line = 0;   // 0..524
  unsigned pixel = 0;  // 0..799
  bool operator==(const PixelPos& o) const { return frame == o.frame && line == o.line && pixel == o.pixel; }
};

struct TimingConfig {
  std::uint64_t pixel_hz = 25175000;  // pixel clock in Hz (25.175 MHz: the VESA/DMT value)
  ps_t phase_ps = 0;                  // time of pixel-clock edge 0
  std::uint64_t start_edge = 0;       // edge index of frame 0, line 0, pixel 0 (first active pixel)
};

class VgaTiming {
 public:
  // Horizontal, in pixel clocks.
  static constexpr unsigned kHActive = 640, kHFront = 16, kHSync = 96, kHBack = 48;
  static constexpr unsigned kHTotal = kHActive + kHFront + kHSync + kHBack;  // 800
  static constexpr unsigned kHSyncBegin = kHActive + kHFront;                // 656
  static constexpr unsigned kHSyncEnd = kHSyncBegin + kHSync;                // 752
  // Vertical, in lines.
  static constexpr unsigned kVActive = 480, kVFront = 10, kVSync = 2, kVBack = 33;
  static constexpr unsigned kVTotal = kVActive + kVFront + kVSync + kVBack;  // 525
  static constexpr unsigned kVSyncBegin = kVActive + kVFront;                // 490
  static constexpr unsigned kVSyncEnd = kVSyncBegin + kVSync;                // 492
  static constexpr std::uint64_t kFrameClocks = std::uint64_t(kHTotal) * kVTotal;  // 420000
  // Both syncs are negative pulses in this mode (HSYNC/VSYNC low inside the sync intervals).
  static constexpr bool kHSyncActiveLow = true, kVSyncActiveLow = true;
  // Active video read through the FIFO: 4 pixels per 32-bit word.
  static constexpr unsigned kPixelsPerWord = 4;
  static constexpr unsigned kWordsPerLine = kHActive / kPixelsPerWord;        // 160
  static constexpr std::uint64_t kWordsPerFrame = std::uint64_t(kWordsPerLine) * kVActive;  // 76800

  // The three pixel clocks of the issue: VESA 25.175 MHz, Terasic's DE2-70 demos 25.000 MHz, the
  // board's 28.636 MHz oscillator (what the thesis' 28 MB/s suggests).
  static constexpr double kVesaMHz = 25.175, kTerasicMHz = 25.0, kBoardOscMHz = 28.636;
  static constexpr std::uint64_t kMaxPixelHz = 1000000000ULL;  // 1 GHz: keeps 1 ps edge resolution meaningful

  // Throws InputError on a zero or absurd pixel clock.
  explicit VgaTiming(const TimingConfig& cfg = {});
  // Pixel clock given in MHz (rounded to the Hz; 25.175 and 28.636 are exact). InputError if not
  // finite, <= 0 or above 1000 MHz.
  static TimingConfig config_mhz(double f_mhz, ps_t phase_ps = 0, std::uint64_t start_edge = 0);

  const TimingConfig& config() const { return cfg_; }
  const timing::Clock& clock() const { return clk_; }

  // Pixel-clock edge that starts pixel (f, l, p); std::out_of_range if l >= 525 or p >= 800.
  std::uint64_t edge(std::uint64_t f, unsigned l, unsigned p) const;
  ps_t time(std::uint64_t f, unsigned l, unsigned p) const { return clk_.edge(edge(f, l, p)); }
  // Inverse of edge(); std::out_of_range for an edge before start_edge.
  PixelPos position(std::uint64_t edge_index) const;
  static bool is_active(const PixelPos& p) { return p.line < kVActive && p.pixel < kHActive; }

  // The read edge of word w (0..159) of active line l (0..479): edge(f, l, 4w), the edge that
  // starts the word's first pixel (docs/vga.md, "Which edge reads which word").
  std::uint64_t word_edge(std::uint64_t f, unsigned l, unsigned w) const;
  // Word slot n = f * 76800 + l * 160 + w, counted from frame 0 (the n-th read request).
  std::uint64_t slot_edge(std::uint64_t n) const;
  // First read edge at or after edge index e (the closed form of the read schedule).
  std::uint64_t next_word_edge(std::uint64_t e) const;
  // Last read edge of frame f (line 479, pixel 636): once it is evaluated, frame f is complete.
  std::uint64_t last_word_edge(std::uint64_t f) const { return word_edge(f, kVActive - 1, kWordsPerLine - 1); }

  // Intervals in picoseconds, [begin, end).
  Interval frame(std::uint64_t f) const;                   // line 0 pixel 0 .. next frame
  Interval line(std::uint64_t f, unsigned l) const;        // pixel 0 .. next line
  Interval active(std::uint64_t f, unsigned l) const;      // pixels 0..639 of line l (< 480)
  Interval hblank(std::uint64_t f, unsigned l) const;      // pixels 640..799
  Interval hsync(std::uint64_t f, unsigned l) const;       // pixels 656..751
  Interval vactive(std::uint64_t f) const;                 // lines 0..479
  Interval vblank(std::uint64_t f) const;                  // lines 480..524
  Interval vsync(std::uint64_t f) const;                   // lines 490..491 (aligned to line starts)

  // time(f+1,0,0) - time(f,0,0): 420000 pixel clocks, exact to the picosecond (the floor in the
  // clock's edge formula makes consecutive frames differ by at most 1 ps).
  ps_t frame_period_ps(std::uint64_t f = 0) const;
  double frame_rate_hz() const { return double(clk_.hz) / double(kFrameClocks); }
  double line_rate_hz() const { return double(clk_.hz) / double(kHTotal); }

 private:
  TimingConfig cfg_;
  timing::Clock clk_;
};

}  // namespace stereovp::vga
