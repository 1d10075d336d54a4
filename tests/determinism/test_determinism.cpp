// Determinism as a user relies on it: two runs of the same configuration and seeds (camera read
// noise on) write byte-identical images and config.json and the same stats.json but for its wall
// clock fields -- with the model core, the RTL core and firmware; and a seeded run sweep gives
// the same results and the same point folders on one worker as on three.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_command.h"

namespace fs = std::filesystem;
using stereovp::testing::run_command;
using stereovp::testing::slurp;

namespace {

const std::string kBin = std::string(STEREOVP_BIN_DIR) + "/stereovp";
const std::string kSmallNoisy =
    " --set input.scene_width=160 --set input.scene_height=120 --set camera.read_noise_sigma=2.5"
    " --set camera.noise_seed=11 --set input.scene_seed=5";

fs::path scratch(const std::string& name) { return stereovp::testing::scratch_dir("stereovp_determinism", name); }

// The fields that measure the host, not the simulation: wall_s, sim_to_wall, at any depth.
void drop_wall_fields(nlohmann::json& j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) {
      if (it.key().find("wall") != std::string::npos) it = j.erase(it);
      else drop_wall_fields(*it++);
    }
  } else if (j.is_array()) {
    for (auto& e : j) drop_wall_fields(e);
  }
}

// Every file under dir by relative path: its bytes, or for a .json its document minus the wall
// fields (dumped), for results.csv its rows minus the last column (wall_s).
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    std::string text = slurp(e.path());
    if (e.path().extension() == ".json") {
      nlohmann::json j = nlohmann::json::parse(text);
      drop_wall_fields(j);
      text = j.dump(1);
    } else if (e.path().filename() == "results.csv") {
      std::istringstream in(text);
      std::string rows;
      for (std::string l; std::getline(in, l);) rows += l.substr(0, l.rfind(',')) + "\n";
      text = rows;
    }
    m[rel] = text;
  }
  return m;
}

void expect_same(const fs::path& a, const fs::path& b) {
  const auto ca = contents(a), cb = contents(b);
  ASSERT_GT(ca.size(), 2u) << "no outputs in " << a;
  for (const auto& [name, text] : ca) {
    const auto it = cb.find(name);
    ASSERT_NE(it, cb.end()) << name << " only in the first run";
    EXPECT_TRUE(it->second == text) << name << " differs between the runs";
  }
  EXPECT_EQ(ca.size(), cb.size()) << "the second run wrote other files";
}

void run_twice(const std::string& name, const std::string& args) {
  const fs::path d = scratch(name);
  for (const char* out : {"a", "b"}) {
    const auto r = run_command(kBin + " run --quiet --out " + (d / out).string() + args, d);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  expect_same(d / "a", d / "b");
  // Not trivially the same: the noise is seeded and does reach the images.
  const auto r = run_command(kBin + " run --quiet --out " + (d / "c").string() + args + " --set camera.noise_seed=12", d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(slurp(d / "a" / "disparity_0000.png"), slurp(d / "c" / "disparity_0000.png"))
      << "another noise seed gives the same disparity map: the comparison would prove nothing";
}

TEST(Determinism, ModelCoreRunTwiceIsByteIdentical) { run_twice("model", " --frames 3" + kSmallNoisy); }

TEST(Determinism, RtlCoreRunTwiceIsByteIdentical) { run_twice("rtl", " --core rtl --arch 3 --frames 2" + kSmallNoisy); }

TEST(Determinism, FirmwareRunTwiceIsByteIdentical) {
  run_twice("firmware", " --firmware continuous --frames 3" + kSmallNoisy);
}

TEST(Determinism, SweepIsTheSameOnOneWorkerAndOnThree) {
  const fs::path d = scratch("sweep");
  const fs::path spec = d / "spec.json";
  std::ofstream(spec) << R"({"command": "run",
    "base": {"frames": 2, "input.scene_width": 160, "input.scene_height": 120, "camera.read_noise_sigma": 2.0},
    "grid": {"pu.arch": [2, 5]},
    "random": {"count": 3, "seed": 9, "keys": {"pu.threshold": {"integer": [0, 30]}}},
    "seed_keys": ["camera.noise_seed"],
    "metrics": ["pu.torn_frames", "vga.display_tears", "data_lost"]})";
  for (const char* jobs : {"1", "3"}) {
    const auto r = run_command(kBin + " sweep " + spec.string() + " --out " + (d / jobs).string() + " --jobs " + jobs, d);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  expect_same(d / "1", d / "3");
  EXPECT_TRUE(fs::exists(d / "1" / "points"));
}

}  // namespace
