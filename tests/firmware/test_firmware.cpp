// Firmware scenarios (sw/scenarios/) as hardware/software co-verification tests: each runs
// `stereovp run --firmware NAME` on the built-in scene, the firmware's exit code becomes the
// result, and the frames the board wrote are compared with the golden matcher.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "golden/arch.h"
#include "golden/camera_gray.h"
#include "golden/matcher.h"
#include "golden/scene.h"
#include "json_file.h"
#include "run_command.h"
#include "shared_data.h"

namespace fs = std::filesystem;
using nlohmann::json;
using stereovp::testing::load_json;
using stereovp::testing::run_command;

namespace {

constexpr int kExitDataLost = 4, kExitFirmwareFailed = 5;

fs::path scratch(const std::string& name) { return stereovp::testing::scratch_dir("stereovp_fw", name); }

struct FwRun {
  int status;
  std::string output;
  fs::path out;
  json stats;
};

FwRun run_firmware(const std::string& program, const std::string& extra = "") {
  FwRun r;
  static int n = 0;
  r.out = scratch(program + std::to_string(n++));
  const auto c = run_command(stereovp::testing::stereovp_binary().string() + " run --quiet --firmware " + program +
                                 " --out " + (r.out / "run").string() + " " + extra,
                             r.out);
  r.status = c.status;
  r.output = c.out + c.err;
  r.out /= "run";
  if (fs::exists(r.out / "stats.json")) r.stats = load_json(r.out / "stats.json");
  return r;
}

// Gray input of the built-in scene as the cameras deliver it, shifted by k source lines (a Row
// Start k lines further down shows line p + k at line p; lines from outside the image are black).
cv::Mat scene_gray(bool left, int shift = 0) {
  stereovp::golden::SceneParams sp;  // the platform's defaults: seed 1, 640x480, D = 64
  const stereovp::golden::Scene s = stereovp::golden::make_scene(sp);
  const cv::Mat g = stereovp::golden::camera_gray(left ? s.left : s.right);
  cv::Mat out = cv::Mat::zeros(g.size(), CV_8UC1);
  for (int y = 0; y < g.rows; ++y)
    if (y + shift >= 0 && y + shift < g.rows) g.row(y + shift).copyTo(out.row(y));
  return out;
}

cv::Mat golden(int threshold, int shift_left = 0, int shift_right = 0) {
  const cv::Mat l = scene_gray(true, shift_left), r = scene_gray(false, shift_right);
  cv::Mat d(l.size(), CV_8UC1);
  stereovp::golden::match(l.data, r.data, l.cols, l.rows, l.cols, stereovp::golden::params_for_arch(5, threshold), d.data,
                          d.cols);
  return d;
}

cv::Mat disparity(const FwRun& r, int n) {
  char name[32];
  std::snprintf(name, sizeof name, "disparity_%04d.png", n);
  return cv::imread((r.out / name).string(), cv::IMREAD_UNCHANGED);
}

int differing(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return -1;
  return cv::countNonZero(a != b);
}

TEST(Firmware, boot_capture) {
  const FwRun r = run_firmware("boot_capture", "--frames 3");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.stats["firmware"]["exit_code"], 0);
  EXPECT_EQ(r.stats["pu"]["frames"], 3);
  EXPECT_FALSE(r.stats["data_lost"].get<bool>());
  // Both sensors were configured over I2C: every register written and read back.
  for (const char* c : {"left", "right"}) {
    EXPECT_GT(r.stats["firmware"]["i2c"][c]["bytes_written"].get<int>(), 40) << c;
    EXPECT_EQ(r.stats["firmware"]["i2c"][c]["nacks"], 0) << c;
    EXPECT_NEAR(r.stats["firmware"]["i2c"][c]["scl_khz"].get<double>(), 100.0, 0.01) << c;
  }
  EXPECT_EQ(r.stats["firmware"]["irq"]["pu_done"]["raised"], 3);
  const cv::Mat g = golden(10);
  for (int n = 0; n < 3; ++n) {
    EXPECT_EQ(r.stats["pu"]["per_frame"][size_t(n)]["threshold"], 10);
    EXPECT_EQ(differing(disparity(r, n), g), 0) << "frame " << n;
  }
  // The last monitor frame shows the left camera (VGA.DISPLAY = left, base = a left buffer).
  const int shown = r.stats["vga"]["frames_shown"].get<int>();
  char name[32];
  std::snprintf(name, sizeof name, "vga_%04d.png", shown - 1);
  cv::Mat monitor = cv::imread((r.out / name).string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(monitor.empty()) << name;
  EXPECT_EQ(differing(monitor, scene_gray(true)), 0);
  std::snprintf(name, sizeof name, "vga_%04d.png", shown - 3);
  EXPECT_GT(differing(cv::imread((r.out / name).string(), cv::IMREAD_GRAYSCALE), scene_gray(true)), 1000)
      << "before the switch the monitor showed the disparity";
}

TEST(Firmware, boot_capture_reads_the_threshold_from_the_switches) {
  const FwRun r = run_firmware("boot_capture", "--frames 1 --threshold 33");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.stats["firmware"]["switches"].get<int>() & 0xFF, 33);
  EXPECT_EQ(r.stats["pu"]["per_frame"][0]["threshold"], 33);
  EXPECT_EQ(differing(disparity(r, 0), golden(33)), 0);
}

TEST(Firmware, threshold_change) {
  const int kT[6] = {10, 0, 40, 255, 3, 120};  // sw/scenarios/threshold_change
  const FwRun r = run_firmware("threshold_change", "--frames 4");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_EQ(r.stats["pu"]["frames"], 4);
  for (int n = 0; n < 4; ++n) {
    EXPECT_EQ(r.stats["pu"]["per_frame"][size_t(n)]["threshold"], kT[n]) << "frame " << n;
    EXPECT_EQ(differing(disparity(r, n), golden(kT[n])), 0) << "frame " << n << " T " << kT[n];
  }
  // The frames differ from each other: each T really took effect.
  EXPECT_GT(differing(disparity(r, 0), disparity(r, 2)), 0);
}

TEST(Firmware, rectify) {
  const FwRun r = run_firmware("rectify", "--frames 2");
  ASSERT_EQ(r.status, 0) << r.output;
  const cv::Mat g = golden(10, 2, -1);  // sw/scenarios/rectify: left +2, right -1 lines
  for (int n = 0; n < 2; ++n) EXPECT_EQ(differing(disparity(r, n), g), 0) << "frame " << n;
  EXPECT_GT(differing(g, golden(10)), 1000) << "the shift must change the result";
}

TEST(Firmware, double_buffer_has_no_torn_frames) {
  const FwRun r = run_firmware("double_buffer", "--frames 4");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.stats["pu"]["torn_frames"], 0);
  const cv::Mat g = golden(10);
  for (int n = 0; n < 4; ++n) EXPECT_EQ(differing(disparity(r, n), g), 0) << "frame " << n;
}

TEST(Firmware, double_buffer_single_buffer_layout_tears) {
  const FwRun r = run_firmware("double_buffer", "--frames 4 --set board.switches=131072");  // SW[17]
  // The firmware succeeds (it expects torn frames) and the run reports them as lost data.
  ASSERT_EQ(r.status, kExitDataLost) << r.output;
  EXPECT_EQ(r.stats["firmware"]["exit_code"], 0);
  EXPECT_GT(r.stats["pu"]["torn_frames"].get<int>(), 0);
}

TEST(Firmware, continuous) {
  const FwRun r = run_firmware("continuous", "--frames 3");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.stats["pu"]["frames"], 3);
  EXPECT_EQ(r.stats["pu"]["torn_frames"], 0);
  // Back to back: each frame starts right after the previous one is done.
  const json& f = r.stats["pu"]["per_frame"];
  for (int n = 1; n < 3; ++n) {
    const double gap_us = f[size_t(n)]["start_us"].get<double>() - f[size_t(n - 1)]["start_us"].get<double>() -
                          f[size_t(n - 1)]["cycles"].get<double>() / 10.0;
    EXPECT_LT(gap_us, 2.0) << "frame " << n;
  }
  const cv::Mat g = golden(10);
  for (int n = 0; n < 3; ++n) EXPECT_EQ(differing(disparity(r, n), g), 0) << "frame " << n;
}

TEST(Firmware, error_paths) {
  const FwRun r = run_firmware("error_paths");
  ASSERT_EQ(r.status, 0) << r.output;
  const json& b = r.stats["firmware"]["bus"];
  EXPECT_GE(b["unmapped"].get<int>(), 1);
  EXPECT_GE(b["blocks"]["board"]["command_errors"].get<int>(), 1);
  EXPECT_GE(b["blocks"]["i2c_left"]["command_errors"].get<int>(), 1);
  EXPECT_GE(b["blocks"]["pu"]["address_errors"].get<int>(), 2);
  EXPECT_GE(b["blocks"]["memctrl"]["refused_writes"].get<int>(), 2);
  EXPECT_GE(r.stats["firmware"]["bus_errors_seen"].get<int>(), 7);
  EXPECT_GE(r.stats["firmware"]["i2c"]["left"]["address_nacks"].get<int>(), 2);
}

TEST(Firmware, spare_port_traffic_finds_where_loss_begins) {
  const FwRun r = run_firmware("spare_port_traffic", "--set log.modules.firmware=info");
  // The firmware drives the memory past its budget on purpose: data is lost, the firmware passes.
  ASSERT_EQ(r.status, kExitDataLost) << r.output;
  EXPECT_EQ(r.stats["firmware"]["exit_code"], 0);
  // Measured (docs/firmware.md): clean with a copy word every 32 controller cycles, loss at 16.
  EXPECT_NE(r.output.find("spare_port_traffic: clean at PERIOD 32, loss at PERIOD 16"), std::string::npos) << r.output;
  EXPECT_GT(r.stats["ports"]["camera_left"]["fifo"]["overflow"]["count"].get<int>() +
                r.stats["ports"]["camera_right"]["fifo"]["overflow"]["count"].get<int>(),
            0);
  EXPECT_GT(r.stats["firmware"]["spare"]["writes"].get<int>(), 10000);
}

TEST(Firmware, unknown_program_is_a_clear_error) {
  const FwRun r = run_firmware("no_such_program");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown firmware program 'no_such_program'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("boot_capture"), std::string::npos) << r.output;
}

TEST(Firmware, a_hanging_program_ends_at_its_time_limit) {
  // boot_capture waiting for 1000 frames cannot finish in 100 ms of simulated time.
  const FwRun r = run_firmware("boot_capture", "--frames 1000 --set firmware.time_limit_ms=100");
  EXPECT_EQ(r.status, kExitFirmwareFailed) << r.output;
  EXPECT_NE(r.output.find("did not return before the simulated-time limit"), std::string::npos) << r.output;
}

}  // namespace
