// The SystemC wrapper: one SC_THREAD waking a few times per frame keeps the schedule declared
// ahead and finishes frames. Two VGA instances in one elaboration, 3 frames each: one fed by a
// producer thread that keeps its FIFO full (no underflow, screenshots = source), one whose
// producer stops after K words (every later word an underflow, exactly).
#include <gtest/gtest.h>

#include <systemc>

#include <opencv2/imgproc.hpp>

#include "fifo/async_fifo.h"
#include "golden/errors.h"
#include "vga/vga_module.h"
#include "vga_test_util.h"

using namespace stereovp::vga;
using namespace stereovp::vga::testing;

namespace {

// A producer thread: every quantum it writes, at the write-clock edges of the next quantum,
// whenever the FIFO is not full (ahead of SystemC time, as a loosely-timed controller would).
struct ProducerModule : sc_core::sc_module {
  SC_HAS_PROCESS(ProducerModule);
  ProducerModule(sc_core::sc_module_name n, AsyncFifo& f, const cv::Mat& src, std::uint64_t limit, ps_t quantum)
      : sc_core::sc_module(n), prod{f, [&src](std::uint64_t i) { return frame_word(src, i); }, limit}, q(quantum) {
    SC_THREAD(run);
  }
  void run() {
    for (;;) {
      const ps_t now = static_cast<ps_t>(sc_core::sc_time_stamp() / sc_core::sc_time(1, sc_core::SC_PS));
      prod.run_until(now + q);
      ++wakes;
      wait(sc_core::sc_time(static_cast<double>(q), sc_core::SC_PS));
    }
  }
  KeepFullProducer prod;
  ps_t q;
  std::uint64_t wakes = 0;
};

struct FrameCounter : sc_core::sc_module {
  SC_HAS_PROCESS(FrameCounter);
  FrameCounter(sc_core::sc_module_name n, const VgaModule& v) : sc_core::sc_module(n), vga(v) { SC_THREAD(run); }
  void run() {
    for (;;) {
      wait(vga.frame_event());
      ++events;
      shown_at_event.push_back(vga.scanout().frames_shown());
    }
  }
  const VgaModule& vga;
  std::uint64_t events = 0;
  std::vector<std::uint64_t> shown_at_event;
};

AsyncFifo::Config fifo_cfg(const Clock& rclk) {
  AsyncFifo::Config c;
  c.name = "vga_rd";
  c.depth = 32;
  c.wclk = Clock::mhz(50, 321);
  c.rclk = rclk;
  return c;
}

TEST(VgaModule, BadWrapperConfigurationIsAnInputError) {
  VgaModuleConfig c;
  c.wake_lines = 0;
  EXPECT_THROW(VgaModule::validate(c), stereovp::InputError);
  c.wake_lines = 526;
  EXPECT_THROW(VgaModule::validate(c), stereovp::InputError);
  c.wake_lines = 20;
  c.lookahead_lines = 10;
  EXPECT_THROW(VgaModule::validate(c), stereovp::InputError);
  c.lookahead_lines = 20 + 45;  // a vertical blanking beyond the wake period is not enough...
  EXPECT_THROW(VgaModule::validate(c), stereovp::InputError);
  c.lookahead_lines = 20 + 46;  // ...it must reach the line after it
  EXPECT_NO_THROW(VgaModule::validate(c));
}

TEST(VgaModule, RunsThreeFramesWithASimpleProducer) {
  constexpr std::uint64_t kFrames = 3;
  const cv::Mat src = random_frame(21);
  VgaModuleConfig c;
  c.scanout.timing = VgaTiming::config_mhz(25.175, 999, 2000);
  c.scanout.mode = DisplayMode::kLeft;
  c.scanout.frames = kFrames;
  c.scanout.capture_frames = {0, 1, 2};
  VgaModule vga("vga", c);
  VgaModuleConfig c2 = c;
  c2.scanout.capture_frames = {1};
  VgaModule vga2("vga2", c2);
  AsyncFifo fifo(fifo_cfg(vga.scanout().timing().clock()));
  AsyncFifo fifo2(fifo_cfg(vga2.scanout().timing().clock()));
  vga.attach(fifo);
  vga2.attach(fifo2);
  const std::uint64_t K = 76800 + 300 * 160 + 5;  // the second producer stops in frame 1, line 300
  ProducerModule prod("prod", fifo, src, ~0ULL, 2'000'000);  // 2 us quantum
  ProducerModule prod2("prod2", fifo2, src, K, 2'000'000);
  FrameCounter counter("counter", vga);

  const VgaScanout& sc = vga.scanout();
  const ps_t end = sc.timing().time(kFrames - 1, 481, 0);
  sc_core::sc_start(sc_core::sc_time(static_cast<double>(end), sc_core::SC_PS));

  // Full FIFO: every frame complete, nothing lost, the screenshots are the source.
  ASSERT_TRUE(sc.done());
  EXPECT_EQ(sc.stats().frames_shown, kFrames);
  EXPECT_EQ(sc.stats().words_read, kFrames * 76800);
  EXPECT_EQ(sc.stats().underflows, 0u);
  EXPECT_EQ(fifo.stats().underflow.count, 0u);
  cv::Mat src_bgr;
  cv::cvtColor(src, src_bgr, cv::COLOR_GRAY2BGR);
  for (std::uint64_t f = 0; f < kFrames; ++f) {
    ASSERT_TRUE(sc.has_capture(f));
    EXPECT_EQ(count_diff(sc.capture(f), src_bgr), 0u) << "frame " << f;
  }
  // Transaction speed: the thread woke every 15 lines (480 and 525 are multiples of 15), not per
  // line, pixel or word: once at time 0, 35 times in each of frames 0 and 1, and at lines
  // 0, 15, ..., 480 of the last frame, where it finished. Each frame was signalled once.
  EXPECT_EQ(vga.wakes(), 1 + 35 * (kFrames - 1) + 33);
  EXPECT_EQ(counter.events, kFrames);
  EXPECT_EQ(counter.shown_at_event, (std::vector<std::uint64_t>{1, 2, 3}));

  // Starved FIFO: exactly the words after the K-th are lost, with their positions.
  const VgaScanout& sc2 = vga2.scanout();
  ASSERT_TRUE(sc2.done());
  EXPECT_EQ(prod2.prod.n, K);
  EXPECT_EQ(sc2.stats().underflows, kFrames * 76800 - K);
  EXPECT_EQ(fifo2.stats().underflow.count, kFrames * 76800 - K);
  ASSERT_TRUE(sc2.stats().first_underflow);
  EXPECT_EQ(sc2.stats().first_underflow->frame, 1u);
  EXPECT_EQ(sc2.stats().first_underflow->line, 300u);
  EXPECT_EQ(sc2.stats().first_underflow->pixel, 20u);
  EXPECT_EQ(sc2.stats().last_underflow->frame, 2u);
  EXPECT_EQ(sc2.stats().last_underflow->line, 479u);
  EXPECT_EQ(sc2.stats().last_underflow->pixel, 636u);
  EXPECT_EQ(sc2.stats().frames_with_underflow, 2u);
  const cv::Mat& shot = sc2.capture(1);
  EXPECT_EQ(shot.at<cv::Vec3b>(300, 19), src_bgr.at<cv::Vec3b>(300, 19));
  EXPECT_EQ(shot.at<cv::Vec3b>(300, 20), cv::Vec3b(255, 0, 255));
  EXPECT_EQ(shot.at<cv::Vec3b>(479, 639), cv::Vec3b(255, 0, 255));
}

}  // namespace
