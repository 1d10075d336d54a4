// `stereovp contention` as a user runs it: figures printed, JSON written, exit status 0 when
// clean, 4 when words were lost, 2 on bad input with one error line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "run_command.h"

namespace fs = std::filesystem;
using stereovp::testing::run_command;

namespace {

const std::string kBin = std::string(STEREOVP_BIN_DIR) + "/stereovp";

fs::path scratch(const std::string& name) { return stereovp::testing::scratch_dir("stereovp_contention", name); }

TEST(ContentionCli, CleanRunExitsZeroAndWritesJson) {
  const fs::path d = scratch("clean");
  const auto r = run_command(kBin + " contention --frames 1 --json " + (d / "c.json").string(), d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("clean: no word lost"), std::string::npos) << r.out;
  std::ifstream f(d / "c.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["run"]["words_lost"], 0);
  EXPECT_EQ(j["run"]["ports"].size(), 6u);
  EXPECT_TRUE(j["run"]["conserved"].get<bool>());
}

TEST(ContentionCli, LossIsReportedWithExitStatus4) {
  const fs::path d = scratch("loss");
  const auto r = run_command(kBin + " contention --frames 1 --sram-mhz 20", d);
  EXPECT_EQ(r.status, 4);
  EXPECT_NE(r.out.find("WORDS LOST"), std::string::npos) << r.out;
  const auto r2 = run_command(kBin + " contention --frames 1 --read-stop full", d);
  EXPECT_EQ(r2.status, 4);
}

TEST(ContentionCli, BadInputIsOneErrorLineAndExit2) {
  const fs::path d = scratch("bad");
  for (const char* args : {"--policy naive", "--read-stop never", "--fifo-depth 33", "--sram-mhz 0", "--frames 0"}) {
    const auto r = run_command(kBin + " contention " + args, d);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find("stereovp: error:"), std::string::npos) << args << ": " << r.err;
  }
}

TEST(ContentionCli, FindMinClockFindsALowerCleanClock) {
  const fs::path d = scratch("min");
  const auto r = run_command(kBin + " contention --frames 1 --find-min-clock --fifo-depth 128 --json " +
                                 (d / "m.json").string(), d);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream f(d / "m.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  const double m = j["min_clock_mhz"].get<double>();
  EXPECT_GT(m, 5.0);
  EXPECT_LT(m, 50.0);
  // The bisection's neighbour 0.1 MHz below lost words, the result itself is clean.
  bool below_lost = false;
  for (const auto& s : j["search"])
    if (std::abs(s["mhz"].get<double>() - (m - 0.1)) < 1e-6) below_lost = s["words_lost"].get<int>() > 0;
  EXPECT_TRUE(below_lost);
  EXPECT_EQ(j["run"]["words_lost"], 0);
}

// --set takes the configuration keys of docs/platform.md for the typed options: the same run.
TEST(ContentionCli, ConfigurationKeysAreTheTypedOptions) {
  const fs::path d = scratch("keys");
  auto figures = [&](const std::string& args) {
    const auto r = run_command(kBin + " contention --frames 1 " + args + " --json " + (d / "k.json").string(), d);
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
    std::ifstream f(d / "k.json");
    nlohmann::json j = nlohmann::json::parse(f)["run"];
    j.erase("wall_s");
    j.erase("config");  // cam_phase is stored as a fraction: compare the figures
    return j;
  };
  EXPECT_EQ(figures("--policy request --fifo-depth 64 --max-burst 16 --fp-length 16 --sram-mhz 45 --cam-phase 0.37"),
            figures("--set memory.policy=request --set memory.fifo_depth=64 --set memory.burst_length=16 "
                    "--set clocks.sram_mhz=45 --set camera.right.phase_us=8664.475"));
  // The phase is taken at the camera clock wherever it stands on the line.
  EXPECT_EQ(figures("--cam-mhz 80 --cam-phase 0.25"),
            figures("--set camera.right.phase_us=7025.25 --set clocks.camera_mhz=80"));
  for (const char* args : {"--set pu.arch=1", "--set memory.fifo_depth=33", "--set memory.policy=3",
                           "--set memory.fifo_depth=16 --fifo-depth 16", "--set camera.right.phase_us=30000",
                           "--set memory.request_read_threshold=32", "--set frames"}) {
    const auto r = run_command(kBin + " contention " + args, d);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err.rfind("stereovp: error:", 0), 0u) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

}  // namespace
