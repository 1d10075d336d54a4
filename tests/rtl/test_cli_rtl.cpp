// `stereovp match --impl rtl [--stall-seed N]`: the Verilated PU behind the CLI (issue 3 §4).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "pu/pu_rtl_direct.h"
#include "run_command.h"
#include "shared_data.h"

namespace fs = std::filesystem;

namespace {

class CliRtl : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("stereovp_cli_rtl_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    set_ = stereovp::testing::middlebury_dir("tsukuba");
    ASSERT_TRUE(fs::exists(set_ / "left.png")) << "shared Middlebury data missing: " << set_;
  }
  void TearDown() override { fs::remove_all(dir_); }
  stereovp::testing::CommandResult run(const std::string& args) {
    return stereovp::testing::run_command(stereovp::testing::stereovp_binary().string() + " match --left " +
                                              (set_ / "left.png").string() + " --right " +
                                              (set_ / "right.png").string() + " " + args,
                                          dir_);
  }
  static unsigned long long field(const std::string& out, const std::string& key) {
    const auto p = out.find(key);
    if (p == std::string::npos) return ~0ull;
    return std::stoull(out.substr(p + key.size()));
  }
  fs::path dir_, set_;
};

TEST_F(CliRtl, RtlEqualsGoldenAndPrintsCycles) {
  for (int arch : {2, 5}) {
    const std::string a = std::to_string(arch);
    const auto g = run("--arch " + a + " --out " + (dir_ / "golden.png").string());
    ASSERT_EQ(g.status, 0) << g.err;
    const auto r = run("--arch " + a + " --impl rtl --out " + (dir_ / "rtl.png").string() + " --display " +
                       (dir_ / "view.png").string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto s = run("--arch " + a + " --impl rtl --stall-seed 7 --out " + (dir_ / "rtl_stall.png").string());
    ASSERT_EQ(s.status, 0) << s.err;

    const cv::Mat gi = cv::imread((dir_ / "golden.png").string(), cv::IMREAD_UNCHANGED);
    const cv::Mat ri = cv::imread((dir_ / "rtl.png").string(), cv::IMREAD_UNCHANGED);
    const cv::Mat si = cv::imread((dir_ / "rtl_stall.png").string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(gi.empty());
    ASSERT_EQ(ri.size(), gi.size());
    ASSERT_EQ(si.size(), gi.size());
    EXPECT_EQ(cv::countNonZero(ri != gi), 0) << "arch " << arch;
    EXPECT_EQ(cv::countNonZero(si != gi), 0) << "arch " << arch;
    EXPECT_TRUE(fs::exists(dir_ / "view.png"));

    const unsigned long long nominal = stereovp::pu::pu_frame_cycles(arch, gi.cols, gi.rows);
    EXPECT_EQ(field(r.out, "cycles "), nominal) << r.out;
    EXPECT_EQ(field(r.out, "stall cycles "), 0ull) << r.out;
    const unsigned long long stalls = field(s.out, "stall cycles ");
    EXPECT_GT(stalls, 0ull) << s.out;
    EXPECT_EQ(field(s.out, "cycles "), nominal + stalls) << s.out;
  }
}

TEST_F(CliRtl, BadRtlOptions) {
  const std::string out = (dir_ / "d.png").string();
  for (const std::string& args : {"--window 3 --range 32 --impl rtl --out " + out,
                                 "--arch 2 --stall-seed 3 --out " + out,
                                 "--arch 2 --impl verilog --out " + out}) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty());
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

}  // namespace
