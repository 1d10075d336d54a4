// stereovp run end to end, as a user runs it (one board per process, SystemC elaborates once):
// the board's disparity equals stereovp match's golden output on every shared Middlebury pair
// for arch 1-5, the RTL and model cores give identical stats, the thesis clocks run clean at
// >= 30 fps, the thesis' single-buffer layout reports its torn frames, camera options behave,
// and bad inputs fail cleanly.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "golden/camera_gray.h"
#include "golden/matcher.h"
#include "json_file.h"
#include "run_command.h"
#include "shared_data.h"

namespace fs = std::filesystem;
using nlohmann::json;
using stereovp::testing::load_json;
using stereovp::testing::run_command;

namespace {

fs::path scratch(const std::string& name) { return stereovp::testing::scratch_dir("stereovp_run", name); }

std::string bin() { return stereovp::testing::stereovp_binary().string(); }

// The stats a run must reproduce exactly, whatever core: everything but wall-clock figures.
json comparable(json s) {
  s.erase("wall_s");
  s.erase("sim_to_wall");
  s["pu"].erase("core");
  return s;
}

cv::Mat golden_disparity(const fs::path& l, const fs::path& r, int arch, int shift_right_up = 0) {
  const cv::Mat lg = stereovp::golden::camera_gray(cv::imread(l.string()));
  cv::Mat rg = stereovp::golden::camera_gray(cv::imread(r.string()));
  if (shift_right_up) {
    // Row Start moved down by k lines: line p shows source line p + k, the last k lines are black.
    cv::Mat s = cv::Mat::zeros(rg.size(), CV_8UC1);
    rg.rowRange(shift_right_up, rg.rows).copyTo(s.rowRange(0, rg.rows - shift_right_up));
    rg = s;
  }
  cv::Mat d(lg.size(), CV_8UC1);
  stereovp::golden::match(lg.data, rg.data, lg.cols, lg.rows, lg.cols, stereovp::golden::params_for_arch(arch), d.data,
                          d.cols);
  return d;
}

struct E2E {
  std::string set;
  int arch;
};

class RunMiddlebury : public ::testing::TestWithParam<E2E> {};

TEST_P(RunMiddlebury, BoardEqualsGoldenAndCoresAgree) {
  const E2E& c = GetParam();
  const fs::path dir = stereovp::testing::middlebury_dir(c.set);
  const fs::path out = scratch(c.set + std::to_string(c.arch));
  // The motorcycle pair (741 wide) needs more of the sensor than 2x binning allows.
  const std::string bin_opt = c.set == "motorcycle" ? " --set camera.binning=1" : "";
  json stats[2];
  int i = 0;
  for (const char* core : {"model", "rtl"}) {
    const fs::path o = out / core;
    const auto r = run_command(bin() + " run --quiet --frames 1 --arch " + std::to_string(c.arch) + " --core " + core +
                                   " --left " + (dir / "left.png").string() + " --right " + (dir / "right.png").string() +
                                   " --out " + o.string() + bin_opt,
                               out);
    ASSERT_EQ(r.status, 0) << core << ": " << r.err;
    const cv::Mat d = cv::imread((o / "disparity_0000.png").string(), cv::IMREAD_UNCHANGED);
    const cv::Mat want = golden_disparity(dir / "left.png", dir / "right.png", c.arch);
    ASSERT_EQ(d.size(), want.size());
    EXPECT_EQ(cv::countNonZero(d != want), 0) << core << " core differs from the golden matcher";
    stats[i++] = load_json(o / "stats.json");
  }
  EXPECT_EQ(comparable(stats[0]), comparable(stats[1])) << "model and RTL cores must give the same stats";
  EXPECT_FALSE(stats[0]["data_lost"].get<bool>());
  fs::remove_all(out);
}

std::vector<E2E> cases() {
  std::vector<E2E> v;
  for (const auto& s : stereovp::testing::middlebury_sets())
    for (int a = 1; a <= 5; ++a) v.push_back({s, a});
  return v;
}

INSTANTIATE_TEST_SUITE_P(AllSetsAllArchs, RunMiddlebury, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<E2E>& i) {
                           return i.param.set + "_arch" + std::to_string(i.param.arch);
                         });

class ThesisClocks : public ::testing::TestWithParam<int> {};

// 96 / 50 / 10 / 25.175 MHz, 640x480, 3 frames: nothing lost and the PU above 30 fps.
TEST_P(ThesisClocks, CleanAndRealTime) {
  const int arch = GetParam();
  const fs::path out = scratch("thesis" + std::to_string(arch));
  const auto r = run_command(bin() + " run --quiet --frames 3 --arch " + std::to_string(arch) + " --out " + out.string(), out);
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = load_json(out / "stats.json");
  EXPECT_FALSE(s["data_lost"].get<bool>()) << s["losses"].dump();
  for (const auto& [name, p] : s["ports"].items()) {
    if (!p.contains("fifo")) continue;
    EXPECT_EQ(p["fifo"]["overflow"]["count"].get<int>(), 0) << name;
    EXPECT_EQ(p["fifo"]["underflow"]["count"].get<int>(), 0) << name;
  }
  EXPECT_EQ(s["pu"]["frames"].get<int>(), 3);
  EXPECT_EQ(s["pu"]["torn_frames"].get<int>(), 0);
  EXPECT_GE(s["pu"]["simulated_fps"].get<double>(), 30.0);
  EXPECT_EQ(s["vga"]["underflows"].get<int>(), 0);
  // Cameras at ~42.7 fps feed a 32.4 fps PU: some camera frames are dropped, by design only.
  EXPECT_GT(s["cameras"]["left"]["frames_dropped_by_design"].get<int>(), 0);
  EXPECT_EQ(s["cameras"]["left"]["words_lost"].get<int>(), 0);
  for (int n = 0; n < 3; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "disparity_%04d.png", n);
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  EXPECT_TRUE(fs::exists(out / "vga_0000.png"));
  EXPECT_TRUE(fs::exists(out / "config.json"));
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Arch, ThesisClocks, ::testing::Values(1, 2, 3, 4, 5),
                         [](const ::testing::TestParamInfo<int>& i) { return "arch" + std::to_string(i.param); });

// The thesis' single-buffer layout: cameras (a line per ~47.5 us) overwrite lines the PU (a line
// per 64 us) has not read, and the run says so: torn frames counted, exit status 4.
TEST(Run, SingleBufferLayoutReportsTornFrames) {
  const fs::path out = scratch("single");
  const auto r = run_command(bin() + " run --quiet --frames 3 --set memory.layout=single --out " + out.string(), out);
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("torn"), std::string::npos) << r.err;
  const json s = load_json(out / "stats.json");
  EXPECT_TRUE(s["data_lost"].get<bool>());
  EXPECT_GT(s["pu"]["torn_frames"].get<int>(), 0);
  EXPECT_EQ(s["cameras"]["left"]["frames_dropped_by_design"].get<int>(), 0);
  fs::remove_all(out);
}

// memory.quantum_us only trades SystemC waits for controller run-ahead: the frames -- their
// disparity, timing and stalls -- are the same at 0 (a wait per step), 20 (default) and 500 us.
TEST(Run, ControllerQuantumChangesNoFrame) {
  const fs::path out = scratch("quantum");
  json per_frame[3], waits[3];
  std::string disparity[3];
  int i = 0;
  for (const char* q : {"20", "0", "500"}) {
    const fs::path o = out / q;
    const auto r = run_command(bin() + " run --quiet --frames 2 --set input.scene_width=160 --set input.scene_height=120"
                                       " --set memory.quantum_us=" + q + " --out " + o.string(),
                               out);
    ASSERT_EQ(r.status, 0) << q << ": " << r.err;
    const json s = load_json(o / "stats.json");
    EXPECT_FALSE(s["data_lost"].get<bool>()) << q;
    per_frame[i] = s["pu"]["per_frame"];
    waits[i] = s["memory"]["controller_waits"];
    std::ifstream f(o / "disparity_0001.png", std::ios::binary);
    disparity[i++] = std::string(std::istreambuf_iterator<char>(f), {});
  }
  for (int k = 1; k < 3; ++k) {
    EXPECT_EQ(per_frame[k], per_frame[0]) << "quantum run " << k;
    EXPECT_FALSE(disparity[k].empty());
    EXPECT_EQ(disparity[k], disparity[0]) << "quantum run " << k;
  }
  // ... and it is used: without decoupling the controller's thread waits after every step.
  EXPECT_GT(waits[1].get<uint64_t>(), 10 * waits[0].get<uint64_t>());
  fs::remove_all(out);
}

// Rectification by Row Start (thesis §2.3.1) and unsynchronised cameras.
TEST(Run, VerticalOffsetShiftsTheRightImageAndPhaseDoesNotMatter) {
  const fs::path dir = stereovp::testing::middlebury_dir("venus");
  const fs::path out = scratch("offset");
  const std::string pair = " --left " + (dir / "left.png").string() + " --right " + (dir / "right.png").string();
  auto r = run_command(bin() + " run --quiet --frames 1 --arch 3 --set camera.right.vertical_offset=3" + pair +
                           " --out " + (out / "a").string(),
                       out);
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat d = cv::imread((out / "a" / "disparity_0000.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(cv::countNonZero(d != golden_disparity(dir / "left.png", dir / "right.png", 3, 3)), 0);
  EXPECT_GT(cv::countNonZero(d != golden_disparity(dir / "left.png", dir / "right.png", 3, 0)), 1000);
  r = run_command(bin() + " run --quiet --frames 1 --arch 3 --set camera.right.phase_us=9000" + pair + " --out " +
                      (out / "b").string(),
                  out);
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat d2 = cv::imread((out / "b" / "disparity_0000.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(cv::countNonZero(d2 != golden_disparity(dir / "left.png", dir / "right.png", 3)), 0);
  fs::remove_all(out);
}

// A video file per camera (cv::VideoCapture): every frame of the clip is the built-in scene, so
// each PU frame must equal the golden matcher on the decoded frame (MJPEG is lossy: the reference
// is decoded the way the camera's source decodes, FFmpeg first, else OpenCV's own reader).
TEST(Run, VideoInputEqualsGoldenOnTheDecodedFrames) {
  const fs::path out = scratch("video");
  ASSERT_EQ(run_command(bin() + " scene --out " + (out / "scene").string(), out).status, 0);
  for (const char* side : {"left", "right"}) {
    const cv::Mat img = cv::imread((out / "scene" / (std::string(side) + ".png")).string());
    const std::string clip = (out / (std::string(side) + ".avi")).string();
    cv::VideoWriter w(clip, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0, img.size());
    ASSERT_TRUE(w.isOpened());
    for (int i = 0; i < 2; ++i) w.write(img);
    w.release();
    cv::VideoCapture cap;
    ASSERT_TRUE(cap.open(clip, cv::CAP_FFMPEG) || cap.open(clip, cv::CAP_OPENCV_MJPEG));
    cv::Mat f;
    ASSERT_TRUE(cap.read(f));
    cv::imwrite((out / (std::string(side) + "_decoded.png")).string(), f);
  }
  const auto r = run_command(bin() + " run --quiet --frames 3 --left " + (out / "left.avi").string() + " --right " +
                                 (out / "right.avi").string() + " --out " + (out / "run").string(),
                             out);
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = load_json(out / "run" / "stats.json");
  EXPECT_NE(s["cameras"]["left"]["source"].get<std::string>().find("left.avi"), std::string::npos);
  const cv::Mat g = golden_disparity(out / "left_decoded.png", out / "right_decoded.png", 5);
  for (int n = 0; n < 3; ++n) {
    const fs::path png = out / "run" / ("disparity_000" + std::to_string(n) + ".png");
    const cv::Mat d = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(d.empty()) << n;
    EXPECT_EQ(cv::countNonZero(d != g), 0) << "frame " << n;
  }
  fs::remove_all(out);
}

TEST(Run, BadInputs) {
  const fs::path out = scratch("bad");
  const fs::path t = stereovp::testing::middlebury_dir("tsukuba"), v = stereovp::testing::middlebury_dir("venus");
  const fs::path m = stereovp::testing::middlebury_dir("motorcycle");
  const std::string o = " --out " + (out / "o").string();
  struct Bad {
    std::string args, needle;
  };
  const std::vector<Bad> bad{
      {"run --left /nonexistent.png --right " + (t / "right.png").string(), "does not exist"},
      {"run --left " + (t / "left.png").string() + " --right " + (v / "right.png").string(), "right images 434x383"},
      {"run --left " + (t / "left.png").string(), "both a left and a right"},
      {"run --left " + (m / "left.png").string() + " --right " + (m / "right.png").string(), "too large for the sensor"},
      {"run --set memory.polcy=request", "unknown configuration key 'memory.polcy'"},
      {"run --set memory.policy=fastest", "'memory.policy' = 'fastest' is not one of"},
      {"run --set clocks.sram_mhz=0", "'clocks.sram_mhz' = 0 is outside"},
      {"run --set frames=two", "'frames' must be an integer"},
      {"run --arch 7", "'pu.arch' = 7 is outside"},
      {"run --core fast", "'pu.core' = 'fast' is not one of"},
      {"run --config /nonexistent.json", "cannot be read"},
      {"run --set memory.fifo_depth=24", "not a power of two"},
  };
  for (const auto& b : bad) {
    const auto r = run_command(bin() + " " + b.args + o, out);
    EXPECT_EQ(r.status, 2) << b.args << "\n" << r.err;
    EXPECT_NE(r.err.find(b.needle), std::string::npos) << b.args << "\nstderr: " << r.err;
    EXPECT_EQ(r.err.rfind("stereovp: error:", 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(out / "o")) << b.args << ": bad input, yet the output folder was written";
  }
  std::ofstream(out / "bad.json") << "{\"frames\": 2, }";
  const auto r = run_command(bin() + " run --config " + (out / "bad.json").string() + o, out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("not valid JSON"), std::string::npos) << r.err;
  fs::remove_all(out);
}

// Inputs the board finds bad only once it is built (an image source, the sensor's limits) leave no
// partial output either: no config.json, no folder the run created, nothing else in one that existed.
TEST(Run, BadImageSourceLeavesNoOutput) {
  const fs::path out = scratch("bad_source");
  const fs::path t = stereovp::testing::middlebury_dir("tsukuba"), m = stereovp::testing::middlebury_dir("motorcycle");
  std::ofstream(out / "corrupt.png") << "this is not a png";
  const std::vector<std::string> sources{
      "--left " + (out / "corrupt.png").string() + " --right " + (t / "right.png").string(),
      "--left " + (out / "missing_%04d.png").string() + " --right " + (t / "right.png").string(),
      "--left " + (m / "left.png").string() + " --right " + (m / "right.png").string(),  // too large for the sensor
  };
  fs::create_directories(out / "existing");
  std::ofstream(out / "existing" / "keep.txt") << "the user's";
  for (const auto& src : sources) {
    for (const fs::path& dir : {out / "new" / "nested", out / "existing"}) {
      const auto r = run_command(bin() + " run --quiet " + src + " --out " + dir.string(), out);
      EXPECT_EQ(r.status, 2) << src << "\n" << r.err;
      EXPECT_EQ(r.err.rfind("stereovp: error:", 0), 0u) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    EXPECT_FALSE(fs::exists(out / "new")) << src;
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(out / "existing")) left.push_back(e.path().filename().string());
    EXPECT_EQ(left, std::vector<std::string>{"keep.txt"}) << src;
  }
  fs::remove_all(out);
}

// Bad output found while the board runs (inside a SystemC process): still a clear input error
// with exit status 2, not SystemC's "internal error".
TEST(Run, OutputErrorDuringTheRunIsBadInput) {
  const fs::path out = scratch("bad_output");
  fs::create_directories(out / "o" / "vga_0002.png");  // the third monitor frame's file is a directory
  const auto r = run_command(bin() + " run --quiet --frames 2 --out " + (out / "o").string(), out);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("stereovp: error:", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("vga_0002.png"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  fs::remove_all(out);
}

TEST(Run, ConfigFileAndResolvedConfigWritten) {
  const fs::path out = scratch("cfg");
  std::ofstream(out / "c.json") << R"({"frames": 1, "pu": {"arch": 2, "threshold": 20}, "input": {"scene_width": 320, "scene_height": 240}})";
  const auto r = run_command(bin() + " run --quiet --config " + (out / "c.json").string() + " --set pu.threshold=30 --out " +
                                 (out / "o").string(),
                             out);
  ASSERT_EQ(r.status, 0) << r.err;
  const json c = load_json(out / "o" / "config.json");
  EXPECT_EQ(c["pu"]["arch"].get<int>(), 2);
  EXPECT_EQ(c["pu"]["threshold"].get<int>(), 30);  // --set after the file
  EXPECT_EQ(c["clocks"]["sram_mhz"].get<double>(), 50.0);  // defaults filled in
  const json s = load_json(out / "o" / "stats.json");
  EXPECT_EQ(s["image"]["width"].get<int>(), 320);
  EXPECT_EQ(s["pu"]["threshold"].get<int>(), 30);
  fs::remove_all(out);
}

}  // namespace
