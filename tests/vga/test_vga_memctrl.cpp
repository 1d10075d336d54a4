// The VGA scan-out against the other side of its seam: the contention study's VGA traffic pattern
// (models/traffic) must be the very same read schedule, and the real memory-controller engine
// (models/memctrl, plain C++) streaming a frame buffer from the SRAM array into the VGA FIFO must
// give a clean screen at 50 MHz, with the schedule declared only a few lines ahead, and, when it
// is too slow, underflows that the scan-out and the FIFO count identically.
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <random>

#include <opencv2/imgproc.hpp>

#include "fifo/async_fifo.h"
#include "memctrl/array_backend.h"
#include "memctrl/engine.h"
#include "sram/sram_array.h"
#include "traffic/line_schedule.h"
#include "vga/vga_scanout.h"
#include "vga_test_util.h"

using namespace stereovp::vga;
using namespace stereovp::vga::testing;
using namespace stereovp::mem;

namespace {

TEST(VgaSeam, ScheduleEqualsTheTrafficGeneratorsVgaPattern) {
  const std::uint64_t S = 4567, frames = 2;
  ScanoutConfig c;
  c.timing.start_edge = S;
  c.frames = frames;
  VgaScanout sc(c);
  sc.declare_all();
  const LinePattern p = LinePattern::vga(frames, S);
  std::uint64_t n = 0;
  for (std::uint64_t e = 0;; ++n) {
    const std::uint64_t a = sc.next_request(e), b = p.next_at_or_after(e);
    ASSERT_EQ(a, b) << "at edge " << e;
    if (a == kNever) break;
    ASSERT_EQ(a, p.edge_of(n));
    e = a + 1;
  }
  EXPECT_EQ(n, frames * 76800);
  std::mt19937_64 rng(3);
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t e = rng() % (S + frames * 420000 + 1000);
    ASSERT_EQ(sc.next_request(e), p.next_at_or_after(e)) << e;
  }
}

struct Rig {
  static constexpr int kVgaPort = 6;  // R2
  static constexpr std::uint32_t kBase = 2 * 76800;  // the disparity buffer after left and right
  cv::Mat img = random_frame(31);
  SramArray mem;
  ArrayBackend be{mem};
  CtrlConfig cfg;
  std::unique_ptr<AsyncFifo> fifo;
  std::unique_ptr<VgaScanout> sc;
  std::unique_ptr<Controller> ctrl;

  explicit Rig(double ctrl_mhz, std::uint64_t frames) {
    for (std::uint64_t n = 0; n < 76800; ++n) mem.word(kBase + static_cast<std::uint32_t>(n)) = frame_word(img, n);
    cfg.clk = Clock::mhz(ctrl_mhz, 777);
    for (int p = 0; p < kPorts; ++p) cfg.ports[p].enable = p == kVgaPort;
    cfg.ports[kVgaPort].base = kBase;
    ScanoutConfig c;
    c.timing = VgaTiming::config_mhz(25.175, 3210, 3000);
    c.mode = DisplayMode::kLeft;
    c.frames = frames;
    c.capture_frames = {0, frames - 1};
    sc = std::make_unique<VgaScanout>(c);
    AsyncFifo::Config fc;
    fc.name = "vga_rd";
    fc.wclk = cfg.clk;
    fc.rclk = sc->timing().clock();
    fifo = std::make_unique<AsyncFifo>(fc);
    sc->attach_to(*fifo);
    std::array<AsyncFifo*, kPorts> f{};
    f[kVgaPort] = fifo.get();
    ctrl = std::make_unique<Controller>(cfg, f, &be);
  }
  // Run the controller a line at a time, the schedule declared `ahead` lines beyond.
  void run(unsigned ahead) {
    const VgaTiming& t = sc->timing();
    const std::uint64_t frames = sc->config().frames;
    const ps_t end = sc->frame_complete_time(frames - 1);
    for (std::uint64_t n = 0;; ++n) {
      const ps_t tl = t.clock().edge(t.config().start_edge + n * 800);
      sc->declare_through_line(n + ahead);
      ctrl->run(cfg.clk.at_or_after(std::min(tl, end)));
      if (tl >= end) break;
    }
    fifo->advance_attached_to(end);
  }
};

TEST(VgaSeam, RealControllerAt50MHzGivesACleanScreen) {
  Rig r(50.0, 2);
  r.run(/*ahead=*/2);
  ASSERT_TRUE(r.sc->done());
  EXPECT_EQ(r.sc->stats().underflows, 0u);
  EXPECT_EQ(r.fifo->stats().underflow.count, 0u);
  EXPECT_EQ(r.sc->stats().words_read, 2u * 76800u);
  cv::Mat want;
  cv::cvtColor(r.img, want, cv::COLOR_GRAY2BGR);
  EXPECT_EQ(count_diff(r.sc->capture(0), want), 0u);
  EXPECT_EQ(count_diff(r.sc->capture(1), want), 0u);
  // Every word the controller fetched went into the FIFO (none late) and was read or is still there.
  EXPECT_EQ(r.ctrl->port_stats()[Rig::kVgaPort].late, 0u);
  EXPECT_EQ(r.ctrl->port_stats()[Rig::kVgaPort].words, r.fifo->stats().writes);
  EXPECT_EQ(r.fifo->stats().writes, 2u * 76800u + r.fifo->occupancy());
}

TEST(VgaSeam, TooSlowControllerUnderflowsAreAllAccountedFor) {
  // 5 MHz: at most 5 M words/s against the 6.29 M words/s active video needs.
  Rig r(5.0, 2);
  r.run(/*ahead=*/2);
  ASSERT_TRUE(r.sc->done());
  const ScanoutStats& st = r.sc->stats();
  EXPECT_GT(st.underflows, 0u);
  EXPECT_EQ(st.underflows, r.fifo->stats().underflow.count);
  EXPECT_EQ(st.underflows + st.words_read, 2u * 76800u);
  EXPECT_EQ(st.words_read, r.fifo->stats().reads);
  EXPECT_EQ(st.first_underflow->time_ps, r.fifo->stats().underflow.first_ps);
  EXPECT_EQ(st.last_underflow->time_ps, r.fifo->stats().underflow.last_ps);
  // Every lost word is magenta on the screen, every other pixel is not.
  const cv::Mat& shot = r.sc->capture(1);
  cv::Mat magenta;
  cv::inRange(shot, cv::Scalar(255, 0, 255), cv::Scalar(255, 0, 255), magenta);
  std::uint64_t lost_in_1 = 0;
  for (const auto& [f, n] : st.underflow_frames)
    if (f == 1) lost_in_1 = n;
  EXPECT_EQ(static_cast<std::uint64_t>(cv::countNonZero(magenta)), 4 * lost_in_1);
  EXPECT_EQ(cv::countNonZero(magenta), cv::countNonZero(r.sc->last_lost()));
}

}  // namespace
