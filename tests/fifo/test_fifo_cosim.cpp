// RTL/model co-simulation of the async FIFO: the Verilated rtl/fifo/async_fifo.v, the register-level
// reference (ref_fifo.h) and the closed-form transaction model (async_fifo.h) are driven with the
// same random, bursty write/read requests under unrelated clock pairs with random phases. Flags
// after every edge, accepted/refused decisions, read data and loss counts must be identical.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "Vasync_fifo.h"
#include "Vasync_fifo_a3.h"
#include "fifo/async_fifo.h"
#include "fifo/ref_fifo.h"
#include "fifo_traffic.h"
#include "verilated.h"

using namespace stereovp::mem;

namespace {

using stereovp::mem::testing::bursty;
using stereovp::mem::testing::expect_outcomes;
using stereovp::mem::testing::VecSchedule;

enum class Mode { kBothDirect, kWriterAttached, kReaderAttached };

struct CosimCase {
  double wmhz, rmhz;
  unsigned asize;
  Mode mode;
  std::uint64_t seed;
};

template <class Top>
void reset(Top& top) {
  top.wclk = 0; top.rclk = 0; top.winc = 0; top.rinc = 0; top.wdata = 0;
  top.wrst_n = 1; top.rrst_n = 1;  // a real falling edge of the asynchronous resets
  top.eval();
  top.wrst_n = 0; top.rrst_n = 0;
  top.eval();
  top.wrst_n = 1; top.rrst_n = 1;
  top.eval();
}

struct Before {  // the RTL's flags and read data as the clock edges sample them
  bool full, empty;
  std::uint32_t rdata;
};

// One instant of the two clocks: requests set up, then the rising edge(s) present, then low again.
template <class Top>
Before clock_edge(Top& top, bool we, bool re, bool wi, bool ri, std::uint32_t wdata) {
  top.winc = wi; top.wdata = wdata; top.rinc = ri;
  top.eval();
  const Before pre{static_cast<bool>(top.wfull), static_cast<bool>(top.rempty), static_cast<std::uint32_t>(top.rdata)};
  if (we) top.wclk = 1;
  if (re) top.rclk = 1;
  top.eval();
  top.wclk = 0; top.rclk = 0;
  top.eval();
  return pre;
}

// The test must have exercised both flags and both kinds of loss.
void expect_exercised(std::uint64_t overflows, std::uint64_t underflows, std::uint64_t full_edges,
                      std::uint64_t empty_edges) {
  EXPECT_GT(overflows, 10u);
  EXPECT_GT(underflows, 10u);
  EXPECT_GT(full_edges, 100u);
  EXPECT_GT(empty_edges, 100u);
  ::testing::Test::RecordProperty("overflows", std::to_string(overflows));
  ::testing::Test::RecordProperty("underflows", std::to_string(underflows));
}

template <class Top>
void run_cosim(const CosimCase& cc) {
  std::mt19937_64 rng(cc.seed);
  const unsigned depth = 1u << cc.asize;
  const Clock wclk = Clock::mhz(cc.wmhz, rng() % 100000);
  const Clock rclk = Clock::mhz(cc.rmhz, rng() % 100000);
  // Simulated span: enough edges of the slower clock for thousands of flag transitions.
  const ps_t span = 2'000'000'000;  // 2 ms
  const std::size_t nw = wclk.at_or_after(span), nr = rclk.at_or_after(span);
  // Mean request rates chosen so that both sides spend time blocked.
  const double ratio = cc.rmhz / cc.wmhz;  // reads per write edge at equal throughput
  const std::vector<bool> winc = bursty(rng, nw, std::min(1.0, ratio) * 0.9);
  const std::vector<bool> rinc = bursty(rng, nr, std::min(1.0, 1.0 / ratio) * 0.9);
  std::vector<std::uint32_t> wdata(nw);
  for (auto& d : wdata) d = static_cast<std::uint32_t>(rng());

  auto ctx = std::make_unique<VerilatedContext>();
  auto top = std::make_unique<Top>(ctx.get());
  reset(*top);

  RefAsyncFifo ref(depth, 32);
  AsyncFifo::Config fc;
  fc.name = "cosim"; fc.depth = depth; fc.wclk = wclk; fc.rclk = rclk;
  AsyncFifo model(fc);
  VecSchedule wsched(winc, wdata), rsched(rinc, wdata);
  if (cc.mode == Mode::kWriterAttached) model.attach(AsyncFifo::kWrite, &wsched);
  if (cc.mode == Mode::kReaderAttached) model.attach(AsyncFifo::kRead, &rsched);

  std::uint64_t rtl_ovf = 0, rtl_udf = 0, full_edges = 0, empty_edges = 0, rtl_writes = 0, rtl_reads = 0;
  std::vector<VecSchedule::Out> rtl_w, rtl_r;  // per request outcome in the RTL
  std::size_t kw = 0, kr = 0;
  while (kw < nw && kr < nr) {
    const ps_t tw = wclk.edge(kw), tr = rclk.edge(kr);
    const ps_t t = std::min(tw, tr);
    const bool we = tw == t, re = tr == t;
    const bool wi = we && winc[kw], ri = re && rinc[kr];
    const auto [pre_full, pre_empty, pre_rdata] = clock_edge(*top, we, re, wi, ri, we ? wdata[kw] : 0);

    RefAsyncFifo::Edge e;
    e.wedge = we; e.winc = wi; e.wdata = we ? wdata[kw] : 0; e.redge = re; e.rinc = ri;
    const auto res = ref.step(e);
    if (we) {
      ASSERT_EQ(res.w_overflow, wi && pre_full) << "write edge " << kw;
      ASSERT_EQ(ref.wfull(), static_cast<bool>(top->wfull)) << "ref wfull after write edge " << kw
          << " t=" << t << " re=" << re << " ri=" << ri << " wi=" << wi << " wlevel=" << ref.wlevel();
      if (wi) {
        rtl_w.push_back({kw, !pre_full, wdata[kw]});
        rtl_ovf += pre_full;
        rtl_writes += !pre_full;
      }
      full_edges += top->wfull;
    }
    if (re) {
      ASSERT_EQ(res.r_underflow, ri && pre_empty) << "read edge " << kr;
      ASSERT_EQ(ref.rempty(), static_cast<bool>(top->rempty)) << "ref rempty after read edge " << kr;
      if (ri) {
        if (!pre_empty) {
          ASSERT_EQ(res.rdata, pre_rdata) << "ref data at read edge " << kr;
        }
        rtl_r.push_back({kr, !pre_empty, pre_empty ? 0u : pre_rdata});
        rtl_udf += pre_empty;
        rtl_reads += !pre_empty;
      }
      empty_edges += top->rempty;
    }
    // The transaction model: direct sides act now (time order), attached sides lazily.
    if (we && cc.mode != Mode::kWriterAttached) {
      if (wi) {
        ASSERT_EQ(model.write_edge(kw, wdata[kw]), !pre_full) << "model write at edge " << kw;
      }
      ASSERT_EQ(model.wfull_after(static_cast<std::int64_t>(kw)), static_cast<bool>(top->wfull))
          << "model wfull after write edge " << kw << " (" << cc.wmhz << "/" << cc.rmhz << ")";
      ASSERT_EQ(model.wlevel_after(static_cast<std::int64_t>(kw)), ref.wlevel()) << "wlevel " << kw;
    }
    if (re && cc.mode != Mode::kReaderAttached) {
      if (ri) {
        std::uint32_t d = 0;
        ASSERT_EQ(model.read_edge(kr, &d), !pre_empty) << "model read at edge " << kr;
        if (!pre_empty) {
          ASSERT_EQ(d, pre_rdata) << "model data at read edge " << kr;
        }
      }
      ASSERT_EQ(model.rempty_after(static_cast<std::int64_t>(kr)), static_cast<bool>(top->rempty))
          << "model rempty after read edge " << kr << " (" << cc.wmhz << "/" << cc.rmhz << ")";
      ASSERT_EQ(model.rlevel_after(static_cast<std::int64_t>(kr)), ref.rlevel()) << "rlevel " << kr;
    }
    if (we) ++kw;
    if (re) ++kr;
  }
  // Attached side: evaluate the rest of its span and compare request by request.
  const ps_t end = std::min(wclk.edge(kw), rclk.edge(kr));
  model.advance_attached_to(end);
  if (cc.mode == Mode::kWriterAttached) ASSERT_NO_FATAL_FAILURE(expect_outcomes(wsched, rtl_w, false));
  if (cc.mode == Mode::kReaderAttached) ASSERT_NO_FATAL_FAILURE(expect_outcomes(rsched, rtl_r, true));
  EXPECT_EQ(model.stats().overflow.count, rtl_ovf);
  EXPECT_EQ(model.stats().underflow.count, rtl_udf);
  EXPECT_EQ(model.stats().writes, rtl_writes);
  EXPECT_EQ(model.stats().reads, rtl_reads);
  expect_exercised(rtl_ovf, rtl_udf, full_edges, empty_edges);
}

class FifoCosim : public ::testing::TestWithParam<CosimCase> {};

TEST_P(FifoCosim, RtlAndModelsAgreeEdgeForEdge) {
  const CosimCase& cc = GetParam();
  if (cc.asize == 5) run_cosim<Vasync_fifo>(cc);
  else run_cosim<Vasync_fifo_a3>(cc);
}

std::vector<CosimCase> cases() {
  std::vector<CosimCase> v;
  const double pairs[][2] = {{96, 50}, {50, 96}, {50, 10}, {10, 50}, {50, 25.175}, {25.175, 50}, {50, 50}};
  std::uint64_t seed = 1;
  for (const auto& p : pairs)
    for (unsigned asize : {5u, 3u})
      for (Mode m : {Mode::kBothDirect, Mode::kWriterAttached, Mode::kReaderAttached})
        v.push_back({p[0], p[1], asize, m, seed++ * 7919});
  return v;
}

std::string case_name(const ::testing::TestParamInfo<CosimCase>& i) {
  auto mhz = [](double f) {
    std::string s = std::to_string(static_cast<int>(f * 1000 + 0.5));
    return s;
  };
  const char* m = i.param.mode == Mode::kBothDirect ? "direct" : i.param.mode == Mode::kWriterAttached ? "wsched" : "rsched";
  return "w" + mhz(i.param.wmhz) + "kHz_r" + mhz(i.param.rmhz) + "kHz_d" + std::to_string(1u << i.param.asize) + "_" + m;
}

INSTANTIATE_TEST_SUITE_P(ClockPairs, FifoCosim, ::testing::ValuesIn(cases()), case_name);

}  // namespace
