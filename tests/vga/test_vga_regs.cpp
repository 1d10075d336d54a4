// The VGA's register block (models/vga/vga_regs.h) through its TLM target socket, on a real
// scan-out reading a real async FIFO that a memory-controller stand-in keeps full for two and a
// half frames; the board's catch-up is that producer running up to the access time. DISPLAY's
// reset value, access rights, a refused source, DISPLAY sampled at each frame's first pixel
// (disparity, left camera, disabled), the frame and underflow counters.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "regmap_gen.h"
#include "tlm_initiator.h"
#include "vga/vga_regs.h"
#include "vga_test_util.h"

namespace {

using namespace stereovp;
using namespace stereovp::vga;
namespace vt = stereovp::vga::testing;
namespace rm = regmap::vga;

struct Rig : bus::CatchUp {
  const cv::Mat img = vt::random_frame(11);
  ScanoutConfig cfg = [] {
    ScanoutConfig c;
    c.timing = VgaTiming::config_mhz(25.175, 0, 2000);  // the producer fills the FIFO first
    c.frames = 3;
    c.num_disparities = 64;
    c.capture_frames = {0, 1, 2};
    return c;
  }();
  VgaScanout scanout{cfg};
  mem::AsyncFifo fifo{{"vga", 32, 32, mem::Clock::mhz(50.0), scanout.timing().clock()}};
  vt::KeepFullProducer producer{fifo, [this](uint64_t n) { return vt::frame_word(img, n); }};
  VgaRegs regs{"vga_regs", scanout, *this};
  stereovp::testing::TlmInitiator cpu{"cpu"};
  uint64_t catch_ups = 0;

  Rig() {
    scanout.attach_to(fifo);
    scanout.declare_all();
    producer.limit = 2 * 76800 + 80 * 160;  // frame 2 runs dry after 80 lines
    cpu.socket.bind(regs.block().socket);
  }
  void catch_up(uint64_t t) override {
    ++catch_ups;
    producer.run_until(t);
    fifo.advance_attached_to(t);  // the scan-out's reads up to t (also once the producer stopped)
  }
  uint64_t frame_start(uint64_t f) const { return scanout.timing().time(f, 0, 0); }
};

Rig& rig() {
  return stereovp::testing::elaborate_once<Rig>([] { return new Rig; });
}

TEST(VgaRegs, DisplayIsSampledAtEachFramesFirstPixel) {
  Rig& r = rig();
  uint32_t v = 0;
  // Reset: enabled, showing the disparity.
  ASSERT_EQ(r.cpu.rd(rm::DISPLAY, &v), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(v, rm::DISPLAY_ENABLE_MASK);
  EXPECT_EQ(r.cpu.read(rm::FRAME_COUNT, 0), 0u);
  // Read-only counters; no source 3.
  EXPECT_EQ(r.cpu.wr(rm::FRAME_COUNT, 1, 0), tlm::TLM_COMMAND_ERROR_RESPONSE);
  EXPECT_EQ(r.cpu.wr(rm::UNDERFLOWS, 1, 0), tlm::TLM_COMMAND_ERROR_RESPONSE);
  EXPECT_EQ(r.cpu.wr(rm::DISPLAY, 3u | rm::DISPLAY_ENABLE_MASK, 1000), tlm::TLM_GENERIC_ERROR_RESPONSE);
  EXPECT_EQ(r.cpu.read(rm::DISPLAY, 1000), rm::DISPLAY_ENABLE_MASK);
  EXPECT_EQ(r.regs.block().stats().refused_writes, 1u);
  // Frame 1 shows the left camera (written just before its first pixel), frame 2 nothing.
  const uint32_t left = (1u << regmap::vga::DISPLAY_SOURCE_SHIFT) | rm::DISPLAY_ENABLE_MASK;
  ASSERT_EQ(r.cpu.wr(rm::DISPLAY, left, r.frame_start(1) - 1), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.cpu.wr(rm::DISPLAY, left, r.frame_start(1) + 1), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.cpu.wr(rm::DISPLAY, 0, r.frame_start(2)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.regs.display_at(r.frame_start(1) - 2), rm::DISPLAY_ENABLE_MASK);
  EXPECT_EQ(r.regs.display_at(r.frame_start(1)), left);
  // The counters bring the scan-out up to their time.
  EXPECT_EQ(r.cpu.read(rm::FRAME_COUNT, r.scanout.frame_complete_time(0)), 1u);
  const uint64_t end = r.scanout.frame_complete_time(2);
  EXPECT_EQ(r.cpu.read(rm::FRAME_COUNT, end), 3u);
  const uint32_t under = r.cpu.read(rm::UNDERFLOWS, end);
  EXPECT_EQ(under, r.scanout.stats().underflows);
  EXPECT_EQ(under, (480u - 80u) * 160u);  // frame 2 ran dry after 80 lines
  ASSERT_TRUE(r.scanout.has_capture(0) && r.scanout.has_capture(1) && r.scanout.has_capture(2));
  const cv::Vec3b d = r.scanout.capture(0).at<cv::Vec3b>(0, 0);  // disparity d shown as d * 255 / 63
  const uint8_t raw = r.img.at<uint8_t>(0, 0);
  EXPECT_EQ(d[0], cv::saturate_cast<uint8_t>(double(raw) * 255.0 / 63.0));
  EXPECT_EQ(r.scanout.capture(1).at<cv::Vec3b>(5, 7), cv::Vec3b::all(r.img.at<uint8_t>(5, 7)));  // left camera: gray
  // Disabled: black where words arrived (the underflowed rest is marked all the same).
  EXPECT_EQ(cv::countNonZero(r.scanout.capture(2)(cv::Rect(0, 0, 640, 79)).reshape(1)), 0);
  EXPECT_GT(cv::countNonZero(r.scanout.capture(2)(cv::Rect(0, 81, 640, 399)).reshape(1)), 0);
}

}  // namespace
