// The board block (models/board/board_regs.h) through its TLM target socket, and the torn-frame
// check behind its TORN_FRAMES counter (models/board/torn_frames.h) on a tagged SSRAM array.
// The stand-in is the board's catch-up (counted). ID/VERSION/switches/scene/frames as configured,
// LEDS read/write with its implemented bits, the microsecond timer, access rights, TORN_FRAMES
// after a catch-up; torn words of another frame, the other camera or power-up contents.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "board/board_regs.h"
#include "board/torn_frames.h"
#include "regmap_gen.h"
#include "tlm_initiator.h"

namespace {

using namespace stereovp;
using stereovp::testing::us;
namespace rm = regmap::board;

struct Rig : bus::CatchUp {
  mem::SramArray sram{true};
  std::vector<std::string> warnings;
  board::TornFrameCheck torn{sram, {0, 1}, bus::Logger{nullptr, [this](const std::string& m, const std::string& s) {
                                                         warnings.push_back(m + ": " + s);
                                                       }}};
  board::BoardRegs regs{"board_regs", {0x20000u | 42u, 320, 240, 7}, *this, [this] { return torn.torn_frames(); }};
  stereovp::testing::TlmInitiator cpu{"cpu"};
  std::vector<uint64_t> catch_ups;
  Rig() { cpu.socket.bind(regs.block().socket); }
  void catch_up(uint64_t t) override { catch_ups.push_back(t); }
  // Words [a, a + n) written by camera port `port` for its frame `frame`.
  void camera_wrote(uint32_t a, uint32_t n, uint8_t port, uint32_t frame) {
    for (uint32_t i = 0; i < n; ++i) sram.set_tag(a + i, mem::SramTag{port, frame});
  }
};

Rig& rig() {
  return stereovp::testing::elaborate_once<Rig>([] { return new Rig; });
}

TEST(BoardRegs, ConfiguredValuesTimerAndAccessRights) {
  Rig& r = rig();
  EXPECT_EQ(r.cpu.read(rm::ID), 0x53565031u);
  EXPECT_EQ(r.cpu.read(rm::VERSION), r.regs.block().reg("VERSION").desc().reset);
  EXPECT_EQ(r.cpu.read(rm::SWITCHES), 0x20000u | 42u);
  EXPECT_EQ(r.cpu.read(rm::SCENE_SIZE), 320u | 240u << 16);
  EXPECT_EQ(r.cpu.read(rm::FRAMES), 7u);
  EXPECT_EQ(r.cpu.read(rm::LEDS), 0u);
  ASSERT_EQ(r.cpu.wr(rm::LEDS, 0xFFFFFFFFu), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.cpu.read(rm::LEDS), r.regs.block().reg("LEDS").desc().mask);  // the red LEDs only
  EXPECT_EQ(r.regs.leds(), r.regs.block().reg("LEDS").desc().mask);
  EXPECT_EQ(r.cpu.read(rm::TIME_US, us(12.5)), 12u);
  EXPECT_EQ(r.cpu.read(rm::TIME_US, us(4000)), 4000u);
  for (uint32_t off : {rm::ID, rm::VERSION, rm::SWITCHES, rm::SCENE_SIZE, rm::FRAMES, rm::TIME_US, rm::TORN_FRAMES})
    EXPECT_EQ(r.cpu.wr(off, 0), tlm::TLM_COMMAND_ERROR_RESPONSE) << off;
  EXPECT_EQ(r.cpu.read(rm::SWITCHES), 0x20000u | 42u);
  uint32_t v = 0;
  EXPECT_EQ(r.cpu.rd(rm::TORN_FRAMES + 4, &v), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  EXPECT_TRUE(r.catch_ups.empty());  // nothing above needs the hardware's state
}

TEST(BoardRegs, TornFramesCountsPuFramesWithAWordOfAnotherFrame) {
  Rig& r = rig();
  r.camera_wrote(0, 16, 0, 5);     // left camera frame 5
  r.camera_wrote(100, 16, 1, 5);   // right camera frame 5
  r.camera_wrote(8, 4, 0, 6);      // ... overwritten in part by left frame 6
  r.camera_wrote(200, 8, 0, 5);    // a left-camera frame where the right PU port reads
  // PU frame 0: right is clean, left reads words 8..11 of the next frame.
  for (uint32_t a = 0; a < 16; ++a) r.torn.word_read(0, a, 0);
  for (uint32_t a = 100; a < 116; ++a) r.torn.word_read(1, a, 0);
  EXPECT_EQ(r.torn.torn_frames(), 1u);
  EXPECT_EQ(r.torn.torn_words().at(0), 4u);
  ASSERT_EQ(r.warnings.size(), 1u);  // once per PU frame
  EXPECT_NE(r.warnings[0].find("PU frame 0 reads a torn left frame (a word of port 0 frame 6)"), std::string::npos)
      << r.warnings[0];
  EXPECT_EQ(r.cpu.read(rm::TORN_FRAMES, us(50)), 1u);
  ASSERT_EQ(r.catch_ups.size(), 1u);  // the counter brings the hardware up to the read first
  EXPECT_EQ(r.catch_ups[0], us(50));
  // PU frame 1: the right port's first word is the left camera's; PU frame 2: power-up contents.
  r.torn.word_read(1, 200, 1);
  r.torn.word_read(0, 5000, 2);
  EXPECT_EQ(r.torn.torn_frames(), 3u);
  EXPECT_NE(r.warnings.back().find("a word of no camera frame"), std::string::npos) << r.warnings.back();
  // A clean frame does not count.
  for (uint32_t a = 100; a < 116; ++a) r.torn.word_read(1, a, 3);
  EXPECT_EQ(r.cpu.read(rm::TORN_FRAMES, us(60)), 3u);
  EXPECT_EQ(r.torn.torn_words().count(3), 0u);
}

}  // namespace
