// BoardConfig: the defaults as types, every range and enum check with its message, the checks
// across keys, the order of the CLI's overrides, and the SRAM layouts (docs/platform.md).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "board_config.h"
#include "config.h"
#include "golden/errors.h"
#include "sram/sram_array.h"

namespace {

using nlohmann::json;
using stereovp::InputError;
using namespace stereovp::platform;

// The message board_config() throws for `cfg` ("" if it does not throw).
std::string error_of(const json& cfg) {
  try {
    (void)board_config(cfg);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

json with(const std::string& key, const json& value) {
  json c = default_config();
  set_config_value(c, key, value, "test");
  return c;
}

TEST(BoardConfig, DefaultsAsTypes) {
  const BoardConfig c = board_config(default_config());
  EXPECT_EQ(c.frames, 3);
  EXPECT_DOUBLE_EQ(c.clocks.camera_mhz, 96.0);
  EXPECT_DOUBLE_EQ(c.clocks.sram_mhz, 50.0);
  EXPECT_DOUBLE_EQ(c.clocks.pu_mhz, 10.0);
  EXPECT_DOUBLE_EQ(c.clocks.vga_mhz, 25.175);
  EXPECT_TRUE(c.input.scene());
  EXPECT_EQ(c.input.scene_seed, 1u);
  EXPECT_EQ(c.input.scene_width, 640);
  EXPECT_EQ(c.input.scene_height, 480);
  EXPECT_DOUBLE_EQ(c.camera.xclkin_mhz, 25.0);
  EXPECT_EQ(c.camera.binning, 2);
  EXPECT_DOUBLE_EQ(c.camera.read_noise_sigma, 0.0);
  EXPECT_EQ(c.camera.noise_seed, 1u);
  EXPECT_EQ(c.camera.side[0].vertical_offset, 0);
  EXPECT_DOUBLE_EQ(c.camera.side[0].phase_us, 0.0);
  EXPECT_DOUBLE_EQ(c.camera.side[1].phase_us, 1234.5);
  EXPECT_TRUE(c.memory.double_buffered);
  EXPECT_EQ(c.memory.fifo_depth, 32u);
  EXPECT_EQ(c.memory.policy, stereovp::mem::Policy::kSelfInitiating);
  EXPECT_EQ(c.memory.read_stop, stereovp::mem::ReadStop::kLookahead);
  EXPECT_EQ(c.memory.request_write_threshold, 16u);
  EXPECT_EQ(c.memory.request_read_threshold, 16u);
  EXPECT_EQ(c.memory.burst_length, 16u);
  EXPECT_DOUBLE_EQ(c.memory.quantum_us, 20.0);
  EXPECT_EQ(c.pu.arch, 5);
  EXPECT_EQ(c.pu.core, "model");
  EXPECT_EQ(c.pu.threshold, 10);
  EXPECT_EQ(c.vga.display, stereovp::vga::DisplayMode::kDisparity);
  EXPECT_FALSE(c.vga.false_colour);
  EXPECT_TRUE(c.vga.screenshots);
  EXPECT_EQ(c.board.switches, 0u);
  EXPECT_FALSE(c.firmware.enabled());
  EXPECT_DOUBLE_EQ(c.firmware.time_limit_ms, 2000.0);
  EXPECT_DOUBLE_EQ(c.firmware.quantum_us, 1.0);
  EXPECT_DOUBLE_EQ(c.firmware.watchdog_s, 10.0);
  EXPECT_EQ(c.log.level, "warning");
  EXPECT_TRUE(c.log.modules.empty());
}

TEST(BoardConfig, ValuesAreRead) {
  json c = default_config();
  for (const auto& [k, v] : std::vector<std::pair<std::string, json>>{
           {"memory.layout", "single"}, {"memory.policy", "fixed-priority"}, {"memory.read_stop", "full"},
           {"memory.quantum_us", 5.5}, {"camera.right.vertical_offset", -3}, {"vga.display", "right"},
           {"board.switches", 0x20000}, {"firmware.program", "boot_capture"}, {"log.modules.pu", "debug"},
           {"input.left", "l.png"}, {"input.right", "r.png"}})
    set_config_value(c, k, v, "test");
  const BoardConfig b = board_config(c);
  EXPECT_FALSE(b.memory.double_buffered);
  EXPECT_EQ(b.memory.policy, stereovp::mem::Policy::kFixedPriority);
  EXPECT_EQ(b.memory.read_stop, stereovp::mem::ReadStop::kFull);
  EXPECT_DOUBLE_EQ(b.memory.quantum_us, 5.5);
  EXPECT_EQ(b.camera.side[1].vertical_offset, -3);
  EXPECT_EQ(b.vga.display, stereovp::vga::DisplayMode::kRight);
  EXPECT_EQ(b.board.switches, 0x20000u);
  EXPECT_TRUE(b.firmware.enabled());
  EXPECT_EQ(b.log.modules.at("pu"), "debug");
  EXPECT_FALSE(b.input.scene());
  EXPECT_EQ(b.input.right, "r.png");
}

struct Bad {
  std::string key;
  json value;
  std::string message;
};

TEST(BoardConfig, EveryRangeCheckNamesItsKey) {
  const std::vector<Bad> bad{
      {"frames", 0, "configuration key 'frames' = 0 is outside 1 .. 100000"},
      {"frames", 100001, "configuration key 'frames' = 100001 is outside 1 .. 100000"},
      {"clocks.camera_mhz", 200.5, "configuration key 'clocks.camera_mhz' = 200.5 is outside 1 .. 200"},
      {"clocks.sram_mhz", 0, "configuration key 'clocks.sram_mhz' = 0 is outside 1 .. 250"},
      {"clocks.pu_mhz", 0.05, "configuration key 'clocks.pu_mhz' = 0.05 is outside 0.1 .. 200"},
      {"clocks.vga_mhz", 101, "configuration key 'clocks.vga_mhz' = 101 is outside 1 .. 100"},
      {"input.scene_width", 15, "configuration key 'input.scene_width' = 15 is outside 16 .. 1024"},
      {"input.scene_height", 1025, "configuration key 'input.scene_height' = 1025 is outside 16 .. 1024"},
      {"camera.xclkin_mhz", 5, "configuration key 'camera.xclkin_mhz' = 5 is outside 6 .. 96"},
      {"camera.binning", 5, "configuration key 'camera.binning' = 5 is outside 1 .. 4"},
      {"camera.read_noise_sigma", -1, "configuration key 'camera.read_noise_sigma' = -1 is outside 0 .. 1000"},
      {"camera.left.vertical_offset", -201, "configuration key 'camera.left.vertical_offset' = -201 is outside -200 .. 200"},
      {"camera.right.vertical_offset", 201, "configuration key 'camera.right.vertical_offset' = 201 is outside -200 .. 200"},
      {"camera.left.phase_us", -0.5, "configuration key 'camera.left.phase_us' = -0.5 is outside 0 .. 1e+06"},
      {"camera.right.phase_us", 2e6, "configuration key 'camera.right.phase_us' = 2000000.0 is outside 0 .. 1e+06"},
      {"memory.fifo_depth", 2, "configuration key 'memory.fifo_depth' = 2 is outside 4 .. 4096"},
      {"memory.fifo_depth", 24, "configuration key 'memory.fifo_depth' = 24 is not a power of two"},
      {"memory.request_write_threshold", 0, "configuration key 'memory.request_write_threshold' = 0 is outside 1 .. 4096"},
      {"memory.request_read_threshold", 4097, "configuration key 'memory.request_read_threshold' = 4097 is outside 0 .. 4096"},
      {"memory.burst_length", 0, "configuration key 'memory.burst_length' = 0 is outside 1 .. 4096"},
      {"memory.quantum_us", -1, "configuration key 'memory.quantum_us' = -1 is outside 0 .. 10000"},
      {"memory.quantum_us", 10001, "configuration key 'memory.quantum_us' = 10001 is outside 0 .. 10000"},
      {"pu.arch", 0, "configuration key 'pu.arch' = 0 is outside 1 .. 5"},
      {"pu.threshold", 256, "configuration key 'pu.threshold' = 256 is outside 0 .. 255"},
      {"board.switches", 0x40000, "configuration key 'board.switches' = 262144 is outside 0 .. 262143"},
      {"board.switches", 0x100 | 0x10,
       "configuration key 'board.switches' sets SW[7:0]; those mirror pu.threshold (use --threshold)"},
      {"firmware.time_limit_ms", 0, "configuration key 'firmware.time_limit_ms' = 0 is outside 0.001 .. 1e+06"},
      {"firmware.quantum_us", 1001, "configuration key 'firmware.quantum_us' = 1001 is outside 0.001 .. 1000"},
      {"firmware.watchdog_s", 86401, "configuration key 'firmware.watchdog_s' = 86401 is outside 0 .. 86400"},
  };
  for (const Bad& b : bad) EXPECT_EQ(error_of(with(b.key, b.value)), b.message) << b.key << " = " << b.value.dump();
}

TEST(BoardConfig, EveryEnumCheckListsTheChoices) {
  const std::vector<Bad> bad{
      {"memory.layout", "triple", "configuration key 'memory.layout' = 'triple' is not one of single, double"},
      {"memory.policy", "fastest",
       "configuration key 'memory.policy' = 'fastest' is not one of self-initiating, request, fixed-priority"},
      {"memory.read_stop", "never", "configuration key 'memory.read_stop' = 'never' is not one of lookahead, full"},
      {"pu.core", "fast", "configuration key 'pu.core' = 'fast' is not one of rtl, model"},
      {"vga.display", "both", "configuration key 'vga.display' = 'both' is not one of disparity, left, right"},
      {"log.level", "loud", "configuration key 'log.level' = 'loud' is not one of debug, info, warning, error"},
      {"log.modules.pu", "loud", "configuration key 'log.modules.pu' = 'loud' is not one of debug, info, warning, error"},
  };
  for (const Bad& b : bad) EXPECT_EQ(error_of(with(b.key, b.value)), b.message) << b.key;
}

TEST(BoardConfig, ChecksAcrossKeys) {
  EXPECT_EQ(error_of(with("camera.binning", 3)), "configuration key 'camera.binning' = 3 is not 1, 2 or 4");
  EXPECT_EQ(error_of(with("input.left", "l.png")), "give both a left and a right image, or neither");
  EXPECT_EQ(error_of(with("input.right", "r.png")), "give both a left and a right image, or neither");
  // The first failing key in the table's order is the one reported.
  json c = with("pu.arch", 9);
  set_config_value(c, "clocks.sram_mhz", 0, "test");
  EXPECT_EQ(error_of(c), "configuration key 'clocks.sram_mhz' = 0 is outside 1 .. 250");
}

TEST(BoardConfig, ResolveAppliesTypedOptionsLastAndChecks) {
  const json c = resolve_config("", {"pu.arch=2", "memory.quantum_us=7"}, {{"pu.arch", 3, "--arch"}});
  EXPECT_EQ(c["pu"]["arch"].get<int>(), 3);
  EXPECT_EQ(board_config(c).memory.quantum_us, 7.0);
  try {
    (void)resolve_config("", {"memory.quantum_us=-2"});
    FAIL() << "a quantum below 0 was taken";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "configuration key 'memory.quantum_us' = -2 is outside 0 .. 10000");
  }
  EXPECT_THROW((void)resolve_config("", {}, {{"pu.arch", "five", "--arch"}}), InputError);
  EXPECT_THROW((void)resolve_config("", {"memory.quantum=3"}), InputError);
}

constexpr uint32_t kVgaStride = 160, kVgaLines = 480;

TEST(SramLayout, DoubleAtTheThesisSize) {
  const SramLayout l = sram_layout(true, 640, 480);
  const uint32_t S = 76800;  // 160 words x 480 lines
  EXPECT_TRUE(l.double_buffered);
  EXPECT_EQ(l.words_per_line, 160u);
  EXPECT_EQ(l.stride, 160u);
  EXPECT_EQ(l.lines, 480u);
  EXPECT_EQ(l.frame_words, 160u * 480u);
  EXPECT_EQ(l.buffer_words, S);
  EXPECT_EQ(l.camera_bases[0], (std::vector<uint32_t>{0, S}));
  EXPECT_EQ(l.camera_bases[1], (std::vector<uint32_t>{2 * S, 3 * S}));
  EXPECT_EQ(l.disparity_bases, (std::vector<uint32_t>{4 * S, 5 * S}));
}

TEST(SramLayout, SmallImagesKeepTheVgaWindow) {
  // 101x77: 26 words per line, but lines one VGA line apart and 480 lines per buffer.
  const SramLayout l = sram_layout(true, 101, 77);
  EXPECT_EQ(l.words_per_line, 26u);
  EXPECT_EQ(l.stride, kVgaStride);
  EXPECT_EQ(l.frame_words, 26u * 77u);
  EXPECT_EQ(l.buffer_words, kVgaStride * kVgaLines);
}

TEST(SramLayout, DoubleWithOneDisparityBufferWhenSixDoNotFit) {
  const SramLayout l = sram_layout(true, 800, 480);  // S = 200 x 480 = 96,000 words: 5 fit, 6 do not
  const uint32_t S = 96000;
  EXPECT_EQ(l.stride, 200u);
  EXPECT_EQ(l.buffer_words, S);
  EXPECT_EQ(l.camera_bases[1], (std::vector<uint32_t>{2 * S, 3 * S}));
  EXPECT_EQ(l.disparity_bases, (std::vector<uint32_t>{4 * S}));
}

TEST(SramLayout, Single) {
  const SramLayout l = sram_layout(false, 640, 480);
  const uint32_t S = 76800;
  EXPECT_FALSE(l.double_buffered);
  EXPECT_EQ(l.camera_bases[0], (std::vector<uint32_t>{0}));
  EXPECT_EQ(l.camera_bases[1], (std::vector<uint32_t>{S}));
  EXPECT_EQ(l.disparity_bases, (std::vector<uint32_t>{2 * S}));
}

TEST(SramLayout, FramesTheSsramCannotHold) {
  // 1024 wide: S = 256 x 480 = 122,880 words; five are 614,400 > 524,288, three fit.
  try {
    (void)sram_layout(true, 1024, 480);
    FAIL() << "five 1024x480 buffers do not fit";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "double-buffered frames of 1024x480 need 2457600 bytes; the SSRAM holds 2097152");
  }
  EXPECT_EQ(sram_layout(false, 1024, 480).disparity_bases, (std::vector<uint32_t>{2 * 122880}));
  try {
    (void)sram_layout(false, 1024, 1024);  // S = 256 x 1024: three need 3 MB
    FAIL() << "three 1024x1024 buffers do not fit";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "frames of 1024x1024 need 3145728 bytes; the SSRAM holds 2097152");
  }
  EXPECT_EQ(stereovp::mem::SramArray::kWords * 4ull, 2097152ull);
}

}  // namespace
