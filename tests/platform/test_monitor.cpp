// The monitor (docs/platform.md, "Frame buffers and hand-over"; docs/vga.md): a screenshot never
// shows a partly written disparity frame unless a display tear is counted. With two disparity
// buffers the VGA shows the newest complete one, and before there is one a buffer the PU is not
// writing (power-up black); with one buffer it must show the frame being written, and counts it.
// A malformed camera frame shown (vga.display left/right) is counted too.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "golden/arch.h"
#include "json_file.h"
#include "run_command.h"
#include "shared_data.h"

namespace fs = std::filesystem;
using nlohmann::json;
using stereovp::testing::load_json;
using stereovp::testing::run_command;

namespace {

fs::path scratch(const std::string& name) { return stereovp::testing::scratch_dir("stereovp_monitor", name); }

std::string bin() { return stereovp::testing::stereovp_binary().string(); }

std::vector<fs::path> outputs(const fs::path& dir, const std::string& prefix) {
  std::vector<fs::path> v;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(prefix, 0) == 0 && e.path().extension() == ".png") v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

// What the grey monitor shows for a disparity map: d scaled by 255/(D-1) (docs/vga.md).
cv::Mat displayed(const cv::Mat& d, int range) {
  cv::Mat lut(1, 256, CV_8UC1);
  for (int v = 0; v < 256; ++v) lut.at<uint8_t>(v) = cv::saturate_cast<uint8_t>(double(v) * 255.0 / double(range - 1));
  cv::Mat out;
  cv::LUT(d, lut, out);
  return out;
}

// The image area of a grey screenshot (the three channels are equal).
cv::Mat image_area(const fs::path& png, cv::Size size) {
  const cv::Mat bgr = cv::imread(png.string(), cv::IMREAD_COLOR);
  EXPECT_FALSE(bgr.empty()) << png;
  std::vector<cv::Mat> ch;
  cv::split(bgr(cv::Rect(cv::Point(0, 0), size)), ch);
  EXPECT_EQ(cv::countNonZero(ch[0] != ch[1]) + cv::countNonZero(ch[0] != ch[2]), 0) << png;
  return ch[0];
}

bool same(const cv::Mat& a, const cv::Mat& b) { return a.size() == b.size() && cv::countNonZero(a != b) == 0; }

struct Case {
  std::string name, args;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class MonitorDoubleLayout : public ::testing::TestWithParam<Case> {};

// Every screenshot is all black in the image area (no disparity frame complete yet) or exactly
// one complete disparity frame, and no tear is counted; the run shows both kinds.
TEST_P(MonitorDoubleLayout, ShowsNoPartlyWrittenFrame) {
  const fs::path out = scratch(GetParam().name);
  const auto r = run_command(bin() + " run --quiet " + GetParam().args + " --out " + out.string(), out);
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = load_json(out / "stats.json");
  EXPECT_EQ(s["vga"]["display_tears"].get<int>(), 0);
  const int range = stereovp::golden::arch_spec(s["pu"]["arch"].get<int>()).range;
  std::vector<cv::Mat> frames;
  for (const fs::path& p : outputs(out, "disparity_")) frames.push_back(displayed(cv::imread(p.string(), cv::IMREAD_GRAYSCALE), range));
  ASSERT_FALSE(frames.empty());
  const std::vector<fs::path> shots = outputs(out, "vga_");
  ASSERT_GE(shots.size(), 3u);
  int black = 0, complete = 0;
  for (const fs::path& p : shots) {
    const cv::Mat a = image_area(p, frames[0].size());
    if (cv::countNonZero(a) == 0) {
      ++black;
      continue;
    }
    bool found = false;
    for (const cv::Mat& f : frames) found = found || same(a, f);
    EXPECT_TRUE(found) << p.filename() << " shows no complete disparity frame";
    complete += found;
  }
  EXPECT_GT(black, 0);
  EXPECT_GT(complete, 0);
  fs::remove_all(out);
}

std::vector<Case> double_layout_cases() {
  const fs::path cones = stereovp::testing::middlebury_dir("cones");
  return {{"default", ""},
          {"cones", "--left " + (cones / "left.png").string() + " --right " + (cones / "right.png").string()}};
}

INSTANTIATE_TEST_SUITE_P(Runs, MonitorDoubleLayout, ::testing::ValuesIn(double_layout_cases()),
                         [](const auto& i) { return i.param.name; });

// One disparity buffer: the monitor shows frame 0 while the PU writes it (the only frame, so no
// two frames ever mix): written beside never-written words is a display tear, reported, not loss.
TEST(Monitor, SingleLayoutCountsTheFirstFrameBeingWritten) {
  const fs::path out = scratch("single");
  const auto r = run_command(bin() + " run --quiet --frames 1 --set memory.layout=single --out " + out.string(), out);
  ASSERT_TRUE(r.status == 0 || r.status == 4) << r.err;  // the single layout also tears the PU's input
  const json s = load_json(out / "stats.json");
  EXPECT_GT(s["vga"]["display_tears"].get<int>(), 0);
  for (const auto& l : s["losses"]) EXPECT_EQ(l.get<std::string>().find("tear"), std::string::npos) << l;
  fs::remove_all(out);
}

// vga.display=left: the monitor shows the left camera's newest complete buffer. A camera frame
// that ended malformed (a dropped line) and is shown is a display tear, as a partly written
// disparity frame is: reported, not loss (the PU's reads of it are the loss, exit 4). 160x120:
// camera frame 1 is complete (13.9 ms) and frame 2 not when monitor frame 1 starts (18.1 ms).
TEST(Monitor, AMalformedCameraFrameShownIsADisplayTear) {
  const fs::path out = scratch("malformed");
  const std::string board = " run --quiet --frames 4 --set vga.display=left --set input.scene_width=160 "
                            "--set input.scene_height=120 --out ";
  auto r = run_command(bin() + board + (out / "clean").string(), out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(load_json(out / "clean" / "stats.json")["vga"]["display_tears"].get<int>(), 0);
  r = run_command(bin() + board + (out / "fault").string() +
                      R"( --set 'faults.list=[{"type":"camera_drop_line","camera":"left","frame":1,"line":3}]')",
                  out);
  ASSERT_EQ(r.status, 4) << r.err;  // the PU read it too
  const json s = load_json(out / "fault" / "stats.json");
  ASSERT_EQ(s["cameras"]["left"]["frames_malformed"].get<int>(), 1);
  EXPECT_EQ(s["vga"]["display_tears"].get<int>(), 1);
  for (const auto& l : s["losses"]) EXPECT_EQ(l.get<std::string>().find("tear"), std::string::npos) << l;
  // Monitor frame 1 shows it: gray line 3, never delivered, is black (the interface's zero fill).
  const cv::Size image(160, 120);
  EXPECT_EQ(cv::countNonZero(image_area(out / "fault" / "vga_0001.png", image).row(3)), 0);
  EXPECT_GT(cv::countNonZero(image_area(out / "clean" / "vga_0001.png", image).row(3)), 0);
  fs::remove_all(out);
}
}  // namespace
