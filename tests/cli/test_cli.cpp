// The stereovp CLI as a user meets it: outputs of scene/match, and one clear error line with
// exit status 2 and no partial output for every kind of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "golden/camera_gray.h"
#include "golden/matcher.h"
#include "run_command.h"
#include "shared_data.h"

namespace fs = std::filesystem;
using namespace stereovp;
using stereovp::testing::run_command;

namespace {

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("stereovp_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    bin_ = stereovp::testing::stereovp_binary().string();
    tsukuba_ = stereovp::testing::middlebury_dir("tsukuba");
  }
  void TearDown() override { fs::remove_all(dir_); }

  stereovp::testing::CommandResult run(const std::string& args) { return run_command(bin_ + " " + args, dir_); }
  std::string pair() const {
    return "--left " + (tsukuba_ / "left.png").string() + " --right " + (tsukuba_ / "right.png").string();
  }
  // A failed command: status 2, exactly one line on stderr mentioning `needle`, no output file.
  void expect_bad_input(const std::string& args, const std::string& needle, const fs::path& must_not_exist) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr was: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("stereovp: error:", 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(must_not_exist)) << must_not_exist;
    for (const auto& e : fs::directory_iterator(dir_))
      EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
  }

  fs::path dir_, tsukuba_;
  std::string bin_;
};

TEST_F(Cli, MatchWritesRawDisparityEqualToGoldenAndEvaluates) {
  const fs::path out = dir_ / "d.png", view = dir_ / "v.png";
  const auto r = run("match " + pair() + " --arch 5 --out " + out.string() + " --display " + view.string() +
                     " --gt " + (tsukuba_ / "gt.png").string() + " --gt-scale 16 --mask-dir " + tsukuba_.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("nonocc 15.64 %"), std::string::npos) << r.out;
  const cv::Mat d = cv::imread(out.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(d.type(), CV_8UC1);
  const cv::Mat l = golden::camera_gray(cv::imread((tsukuba_ / "left.png").string()));
  const cv::Mat rr = golden::camera_gray(cv::imread((tsukuba_ / "right.png").string()));
  cv::Mat want(l.size(), CV_8UC1);
  golden::match(l.data, rr.data, l.cols, l.rows, l.cols, golden::params_for_arch(5), want.data, want.cols);
  EXPECT_EQ(cv::norm(d, want, cv::NORM_INF), 0);
  const cv::Mat v = cv::imread(view.string(), cv::IMREAD_UNCHANGED);
  cv::Mat want_view;
  want.convertTo(want_view, CV_8U, 255.0 / 63.0);
  EXPECT_EQ(cv::norm(v, want_view, cv::NORM_INF), 0);
}

TEST_F(Cli, MatchJsonAndWindowRange) {
  const auto r = run("match " + pair() + " --window 3 --range 32 --threshold 10 --json --out " +
                     (dir_ / "d.png").string() + " --gt " + (tsukuba_ / "gt.png").string() + " --gt-scale 16");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"bad_percent\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"all\""), std::string::npos) << r.out;  // default region without masks
}

TEST_F(Cli, GroundTruthScaleFromMetaTxt) {
  const auto r = run("match " + pair() + " --arch 5 --out " + (dir_ / "d.png").string() + " --gt " +
                     (tsukuba_ / "gt.png").string() + " --mask-dir " + tsukuba_.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("nonocc 15.64 %"), std::string::npos) << r.out;
}

TEST_F(Cli, SceneWritesPairGroundTruthAndMeta) {
  const auto r = run("scene --out " + (dir_ / "s").string() + " --width 160 --height 120 --range 32 --seed 5");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"left.png", "right.png", "gt.png", "nonocc.png", "disc.png", "meta.txt"})
    EXPECT_TRUE(fs::exists(dir_ / "s" / f)) << f;
  EXPECT_EQ(cv::imread((dir_ / "s" / "left.png").string()).cols, 160);
  EXPECT_NE(stereovp::testing::slurp(dir_ / "s" / "meta.txt").find("gt_scale=8"), std::string::npos);
}

TEST_F(Cli, BadInputs) {
  const fs::path out = dir_ / "d.png";
  const std::string o = " --out " + out.string();
  const std::string left = (tsukuba_ / "left.png").string();
  expect_bad_input("match --left /nonexistent.png --right " + left + " --arch 1" + o, "does not exist", out);
  expect_bad_input("match --left " + dir_.string() + " --right " + left + " --arch 1" + o, "is a directory", out);
  std::ofstream(dir_ / "corrupt.png") << "this is not a png";
  expect_bad_input("match --left " + (dir_ / "corrupt.png").string() + " --right " + left + " --arch 1" + o,
                   "not a readable image", out);
  expect_bad_input("match --left " + left + " --right " + (stereovp::testing::middlebury_dir("venus") / "right.png").string() +
                       " --arch 1" + o,
                   "right image 434x383", out);
  cv::imwrite((dir_ / "tiny.png").string(), cv::Mat(4, 4, CV_8UC1, cv::Scalar(9)));
  expect_bad_input("match --left " + (dir_ / "tiny.png").string() + " --right " + (dir_ / "tiny.png").string() +
                       " --arch 5" + o,
                   "smaller than the 5x5 window", out);
  expect_bad_input("match " + pair() + " --arch 6" + o, "unsupported architecture 6", out);
  expect_bad_input("match " + pair() + " --window 4 --range 32" + o, "unsupported window 4", out);
  expect_bad_input("match " + pair() + " --window 3 --range 129" + o, "unsupported disparity range 129", out);
  expect_bad_input("match " + pair() + " --arch 1 --threshold 256" + o, "unsupported threshold 256", out);
  expect_bad_input("match " + pair() + " --arch 1 --window 3" + o, "not both", out);
  expect_bad_input("match " + pair() + o, "give --arch", out);
  expect_bad_input("match " + pair() + " --arch 1 --out /nonexistent/dir/d.png", "does not exist",
                   "/nonexistent/dir/d.png");
  expect_bad_input("match " + pair() + " --arch 1 --out " + dir_.string(), "is a directory", out);
  expect_bad_input("match " + pair() + " --arch 1 --out " + (dir_ / "d.unknownext").string(), "cannot write",
                   dir_ / "d.unknownext");
  cv::imwrite((dir_ / "gt.png").string(), cv::Mat(288, 384, CV_8UC1, cv::Scalar(16)));  // no meta.txt beside it
  expect_bad_input("match " + pair() + " --arch 1" + o + " --gt " + (dir_ / "gt.png").string(), "--gt-scale", out);
  expect_bad_input("match " + pair() + " --arch 1 --arch-typo 3" + o, "arch-typo", out);
  expect_bad_input("match " + pair() + " --arch x" + o, "--arch", out);
  expect_bad_input("scene --out /proc/none/scene", "cannot create", "/proc/none/scene");
  expect_bad_input("scene --out " + (dir_ / "s").string() + " --range 200", "range 200", dir_ / "s" / "left.png");
}

TEST_F(Cli, NoSubcommandIsAnError) {
  const auto r = run("");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(run("--help").status, 0);
}

}  // namespace
