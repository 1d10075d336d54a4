#pragma once
// Test traffic for the memory controller's equivalence tests: a PatternSchedule that logs every
// outcome (edge, accepted, word) and a random line pattern (bursty lines of words at random
// spacings and offsets, a random number of frames). tests/rtl/test_memctrl_rtl.cpp uses both; the
// same shapes are in tests/memctrl/test_memctrl_equiv.cpp, which may move to this header.
#include <cstdint>
#include <random>
#include <vector>

#include "traffic/line_schedule.h"

namespace stereovp::mem::test_traffic {

class RecordingSchedule : public PatternSchedule {
 public:
  using PatternSchedule::PatternSchedule;
  void outcome(std::uint64_t seq, std::uint64_t edge, bool acc, std::uint32_t w) override {
    PatternSchedule::outcome(seq, edge, acc, w);
    log.push_back({edge, acc, w});
  }
  struct E {
    std::uint64_t edge;
    bool acc;
    std::uint32_t w;
    bool operator==(const E& o) const { return edge == o.edge && acc == o.acc && w == o.w; }
  };
  std::vector<E> log;
};

inline LinePattern random_line_pattern(std::mt19937_64& g) {
  LinePattern p;
  p.words_per_line = 1 + g() % 40;
  p.word_spacing = 1 + g() % 6;
  p.line_offset = g() % 10;
  p.line_period = p.line_offset + (p.words_per_line - 1) * p.word_spacing + 1 + g() % 120;
  p.lines_per_frame = 1 + g() % 10;
  p.frame_period = p.lines_per_frame * p.line_period + g() % 600;
  p.frames = 1 + g() % 1000;
  p.start = g() % 2000;
  return p;
}

}  // namespace stereovp::mem::test_traffic
