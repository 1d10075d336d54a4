// Fast burst engine vs cycle-stepped reference on randomized traffic: identical bursts (port,
// start cycle, length, late words), identical producer/consumer outcomes edge by edge (accepted,
// lost, stalled, data), identical SRAM contents — for every policy and read-stop rule.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <random>

#include "fifo/async_fifo.h"
#include "memctrl/array_backend.h"
#include "memctrl/engine.h"
#include "memctrl/reference.h"
#include "sram/sram_array.h"
#include "traffic/line_schedule.h"

using namespace stereovp::mem;

namespace {

class Rec : public PatternSchedule {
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

LinePattern random_pattern(std::mt19937_64& g) {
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

struct Case {
  CtrlConfig cfg;
  unsigned depth;
  std::array<bool, kPorts> bound{};
  std::array<bool, kPorts> hold{};
  std::array<Clock, kPorts> clk{};
  std::array<LinePattern, kPorts> pat{};
  std::uint64_t cycles;
};

Case random_case(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  Case c;
  c.depth = 4u << (g() % 4);  // 4..32
  c.cfg.clk = Clock::mhz(10.0 + static_cast<double>(g() % 900) / 10.0, g() % 50000);
  c.cfg.policy = static_cast<Policy>(g() % 3);
  c.cfg.read_stop = g() % 2 ? ReadStop::kLookahead : ReadStop::kFull;
  if (g() % 2) c.cfg.write_threshold = 1 + g() % c.depth;
  if (g() % 2) c.cfg.read_threshold = g() % c.depth;
  if (g() % 2) c.cfg.max_burst = 1 + g() % (2 * c.depth);
  if (g() % 2) c.cfg.fp_length = 1 + g() % c.depth;
  std::shuffle(c.cfg.visit_order.begin(), c.cfg.visit_order.end(), g);
  std::shuffle(c.cfg.priority.begin(), c.cfg.priority.end(), g);
  for (int p = 0; p < kPorts; ++p) {
    c.bound[p] = g() % 5 != 0;
    c.hold[p] = g() % 4 == 0;
    c.clk[p] = Clock::mhz(5.0 + static_cast<double>(g() % 1150) / 10.0, g() % 200000);
    c.pat[p] = random_pattern(g);
    AddrGenConfig& a = c.cfg.ports[p];
    a.words_per_line = 1 + g() % 50;
    a.line_stride = a.words_per_line + g() % 20;
    a.lines_per_frame = 1 + g() % 8;
    a.base = static_cast<std::uint32_t>(g() % 400000);
    a.enable = g() % 8 != 0;
  }
  c.cycles = 5000 + g() % 25000;
  return c;
}

struct Coverage { std::uint64_t bursts = 0, late = 0, lost = 0, stalls = 0, words = 0; };

void run_case(std::uint64_t seed, Coverage& cov) {
  const Case c = random_case(seed);
  SCOPED_TRACE("seed " + std::to_string(seed) + " policy " + to_string(c.cfg.policy) + " read_stop " +
               to_string(c.cfg.read_stop) + " depth " + std::to_string(c.depth));
  // Fast engine.
  std::array<std::unique_ptr<AsyncFifo>, kPorts> ff;
  std::array<std::unique_ptr<Rec>, kPorts> fs, rs;
  std::array<AsyncFifo*, kPorts> fptr{};
  std::array<RefPortSpec, kPorts> rspec{};
  for (int p = 0; p < kPorts; ++p) {
    if (!c.bound[p]) continue;
    const bool rd = is_read_port(p);
    AsyncFifo::Config fc;
    fc.depth = c.depth;
    fc.wclk = rd ? c.cfg.clk : c.clk[p];
    fc.rclk = rd ? c.clk[p] : c.cfg.clk;
    ff[p] = std::make_unique<AsyncFifo>(fc);
    fs[p] = std::make_unique<Rec>(c.pat[p], p, c.hold[p]);
    rs[p] = std::make_unique<Rec>(c.pat[p], p, c.hold[p]);
    ff[p]->attach(rd ? AsyncFifo::kRead : AsyncFifo::kWrite, fs[p].get());
    fptr[p] = ff[p].get();
    rspec[p] = RefPortSpec{true, c.depth, c.clk[p], rs[p].get()};
  }
  SramArray fmem, rmem;
  ArrayBackend fb(fmem), rb(rmem);
  Controller fast(c.cfg, fptr, &fb);
  fast.record_bursts = true;
  fast.run(c.cycles);
  RefController ref(c.cfg, rspec, &rb);
  ref.run(c.cycles);

  ASSERT_EQ(fast.bursts.size(), ref.bursts.size());
  for (std::size_t i = 0; i < ref.bursts.size(); ++i) {
    const BurstRecord &a = fast.bursts[i], &b = ref.bursts[i];
    ASSERT_TRUE(a == b) << "burst " << i << ": fast port " << a.port << " start " << a.start_cycle << " words "
                        << a.words << " late " << a.late << " | ref port " << b.port << " start " << b.start_cycle
                        << " words " << b.words << " late " << b.late;
  }
  const ps_t t_cmp = c.cfg.clk.edge(c.cycles);
  for (int p = 0; p < kPorts; ++p) {
    if (!c.bound[p]) continue;
    ff[p]->advance_attached_to(t_cmp);
    auto cut = [&](const std::vector<Rec::E>& v) {
      std::vector<Rec::E> o;
      for (const auto& e : v)
        if (c.clk[p].edge(e.edge) < t_cmp) o.push_back(e);
      return o;
    };
    const auto a = cut(fs[p]->log), b = cut(rs[p]->log);
    ASSERT_EQ(a.size(), b.size()) << "port " << port_name(p);
    for (std::size_t i = 0; i < a.size(); ++i)
      ASSERT_TRUE(a[i] == b[i]) << "port " << port_name(p) << " outcome " << i << " at edge " << a[i].edge << "/"
                                << b[i].edge << " acc " << a[i].acc << "/" << b[i].acc;
    // Controller-side totals over the bursts (both ran the same bursts to completion).
    EXPECT_EQ(fast.port_stats()[p].words, [&] {
      std::uint64_t n = 0;
      for (const auto& r : ref.bursts)
        if (r.port == p) n += r.words;
      return n;
    }());
  }
  for (std::uint32_t a = 0; a < SramArray::kWords; ++a)
    ASSERT_EQ(fmem.word(a), rmem.word(a)) << "SRAM word " << a;
  cov.bursts += ref.bursts.size();
  for (const auto& r : ref.bursts) {
    cov.late += r.late;
    cov.words += r.words;
  }
  for (int p = 0; p < kPorts; ++p) {
    cov.lost += ref.counts[p].ext_lost;
    cov.stalls += ref.counts[p].ext_stalls;
  }
}

TEST(MemctrlEquivalence, RandomizedTrafficAllPolicies) {
  Coverage cov;
  int per_policy[3] = {0, 0, 0};
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    run_case(seed * 1000003, cov);
    if (HasFatalFailure()) return;
    const Case c = random_case(seed * 1000003);
    ++per_policy[static_cast<int>(c.cfg.policy)];
  }
  for (int n : per_policy) EXPECT_GT(n, 20);
  // The random traffic must have exercised bursts, late words, producer/consumer loss and stalls.
  std::printf("coverage: %llu bursts, %llu words, %llu late, %llu lost, %llu stalls\n",
              (unsigned long long)cov.bursts, (unsigned long long)cov.words, (unsigned long long)cov.late,
              (unsigned long long)cov.lost, (unsigned long long)cov.stalls);
  EXPECT_GT(cov.bursts, 10000u);
  EXPECT_GT(cov.late, 100u);
  EXPECT_GT(cov.lost, 1000u);
  EXPECT_GT(cov.stalls, 1000u);
}

}  // namespace
