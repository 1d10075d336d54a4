#include "traffic/line_schedule.h"

#include "golden/errors.h"

namespace stereovp::mem {

LinePattern LinePattern::d5m_camera(std::uint64_t frames, std::uint64_t start, std::uint32_t vblank_rows) {
  // W = 1280, 2x binning: HBMIN = 208*(Row_Bin+1) + 64 + WDC/2 = 416 + 64 + 20 = 500;
  // t_ROW = 2 * (W/2 + HBMIN) = 2280 PIXCLK (issue 4 §4, TRDB-D5M formulas).
  const std::uint64_t t_row = 2 * (1280 / 2 + 500);
  LinePattern p;
  p.start = start;
  p.frame_period = (960 + vblank_rows) * t_row;
  p.line_period = 2 * t_row;      // one gray line per Bayer row pair
  p.line_offset = t_row + 7;      // the B/G2 row; word 0 complete at its PIXCLK 7
  p.word_spacing = 8;             // 4 gray pixels, one per two PIXCLK
  p.words_per_line = 160;
  p.lines_per_frame = 480;
  p.frames = frames;
  return p;
}

LinePattern LinePattern::pu(std::uint64_t frames, std::uint64_t start) {
  LinePattern p;
  p.start = start;
  p.frame_period = 640 * 480;
  p.line_period = 640;
  p.line_offset = 3;   // a word's 4th byte is taken at the 4th clock
  p.word_spacing = 4;
  p.words_per_line = 160;
  p.lines_per_frame = 480;
  p.frames = frames;
  return p;
}

LinePattern LinePattern::vga(std::uint64_t frames, std::uint64_t start) {
  LinePattern p;
  p.start = start;
  p.frame_period = 800 * 525;
  p.line_period = 800;
  p.line_offset = 0;   // the word for pixels 4m..4m+3 is taken at pixel 4m
  p.word_spacing = 4;
  p.words_per_line = 160;
  p.lines_per_frame = 480;
  p.frames = frames;
  return p;
}

void LinePattern::validate(const std::string& what) const {
  if (words_per_line == 0 || lines_per_frame == 0 || word_spacing == 0 || line_period == 0 || frame_period == 0)
    throw InputError(what + ": empty traffic pattern");
  if (line_offset + (words_per_line - 1) * word_spacing >= line_period)
    throw InputError(what + ": words of a line do not fit in the line period");
  if (lines_per_frame * line_period > frame_period)
    throw InputError(what + ": lines do not fit in the frame period");
}

std::uint64_t LinePattern::edge_of(std::uint64_t n) const {
  const std::uint64_t f = n / words_per_frame(), r = n % words_per_frame();
  return start + f * frame_period + (r / words_per_line) * line_period + line_offset + (r % words_per_line) * word_spacing;
}

std::uint64_t LinePattern::next_at_or_after(std::uint64_t e) const {
  const std::uint64_t n = next_unbounded(e);
  return n >= stop ? kNever : n;
}

std::uint64_t LinePattern::next_unbounded(std::uint64_t e) const {
  if (e < start) e = start;
  const std::uint64_t rel = e - start;
  std::uint64_t f = rel / frame_period;
  if (f >= frames) return kNever;
  const std::uint64_t in = rel - f * frame_period;
  std::uint64_t l = in < line_offset ? 0 : (in - line_offset) / line_period;
  for (int it = 0; it < 4; ++it) {
    if (l >= lines_per_frame) {
      if (++f >= frames) return kNever;
      l = 0;
    }
    const std::uint64_t b = f * frame_period + l * line_period + line_offset;
    if (rel <= b) return start + b;
    const std::uint64_t m = (rel - b + word_spacing - 1) / word_spacing;
    if (m < words_per_line) return start + b + m * word_spacing;
    ++l;
  }
  return kNever;  // unreachable for a validated pattern
}

void PatternSchedule::outcome(std::uint64_t seq, std::uint64_t edge, bool acc, std::uint32_t w) {
  ++requests;
  if (acc) {
    ++accepted;
    checksum = checksum * 1000003ull + w + (seq << 1);
  } else {
    ++refused;
    if (first_refused_edge == kNever) first_refused_edge = edge;
    last_refused_edge = edge;
  }
}

}  // namespace stereovp::mem
