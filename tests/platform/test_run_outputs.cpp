// A command that fails once it has started writing (a screenshot it cannot write, a full disk, a
// later frame of a sequence that is corrupt, a fault campaign whose fault-free run fails, a scene
// file in the way) leaves no partial output: one error line, exit 2, no file it wrote, no folder
// it created, and a folder that existed keeps exactly what it held (golden/output_files.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "run_command.h"
#include "shared_data.h"

namespace fs = std::filesystem;
using stereovp::testing::run_command;

namespace {

fs::path scratch(const std::string& name) { return stereovp::testing::scratch_dir("stereovp_outputs", name); }

std::string bin() { return stereovp::testing::stereovp_binary().string(); }

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(dir)) v.push_back(fs::relative(e.path(), dir).string());
  std::sort(v.begin(), v.end());
  return v;
}

std::string text_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

void expect_one_error_line(const stereovp::testing::CommandResult& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("stereovp: error:", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

// The run fails at the third monitor frame, after config.json, two screenshots and a disparity
// map were complete: the folder keeps what it held (an earlier run's config.json, the user's file,
// the directory in the way), nothing of this run.
TEST(RunOutputs, AScreenshotThatCannotBeWrittenLeavesTheFolderAsItWas) {
  const fs::path out = scratch("screenshot");
  const fs::path o = out / "o";
  fs::create_directories(o / "vga_0002.png");  // the third monitor frame's file is a directory
  std::ofstream(o / "config.json") << "an earlier run's\n";
  std::ofstream(o / "keep.txt") << "the user's\n";
  const auto r = run_command(bin() + " run --quiet --frames 2 --out " + o.string(), out);
  expect_one_error_line(r, "vga_0002.png");
  EXPECT_EQ(names_in(o), (std::vector<std::string>{"config.json", "keep.txt", "vga_0002.png"}));
  EXPECT_EQ(text_of(o / "config.json"), "an earlier run's\n");
  fs::remove_all(out);
}

// A full disk, simulated by a file-size limit (setrlimit RLIMIT_FSIZE through the shell's ulimit,
// SIGXFSZ ignored so that the write fails with EFBIG): config.json fits, the first PNG does not.
// The run created the folder, so none is left.
TEST(RunOutputs, AFullDiskLeavesNoFolder) {
  const fs::path out = scratch("full_disk");
  const fs::path o = out / "new" / "nested";
  const auto r = run_command("trap '' XFSZ; ulimit -f 16; " + bin() + " run --quiet --frames 2 --out " + o.string(), out);
  expect_one_error_line(r, "cannot write");
  EXPECT_FALSE(fs::exists(out / "new")) << "a failed run left " << (fs::exists(o) ? names_in(o).size() : 0) << " files";
  fs::remove_all(out);
}

// An image sequence (a printf pattern: a directory lists only the files a decoder reads) whose
// fourth frame is corrupt: the cameras read it only when they reach it, after the first disparity
// maps and screenshots were written.
TEST(RunOutputs, ASequenceWithABadLaterFrameLeavesNoOutput) {
  const fs::path out = scratch("bad_frame");
  fs::create_directories(out / "left");
  fs::create_directories(out / "right");
  for (int i = 0; i < 6; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "f_%04d.png", i);
    cv::Mat img(120, 160, CV_8UC1);
    cv::randu(img, 0, 255);
    cv::imwrite((out / "right" / name).string(), img);
    if (i == 3)
      std::ofstream(out / "left" / name) << "not a png";
    else
      cv::imwrite((out / "left" / name).string(), img);
  }
  const fs::path o = out / "o";
  const auto r = run_command(bin() + " run --quiet --frames 4 --left " + (out / "left" / "f_%04d.png").string() +
                                 " --right " + (out / "right" / "f_%04d.png").string() + " --out " + o.string(),
                             out);
  expect_one_error_line(r, "f_0003.png");
  EXPECT_FALSE(fs::exists(o)) << "left " << names_in(o).size() << " files";
  fs::remove_all(out);
}

// The campaign's fault-free run fails on its input (a corrupt left image, found by the board):
// the campaign's folder, new, is not left with its runs/ and baseline/.
TEST(RunOutputs, AFaultCampaignThatFailsLeavesNoFolder) {
  const fs::path out = scratch("campaign");
  std::ofstream(out / "corrupt.png") << "not a png";
  const auto r = run_command(bin() + " faults --campaign 2 --jobs 1 --out " + (out / "c").string() +
                                 " --set input.left=" + (out / "corrupt.png").string() + " --set input.right=" +
                                 (out / "corrupt.png").string(),
                             out);
  expect_one_error_line(r, "fault-free run failed");
  EXPECT_FALSE(fs::exists(out / "c"));
  fs::remove_all(out);
}

// stereovp scene writes six files; the third is in the way.
TEST(RunOutputs, ASceneThatCannotBeWrittenLeavesNone) {
  const fs::path out = scratch("scene");
  fs::create_directories(out / "s" / "gt.png");
  const auto r = run_command(bin() + " scene --width 64 --height 48 --out " + (out / "s").string(), out);
  expect_one_error_line(r, "gt.png");
  EXPECT_EQ(names_in(out / "s"), std::vector<std::string>{"gt.png"});
  fs::remove_all(out);
}

// The contention study checks its --json path before it runs, so it writes no trace for nothing.
TEST(RunOutputs, AContentionJsonThatCannotBeWrittenLeavesNoTrace) {
  const fs::path out = scratch("contention");
  const auto r = run_command(bin() + " contention --frames 1 --trace " + (out / "t.json").string() + " --json " +
                                 (out / "missing" / "c.json").string(),
                             out);
  expect_one_error_line(r, "missing");
  EXPECT_FALSE(fs::exists(out / "t.json"));
  fs::remove_all(out);
}

}  // namespace
