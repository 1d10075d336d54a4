#pragma once
// Cycle-exact traffic generators (issue 4 §4) as closed-form FIFO schedules: frames of lines of
// words at fixed clock-edge offsets. No per-word state; next_request() is O(1).
//
//   D5M camera + camera interface (1280x960 binned, PIXCLK 96 MHz): one gray pixel per two PIXCLK
//     on every second Bayer row, 4 pixels per word: 160 words per gray line, one every 8 PIXCLK,
//     the word of pixels 4m..4m+3 written at PIXCLK 8m+7 of the B/G2 row; t_ROW = 2*(640 + HBMIN)
//     = 2280 PIXCLK (HBMIN = 500); frame = (960 + 26) rows (Vertical_Blank default 0x19 + 1).
//   Processing unit at 10 MHz: one byte per clock per image: a word every 4 clocks, 76800 words per
//     640x480 frame, frames back to back (the disparity write port likewise, after a latency).
//   VGA 640x480 at 25.175 MHz: 640 of every 800 pixel clocks on 480 of 525 lines, a word every 4.
#include <cstdint>
#include <string>

#include "fifo/schedule.h"

namespace stereovp::mem {

struct LinePattern {
  std::uint64_t start = 0;          // edge of frame 0
  std::uint64_t frame_period = 0;   // edges per frame
  std::uint64_t line_period = 0;    // edges per line
  std::uint64_t line_offset = 0;    // first word of a line, edges after the line start
  std::uint64_t word_spacing = 1;   // edges between words of a line
  std::uint32_t words_per_line = 0;
  std::uint32_t lines_per_frame = 0;
  std::uint64_t frames = 1;
  std::uint64_t stop = kNever;      // no request at or after this edge (end of a run)

  static LinePattern d5m_camera(std::uint64_t frames, std::uint64_t start = 0, std::uint32_t vblank_rows = 26);
  static LinePattern pu(std::uint64_t frames, std::uint64_t start = 0);
  static LinePattern vga(std::uint64_t frames, std::uint64_t start = 0);

  std::uint64_t words_per_frame() const { return std::uint64_t(words_per_line) * lines_per_frame; }
  std::uint64_t total_words() const { return words_per_frame() * frames; }
  // First word edge >= e (kNever after the last frame).
  std::uint64_t next_at_or_after(std::uint64_t e) const;
  std::uint64_t next_unbounded(std::uint64_t e) const;  // ignoring stop
  // Edge of word n (0-based) of the whole stream.
  std::uint64_t edge_of(std::uint64_t n) const;
  void validate(const std::string& what) const;  // InputError on inconsistent geometry
};

// A FIFO side driven by a LinePattern. Writers produce data word(seq) = a deterministic mix of the
// stream id and seq (so the data path can be checked); readers record what they get.
class PatternSchedule : public SideSchedule {
 public:
  PatternSchedule(const LinePattern& p, std::uint32_t stream_id = 0, bool hold = false)
      : p_(p), id_(stream_id), hold_(hold) {}
  std::uint64_t next_request(std::uint64_t e) override {
    const std::uint64_t n = p_.next_at_or_after(e);
    // a holding side shifts later words by its stalls: the next request is at max(pattern, e)
    return n;
  }
  std::uint32_t data(std::uint64_t seq) override { return word(id_, seq); }
  void outcome(std::uint64_t seq, std::uint64_t edge, bool accepted, std::uint32_t w) override;
  bool hold() const override { return hold_; }

  static std::uint32_t word(std::uint32_t id, std::uint64_t seq) {
    std::uint64_t x = (seq + 1) * 0x9E3779B97F4A7C15ull ^ (std::uint64_t(id) << 56);
    x ^= x >> 29;
    x *= 0xBF58476D1CE4E5B9ull;
    return static_cast<std::uint32_t>(x ^ (x >> 32));
  }

  std::uint64_t requests = 0, accepted = 0, refused = 0;
  std::uint64_t first_refused_edge = kNever, last_refused_edge = 0;
  std::uint64_t checksum = 0;  // order-sensitive hash of the words moved
  const LinePattern& pattern() const { return p_; }

 private:
  LinePattern p_;
  std::uint32_t id_;
  bool hold_;
};

}  // namespace stereovp::mem
