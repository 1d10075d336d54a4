#pragma once
// Value history of a register the hardware samples at instants (a port's frame base at each frame
// start, a capture enable at FVAL rising, the VGA display at a frame's first pixel): at(t) is the
// value written last at a time <= t. The firmware runner synchronises before every write, so
// writes arrive in time order; one behind the previous is a wiring bug (std::logic_error).
#include <algorithm>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <utility>
#include <vector>

#include "time/time.h"

namespace stereovp::bus {

class History {
 public:
  using ps_t = timing::ps_t;

  explicit History(std::uint32_t reset = 0) { v_.push_back({0, reset}); }
  void write(ps_t t, std::uint32_t x) {
    if (t < v_.back().first) throw std::logic_error("register history: a write behind the previous one");
    v_.push_back({t, x});
  }
  std::uint32_t at(ps_t t) const {
    auto it = std::upper_bound(v_.begin(), v_.end(), t,
                               [](ps_t a, const std::pair<ps_t, std::uint32_t>& b) { return a < b.first; });
    return std::prev(it)->second;
  }
  std::uint32_t last() const { return v_.back().second; }
  std::size_t writes() const { return v_.size() - 1; }

 private:
  std::vector<std::pair<ps_t, std::uint32_t>> v_;
};

}  // namespace stereovp::bus
