// Controller cycle counts on hand-made traffic (docs/timing-model.md): single visits, bursts of
// known length, both read-stop rules, each policy. Numbers derived by hand from the documented
// state sequence; the engine must hit them exactly.
#include <gtest/gtest.h>

#include <memory>

#include "fifo/async_fifo.h"
#include "golden/errors.h"
#include "memctrl/array_backend.h"
#include "memctrl/engine.h"
#include "memctrl/stats_json.h"
#include "sram/sram_array.h"

using namespace stereovp::mem;

namespace {

struct Rig {
  CtrlConfig cfg;
  std::array<std::unique_ptr<AsyncFifo>, kPorts> fifo;
  std::array<std::unique_ptr<QueuedSchedule>, kPorts> q;
  SramArray mem;
  ArrayBackend be{mem};
  // Port p bound to a FIFO whose other side runs at `mhz` with the given request edges.
  void bind(int p, double mhz, const std::vector<std::uint64_t>& edges, unsigned depth = 32) {
    const bool rd = is_read_port(p);
    AsyncFifo::Config c;
    c.depth = depth;
    c.wclk = rd ? cfg.clk : Clock::mhz(mhz);
    c.rclk = rd ? Clock::mhz(mhz) : cfg.clk;
    fifo[p] = std::make_unique<AsyncFifo>(c);
    q[p] = std::make_unique<QueuedSchedule>();
    for (std::uint64_t e : edges) q[p]->push(e, static_cast<std::uint32_t>(0x100 + e));
    q[p]->close();
    fifo[p]->attach(rd ? AsyncFifo::kRead : AsyncFifo::kWrite, q[p].get());
  }
  std::vector<BurstRecord> run(std::uint64_t cycles) {
    std::array<AsyncFifo*, kPorts> f{};
    for (int p = 0; p < kPorts; ++p) f[p] = fifo[p].get();
    Controller c(cfg, f, &be);
    c.record_bursts = true;
    c.run(cycles);
    last_cycle = c.cycle();
    busy = c.busy_cycles();
    return c.bursts;
  }
  std::uint64_t last_cycle = 0, busy = 0;
};

std::vector<std::uint64_t> range(std::uint64_t a, std::uint64_t n) {
  std::vector<std::uint64_t> v;
  for (std::uint64_t i = 0; i < n; ++i) v.push_back(a + i);
  return v;
}

TEST(MemctrlUnit, SelfInitiatingWriteBurstAfterIdleVisits) {
  Rig r;
  r.bind(0, 50.0, range(0, 5));  // 5 words written at edges 0..4 of the same 50 MHz clock
  const auto b = r.run(100);
  // W0 checked at 0 (empty: the first word crosses at edge 3), then one cycle per port: 8 again.
  // 8 CHECK, 9 PREWRITE, 10..14 WRITE (5 words), 15 IDLE, 16 CHECK W1.
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].port, 0);
  EXPECT_EQ(b[0].start_cycle, 9u);
  EXPECT_EQ(b[0].words, 5u);
  EXPECT_EQ(b[0].cycles(), 6u);  // n + 1
  EXPECT_EQ(r.be.sram_cycles, 6u);
  for (std::uint32_t a = 0; a < 5; ++a) {
    EXPECT_EQ(r.mem.word(a), 0x100u + a);
    EXPECT_EQ(r.mem.tag(a).port, 0xffu);  // shadow tags off in this array
  }
}

TEST(MemctrlUnit, SelfInitiatingReadBurstLookaheadFillsExactlyTheDepth) {
  Rig r;
  r.bind(4, 50.0, {});  // R0, consumer idle
  const auto b = r.run(60);
  // Cycles 0..3 visit W0..W3 (unbound, 1 cycle each); 4 CHECK R0; addresses 5..36 (32 words);
  // data written at 8..39; burst = 34 cycles (5..38); IDLE 39; next CHECK 40.
  ASSERT_GE(b.size(), 1u);
  EXPECT_EQ(b[0].port, 4);
  EXPECT_EQ(b[0].start_cycle, 5u);
  EXPECT_EQ(b[0].words, 32u);
  EXPECT_EQ(b[0].late, 0u);
  EXPECT_EQ(b[0].cycles(), 34u);
  EXPECT_EQ(r.fifo[4]->occupancy(), 32u);
  EXPECT_EQ(r.fifo[4]->stats().overflow.count, 0u);
  EXPECT_EQ(b.size(), 1u);  // full FIFO, nobody reads: no second burst
}

TEST(MemctrlUnit, LiteralReadStopLosesThreeInFlightWords) {
  Rig r;
  r.cfg.read_stop = ReadStop::kFull;
  r.bind(4, 50.0, {});
  const auto b = r.run(60);
  // wfull after edge 39 (the 32nd write); addresses 37, 38, 39 were already issued: 35 words, 3 late.
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].words, 35u);
  EXPECT_EQ(b[0].late, 3u);
  EXPECT_EQ(b[0].cycles(), 37u);
  EXPECT_EQ(r.fifo[4]->stats().overflow.count, 3u);
  EXPECT_EQ(r.fifo[4]->stats().overflow.first_ps, r.cfg.clk.edge(40));
}

TEST(MemctrlUnit, RequestPolicyWaitsForHalfFullAndRespectsMaxBurst) {
  Rig r;
  r.cfg.policy = Policy::kRequest;
  r.bind(0, 50.0, range(0, 20));
  auto b = r.run(200);
  // Request when the level seen by the controller reaches 16: the 16th word (edge 15) is counted
  // after edge 17; ARB 17, PREWRITE 18, WRITE 19..38 until empty (20 words).
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].start_cycle, 18u);
  EXPECT_EQ(b[0].words, 20u);

  Rig r2;
  r2.cfg.policy = Policy::kRequest;
  r2.cfg.max_burst = 8;
  r2.bind(0, 50.0, range(0, 20));
  b = r2.run(200);
  // 8 words, then the level (12) is below the threshold: no further request.
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].words, 8u);
  EXPECT_EQ(r2.fifo[0]->occupancy(), 12u);
}

TEST(MemctrlUnit, FixedPriorityBurstsExactlyLength) {
  Rig r;
  r.cfg.policy = Policy::kFixedPriority;
  r.bind(0, 50.0, range(0, 40));
  const auto b = r.run(300);
  // LENGTH 16: ARB 17, burst 18..34, IDLE 35, ARB 36 (level 19), burst 37..53, then level 8 < 16.
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].start_cycle, 18u);
  EXPECT_EQ(b[0].words, 16u);
  EXPECT_EQ(b[1].start_cycle, 37u);
  EXPECT_EQ(b[1].words, 16u);
  EXPECT_EQ(r.fifo[0]->occupancy(), 8u);
}

TEST(MemctrlUnit, PriorityOrderDecidesSimultaneousRequests) {
  Rig r;
  r.cfg.policy = Policy::kRequest;
  r.cfg.priority = {1, 0, 2, 3, 4, 5, 6, 7};
  r.bind(0, 50.0, range(0, 16));
  r.bind(1, 50.0, range(0, 16));
  const auto b = r.run(200);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].port, 1);
  EXPECT_EQ(b[1].port, 0);
  EXPECT_EQ(b[1].start_cycle, b[0].start_cycle + b[0].cycles() + 2);  // IDLE, ARB
}

TEST(MemctrlUnit, StatsJsonCarriesPortAndFifoFigures) {
  Rig r;
  r.cfg.read_stop = ReadStop::kFull;
  r.bind(4, 50.0, {});
  std::array<AsyncFifo*, kPorts> f{};
  f[4] = r.fifo[4].get();
  Controller c(r.cfg, f, &r.be);
  c.run(60);
  const auto j = controller_stats_json(c, 60 / 50e6);
  ASSERT_EQ(j["ports"].size(), 8u);
  const auto& p = j["ports"][4];
  EXPECT_EQ(p["port"], "R0");
  EXPECT_EQ(p["words"], 35);
  EXPECT_EQ(p["late_words"], 3);
  EXPECT_EQ(p["fifo"]["overflow"]["count"], 3);
  EXPECT_EQ(p["fifo"]["high_water"], 32);
  EXPECT_FALSE(j["ports"][0]["bound"].get<bool>());
  EXPECT_GT(j["busy_fraction"].get<double>(), 0.5);
}

TEST(MemctrlUnit, BadConfigurationsAreInputErrors) {
  Rig r;
  r.bind(0, 50.0, {});
  std::array<AsyncFifo*, kPorts> f{};
  f[0] = r.fifo[0].get();
  CtrlConfig c = r.cfg;
  c.clk = Clock::mhz(40.0);  // FIFO controller side runs at 50
  EXPECT_THROW(Controller(c, f, &r.be), stereovp::InputError);
  c = r.cfg;
  c.ports[3].base = SramArray::kWords - 10;  // frame buffer beyond the SRAM
  EXPECT_THROW(Controller(c, f, &r.be), stereovp::InputError);
  c = r.cfg;
  c.visit_order = {0, 0, 1};
  EXPECT_THROW(Controller(c, f, &r.be), stereovp::InputError);
  EXPECT_THROW(parse_policy("naive"), stereovp::InputError);
  EXPECT_THROW(parse_read_stop("maybe"), stereovp::InputError);
}

}  // namespace
