// The fast core against the Verilated RTL, pin for pin and cycle for cycle: both cores get the
// same inputs every cycle (FIFO emulation with random empty/full stalls, driven by the RTL's
// rinc/winc) and every output -- rinc, winc, wdata, busy, done, counters -- must be equal.
#include <gtest/gtest.h>

#include <random>

#include "golden/matcher.h"
#include "pu/pu_cores.h"
#include "pu/pu_model_core.h"
#include "test_images.h"

using namespace stereovp;

namespace {

struct Case {
  int arch, width, height, threshold;
  double p_stall;
  uint32_t seed;
};

void expect_equal_pins(const pu::PuOutputs& a, const pu::PuOutputs& b, uint64_t cycle) {
  ASSERT_EQ(a.l_rinc, b.l_rinc) << "cycle " << cycle;
  ASSERT_EQ(a.r_rinc, b.r_rinc) << "cycle " << cycle;
  ASSERT_EQ(a.o_winc, b.o_winc) << "cycle " << cycle;
  if (a.o_winc) {
    ASSERT_EQ(a.o_wdata, b.o_wdata) << "cycle " << cycle;
  }
  ASSERT_EQ(a.busy, b.busy) << "cycle " << cycle;
  ASSERT_EQ(a.done, b.done) << "cycle " << cycle;
  ASSERT_EQ(a.frame_count, b.frame_count) << "cycle " << cycle;
  ASSERT_EQ(a.stall_count, b.stall_count) << "cycle " << cycle;
}

// Runs `frames` frames through both cores in lockstep; returns the output words of the last frame.
std::vector<uint32_t> lockstep(const Case& c, int frames) {
  std::mt19937 rng(c.seed);
  auto rtl = pu::make_pu_core(c.arch, "rtl");
  auto model = pu::make_pu_core(c.arch, "model");
  pu::PuInputs in;
  in.rst = true;
  for (int i = 0; i < 2; ++i) {
    rtl->set_inputs(in);
    model->set_inputs(in);
    rtl->clock();
    model->clock();
  }
  in.rst = false;
  std::bernoulli_distribution stall(c.p_stall);
  std::vector<uint32_t> out;
  uint64_t cycle = 0;
  for (int f = 0; f < frames; ++f) {
    const auto p = stereovp::testing::random_pair(rng, c.width, c.height, 40, f % 2 == 1);
    const cv::Mat l(c.height, c.width, CV_8UC1, const_cast<uint8_t*>(p.left.data()));
    const cv::Mat r(c.height, c.width, CV_8UC1, const_cast<uint8_t*>(p.right.data()));
    const auto lw = pu::pack_words(l), rw = pu::pack_words(r);
    size_t li = 0, ri = 0;
    out.clear();
    in.start = true;
    in.width = uint16_t(c.width);
    in.height = uint16_t(c.height);
    in.threshold = uint8_t(c.threshold);
    bool started = false;
    for (uint64_t guard = 0; guard < 20ull * uint64_t(c.width) * uint64_t(c.height) + 100000; ++guard, ++cycle) {
      // Words present in the input FIFOs, sometimes hidden (stalls); output sometimes full.
      in.l_empty = li >= lw.size() || stall(rng);
      in.r_empty = ri >= rw.size() || stall(rng);
      in.l_rdata = li < lw.size() ? lw[li] : 0;
      in.r_rdata = ri < rw.size() ? rw[ri] : 0;
      in.o_full = stall(rng);
      rtl->set_inputs(in);
      model->set_inputs(in);
      const auto a = rtl->outputs(), b = model->outputs();
      expect_equal_pins(a, b, cycle);
      if (::testing::Test::HasFatalFailure()) return out;
      if (a.l_rinc) ++li;
      if (a.r_rinc) ++ri;
      if (a.o_winc) out.push_back(a.o_wdata);
      rtl->clock();
      model->clock();
      if (in.start) {
        in.start = false;
        started = true;
        continue;
      }
      if (started && a.done) break;
    }
    EXPECT_TRUE(rtl->outputs().done) << "frame " << f << " did not finish";
  }
  return out;
}

class ModelCore : public ::testing::TestWithParam<Case> {};

TEST_P(ModelCore, PinsEqualRtlEveryCycle) {
  const Case& c = GetParam();
  const auto words = lockstep(c, 2);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  EXPECT_EQ(words.size(), size_t((c.width + 3) / 4) * size_t(c.height));
}

std::vector<Case> cases() {
  std::vector<Case> v;
  uint32_t seed = 1;
  for (int arch = 1; arch <= 5; ++arch) {
    const int w = arch == 5 ? 5 : 3;
    v.push_back({arch, 37, 11, 10, 0.0, seed++});
    v.push_back({arch, 64, 9, 0, 0.3, seed++});
    v.push_back({arch, 101, w, 255, 0.2, seed++});
    v.push_back({arch, 70, 16, 10, 0.05, seed++});
  }
  return v;
}

INSTANTIATE_TEST_SUITE_P(AllArchs, ModelCore, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           return "arch" + std::to_string(i.param.arch) + "_" + std::to_string(i.param.width) + "x" +
                                  std::to_string(i.param.height) + "_T" + std::to_string(i.param.threshold) + "_s" +
                                  std::to_string(int(i.param.p_stall * 100));
                         });

// Clocks the RTL through the edges of a settled run of the model core with the same settled
// inputs and compares what they did; returns whether the frame ended. li: words read so far.
bool settled_run_equals_rtl(const pu::SettledRun& run, pu::PuCore& rtl, pu::PuInputs& in,
                            const std::vector<uint32_t>& lw, const std::vector<uint32_t>& rw, size_t& li,
                            const std::string& at) {
  EXPECT_GT(run.edges, 0u) << at;
  in.l_empty = in.r_empty = in.o_full = false;
  std::vector<uint64_t> reads, writes;
  std::vector<uint32_t> words;
  bool reason = false, ended = false;  // reason: stopped at a budget or the frame's end, not at max_edges
  for (uint64_t e = 0; e < run.edges; ++e) {
    in.l_rdata = lw[li];
    in.r_rdata = rw[li];
    rtl.set_inputs(in);
    const auto a = rtl.outputs();
    EXPECT_EQ(a.l_rinc, a.r_rinc) << at;
    if (a.l_rinc) reads.push_back(e), ++li;
    if (a.o_winc) writes.push_back(e), words.push_back(a.o_wdata);
    rtl.clock();
    ended = rtl.outputs().frame_count != a.frame_count;
    if (reads.size() == run.max_reads || writes.size() == run.max_writes || ended) {
      EXPECT_EQ(e + 1, run.edges) << at << ": the run went past the edge where a flag needs looking up";
      reason = true;
      break;
    }
  }
  EXPECT_TRUE(reason || run.edges == run.max_edges) << at << ": the run stopped early";
  EXPECT_EQ(run.frame_ended, ended) << at;
  EXPECT_EQ(run.read_edges, reads) << at;
  EXPECT_EQ(run.write_edges, writes) << at;
  EXPECT_EQ(run.write_words, words) << at;
  return ended;
}

// Settled runs (PuCore::run_settled, the driver's run-ahead) of the given core against the
// Verilated RTL clocked edge by edge with the same settled flags: the same edges reading and
// writing, the same words, and afterwards the same pins. Between the runs, edges with random
// stalls step both cores as above, so the runs start at every phase of the control: inside the
// pipeline lead, mid-word, at row ends, with a word pending, at the frame's end.
void expect_settled_runs_equal_rtl_edge_by_edge(const std::string& core) {
  for (int arch = 1; arch <= 5; ++arch) {
    std::mt19937 rng(uint32_t(100 + arch));
    const int W = arch == 2 ? 37 : 29 + 4 * arch, H = 9;  // widths with and without a partial last word
    auto rtl = pu::make_pu_core(arch, "rtl");
    auto settled_core = pu::make_pu_core(arch, core);
    pu::PuCore& model = *settled_core;
    pu::PuInputs in;
    in.rst = true;
    for (int i = 0; i < 2; ++i) {
      rtl->set_inputs(in);
      model.set_inputs(in);
      rtl->clock();
      model.clock();
    }
    in.rst = false;
    std::bernoulli_distribution stall(0.3);
    uint64_t settled_edges = 0, runs = 0, edge = 0;
    for (int f = 0; f < 3; ++f) {
      const auto p = stereovp::testing::random_pair(rng, W, H, 40, f == 1);
      const cv::Mat l(H, W, CV_8UC1, const_cast<uint8_t*>(p.left.data()));
      const cv::Mat r(H, W, CV_8UC1, const_cast<uint8_t*>(p.right.data()));
      auto lw = pu::pack_words(l), rw = pu::pack_words(r);
      const size_t frame_words = lw.size();
      for (int i = 0; i < 64; ++i) lw.push_back(uint32_t(rng())), rw.push_back(uint32_t(rng()));  // the next frame's
      size_t li = 0;
      in.start = true;
      in.width = uint16_t(W);
      in.height = uint16_t(H);
      in.threshold = 10;
      bool started = false, done = false;
      for (int guard = 0; guard < 100000 && !done; ++guard) {
        const std::string at = core + " arch " + std::to_string(arch) + " frame " + std::to_string(f) + " edge " +
                               std::to_string(edge);
        if (started && rng() % 3 == 0) {
          pu::SettledRun run;
          run.l_words = &lw[li];
          run.r_words = &rw[li];
          run.max_reads = std::min<uint64_t>(lw.size() - li, rng() % 12 + 1);
          run.max_writes = rng() % 12 + 1;
          run.max_edges = rng() % 4 ? rng() % 40 + 1 : 5000;
          model.run_settled(run);
          done = settled_run_equals_rtl(run, *rtl, in, lw, rw, li, at);
          model.set_inputs(in);
          rtl->set_inputs(in);
          expect_equal_pins(rtl->outputs(), model.outputs(), edge);
          if (::testing::Test::HasFailure()) return;
          edge += run.edges;
          settled_edges += run.edges;
          ++runs;
          continue;
        }
        in.l_empty = li >= frame_words || stall(rng);
        in.r_empty = in.l_empty || stall(rng);
        in.l_rdata = lw[li];
        in.r_rdata = rw[li];
        in.o_full = stall(rng);
        rtl->set_inputs(in);
        model.set_inputs(in);
        const auto a = rtl->outputs();
        expect_equal_pins(a, model.outputs(), edge);
        if (::testing::Test::HasFatalFailure()) return;
        if (a.l_rinc) ++li;
        rtl->clock();
        model.clock();
        ++edge;
        if (in.start) {
          in.start = false;
          started = true;
        }
        if (rtl->outputs().frame_count != a.frame_count) done = true;
      }
      ASSERT_TRUE(done) << "arch " << arch << " frame " << f << " did not finish";
    }
    EXPECT_GT(runs, 20u) << core << " arch " << arch;
    EXPECT_GT(settled_edges, uint64_t(W * H)) << core << " arch " << arch << ": the runs covered too little";
  }
}

TEST(ModelCore, SettledRunsEqualRtlEdgeByEdge) { expect_settled_runs_equal_rtl_edge_by_edge("model"); }

// The Verilated core's own settled runs (one call for the run's edges, only the head words set
// per edge) against a second Verilated core clocked edge by edge through step()'s path.
TEST(RtlCore, SettledRunsEqualRtlEdgeByEdge) { expect_settled_runs_equal_rtl_edge_by_edge("rtl"); }

TEST(RtlCore, SettledRunOutsideAFrameThrows) {
  auto rtl = pu::make_pu_core(1, "rtl");
  std::vector<uint32_t> words(4, 0);
  pu::SettledRun run;
  run.l_words = run.r_words = words.data();
  run.max_edges = run.max_reads = run.max_writes = 4;
  EXPECT_THROW(rtl->run_settled(run), std::logic_error);  // never started: not busy
}

TEST(ModelCore, RejectsBadArchAndCore) {
  EXPECT_THROW(pu::PuModelCore(0), std::invalid_argument);
  EXPECT_THROW(pu::make_pu_core(1, "fast"), std::invalid_argument);
}

}  // namespace
