// The controller RTL (rtl/memctrl) against the C++ controller's cycle-stepped reference
// (models/memctrl/reference.cpp) on the same port traffic: the Verilated memctrl_equiv_top (the
// controller with eight Cummings FIFOs on their own clocks) drives the C++ pin-level SSRAM
// (models/sram/ssram_pins.h); the reference runs on its register-level FIFOs and a plain array.
// Identical burst records (port, start cycle, words, late words), identical SSRAM accesses (cycle,
// port, address, data, read/write), identical producer/consumer outcomes edge by edge and
// identical SSRAM contents, for every policy, both read stops and depths 8..64, clean and lossy.
// Verilated headers first (SystemC pitfall of the project: they must precede <systemc>).
#include "Vmemctrl_equiv_a3_s0.h"
#include "Vmemctrl_equiv_a3_s1.h"
#include "Vmemctrl_equiv_a4_s0.h"
#include "Vmemctrl_equiv_a4_s1.h"
#include "Vmemctrl_equiv_a5_s0.h"
#include "Vmemctrl_equiv_a5_s1.h"
#include "Vmemctrl_equiv_a6_s0.h"
#include "Vmemctrl_equiv_a6_s1.h"
#include "verilated.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "memctrl/reference.h"
#include "memctrl_cases.h"
#include "sram/ssram_pins.h"

using namespace stereovp::mem;
using stereovp::mem::rtltest::MemctrlCase;
using stereovp::mem::rtltest::memctrl_case;

namespace {

// A producer/consumer that logs every outcome (edge, accepted, word).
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

struct MemAccess {
  std::uint64_t cycle;  // controller cycle the access is on the pins
  int port;
  std::uint32_t addr, data;
  bool write;
  bool operator==(const MemAccess& o) const {
    return cycle == o.cycle && port == o.port && addr == o.addr && data == o.data && write == o.write;
  }
};

// The reference's memory: a plain array that logs each access.
class LoggingBackend : public MemBackend {
 public:
  explicit LoggingBackend(SramArray& a) : a_(a) {}
  std::uint32_t read_word(int port, std::uint32_t addr, std::uint64_t cycle) override {
    log.push_back({cycle, port, addr, a_.word(addr), false});
    return a_.word(addr);
  }
  void write_word(int port, std::uint32_t addr, std::uint32_t data, std::uint32_t, std::uint64_t cycle) override {
    a_.write(addr, data);
    log.push_back({cycle, port, addr, data, true});
  }
  std::vector<MemAccess> log;

 private:
  SramArray& a_;
};

template <class W>
void put_bits(W& w, unsigned lsb, unsigned width, std::uint32_t v) {
  for (unsigned b = 0; b < width; ++b) {
    const unsigned bit = lsb + b;
    const std::uint32_t m = 1u << (bit % 32);
    if ((v >> b) & 1u) w[bit / 32] |= m;
    else w[bit / 32] &= ~m;
  }
}
template <class W>
std::uint32_t get_word(const W& w, unsigned i) { return w[i]; }

std::uint32_t pack_order(const std::vector<int>& v) {
  std::uint32_t x = 0;
  for (std::size_t i = 0; i < v.size(); ++i) x |= static_cast<std::uint32_t>(v[i]) << (3 * i);
  return x;
}

struct RtlResult {
  std::vector<BurstRecord> bursts;
  std::vector<MemAccess> mem;
  std::uint64_t undriven_captures = 0, pin_mismatches = 0;
};

// The RTL run: every rising edge of every clock in time order, as RefController::run steps them.
template <class Top>
void run_rtl(const MemctrlCase& c, std::array<std::unique_ptr<Rec>, kPorts>& sched, SsramPins& ssram, RtlResult& out) {
  auto ctx = std::make_unique<VerilatedContext>();
  auto top = std::make_unique<Top>(ctx.get());
  const CtrlConfig& cfg = c.cfg;
  top->cfg_policy = static_cast<std::uint8_t>(cfg.policy);
  top->cfg_visit_order = pack_order(cfg.visit_order);
  top->cfg_visit_len = static_cast<std::uint8_t>(cfg.visit_order.size());
  top->cfg_priority = pack_order(cfg.priority);
  top->cfg_priority_len = static_cast<std::uint8_t>(cfg.priority.size());
  top->cfg_write_threshold = cfg.write_threshold;
  top->cfg_read_threshold = cfg.read_threshold;
  top->cfg_max_burst = cfg.max_burst;
  top->cfg_fp_length = cfg.fp_length;
  std::uint8_t en = 0;
  for (int p = 0; p < kPorts; ++p) {
    const AddrGenConfig& a = cfg.ports[p];
    if (c.bound[p] && a.enable) en |= 1u << p;
    put_bits(top->cfg_base, 19 * p, 19, a.base);
    put_bits(top->cfg_words_per_line, 19 * p, 19, a.words_per_line);
    put_bits(top->cfg_line_stride, 19 * p, 19, a.line_stride);
    put_bits(top->cfg_lines_per_frame, 19 * p, 19, a.lines_per_frame);
  }
  top->cfg_enable = en;
  std::uint8_t* const xclk[kPorts] = {&top->ext_clk0, &top->ext_clk1, &top->ext_clk2, &top->ext_clk3,
                                      &top->ext_clk4, &top->ext_clk5, &top->ext_clk6, &top->ext_clk7};
  // FIFOs: a real falling edge of their asynchronous reset; the controller's synchronous reset is
  // sampled at its edge 0, so its first decision is made in cycle 0 as the reference's.
  top->clk = 0;
  for (auto* x : xclk) *x = 0;
  top->rst_n = 0;
  top->fifo_rst_n = 1;
  top->eval();
  top->fifo_rst_n = 0;
  top->eval();
  top->fifo_rst_n = 1;
  top->eval();

  std::array<std::uint64_t, kPorts> ext_edge{}, ext_next{}, ext_seq{};
  for (int p = 0; p < kPorts; ++p) ext_next[p] = c.bound[p] ? sched[p]->next_request(0) : kNever;
  std::uint64_t cyc = 0;
  bool open = false;
  BurstRecord rec;
  for (;;) {
    ps_t t = cfg.clk.edge(cyc);
    for (int p = 0; p < kPorts; ++p)
      if (c.bound[p]) t = std::min(t, c.clk[p].edge(ext_edge[p]));
    const bool cedge = cfg.clk.edge(cyc) == t;
    std::array<bool, kPorts> eedge{}, ereq{};
    std::uint8_t inc = 0;
    for (int p = 0; p < kPorts; ++p) {
      if (!c.bound[p]) continue;
      eedge[p] = c.clk[p].edge(ext_edge[p]) == t;
      ereq[p] = eedge[p] && ext_next[p] == ext_edge[p];
      if (ereq[p]) inc |= 1u << p;
      if (p < 4) put_bits(top->ext_wdata, 32 * p, 32, ereq[p] ? sched[p]->data(ext_seq[p]) : 0);
    }
    top->ext_inc = inc;
    top->eval();
    // Before the edge: what the producers, consumers, the SSRAM and the FIFOs sample.
    std::array<bool, kPorts> accepted{};
    std::array<std::uint32_t, kPorts> word{};
    for (int p = 0; p < kPorts; ++p) {
      if (!ereq[p]) continue;
      if (p < 4) {
        accepted[p] = !((top->ext_wfull >> p) & 1u);
        word[p] = sched[p]->data(ext_seq[p]);
      } else {
        accepted[p] = !((top->ext_rempty >> (p - 4)) & 1u);
        word[p] = accepted[p] ? get_word(top->ext_rdata, static_cast<unsigned>(p - 4)) : 0;
      }
    }
    SsramPinsIn pins;
    int acc_port = -1;
    if (cedge) {
      pins.a = top->sram_a;
      pins.dq = top->sram_dq_o;
      pins.dq_driven = top->sram_dq_oe;
      pins.be_n = top->sram_be_n;
      pins.adsc_n = top->sram_adsc_n;
      pins.adsp_n = top->sram_adsp_n;
      pins.adv_n = top->sram_adv_n;
      pins.oe_n = top->sram_oe_n;
      pins.we_n = top->sram_we_n;
      pins.gw_n = top->sram_gw_n;
      pins.ce1_n = top->sram_ce1_n;
      pins.ce2 = top->sram_ce2;
      pins.ce3_n = top->sram_ce3_n;
      acc_port = top->st_acc ? top->st_acc_port : -1;
      if (top->ctl_winc) {
        if (!ssram.drives(top->sram_oe_n)) ++out.undriven_captures;
        if (top->ctl_winc & top->ctl_wfull) ++rec.late;
      }
    }
    if (cedge) top->clk = 1;
    for (int p = 0; p < kPorts; ++p)
      if (eedge[p]) *xclk[p] = 1;
    top->eval();
    top->clk = 0;
    for (auto* x : xclk) *x = 0;
    if (cedge) top->rst_n = 1;
    top->eval();
    // The pins are defined from the controller's reset edge (edge 0) on: the SSRAM's first edge
    // is edge 1.
    if (cedge && cyc > 0) {
      const SsramPins::Access a = ssram.edge(pins);
      const bool access = a.kind == SsramPins::Access::kRead || a.kind == SsramPins::Access::kWrite;
      if (access != (acc_port >= 0)) ++out.pin_mismatches;
      if (access) {
        out.mem.push_back({cyc - 1, acc_port, a.addr, a.data, a.kind == SsramPins::Access::kWrite});
        if (open) ++rec.words;
      }
      top->sram_dq_i = ssram.drives(top->sram_oe_n) ? ssram.dq() : 0u;
      top->eval();
    }
    if (cedge) {
      // The state of cycle cyc.
      if (top->st_burst_end && open) {
        out.bursts.push_back(rec);
        open = false;
      }
      if (top->st_burst_first) {
        rec = BurstRecord{};
        rec.port = top->st_port;
        rec.start_cycle = cyc;
        open = true;
      }
    }
    // The producers' and consumers' outcomes (RefController::external_outcome).
    for (int p = 0; p < kPorts; ++p) {
      if (!eedge[p]) continue;
      const std::uint64_t k = ext_edge[p]++;
      if (!ereq[p]) continue;
      Rec& s = *sched[p];
      if (accepted[p] || !s.hold()) {
        s.outcome(ext_seq[p], k, accepted[p], accepted[p] ? word[p] : 0);
        ++ext_seq[p];
        ext_next[p] = s.next_request(k + 1);
      } else {
        ext_next[p] = k + 1;  // a holding side retries at its next edge
      }
    }
    if (cedge) {
      ++cyc;
      // The reference stops at its first decision cycle >= the limit, before that cycle's edge.
      if (cyc - 1 >= c.cycles && top->st_decide) break;
    }
  }
  top->final();
}

struct Coverage {
  std::uint64_t cases = 0, bursts = 0, words = 0, late = 0, lost = 0, stalls = 0;
  std::uint64_t clean_cases = 0, lossy_cases = 0;
  int per_policy[3] = {0, 0, 0};
};

template <class Top>
void run_case(const MemctrlCase& c, Coverage& cov) {
  std::array<std::unique_ptr<Rec>, kPorts> rsched, tsched;
  std::array<RefPortSpec, kPorts> spec{};
  for (int p = 0; p < kPorts; ++p) {
    if (!c.bound[p]) continue;
    rsched[p] = std::make_unique<Rec>(c.pat[p], p, c.hold[p]);
    tsched[p] = std::make_unique<Rec>(c.pat[p], p, c.hold[p]);
    spec[p] = RefPortSpec{true, c.depth, c.clk[p], rsched[p].get()};
  }
  SramArray ref_mem, rtl_mem;
  LoggingBackend backend(ref_mem);
  RefController ref(c.cfg, spec, &backend);
  ref.run(c.cycles);

  SsramPins ssram(rtl_mem);
  RtlResult rtl;
  run_rtl<Top>(c, tsched, ssram, rtl);

  EXPECT_EQ(rtl.undriven_captures, 0u) << "the FIFO took a word the SSRAM did not drive";
  EXPECT_EQ(rtl.pin_mismatches, 0u) << "SSRAM accesses and the controller's access strobe disagree";
  EXPECT_EQ(ssram.contention, 0u);
  EXPECT_EQ(ssram.undriven_writes, 0u);
  ASSERT_EQ(rtl.bursts.size(), ref.bursts.size());
  for (std::size_t i = 0; i < ref.bursts.size(); ++i) {
    const BurstRecord &a = rtl.bursts[i], &b = ref.bursts[i];
    ASSERT_TRUE(a == b) << "burst " << i << ": rtl port " << a.port << " start " << a.start_cycle << " words "
                        << a.words << " late " << a.late << " | ref port " << b.port << " start " << b.start_cycle
                        << " words " << b.words << " late " << b.late;
  }
  ASSERT_EQ(rtl.mem.size(), backend.log.size());
  for (std::size_t i = 0; i < rtl.mem.size(); ++i) {
    const MemAccess &a = rtl.mem[i], &b = backend.log[i];
    ASSERT_TRUE(a == b) << "SSRAM access " << i << ": rtl cycle " << a.cycle << " port " << a.port << " addr "
                        << a.addr << " data " << a.data << " w " << a.write << " | ref cycle " << b.cycle << " port "
                        << b.port << " addr " << b.addr << " data " << b.data << " w " << b.write;
  }
  const ps_t t_cmp = c.cfg.clk.edge(c.cycles);
  for (int p = 0; p < kPorts; ++p) {
    if (!c.bound[p]) continue;
    auto cut = [&](const std::vector<Rec::E>& v) {
      std::vector<Rec::E> o;
      for (const auto& e : v)
        if (c.clk[p].edge(e.edge) < t_cmp) o.push_back(e);
      return o;
    };
    const auto a = cut(tsched[p]->log), b = cut(rsched[p]->log);
    ASSERT_EQ(a.size(), b.size()) << "port " << port_name(p);
    for (std::size_t i = 0; i < a.size(); ++i)
      ASSERT_TRUE(a[i] == b[i]) << "port " << port_name(p) << " outcome " << i << " at edge " << a[i].edge << "/"
                                << b[i].edge << " acc " << a[i].acc << "/" << b[i].acc;
  }
  for (std::uint32_t a = 0; a < SramArray::kWords; ++a) ASSERT_EQ(rtl_mem.word(a), ref_mem.word(a)) << "SSRAM word " << a;

  ++cov.cases;
  ++cov.per_policy[static_cast<int>(c.cfg.policy)];
  cov.bursts += ref.bursts.size();
  for (const auto& r : ref.bursts) {
    cov.words += r.words;
    cov.late += r.late;
  }
  std::uint64_t lost = 0;
  for (int p = 0; p < kPorts; ++p) {
    lost += ref.counts[p].ext_lost;
    cov.stalls += ref.counts[p].ext_stalls;
  }
  cov.lost += lost;
  ++(lost ? cov.lossy_cases : cov.clean_cases);
  if (c.clean) EXPECT_EQ(lost, 0u) << "a clean case lost words";
}

template <class Top>
void run_build(unsigned asize, ReadStop stop, std::uint64_t cases) {
  Coverage cov;
  for (std::uint64_t i = 0; i < cases; ++i) {
    const MemctrlCase c = memctrl_case(i, asize, stop);
    SCOPED_TRACE("case " + std::to_string(i) + " policy " + to_string(c.cfg.policy) + " read_stop " +
                 to_string(stop) + " depth " + std::to_string(c.depth) + (c.clean ? " clean" : " lossy"));
    run_case<Top>(c, cov);
    if (::testing::Test::HasFatalFailure()) return;
  }
  std::printf("depth %u read_stop %s: %llu cases (%llu clean, %llu lossy), %llu bursts, %llu words, %llu late, "
              "%llu lost, %llu stalls\n",
              1u << asize, to_string(stop).c_str(), (unsigned long long)cov.cases, (unsigned long long)cov.clean_cases,
              (unsigned long long)cov.lossy_cases, (unsigned long long)cov.bursts, (unsigned long long)cov.words,
              (unsigned long long)cov.late, (unsigned long long)cov.lost, (unsigned long long)cov.stalls);
  for (int n : cov.per_policy) EXPECT_GT(n, 0);
  EXPECT_GT(cov.clean_cases, 0u);
  EXPECT_GT(cov.lossy_cases, 0u);
  EXPECT_GT(cov.bursts, 1000u);
  EXPECT_GT(cov.stalls, 100u);
}

constexpr std::uint64_t kCases = 24;

TEST(MemctrlRtl, Depth8Lookahead) { run_build<Vmemctrl_equiv_a3_s0>(3, ReadStop::kLookahead, kCases); }
TEST(MemctrlRtl, Depth8Full) { run_build<Vmemctrl_equiv_a3_s1>(3, ReadStop::kFull, kCases); }
TEST(MemctrlRtl, Depth16Lookahead) { run_build<Vmemctrl_equiv_a4_s0>(4, ReadStop::kLookahead, kCases); }
TEST(MemctrlRtl, Depth16Full) { run_build<Vmemctrl_equiv_a4_s1>(4, ReadStop::kFull, kCases); }
TEST(MemctrlRtl, Depth32Lookahead) { run_build<Vmemctrl_equiv_a5_s0>(5, ReadStop::kLookahead, kCases); }
TEST(MemctrlRtl, Depth32Full) { run_build<Vmemctrl_equiv_a5_s1>(5, ReadStop::kFull, kCases); }
TEST(MemctrlRtl, Depth64Lookahead) { run_build<Vmemctrl_equiv_a6_s0>(6, ReadStop::kLookahead, kCases); }
TEST(MemctrlRtl, Depth64Full) { run_build<Vmemctrl_equiv_a6_s1>(6, ReadStop::kFull, kCases); }

}  // namespace
