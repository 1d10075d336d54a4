// Synchronizer faults of the async FIFO (docs/faults.md): the transaction model with a late
// synchronizer window or flipped Gray pointer bits (AsyncFifo::add_sync_late / add_sync_flip)
// against the register-level reference with the same flops forced (RefAsyncFifo::fault; the
// reference is checked against rtl/fifo/async_fifo.v in test_fifo_cosim). Random bursty traffic
// on both sides, each side direct or attached: every flag, level, accept decision and word read
// must agree edge for edge, and the model's corrupted-word count must match the words the
// reference delivered out of order or never delivered.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "fifo/async_fifo.h"
#include "fifo/ref_fifo.h"
#include "fifo_traffic.h"

using namespace stereovp::mem;

namespace {

using stereovp::mem::testing::bursty;
using stereovp::mem::testing::expect_outcomes;
using stereovp::mem::testing::VecSchedule;

enum class Mode { kBothDirect, kWriterAttached, kReaderAttached };

struct FaultCase {
  std::string name;
  Mode mode;
  int side;     // 0: the write side's synchronizer (wq2_rptr), 1: the read side's (rq2_wptr)
  bool late;    // a late window, else flips
  std::uint64_t seed;
};

struct Flip {
  std::uint64_t edge;
  unsigned bit;
};

// Corrupted words, from the reference's data: the reads should return the written words in
// order, each once. A read of anything older (or of a slot never written) is one corrupted
// word; a read of a newer one skips the words in between, each corrupted.
std::uint64_t corrupted_words(const std::vector<VecSchedule::Out>& writes, const std::vector<VecSchedule::Out>& reads) {
  std::unordered_map<std::uint32_t, std::uint64_t> written;  // word -> write number
  for (const auto& w : writes)
    if (w.accepted) written.emplace(w.word, written.size());
  std::uint64_t corrupted = 0, next_due = 0;
  for (const auto& r : reads) {
    if (!r.accepted) continue;
    const auto it = written.find(r.word);
    const std::uint64_t n = it == written.end() ? 0 : it->second;
    if (it == written.end() || n < next_due) {
      ++corrupted;
      continue;
    }
    corrupted += n - next_due;
    next_due = n + 1;
  }
  return corrupted;
}

// 40 pointer bit flips at distinct random edges of the faulty side's clock; `acted` counts those applied.
std::vector<Flip> plant_flips(AsyncFifo& model, AsyncFifo::Side side, const Clock& sclk, std::size_t nside,
                              unsigned asize, std::mt19937_64& rng, int& acted) {
  std::vector<Flip> flips;
  for (int i = 0; i < 40; ++i) {
    const std::uint64_t e = 50 + rng() % (nside - 100);
    const unsigned bit = static_cast<unsigned>(rng() % (asize + 1));
    bool dup = false;
    for (const Flip& f : flips) dup = dup || f.edge == e;
    if (dup) continue;
    flips.push_back({e, bit});
    model.add_sync_flip(side, sclk.edge(e), bit, [&acted](ps_t) { ++acted; });
  }
  return flips;
}

void run_case(const FaultCase& fc) {
  std::mt19937_64 rng(fc.seed);
  const unsigned depth = 8, asize = 3;
  const Clock wclk = Clock::mhz(96, rng() % 100000), rclk = Clock::mhz(50, rng() % 100000);
  const ps_t span = 400'000'000;  // 0.4 ms
  const std::size_t nw = wclk.at_or_after(span), nr = rclk.at_or_after(span);
  const std::vector<bool> winc = bursty(rng, nw, 0.5), rinc = bursty(rng, nr, 0.9);
  std::vector<std::uint32_t> wdata(nw);
  for (std::size_t k = 0; k < nw; ++k) wdata[k] = static_cast<std::uint32_t>(k + 1);  // unique, 0: never written

  AsyncFifo::Config cfg;
  cfg.name = "faulty"; cfg.depth = depth; cfg.wclk = wclk; cfg.rclk = rclk;
  AsyncFifo model(cfg);
  VecSchedule wsched(winc, wdata), rsched(rinc, wdata);
  if (fc.mode == Mode::kWriterAttached) model.attach(AsyncFifo::kWrite, &wsched);
  if (fc.mode == Mode::kReaderAttached) model.attach(AsyncFifo::kRead, &rsched);

  const AsyncFifo::Side side = fc.side == 0 ? AsyncFifo::kWrite : AsyncFifo::kRead;
  const Clock& sclk = fc.side == 0 ? wclk : rclk;
  const std::size_t nside = fc.side == 0 ? nw : nr;
  int acted = 0;
  const ps_t late_from = fc.late ? span / 4 : 0, late_to = fc.late ? span / 2 : 0;
  std::vector<Flip> flips;
  if (fc.late) model.add_sync_late(side, late_from, late_to, [&](ps_t) { ++acted; });
  else flips = plant_flips(model, side, sclk, nside, asize, rng, acted);

  RefAsyncFifo ref(depth, 32);
  std::vector<VecSchedule::Out> ref_w, ref_r;
  std::uint64_t ref_ovf = 0, ref_udf = 0, full_edges = 0, empty_edges = 0;
  std::size_t kw = 0, kr = 0;
  while (kw < nw && kr < nr) {
    const ps_t tw = wclk.edge(kw), tr = rclk.edge(kr);
    const ps_t t = std::min(tw, tr);
    const bool we = tw == t, re = tr == t;
    RefAsyncFifo::Edge e;
    e.wedge = we;
    e.winc = we && winc[kw];
    e.wdata = we ? wdata[kw] : 0;
    e.redge = re;
    e.rinc = re && rinc[kr];
    const bool pre_full = ref.wfull(), pre_empty = ref.rempty();
    for (int s = 0; s < 2; ++s) {
      const bool edge_here = s == 0 ? we : re;
      const std::uint64_t k = s == 0 ? kw : kr;
      ref.fault[s] = {};
      if (!edge_here || s != fc.side) continue;
      if (fc.late) ref.fault[s].late = t >= late_from && t < late_to;
      for (const Flip& f : flips)
        if (f.edge == k) ref.fault[s].flip ^= 1u << f.bit;
    }
    const auto res = ref.step(e);
    if (e.winc) ref_w.push_back({kw, res.w_accepted, wdata[kw]}), ref_ovf += res.w_overflow;
    if (e.rinc) ref_r.push_back({kr, res.r_accepted, res.r_accepted ? res.rdata : 0}), ref_udf += res.r_underflow;
    if (we && fc.mode != Mode::kWriterAttached) {
      if (e.winc) {
        ASSERT_EQ(model.write_edge(kw, wdata[kw]), !pre_full) << "write at edge " << kw;
      }
      ASSERT_EQ(model.wfull_after(static_cast<std::int64_t>(kw)), ref.wfull()) << "wfull after write edge " << kw;
      ASSERT_EQ(model.wlevel_after(static_cast<std::int64_t>(kw)), ref.wlevel()) << "wlevel " << kw;
    }
    if (re && fc.mode != Mode::kReaderAttached) {
      if (e.rinc) {
        std::uint32_t d = 0;
        ASSERT_EQ(model.read_edge(kr, &d), !pre_empty) << "read at edge " << kr;
        if (!pre_empty) {
          ASSERT_EQ(d, res.rdata) << "data at read edge " << kr;
        }
      }
      ASSERT_EQ(model.rempty_after(static_cast<std::int64_t>(kr)), ref.rempty()) << "rempty after read edge " << kr;
      ASSERT_EQ(model.rlevel_after(static_cast<std::int64_t>(kr)), ref.rlevel()) << "rlevel " << kr;
    }
    full_edges += we && ref.wfull();
    empty_edges += re && ref.rempty();
    if (we) ++kw;
    if (re) ++kr;
  }
  model.advance_attached_to(std::min(wclk.edge(kw), rclk.edge(kr)));
  const VecSchedule* attached = fc.mode == Mode::kWriterAttached ? &wsched : fc.mode == Mode::kReaderAttached ? &rsched : nullptr;
  if (attached) {
    ASSERT_NO_FATAL_FAILURE(expect_outcomes(*attached, fc.mode == Mode::kWriterAttached ? ref_w : ref_r,
                                            fc.mode == Mode::kReaderAttached));
  }
  EXPECT_EQ(model.stats().overflow.count, ref_ovf);
  EXPECT_EQ(model.stats().underflow.count, ref_udf);
  EXPECT_GT(full_edges, 10u);
  EXPECT_GT(empty_edges, 10u);
  EXPECT_GT(acted, 0);

  const std::uint64_t want_corrupted = corrupted_words(ref_w, ref_r);
  EXPECT_EQ(model.stats().corrupted.count, want_corrupted);
  if (fc.late) {
    EXPECT_EQ(want_corrupted, 0u);  // an older pointer only delays flags
  } else {
    EXPECT_GT(want_corrupted, 0u);  // 40 flips in busy traffic: some clear a flag that was set
  }
  std::printf("%s: %llu corrupted words, %llu overflows, %llu underflows\n", fc.name.c_str(),
              (unsigned long long)want_corrupted, (unsigned long long)ref_ovf, (unsigned long long)ref_udf);
}

class FifoSyncFaults : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FifoSyncFaults, ModelAgreesWithTheForcedReference) { run_case(GetParam()); }

std::vector<FaultCase> cases() {
  std::vector<FaultCase> v;
  std::uint64_t seed = 11;
  for (Mode m : {Mode::kBothDirect, Mode::kWriterAttached, Mode::kReaderAttached})
    for (int side : {0, 1})
      for (bool late : {true, false}) {
        const char* mn = m == Mode::kBothDirect ? "direct" : m == Mode::kWriterAttached ? "wsched" : "rsched";
        v.push_back({std::string(mn) + (side ? "_read" : "_write") + (late ? "_late" : "_flip"), m, side, late,
                     seed++ * 104729});
      }
  return v;
}

INSTANTIATE_TEST_SUITE_P(Cases, FifoSyncFaults, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<FaultCase>& i) { return i.param.name; });

// A flipped bit that makes an empty FIFO look not empty: the reader takes a slot never written
// (counted corrupted) and then runs ahead of the writer until the pointers meet modulo 2 * depth.
TEST(FifoSyncFaults, FalseNotEmptyReadsAStaleSlot) {
  AsyncFifo::Config cfg;
  cfg.depth = 4;
  cfg.wclk = Clock::mhz(50);
  cfg.rclk = Clock::mhz(50, 3000);
  AsyncFifo f(cfg);
  // Read side's synchronizer after read edge 10 holds pointer 0 with Gray bit 0 set: binary 1.
  f.add_sync_flip(AsyncFifo::kRead, cfg.rclk.edge(10), 0, nullptr);
  EXPECT_TRUE(f.rempty_after(10));   // the flag registered at edge 10 used the value before it
  EXPECT_FALSE(f.rempty_after(11));  // "one word there"
  EXPECT_EQ(f.rlevel_after(10), 1u);
  std::uint32_t d = 7;
  EXPECT_TRUE(f.read_edge(12, &d));
  EXPECT_EQ(d, 0u);  // the slot's reset content
  EXPECT_EQ(f.stats().corrupted.count, 1u);
  EXPECT_EQ(f.occupancy(), 7u);  // the reader one ahead: 2 * depth - 1 modulo the pointers
  EXPECT_FALSE(f.rempty_after(12));  // and the FIFO now looks far from empty
}

}  // namespace
