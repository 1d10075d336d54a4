// The PU on real async FIFOs, clocked lazily by the FIFOs' demand, against a cycle-stepped
// controller stand-in that fills the input FIFOs and drains the output FIFO (with random gaps):
// the disparity image equals the golden matcher, the RTL and model cores produce identical
// access sequences, and with inputs always available a frame takes W*H + latency cycles.
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "golden/matcher.h"
#include "pu/pu_fifo_driver.h"
#include "test_images.h"

using namespace stereovp;
using mem::AsyncFifo;

namespace {

struct PuRun {
  std::vector<uint32_t> out_words;
  std::vector<uint64_t> out_edges;  // controller edges at which disparity words were taken
  std::vector<pu::PuFrameRecord> frames;
  uint64_t fifo_losses = 0;  // overflows + underflows on the three FIFOs
  std::vector<uint64_t> in_edges;  // controller edges at which input words were taken (the PU's reads decide)
  uint64_t busy_cycles = 0, edges_run_ahead = 0;
  // What the board sees, after every advance() of the stand-in: (k, next_edge, frames_done,
  // busy_cycles, running); and at every frame-end callback: (next_edge, requests the three FIFOs
  // have evaluated).
  std::vector<std::array<uint64_t, 5>> trace;
  std::vector<std::array<uint64_t, 4>> done_calls;
};

PuRun run(const std::string& core, int arch, const stereovp::testing::GrayPair& p, int frames, double gap,
        uint32_t seed, double ctrl_mhz = 50.0, bool run_ahead = true, double out_skip = 0.0) {
  const mem::Clock cc = mem::Clock::mhz(ctrl_mhz), pc = mem::Clock::mhz(10.0, 3333);
  AsyncFifo left({"pu_left", 32, 32, cc, pc}), right({"pu_right", 32, 32, cc, pc}), out({"pu_out", 32, 32, pc, cc});
  pu::PuFifoDriver::Config cfg;
  cfg.arch = arch;
  cfg.core = core;
  cfg.clk = pc;
  cfg.width = p.width;
  cfg.height = p.height;
  cfg.run_ahead = run_ahead;
  pu::PuFifoDriver drv(cfg, &left, &right, &out);
  uint64_t k = 0;
  drv.set_controller_final([&] { return cc.edge(k); });
  drv.set_frame_limit(uint64_t(frames));
  PuRun res;
  drv.on_frame_done([&](const pu::PuFrameRecord&) {
    res.done_calls.push_back({drv.next_edge(), left.attached_requests(AsyncFifo::kRead),
                              right.attached_requests(AsyncFifo::kRead), out.attached_requests(AsyncFifo::kWrite)});
  });
  const cv::Mat l(p.height, p.width, CV_8UC1, const_cast<uint8_t*>(p.left.data()));
  const cv::Mat r(p.height, p.width, CV_8UC1, const_cast<uint8_t*>(p.right.data()));
  const auto lw = pu::pack_words(l), rw = pu::pack_words(r);
  std::mt19937 rng(seed);
  std::bernoulli_distribution skip(gap);
  std::bernoulli_distribution skip_out(out_skip);
  size_t li = 0, ri = 0;
  // The stand-in asks the flags once per cycle like the controller; the driver is advanced as the
  // board's step hook does, before every decision.
  const size_t want_out = size_t(frames) * size_t((p.width + 3) / 4) * size_t(p.height);
  for (; k < 100000000 && res.out_words.size() < want_out; ++k) {
    // One access per controller cycle, cycling over the three ports, with random idle cycles.
    if (skip(rng)) continue;
    if (k % 7 == 0) {
      drv.advance();
      res.trace.push_back({k, drv.next_edge(), drv.frames_done(), drv.busy_cycles(), drv.running() ? 1u : 0u});
    }
    switch (k % 3) {
      case 0:
        if (!left.wfull_after(int64_t(k) - 1)) left.write_edge(k, lw[li++ % lw.size()]), res.in_edges.push_back(k);
        break;
      case 1:
        if (!right.wfull_after(int64_t(k) - 1)) right.write_edge(k, rw[ri++ % rw.size()]), res.in_edges.push_back(k);
        break;
      default: {
        uint32_t w;
        if (skip_out(rng)) break;
        if (!out.rempty_after(int64_t(k) - 1) && out.read_edge(k, &w)) {
          res.out_words.push_back(w);
          res.out_edges.push_back(k);
        }
      }
    }
  }
  drv.advance();
  res.frames = drv.frames();
  res.busy_cycles = drv.busy_cycles();
  res.edges_run_ahead = drv.edges_run_ahead();
  res.fifo_losses = left.stats().overflow.count + left.stats().underflow.count + right.stats().overflow.count +
                    right.stats().underflow.count + out.stats().overflow.count +
                    out.stats().underflow.count;
  return res;
}

TEST(PuFifoDriver, ImagesEqualGoldenAndCoresAgree) {
  std::mt19937 rng(5);
  for (int arch : {1, 3, 5}) {
    const auto p = stereovp::testing::random_pair(rng, 45, 13, 40, false);
    const auto want = golden::match(p.left, p.right, p.width, p.height, golden::params_for_arch(arch));
    const PuRun m = run("model", arch, p, 2, 0.3, 9, 8.0);
    const PuRun r = run("rtl", arch, p, 2, 0.3, 9, 8.0);
    ASSERT_EQ(m.frames.size(), 2u);
    EXPECT_EQ(m.out_edges, r.out_edges) << "arch " << arch;
    EXPECT_EQ(m.out_words, r.out_words) << "arch " << arch;
    ASSERT_EQ(r.frames.size(), 2u);
    for (size_t f = 0; f < 2; ++f) {
      EXPECT_EQ(m.frames[f].start_edge, r.frames[f].start_edge);
      EXPECT_EQ(m.frames[f].done_edge, r.frames[f].done_edge);
      EXPECT_EQ(m.frames[f].stall_cycles, r.frames[f].stall_cycles);
      EXPECT_GT(m.frames[f].stall_cycles, 0u);  // the random gaps do starve the PU
      EXPECT_EQ(m.frames[f].done_edge - m.frames[f].start_edge + 1,
                pu::pu_frame_cycles(arch, p.width, p.height) + m.frames[f].stall_cycles);
    }
    const size_t wpl = size_t((p.width + 3) / 4);
    std::vector<uint32_t> frame1(m.out_words.begin() + long(wpl * size_t(p.height)), m.out_words.end());
    const cv::Mat got = pu::unpack_words(frame1, p.width, p.height);
    for (int y = 0; y < p.height; ++y)
      for (int x = 0; x < p.width; ++x)
        ASSERT_EQ(got.at<uint8_t>(y, x), want[size_t(y * p.width + x)]) << "arch " << arch << " " << x << "," << y;
    EXPECT_EQ(m.fifo_losses, 0u);  // no FIFO loss: the PU holds, the stand-in respects the flags
  }
}

// Run-ahead (the core clocked ahead of the controller while its flags are settled, published at
// the pace) against the driver that clocks every edge at the controller's pace: the same FIFO
// accesses at the same edges on all three FIFOs, the same frames, stalls and busy cycles.
TEST(PuFifoDriver, RunAheadEqualsThePacedDriver) {
  std::mt19937 rng(11);
  // Fed, starved inputs (sparse or slow controller), and a slowly drained output FIFO.
  struct Feed {
    double gap, ctrl_mhz, out_skip;
  };
  const Feed feeds[] = {{0.0, 50, 0}, {0.3, 50, 0}, {0.7, 50, 0}, {0.95, 50, 0}, {0.85, 12, 0}, {0.0, 50, 0.9}};
  for (int arch : {1, 5})
    for (const char* core : {"model", "rtl"})
      for (const Feed& fd : feeds) {
        const auto p = stereovp::testing::random_pair(rng, 53, 17, 40, false);
        const PuRun ahead = run(core, arch, p, 3, fd.gap, 21, fd.ctrl_mhz, true, fd.out_skip);
        const PuRun paced = run(core, arch, p, 3, fd.gap, 21, fd.ctrl_mhz, false, fd.out_skip);
        const std::string what = std::string(core) + " arch " + std::to_string(arch) + " gap " + std::to_string(fd.gap) +
                                 " ctrl " + std::to_string(fd.ctrl_mhz) + " out_skip " + std::to_string(fd.out_skip);
        EXPECT_EQ(ahead.trace, paced.trace) << what << ": the board saw a different published state";
        EXPECT_EQ(ahead.done_calls, paced.done_calls) << what << ": frame end announced at another point";
        EXPECT_GT(ahead.edges_run_ahead, 0u) << what << ": nothing was run ahead, the test proves nothing";
        EXPECT_EQ(paced.edges_run_ahead, 0u) << what;
        EXPECT_EQ(ahead.in_edges, paced.in_edges) << what;
        EXPECT_EQ(ahead.out_edges, paced.out_edges) << what;
        EXPECT_EQ(ahead.out_words, paced.out_words) << what;
        EXPECT_EQ(ahead.busy_cycles, paced.busy_cycles) << what;
        ASSERT_EQ(ahead.frames.size(), paced.frames.size()) << what;
        for (size_t f = 0; f < ahead.frames.size(); ++f) {
          EXPECT_EQ(ahead.frames[f].start_edge, paced.frames[f].start_edge) << what;
          EXPECT_EQ(ahead.frames[f].done_edge, paced.frames[f].done_edge) << what;
          EXPECT_EQ(ahead.frames[f].stall_cycles, paced.frames[f].stall_cycles) << what;
        }
        EXPECT_EQ(ahead.fifo_losses, 0u) << what;
      }
}

TEST(PuFifoDriver, OnePixelPerClockWhenFed) {
  std::mt19937 rng(6);
  const auto p = stereovp::testing::random_pair(rng, 64, 20, 30, true);
  // A fast controller that never idles keeps the inputs ahead of the PU: only the fixed
  // pipeline latency and the reset/start edges remain beside W*H.
  const PuRun m = run("model", 5, p, 1, 0.0, 1, 200.0);
  ASSERT_EQ(m.frames.size(), 1u);
  const auto& f = m.frames[0];
  // Every cycle beyond W*H + latency is a counted stall (here: the first right word arriving
  // one synchronizer period after the first left word).
  EXPECT_LE(f.stall_cycles, 2u);
  EXPECT_EQ(f.done_edge - f.start_edge + 1, pu::pu_frame_cycles(5, p.width, p.height) + f.stall_cycles)
      << "start " << f.start_edge << " done " << f.done_edge << " stalls " << f.stall_cycles;
}

}  // namespace
