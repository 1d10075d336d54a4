#pragma once
// Random FIFO traffic for the FIFO tests (test_fifo_cosim, test_fifo_sync_faults): bursty request
// patterns, and a side schedule that replays one for a lazily evaluated (attached) side.
#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "fifo/schedule.h"

namespace stereovp::mem::testing {

// Bursty request pattern: alternating on/off phases with random lengths and densities.
inline std::vector<bool> bursty(std::mt19937_64& rng, std::size_t n, double mean_rate) {
  std::vector<bool> v(n);
  std::uniform_real_distribution<double> u(0, 1);
  std::size_t i = 0;
  while (i < n) {
    const std::size_t len = 1 + rng() % 80;
    const double p = u(rng) < 0.5 ? std::min(1.0, mean_rate * (1.0 + u(rng) * 2.0)) : mean_rate * u(rng) * 0.3;
    for (std::size_t j = 0; j < len && i < n; ++j, ++i) v[i] = u(rng) < p;
  }
  return v;
}

// A schedule of precomputed request edges (attached-side variant), recording every outcome.
class VecSchedule : public SideSchedule {
 public:
  VecSchedule(const std::vector<bool>& inc, const std::vector<std::uint32_t>& data) : data_(data) {
    for (std::size_t k = 0; k < inc.size(); ++k)
      if (inc[k]) edges_.push_back(k);
  }
  std::uint64_t next_request(std::uint64_t e) override {
    while (pos_ < edges_.size() && edges_[pos_] < e) ++pos_;
    return pos_ < edges_.size() ? edges_[pos_] : kNever;
  }
  std::uint32_t data(std::uint64_t) override { return data_[edges_[pos_]]; }
  void outcome(std::uint64_t, std::uint64_t edge, bool accepted, std::uint32_t word) override {
    out.push_back({edge, accepted, word});
  }
  struct Out {
    std::uint64_t edge;
    bool accepted;
    std::uint32_t word;
  };
  std::vector<Out> out;

 private:
  std::vector<std::uint64_t> edges_;
  std::size_t pos_ = 0;
  const std::vector<std::uint32_t>& data_;
};

// The lazily evaluated side's outcomes, request by request, against the reference's (`with_words`:
// the words it read too).
inline void expect_outcomes(const VecSchedule& attached, const std::vector<VecSchedule::Out>& want, bool with_words) {
  ASSERT_EQ(attached.out.size(), want.size());
  for (std::size_t j = 0; j < want.size(); ++j) {
    ASSERT_EQ(attached.out[j].edge, want[j].edge);
    ASSERT_EQ(attached.out[j].accepted, want[j].accepted) << "attached access at edge " << want[j].edge;
    if (with_words) {
      ASSERT_EQ(attached.out[j].word, want[j].word) << "attached read data at edge " << want[j].edge;
    }
  }
}

}  // namespace stereovp::mem::testing
