// One camera interface's register block (models/camera/camif_regs.h) through its TLM target
// socket, on a real D5M camera module (a 32x16 window of a still image, PLL off: PIXCLK = XCLKIN)
// writing a real async FIFO that nobody drains, so every captured frame loses words. The
// stand-ins are the board's catch-up (evaluate the camera's FIFO up to the access) and the two
// frame interrupt lines. CTRL.CAPTURE sampled at each FVAL rising, the counters at their
// instant (a frame begun but not yet gated counts with the decision it will take), settings the
// board cannot take (another PIXCLK from the PLL) skipped and logged once, GEOMETRY/FRAME_US
// from the sensor's registers, access rights.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/camif_regs.h"
#include "camera/d5m_registers.h"
#include "camera/image_source.h"
#include "regmap_gen.h"
#include "tlm_initiator.h"

namespace {

using namespace stereovp;
using namespace stereovp::camera;
using mem::ps_t;
using stereovp::testing::us;
namespace rm = regmap::camif;

constexpr int kW = 32, kH = 16;
constexpr double kXclkin = 25e6;

CameraModule::Config camera_config() {
  CameraModule::Config c;
  c.sensor.xclkin_hz = kXclkin;
  c.pixclk_hz = kXclkin;
  return c;
}

struct Rig : bus::CatchUp {
  std::unique_ptr<ImageSource> src = still_image_source(cv::Mat(kH, kW, CV_8UC1, cv::Scalar(77)), "gray");
  CameraModule cam{"camera", camera_config(), *src};
  mem::AsyncFifo fifo{{"cam_fifo", 32, 32, cam.pixclk(), mem::Clock::mhz(50.0)}};
  std::vector<ps_t> starts, ends;
  std::vector<std::string> warnings;
  CamifRegs regs{"camif_regs",
                 cam,
                 "camera_left",
                 CamifRegs::BoardSide{kXclkin, kXclkin, SensorOptions{}, kW, kH},
                 *this,
                 CamifRegs::Irqs{[this](ps_t t) { starts.push_back(t); }, [this](ps_t t) { ends.push_back(t); }},
                 bus::Logger{nullptr, [this](const std::string& m, const std::string& s) { warnings.push_back(m + ": " + s); }}};
  stereovp::testing::TlmInitiator cpu{"cpu"};

  Rig() {
    D5mRegisters& r = cam.sensor().registers();
    r.write(reg::kRowSize, uint16_t(2 * kH - 1));
    r.write(reg::kColumnSize, uint16_t(2 * kW - 1));
    cam.attach(fifo);
    cpu.socket.bind(regs.block().socket);
  }
  void catch_up(uint64_t t) override { fifo.advance_attached_to(t); }
  D5mGeometry geometry() const { return compute_geometry(const_cast<CameraModule&>(cam).sensor().registers()); }
  ps_t frame_start(uint64_t k) const { return cam.pixclk().edge(k * geometry().frame_pixclks); }
  ps_t now() const { return ps_t(sc_core::sc_time_stamp().value()); }
  uint32_t rd(uint32_t off, ps_t t) { return cpu.read(off, t - now()); }  // at absolute time t
  tlm::tlm_response_status wr(uint32_t off, uint32_t v, ps_t t) { return cpu.wr(off, v, t - now()); }
  void run_to(ps_t t) { sc_core::sc_start(sc_core::sc_time(double(t - now()), sc_core::SC_PS)); }
};

TEST(CamifRegs, CaptureGateCountersAndBadSettings) {
  Rig r;
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  const D5mGeometry g = r.geometry();
  // Reset and the registers' view of the sensor.
  EXPECT_EQ(r.rd(rm::CTRL, 0), 0u);
  // Frame 0's FVAL rises at time 0, with capture off.
  EXPECT_EQ(r.rd(rm::FRAMES_STARTED, 0), 1u);
  EXPECT_EQ(r.rd(rm::FRAMES_SKIPPED, 0), 1u);
  EXPECT_EQ(r.rd(rm::FRAMES_CAPTURED, 0), 0u);
  EXPECT_EQ(r.rd(rm::FRAMES_OVERFLOW, 0), 0u);
  EXPECT_EQ(r.rd(rm::GEOMETRY, 0), uint32_t(kW) | uint32_t(kH) << 16);
  EXPECT_EQ(r.rd(rm::FRAME_US, 0), uint32_t(double(g.frame_pixclks) / kXclkin * 1e6));
  for (uint32_t off : {rm::FRAMES_STARTED, rm::FRAMES_CAPTURED, rm::FRAMES_SKIPPED, rm::FRAMES_OVERFLOW, rm::GEOMETRY,
                       rm::FRAME_US})
    EXPECT_EQ(r.wr(off, 1, 0), tlm::TLM_COMMAND_ERROR_RESPONSE) << off;
  // Frame 0 with capture off; frames 1 and 2 captured (enabled just before FVAL of frame 1);
  // frame 3 off again (disabled exactly at its FVAL: the write counts).
  ASSERT_EQ(r.wr(rm::CTRL, rm::CTRL_CAPTURE_MASK, r.frame_start(1) - 1), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.wr(rm::CTRL, 0, r.frame_start(3)), tlm::TLM_OK_RESPONSE);
  r.run_to(r.frame_start(3) + us(1));
  const ps_t t1 = r.now();
  EXPECT_EQ(r.rd(rm::FRAMES_STARTED, t1), 4u);
  EXPECT_EQ(r.rd(rm::FRAMES_CAPTURED, t1), 2u);
  EXPECT_EQ(r.rd(rm::FRAMES_SKIPPED, t1), 2u);
  EXPECT_EQ(r.rd(rm::FRAMES_OVERFLOW, t1), 2u);  // 128 words a frame into a FIFO of 32 nobody reads
  EXPECT_EQ(r.cam.stats().frames_skipped_disabled, 2u);
  ASSERT_GE(r.starts.size(), 4u);
  for (uint64_t k = 0; k < 4; ++k) {
    EXPECT_EQ(r.starts[k], r.frame_start(k)) << k;
    EXPECT_EQ(r.ends[k], r.cam.pixclk().edge(k * g.frame_pixclks + uint64_t(g.height) * g.row_pixclks)) << k;
  }
  EXPECT_TRUE(r.warnings.empty());

  // The sensor's PLL now gives 50 MHz while the board runs the camera at 25: capture on, but the
  // next frames are not captured (bad settings, logged once).
  D5mRegisters& s = r.cam.sensor().registers();
  const auto [c1, c2] = pll_settings_for(kXclkin, 2 * kXclkin);
  s.write(reg::kPllConfig1, c1);
  s.write(reg::kPllConfig2, c2);
  s.write(reg::kPllControl, reg::kPllControlPowerOn | reg::kPllControlUsePll);
  ASSERT_EQ(r.wr(rm::CTRL, rm::CTRL_CAPTURE_MASK, t1), tlm::TLM_OK_RESPONSE);
  // Frame 4 has begun (announced) but its gate has not run yet: counted as it will be decided.
  r.run_to(r.frame_start(4) - r.cam.pixclk().edge(g.row_pixclks));
  EXPECT_EQ(r.starts.size(), 5u);
  EXPECT_EQ(r.cam.stats().frames_bad_config, 0u);
  EXPECT_EQ(r.rd(rm::FRAMES_STARTED, r.frame_start(4)), 5u);
  EXPECT_EQ(r.rd(rm::FRAMES_SKIPPED, r.frame_start(4)), 3u);
  EXPECT_EQ(r.rd(rm::FRAMES_CAPTURED, r.frame_start(4)), 2u);
  r.run_to(r.frame_start(5) + us(1));
  EXPECT_EQ(r.cam.stats().frames_bad_config, 2u);
  EXPECT_EQ(r.regs.frames_bad_config(), 2u);
  EXPECT_EQ(r.rd(rm::FRAMES_SKIPPED, r.now()), 4u);
  EXPECT_EQ(r.rd(rm::FRAMES_CAPTURED, r.now()), 2u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("camera_left: frame 4 not captured: the sensor's PLL gives a PIXCLK of 50"),
            std::string::npos)
      << r.warnings[0];
}

}  // namespace
