// The two BoardControls without running the board: the direct configuration's frame-buffer
// bookkeeping (FrameBuffers: which buffer a camera frame goes to, which frame the PU gets, when a
// buffer is free again, what the VGA shows), the power-up state each control asks of the
// hardware, and the torn-frame check's two rules on a tagged SSRAM.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "board/torn_frames.h"
#include "board_config.h"
#include "config.h"
#include "de2_70.h"
#include "direct_control.h"
#include "firmware_control.h"

namespace {

using namespace stereovp;
using namespace stereovp::platform;
using mem::kNever;
namespace port = mem::port;

constexpr uint32_t S = 76800;  // one 640x480 buffer

TEST(FrameBuffers, DoubleBufferingHandsOverTheOldestCompleteFrame) {
  FrameBuffers fb(sram_layout(true, 640, 480));
  // Camera 0 captures into its two buffers; a third frame finds none free: dropped by design.
  ASSERT_TRUE(fb.start_capture(0, 10));
  EXPECT_EQ(fb.write_base(0, 0), 0u);
  ASSERT_TRUE(fb.start_capture(0, 20));
  EXPECT_EQ(fb.write_base(0, 1), S);
  EXPECT_FALSE(fb.start_capture(0, 30));
  // Nothing complete yet: PU frame 0 has no input.
  EXPECT_EQ(fb.assign(0, 0), kNever);
  fb.frame_written(0, 1, 500);
  fb.frame_written(0, 0, 700);
  // The oldest complete frame (camera frame 0, complete at 700) goes to PU frame 0; asking again
  // gives the same answer.
  EXPECT_EQ(fb.assign(0, 0), 700u);
  EXPECT_EQ(fb.assign(0, 0), 700u);
  EXPECT_EQ(fb.read_base(0, 0), 0u);
  EXPECT_EQ(fb.expected_tag(0, 0), 0u);
  EXPECT_EQ(fb.assign(0, 1), 500u);
  EXPECT_EQ(fb.read_base(0, 1), S);
  EXPECT_EQ(fb.expected_tag(0, 1), 1u);
  // Buffer 0 is free once the PU's read port read its last word, and only from then on.
  const uint32_t words = 160 * 480;
  for (uint32_t i = 1; i < words; ++i) ASSERT_FALSE(fb.count_word(0)) << i;
  EXPECT_TRUE(fb.count_word(0));
  fb.read_done(0, 0, 900);
  EXPECT_FALSE(fb.start_capture(0, 899));
  EXPECT_TRUE(fb.start_capture(0, 900));
  EXPECT_EQ(fb.write_base(0, 2), 0u);
  // The other camera's buffers are its own.
  ASSERT_TRUE(fb.start_capture(1, 10));
  EXPECT_EQ(fb.write_base(1, 0), 2 * S);
}

TEST(FrameBuffers, SingleBufferGivesTheNewestFrameAndNeverSkips) {
  FrameBuffers fb(sram_layout(false, 640, 480));
  for (uint32_t f = 0; f < 3; ++f) {
    ASSERT_TRUE(fb.start_capture(1, 10 * f));
    EXPECT_EQ(fb.write_base(1, f), S);
    fb.frame_written(1, f, 100 * (f + 1));
  }
  EXPECT_EQ(fb.assign(1, 0), 300u);  // camera frame 2, the newest
  EXPECT_EQ(fb.expected_tag(1, 0), 2u);
  EXPECT_EQ(fb.assign(1, 1), kNever);  // nothing newer than the frame used last
  ASSERT_TRUE(fb.start_capture(1, 400));
  fb.frame_written(1, 3, 450);
  EXPECT_EQ(fb.assign(1, 1), 450u);
  EXPECT_EQ(fb.read_base(1, 1), S);
}

TEST(FrameBuffers, TheMonitorShowsTheNewestCompleteBuffer) {
  FrameBuffers fb(sram_layout(true, 640, 480));
  // Before any frame is complete: the buffer the PU does not write first (power-up black).
  EXPECT_EQ(fb.disparity_base(0), 4 * S);
  EXPECT_EQ(fb.display_base(vga::DisplayMode::kDisparity), 5 * S);
  fb.disparity_done(0);
  EXPECT_EQ(fb.display_base(vga::DisplayMode::kDisparity), 4 * S);
  fb.disparity_done(1);
  EXPECT_EQ(fb.display_base(vga::DisplayMode::kDisparity), 5 * S);
  EXPECT_EQ(fb.disparity_base(2), 4 * S);
  EXPECT_EQ(fb.display_base(vga::DisplayMode::kLeft), 0u);
  ASSERT_TRUE(fb.start_capture(0, 0));
  EXPECT_EQ(fb.write_base(0, 0), 0u);
  EXPECT_EQ(fb.display_base(vga::DisplayMode::kLeft), S);  // not the buffer being written
  ASSERT_TRUE(fb.start_capture(0, 0));
  fb.frame_written(0, 0, 10);
  EXPECT_EQ(fb.display_base(vga::DisplayMode::kLeft), 0u);  // camera frame 0 complete
  fb.frame_written(0, 1, 20);
  EXPECT_EQ(fb.display_base(vga::DisplayMode::kLeft), S);  // camera frame 1 is newer
  EXPECT_EQ(fb.display_base(vga::DisplayMode::kRight), 2 * S);
}

TEST(Controls, PowerUpStateAndTornRule) {
  BoardConfig cfg = board_config(default_config());
  const SramLayout layout = sram_layout(cfg, 640, 480);
  const De2_70Config direct_hw = de2_70_config(cfg, layout, {640, 480}, "");
  // The direct configuration: image ports at the layout's geometry, the spare ports off.
  DirectControl direct(cfg, layout);
  De2_70Config hw = direct_hw;
  direct.configure(hw);
  for (int p = 0; p < mem::kPorts; ++p) {
    EXPECT_EQ(hw.controller.ports[size_t(p)].enable, p != port::kSpareWrite && p != port::kSpareRead) << p;
    EXPECT_EQ(hw.controller.ports[size_t(p)].line_stride, 160u) << p;
  }
  EXPECT_FALSE(hw.spare_fifos);
  EXPECT_TRUE(hw.vga.flush);
  EXPECT_EQ(hw.quantum_ps, 20000000u);
  EXPECT_TRUE(direct.handed_over());
  EXPECT_EQ(direct.limit_step(1234), 1234u);
  EXPECT_FALSE(direct.disparity_frame(3).has_value());  // beyond the 3 frames asked for
  EXPECT_EQ(direct.disparity_frame(1)->base, 5 * S);

  // Firmware: every port disabled but the VGA's, spare FIFOs for the copy engine, no VGA flush.
  cfg.firmware.program = "boot_capture";
  FirmwareControl fw(cfg);
  hw = direct_hw;
  fw.configure(hw);
  for (int p = 0; p < mem::kPorts; ++p) EXPECT_EQ(hw.controller.ports[size_t(p)].enable, p == port::kVga) << p;
  EXPECT_EQ(hw.controller.ports[size_t(port::kVga)].base, 0u);
  EXPECT_TRUE(hw.spare_fifos);
  EXPECT_FALSE(hw.vga.flush);
  EXPECT_FALSE(fw.handed_over());
  EXPECT_EQ(fw.time_limit(), sc_core::sc_time(2000, sc_core::SC_MS));
  // With firmware the board reserves (and reports) the single layout.
  EXPECT_FALSE(sram_layout(cfg, 640, 480).double_buffered);
}

// Words [a, a + n) of the SSRAM written by write port `port` for its frame `frame`.
void wrote(mem::SramArray& sram, uint32_t a, uint32_t n, uint8_t port_no, uint32_t frame) {
  for (uint32_t i = 0; i < n; ++i) sram.set_tag(a + i, mem::SramTag{port_no, frame});
}

TEST(TornFrameCheck, HandedOverAndFirstWordRules) {
  mem::SramArray sram(true);
  wrote(sram, 0, 8, 0, 5);     // left camera frame 5
  wrote(sram, 8, 8, 0, 6);     // left camera frame 6
  wrote(sram, 100, 8, 1, 5);   // right camera frame 5
  std::vector<std::string> warnings;
  const bus::Logger log{nullptr, [&](const std::string& m, const std::string& s) { warnings.push_back(m + ": " + s); }};
  // PU frame 0 was handed left frame 6, PU frame 1 left frame 5 (right: 5 for both).
  board::TornFrameCheck handed(sram, {0, 1}, log, [](int c, uint32_t n) { return c == 0 && n == 0 ? 6u : 5u; });
  board::TornFrameCheck first(sram, {0, 1}, log);
  for (board::TornFrameCheck* t : {&handed, &first}) {
    for (uint32_t a = 0; a < 8; ++a) t->word_read(0, a, 0);  // frame 5's words for PU frame 0
    for (uint32_t a = 8; a < 16; ++a) t->word_read(0, a, 1);  // frame 6's words for PU frame 1
    for (uint32_t a = 100; a < 108; ++a) t->word_read(1, a, 1);
  }
  // Handed over: every word of both frames is of the wrong camera frame, each frame torn once.
  EXPECT_EQ(handed.torn_frames(), 2u);
  EXPECT_EQ(handed.torn_words(0), 8u);
  EXPECT_EQ(handed.torn_words(1), 8u);
  ASSERT_GE(warnings.size(), 2u);
  EXPECT_EQ(warnings[0], "board: PU frame 0 reads a torn left frame (word of camera frame 5, expected 6)");
  EXPECT_EQ(warnings[1], "board: PU frame 1 reads a torn left frame (word of camera frame 6, expected 5)");
  // First word: each PU frame reads one whole camera frame -- consistent, not torn.
  EXPECT_EQ(first.torn_frames(), 0u);
  EXPECT_EQ(warnings.size(), 2u);
  // Both rules: a word of the other camera, or one no camera wrote, is torn.
  for (board::TornFrameCheck* t : {&handed, &first}) {
    t->word_read(1, 0, 2);      // the left camera's word on the right port
    t->word_read(0, 5000, 3);   // power-up contents
    t->word_read(0, 5001, 3);
  }
  EXPECT_EQ(handed.torn_frames(), 4u);
  EXPECT_EQ(first.torn_frames(), 2u);
  // Power-up words: every one torn when a frame was handed over, only the first (the rest agree
  // with it) under the first-word rule.
  EXPECT_EQ(handed.torn_words(3), 2u);
  EXPECT_EQ(first.torn_words(3), 1u);
  EXPECT_EQ(warnings.back(), "board: PU frame 3 reads a torn left frame (a word of no camera frame)");
}

}  // namespace
