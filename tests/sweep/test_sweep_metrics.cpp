// The sweep's metric vocabulary against real outputs: every figure of a run's stats.json (plain and
// firmware) and of the contention JSON is a known metric, and every metric the vocabulary names
// exists in them -- a renamed or removed field fails here, not in somebody's sweep.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cmd_sweep.h"
#include "run_command.h"

namespace fs = std::filesystem;
using stereovp::testing::run_command;
using stereovp::testing::slurp;

namespace {

const std::string kBin = std::string(STEREOVP_BIN_DIR) + "/stereovp";

void leaves(const nlohmann::json& v, const std::string& path, std::set<std::string>& out) {
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) leaves(it.value(), path.empty() ? it.key() : path + "." + it.key(), out);
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) leaves(v[i], path + "." + std::to_string(i), out);
  } else {
    out.insert(path);
  }
}

// The concrete paths of a pattern without * or # ({a,b} expanded).
std::vector<std::string> expansions(const std::string& pattern) {
  std::vector<std::string> out{""};
  std::string seg;
  int depth = 0;
  auto flush = [&] {
    std::vector<std::string> alts;
    if (!seg.empty() && seg.front() == '{') {
      std::istringstream in(seg.substr(1, seg.size() - 2));
      for (std::string a; std::getline(in, a, ',');) alts.push_back(a);
    } else {
      alts.push_back(seg);
    }
    std::vector<std::string> next;
    for (const auto& o : out)
      for (const auto& a : alts) next.push_back(o.empty() ? a : o + "." + a);
    out = next;
    seg.clear();
  };
  for (char c : pattern) {
    depth += c == '{' ? 1 : c == '}' ? -1 : 0;
    if (c == '.' && depth == 0) flush();
    else seg += c;
  }
  flush();
  return out;
}

void check(const std::string& command, const std::vector<nlohmann::json>& docs) {
  std::set<std::string> found;
  for (const auto& d : docs) leaves(d, "", found);
  for (const auto& path : found) {
    EXPECT_TRUE(stereovp::sweep::metric_known(command, path)) << command << ": " << path << " is not a known metric";
  }
  for (const auto& pattern : stereovp::sweep::metric_patterns(command)) {
    if (pattern.find_first_of("*#") != std::string::npos) continue;
    for (const auto& path : expansions(pattern)) {
      bool exists = false;
      for (const auto& d : docs) {
        const nlohmann::json* at = &d;
        std::istringstream in(path);
        exists = true;
        for (std::string part; exists && std::getline(in, part, '.');) {
          exists = at->is_object() && at->contains(part);
          if (exists) at = &(*at)[part];
        }
        if (exists) break;
      }
      EXPECT_TRUE(exists) << command << ": metric " << path << " is in no output";
    }
  }
}

TEST(SweepMetrics, RunVocabularyIsStatsJson) {
  const fs::path d = stereovp::testing::scratch_dir("stereovp_sweep_metrics", "run");
  const auto a = run_command(kBin + " run --quiet --frames 1 --set input.scene_width=160 --set input.scene_height=120 --out " +
                                 (d / "plain").string(), d);
  ASSERT_EQ(a.status, 0) << a.err;
  const auto b = run_command(kBin + " run --quiet --firmware boot_capture --out " + (d / "fw").string(), d);
  ASSERT_EQ(b.status, 0) << b.err;
  check("run", {nlohmann::json::parse(slurp(d / "plain" / "stats.json")),
                nlohmann::json::parse(slurp(d / "fw" / "stats.json"))});
}

TEST(SweepMetrics, ContentionVocabularyIsTheContentionJson) {
  const fs::path d = stereovp::testing::scratch_dir("stereovp_sweep_metrics", "contention");
  const auto r = run_command(kBin + " contention --frames 1 --find-min-clock --fifo-depth 128 --json " +
                                 (d / "c.json").string(), d);
  ASSERT_EQ(r.status, 0) << r.err;
  check("contention", {nlohmann::json::parse(slurp(d / "c.json"))});
}

TEST(SweepMetrics, PatternsMatchWholeSegments) {
  using stereovp::sweep::metric_known;
  EXPECT_TRUE(metric_known("run", "ports.vga.fifo.underflow.count"));
  EXPECT_TRUE(metric_known("run", "pu.per_frame.2.cycles"));
  EXPECT_TRUE(metric_known("run", "firmware.irq.pu_done.raised"));
  EXPECT_FALSE(metric_known("run", "pu.per_frame.x.cycles"));
  EXPECT_FALSE(metric_known("run", "ports.vga"));
  EXPECT_FALSE(metric_known("run", "ports.vga.fifo.underflow.count.more"));
  EXPECT_FALSE(metric_known("contention", "ports.spare_write.words"));
  EXPECT_FALSE(metric_known("contention", "pu.simulated_fps"));
}

}  // namespace
