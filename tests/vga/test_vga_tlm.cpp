// The VGA wrapper on the platform's real seam, in SystemC: the memory controller's TLM wrapper
// (MemCtrl, one wait() per burst) streams a frame buffer from the SSRAM target into the VGA read
// port's FIFO; VgaModule keeps the schedule declared ahead and finishes frames. Two such chains in
// one elaboration: the default lookahead (a frame) and the smallest one the wrapper accepts
// (wake_lines + 46: the controller's idle jump looks across a whole vertical blanking). 3 frames
// each: clean screen (every screenshot is the frame buffer), no underflow, both sides count the
// same words.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>

#include <opencv2/imgproc.hpp>
#include <systemc>

#include "fifo/async_fifo.h"
#include "memctrl/memctrl.h"
#include "sram/ssram.h"
#include "vga/vga_module.h"
#include "vga_test_util.h"

using namespace stereovp::vga;
using namespace stereovp::vga::testing;
using namespace stereovp::mem;

namespace {

constexpr int kVgaPort = 6;                  // R2
constexpr std::uint32_t kBase = 2 * 76800;   // disparity buffer after left and right
constexpr std::uint64_t kFrames = 3;

// VGA wrapper + FIFO + controller + SSRAM holding the frame buffer.
struct Chain {
  cv::Mat img;
  CtrlConfig cc;
  VgaModule vga;
  AsyncFifo fifo;
  Ssram sram;
  MemCtrl ctrl;

  static CtrlConfig ctrl_cfg() {
    CtrlConfig cc;
    cc.clk = Clock::mhz(50.0, 0);
    for (int p = 0; p < kPorts; ++p) cc.ports[p].enable = p == kVgaPort;
    cc.ports[kVgaPort].base = kBase;
    return cc;
  }
  static VgaModuleConfig vga_cfg(unsigned wake, unsigned ahead) {
    VgaModuleConfig vc;
    vc.scanout.timing = VgaTiming::config_mhz(25.175, 4321, 5000);
    vc.scanout.mode = DisplayMode::kDisparity;
    vc.scanout.num_disparities = 256;  // d * 255 / 255: the raw bytes, so the source is the expectation
    vc.scanout.frames = kFrames;
    vc.scanout.capture_frames = {0, 1, 2};
    vc.wake_lines = wake;
    vc.lookahead_lines = ahead;
    return vc;
  }
  static AsyncFifo::Config fifo_cfg(const Clock& w, const Clock& r) {
    AsyncFifo::Config fc;
    fc.name = "vga_rd";
    fc.wclk = w;
    fc.rclk = r;
    return fc;
  }
  static std::array<AsyncFifo*, kPorts> ports(AsyncFifo* f) {
    std::array<AsyncFifo*, kPorts> a{};
    a[kVgaPort] = f;
    return a;
  }
  Chain(const char* name, std::uint32_t seed, unsigned wake, unsigned ahead)
      : img(random_frame(seed)),
        cc(ctrl_cfg()),
        vga((std::string(name) + "_vga").c_str(), vga_cfg(wake, ahead)),
        fifo(fifo_cfg(cc.clk, vga.scanout().timing().clock())),
        sram((std::string(name) + "_sram").c_str(), 50.0, true),
        ctrl((std::string(name) + "_ctrl").c_str(), cc, ports(&fifo), true) {
    vga.attach(fifo);
    for (std::uint64_t n = 0; n < 76800; ++n) sram.array().word(kBase + static_cast<std::uint32_t>(n)) = frame_word(img, n);
    ctrl.socket.bind(sram.socket);
    ctrl.set_end_cycle(cc.clk.at_or_after(end()));
  }
  ps_t end() const { return vga.scanout().timing().time(kFrames - 1, 481, 0); }

  void check() {
    const VgaScanout& sc = vga.scanout();
    ASSERT_TRUE(sc.done());
    EXPECT_EQ(sc.stats().frames_shown, kFrames);
    EXPECT_EQ(sc.stats().underflows, 0u);
    EXPECT_EQ(fifo.stats().underflow.count, 0u);
    EXPECT_EQ(sc.stats().words_read, kFrames * 76800);
    EXPECT_EQ(sc.stats().disparity_out_of_range, 0u);
    EXPECT_EQ(vga.frames_signalled(), kFrames);
    cv::Mat want;
    cv::cvtColor(img, want, cv::COLOR_GRAY2BGR);
    for (std::uint64_t f = 0; f < kFrames; ++f) EXPECT_EQ(count_diff(sc.capture(f), want), 0u) << "frame " << f;
    const auto& ps = ctrl.engine().port_stats()[kVgaPort];
    EXPECT_EQ(ps.late, 0u);
    EXPECT_EQ(ps.words, fifo.stats().writes);
    EXPECT_EQ(fifo.stats().reads, kFrames * 76800);
    EXPECT_EQ(ctrl.bus_errors(), 0u);
    // Transaction speed on the VGA side: a few dozen wake-ups per frame, whatever the controller does.
    EXPECT_LE(vga.wakes(), kFrames * 36 + 1);
  }
};

TEST(VgaTlm, ControllerAndSramFeedTheWrapperCleanly) {
  Chain deflt("a", 41, 15, 525);
  Chain tight("b", 42, 15, 15 + VgaModule::kMinLookaheadBeyondWake);
  sc_core::sc_start(sc_core::sc_time(static_cast<double>(std::max(deflt.end(), tight.end())), sc_core::SC_PS));
  {
    SCOPED_TRACE("default lookahead");
    deflt.check();
  }
  {
    SCOPED_TRACE("smallest lookahead");
    tight.check();
  }
}

}  // namespace
