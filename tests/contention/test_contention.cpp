// The contention study on the thesis traffic (issue 4 §4/§5): zero loss at 50 MHz with the default
// policy, loss reported (and conservation still exact) well below the 40.9 MHz budget, and the
// literal read-stop rule losing its in-flight words.
#include <gtest/gtest.h>

#include <cstdio>

#include "golden/errors.h"
#include "traffic/contention.h"

using namespace stereovp::mem;

namespace {

void print(const ContentionResult& r) {
  std::printf("%s/%s @ %.1f MHz: lost %llu, busy %.3f, wall %.2f s\n", to_string(r.cfg.policy).c_str(),
              to_string(r.cfg.read_stop).c_str(), r.cfg.sram_mhz, static_cast<unsigned long long>(r.total_lost()),
              r.busy_fraction, r.wall_s);
  for (const auto& p : r.ports)
    std::printf("  %s %-13s produced %8llu delivered %8llu lost %6llu residual %3llu ovf %6llu udf %6llu "
                "bursts %6llu mean %.1f max %llu %.1f MB/s hw %u\n",
                p.port.c_str(), p.role.c_str(), (unsigned long long)p.produced, (unsigned long long)p.delivered,
                (unsigned long long)p.lost, (unsigned long long)p.residual, (unsigned long long)p.overflows,
                (unsigned long long)p.underflows, (unsigned long long)p.bursts, p.mean_burst,
                (unsigned long long)p.max_burst, p.mbytes_per_s, p.high_water);
}

TEST(Contention, ThesisClocksSelfInitiatingLookaheadIsClean) {
  ContentionConfig c;
  c.frames = 2;
  const ContentionResult r = run_contention(c);
  print(r);
  EXPECT_TRUE(r.conserved());
  EXPECT_EQ(r.total_lost(), 0u);
  EXPECT_TRUE(r.clean());
  ASSERT_EQ(r.ports.size(), 6u);
  // Every stream moved its words: cameras 76800 words per frame each.
  EXPECT_EQ(r.ports[0].produced, 2u * 76800u);
  EXPECT_EQ(r.ports[0].delivered + r.ports[0].residual, 2u * 76800u);
  for (const auto& p : r.ports) EXPECT_GT(p.delivered, 100000u) << p.port;
  EXPECT_GT(r.busy_fraction, 0.5);
  EXPECT_LT(r.busy_fraction, 1.0);
}

TEST(Contention, WellBelowBudgetLossIsCountedAndConserved) {
  ContentionConfig c;
  c.frames = 1;
  c.sram_mhz = 20.0;  // budget: 163.7 MB/s = 40.9 MHz; the measured minimum is far lower (docs/contention.md)
  const ContentionResult r = run_contention(c);
  print(r);
  EXPECT_TRUE(r.conserved());
  EXPECT_GT(r.total_lost(), 0u);
  EXPECT_FALSE(r.clean());
}

TEST(Contention, LiteralReadStopLosesInFlightWords) {
  ContentionConfig c;
  c.frames = 1;
  c.read_stop = ReadStop::kFull;
  const ContentionResult r = run_contention(c);
  print(r);
  EXPECT_TRUE(r.conserved());
  std::uint64_t late = 0;
  for (const auto& p : r.ports)
    if (p.port[0] == 'R') late += p.overflows;
  EXPECT_GT(late, 0u);
  EXPECT_FALSE(r.clean());
}

TEST(Contention, BadOptionsAreInputErrors) {
  ContentionConfig c;
  c.fifo_depth = 33;
  EXPECT_THROW(run_contention(c), stereovp::InputError);
  c = ContentionConfig{};
  c.sram_mhz = 0.5;
  EXPECT_THROW(run_contention(c), stereovp::InputError);
  c = ContentionConfig{};
  c.frames = 0;
  EXPECT_THROW(run_contention(c), stereovp::InputError);
}

}  // namespace

namespace {

// The contention tables of docs/contention.md must not depend on the controller's engine: every
// figure of the study (but the wall time) equal for step and batch, clean and lossy, per policy.
TEST(Contention, BatchEngineGivesTheStepEnginesFigures) {
  struct Point { Policy policy; double mhz; unsigned depth, burst; ReadStop stop; };
  const Point points[] = {{Policy::kSelfInitiating, 50.0, 32, 0, ReadStop::kLookahead},
                          {Policy::kSelfInitiating, 40.0, 32, 0, ReadStop::kLookahead},
                          {Policy::kSelfInitiating, 20.0, 16, 0, ReadStop::kFull},
                          {Policy::kRequest, 50.0, 32, 4, ReadStop::kLookahead},
                          {Policy::kFixedPriority, 43.0, 16, 0, ReadStop::kLookahead}};
  std::uint64_t lost = 0;
  for (const Point& pt : points) {
    ContentionConfig c;
    c.frames = 1;
    c.policy = pt.policy;
    c.sram_mhz = pt.mhz;
    c.fifo_depth = pt.depth;
    c.max_burst = pt.burst;
    c.read_stop = pt.stop;
    nlohmann::json figures[2];
    for (Engine e : {Engine::kStep, Engine::kBatch}) {
      c.engine = e;
      nlohmann::json j = run_contention(c).to_json();
      j.erase("wall_s");
      figures[e == Engine::kBatch] = j;
      if (e == Engine::kStep) lost += j["words_lost"].get<std::uint64_t>();
    }
    EXPECT_EQ(figures[1].dump(1), figures[0].dump(1)) << to_string(pt.policy) << " at " << pt.mhz << " MHz";
  }
  EXPECT_GT(lost, 1000u);  // the lossy points lose words
}

}  // namespace
