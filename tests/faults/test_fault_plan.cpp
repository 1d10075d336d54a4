// The fault plan as the configuration gives it: every type read back from its own record, each
// bad value one InputError naming the key, random faults inside their bounds.
#include <gtest/gtest.h>

#include "board_config.h"
#include "config.h"
#include "faults/fault_plan.h"
#include "golden/errors.h"
#include "sram/sram_array.h"

using nlohmann::json;
using namespace stereovp;
using faults::Fault;
using faults::Type;

namespace {

std::string error_of(const json& fault) {
  try {
    faults::parse_fault(fault, "faults.list[0]");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FaultPlan, EveryTypeRoundTripsThroughItsRecord) {
  std::mt19937_64 rng(5);
  const faults::Bounds b{100000.0, 4, 120, 160};
  std::vector<Type> all;
  for (int t = 0; t < faults::kTypes; ++t) all.push_back(Type(t));
  std::set<int> seen;
  for (int i = 0; i < 400; ++i) {
    const Fault f = faults::random_fault(rng, b, all);
    seen.insert(int(f.type));
    const Fault g = faults::parse_fault(faults::to_json(f), "x");
    EXPECT_EQ(faults::to_json(g), faults::to_json(f));
    EXPECT_EQ(faults::place(g), faults::place(f));
    EXPECT_LT(f.addr, mem::SramArray::kWords);
    EXPECT_LE(uint64_t(f.addr) + f.words, mem::SramArray::kWords);
    EXPECT_LT(f.time_us, b.run_us);
    EXPECT_LT(f.frame, b.camera_frames);
    EXPECT_LT(f.line, b.lines);
    EXPECT_GE(f.bit, 0);
    EXPECT_LE(f.bit, 31);
  }
  EXPECT_EQ(int(seen.size()), faults::kTypes);
}

TEST(FaultPlan, BadValuesNameTheKey) {
  EXPECT_NE(error_of({{"type", "sram_melt"}}).find("unknown fault type 'sram_melt'"), std::string::npos);
  EXPECT_NE(error_of({{"type", "sram_flip"}, {"time_us", 1}, {"addr", 524288}, {"bit", 0}}).find("\"addr\""),
            std::string::npos);
  EXPECT_NE(error_of({{"type", "sram_flip"}, {"time_us", 1}, {"addr", 0}, {"bit", 32}}).find("\"bit\""),
            std::string::npos);
  EXPECT_NE(error_of({{"type", "sram_flip"}, {"time_us", -1}, {"addr", 0}, {"bit", 1}}).find("\"time_us\""),
            std::string::npos);
  EXPECT_NE(error_of({{"type", "sram_flip"}, {"addr", 0}, {"bit", 1}}).find("needs \"time_us\""), std::string::npos);
  EXPECT_NE(error_of({{"type", "camera_drop_line"}, {"camera", "middle"}, {"frame", 0}, {"line", 1}}).find("camera"),
            std::string::npos);
  EXPECT_NE(error_of({{"type", "camera_drop_line"}, {"camera", "left"}, {"frame", 0}, {"line", 1}, {"bit", 3}})
                .find("unknown key \"bit\""),
            std::string::npos);
  EXPECT_NE(error_of({{"type", "sram_stuck"}, {"time_us", 0}, {"addr", 524287}, {"words", 2}, {"bit", 0}, {"value", 1}})
                .find("\"words\""),
            std::string::npos);
  EXPECT_NE(error_of(json::array()).find("must be an object"), std::string::npos);
  for (const auto& msg : {error_of({{"type", "x"}}), error_of({{"type", "sram_flip"}})})
    EXPECT_EQ(msg.rfind("configuration key 'faults.list[0]'", 0), 0u) << msg;
}

TEST(FaultPlan, ConfigurationChecksTimesAgainstTheRun) {
  // The built-in scene at 160x120, one frame: the run stops at 1 s simulated.
  const std::vector<std::string> base = {"input.scene_width=160", "input.scene_height=120", "frames=1"};
  auto with = [&](const std::string& fault) {
    std::vector<std::string> s = base;
    s.push_back("faults.list=[" + fault + "]");
    return s;
  };
  EXPECT_NO_THROW(platform::resolve_config("", with(R"({"type":"sram_flip","time_us":999999,"addr":5,"bit":1})")));
  try {
    platform::resolve_config("", with(R"({"type":"sram_flip","time_us":1000000,"addr":5,"bit":1})"));
    FAIL() << "a time past the run was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("past the run"), std::string::npos) << e.what();
  }
  EXPECT_THROW(platform::resolve_config("", {"faults.list=5"}), InputError);
  EXPECT_THROW(platform::resolve_config("", {"faults.other=[]"}), InputError);
  const platform::BoardConfig c = platform::board_config(
      platform::resolve_config("", with(R"({"type":"camera_pixclk_drift","camera":"right","ppm":-50})")));
  ASSERT_EQ(c.faults.size(), 1u);
  EXPECT_EQ(c.faults[0].type, Type::kCameraPixclkDrift);
  EXPECT_EQ(c.faults[0].camera, 1);
  EXPECT_EQ(c.faults[0].ppm, -50);
}

}  // namespace
