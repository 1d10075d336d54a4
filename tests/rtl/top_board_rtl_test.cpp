// `stereovp run --board rtl` (platform/board_rtl.h, issue 16 §2 "The whole system"): the
// Verilated de2_70_top on the D5M pin drivers and the pin-level SSRAM must write the disparity
// `stereovp match` computes from the same images, and refuse what it cannot run with one error
// line, exit 2 and no output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "run_command.h"
#include "shared_data.h"

namespace fs = std::filesystem;
using stereovp::testing::run_command;

namespace {

class BoardRtl : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = stereovp::testing::scratch_dir("stereovp_board_rtl",
                                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  stereovp::testing::CommandResult sv(const std::string& args) {
    return run_command(stereovp::testing::stereovp_binary().string() + " " + args, dir_);
  }
  fs::path dir_;
};

// A small built-in scene keeps a frame to seconds; the run reads the same scene images the
// scene command writes.
TEST_F(BoardRtl, DisparityEqualsMatch) {
  for (int arch : {2, 5}) {
    const std::string a = std::to_string(arch), range = arch <= 2 ? "32" : "64";
    const fs::path scene = dir_ / ("scene" + a), run = dir_ / ("run" + a), want = dir_ / ("match" + a + ".png");
    auto r = sv("scene --out " + scene.string() + " --width 160 --height 120 --range " + range);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string lr = " --left " + (scene / "left.png").string() + " --right " + (scene / "right.png").string();
    r = sv("match" + lr + " --arch " + a + " --out " + want.string());
    ASSERT_EQ(r.status, 0) << r.err;
    r = sv("run --board rtl" + lr + " --arch " + a + " --frames 2 --quiet --out " + run.string());
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const cv::Mat g = cv::imread(want.string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(g.empty());
    for (const char* f : {"disparity_0000.png", "disparity_0001.png"}) {
      const cv::Mat d = cv::imread((run / f).string(), cv::IMREAD_UNCHANGED);
      ASSERT_EQ(d.size(), g.size()) << f;
      EXPECT_EQ(cv::countNonZero(d != g), 0) << "arch " << arch << ", " << f;
    }
    EXPECT_TRUE(fs::exists(run / "stats.json"));
  }
}

TEST_F(BoardRtl, BadInput) {
  // An image wider than the line buffers (1024 pixels).
  const cv::Mat wide(40, 1100, CV_8UC3, cv::Scalar(90, 120, 60));
  ASSERT_TRUE(cv::imwrite((dir_ / "wide.png").string(), wide));
  const std::string w = " --left " + (dir_ / "wide.png").string() + " --right " + (dir_ / "wide.png").string();
  for (const std::string& args : {std::string("--arch 3"), std::string("--arch 2") + w,
                                  std::string("--arch 2 --set memory.layout=single"),
                                  std::string("--arch 2 --firmware boot_capture")}) {
    const fs::path out = dir_ / "out";
    const auto r = sv("run --board rtl " + args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("stereovp: error: ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  const auto r = sv("run --board verilog --out " + (dir_ / "o").string());
  EXPECT_EQ(r.status, 2) << r.err;
}

}  // namespace
