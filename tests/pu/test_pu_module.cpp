// The PU as a SystemC module: frames complete with a controller stand-in thread feeding its FIFOs,
// and the frame-done event fires at the simulated time of each frame's done edge.
#include <gtest/gtest.h>

#include <random>

#include <systemc>

#include "golden/matcher.h"
#include "pu/pu_module.h"
#include "test_images.h"

using namespace stereovp;
using mem::AsyncFifo;

namespace {

SC_MODULE(Feeder) {
  AsyncFifo *left = nullptr, *right = nullptr, *out = nullptr;
  std::vector<uint32_t> lw, rw, got;
  mem::Clock clk;
  size_t want = 0;
  uint64_t k = 0;  // the controller stand-in's current cycle
  SC_CTOR(Feeder) { SC_THREAD(run); }
  void run() {
    size_t li = 0, ri = 0;
    for (k = 0; got.size() < want; ++k) {
      // One controller cycle per step of this test harness (a stand-in, not the fast engine).
      const mem::ps_t t = clk.edge(k), now = mem::ps_t(sc_core::sc_time_stamp().value());
      if (t > now) wait(sc_core::sc_time(double(t - now), sc_core::SC_PS));
      if (k % 3 == 0 && !left->wfull_after(int64_t(k) - 1)) left->write_edge(k, lw[li++ % lw.size()]);
      if (k % 3 == 1 && !right->wfull_after(int64_t(k) - 1)) right->write_edge(k, rw[ri++ % rw.size()]);
      uint32_t w;
      if (k % 3 == 2 && !out->rempty_after(int64_t(k) - 1) && out->read_edge(k, &w)) got.push_back(w);
    }
    sc_core::sc_stop();
  }
};

SC_MODULE(Watcher) {
  const sc_core::sc_event* ev = nullptr;
  std::vector<sc_core::sc_time> times;
  SC_CTOR(Watcher) { SC_THREAD(run); }
  void run() {
    for (;;) {
      wait(*ev);
      times.push_back(sc_core::sc_time_stamp());
    }
  }
};

TEST(PuModule, FramesCompleteAndDoneEventIsOnTime) {
  std::mt19937 rng(3);
  const auto p = stereovp::testing::random_pair(rng, 48, 14, 30, false);
  const mem::Clock cc = mem::Clock::mhz(30.0), pc = mem::Clock::mhz(10.0, 1234);
  AsyncFifo left({"l", 32, 32, cc, pc}), right({"r", 32, 32, cc, pc}), out({"o", 32, 32, pc, cc});
  pu::PuFifoDriver::Config cfg;
  cfg.arch = 3;
  cfg.clk = pc;
  cfg.width = p.width;
  cfg.height = p.height;
  pu::PuModule pum("pu", cfg, &left, &right, &out, sc_core::sc_time(5, sc_core::SC_US));
  pum.driver().set_frame_limit(2);
  Feeder feed("feeder");
  feed.left = &left;
  feed.right = &right;
  feed.out = &out;
  feed.clk = cc;
  pum.driver().set_controller_final([&] { return cc.edge(feed.k); });
  const cv::Mat l(p.height, p.width, CV_8UC1, const_cast<uint8_t*>(p.left.data()));
  const cv::Mat r(p.height, p.width, CV_8UC1, const_cast<uint8_t*>(p.right.data()));
  feed.lw = pu::pack_words(l);
  feed.rw = pu::pack_words(r);
  feed.want = 2 * feed.lw.size();
  Watcher watch("watcher");
  watch.ev = &pum.frame_done_event();
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_SEC));
  const auto& frames = pum.driver().frames();
  ASSERT_EQ(frames.size(), 2u);
  ASSERT_EQ(watch.times.size(), 2u);
  for (size_t i = 0; i < 2; ++i)
    EXPECT_EQ(watch.times[i].value(), pc.edge(frames[i].done_edge)) << "frame " << i;
  const auto want = golden::match(p.left, p.right, p.width, p.height, golden::params_for_arch(3));
  const std::vector<uint32_t> second(feed.got.begin() + long(feed.lw.size()), feed.got.end());
  const cv::Mat d = pu::unpack_words(second, p.width, p.height);
  EXPECT_EQ(std::vector<uint8_t>(d.datastart, d.dataend), want);
}

}  // namespace
