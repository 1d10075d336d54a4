// `stereovp sweep` as a user runs it: bad specs are one error line and exit 2 with nothing run or
// written; a local sweep gives the figures of the bare runs; --resume runs only what is missing,
// also after an interruption; failed points are recorded; the Slurm script and its task mode.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run_command.h"

namespace fs = std::filesystem;
using stereovp::testing::run_command;
using stereovp::testing::slurp;

namespace {

const std::string kBin = std::string(STEREOVP_BIN_DIR) + "/stereovp";
const std::string kSmall = std::string(STEREOVP_SOURCE_DIR) + "/tests/sweep/small_contention.json";

fs::path scratch(const std::string& name) { return stereovp::testing::scratch_dir("stereovp_sweep", name); }

fs::path write_spec(const fs::path& dir, const std::string& text) {
  const fs::path p = dir / "spec.json";
  std::ofstream(p) << text;
  return p;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// results.csv without its last column (wall_s), which is the only one that may differ.
std::vector<std::string> results_without_wall(const fs::path& out) {
  std::vector<std::string> rows = lines(slurp(out / "results.csv"));
  for (auto& r : rows) r = r.substr(0, r.rfind(','));
  return rows;
}

std::string sweep(const fs::path& spec, const fs::path& out, const std::string& extra = "") {
  return kBin + " sweep " + spec.string() + " --out " + out.string() + " " + extra;
}

struct BadSpec {
  const char* name;
  const char* spec;
  const char* named;  // what the error line must name
};

TEST(SweepCli, BadSpecIsOneErrorLineExit2AndNothingWritten) {
  const BadSpec cases[] = {
      {"unknown_key", R"({"command":"contention","grid":{"memory.layout":["double"]},"metrics":["words_lost"]})",
       "memory.layout"},
      {"unknown_run_key", R"({"command":"run","base":{"pu.archh":1},"grid":{"pu.arch":[1]},"metrics":["data_lost"]})",
       "pu.archh"},
      {"bad_value", R"({"command":"contention","grid":{"memory.fifo_depth":[32,33]},"metrics":["words_lost"]})", "33"},
      {"bad_type", R"({"command":"contention","grid":{"memory.policy":[3]},"metrics":["words_lost"]})", "memory.policy"},
      {"bad_run_value", R"({"command":"run","grid":{"input.scene_width":[64,0]},"metrics":["data_lost"]})",
       "input.scene_width"},
      {"bad_random_range",
       R"({"command":"contention","random":{"count":3,"keys":{"camera.right.phase_us":{"uniform":[0,30000]}}},"metrics":["words_lost"]})",
       "camera.right.phase_us"},
      {"unknown_metric", R"({"command":"contention","grid":{"frames":[1]},"metrics":["ports.camera_left.highwater"]})",
       "ports.camera_left.highwater"},
      {"unknown_run_metric", R"({"command":"run","grid":{"frames":[1]},"metrics":["pu.fps"]})", "pu.fps"},
      {"min_clock_without_search", R"({"command":"contention","grid":{"frames":[1]},"metrics":["min_clock_mhz"]})",
       "find_min_clock"},
      {"empty", R"({"command":"contention","base":{"frames":1},"metrics":["words_lost"]})", "empty sweep"},
      {"empty_grid", R"({"command":"contention","grid":{"frames":[]},"metrics":["words_lost"]})", "frames"},
      {"zero_count",
       R"({"command":"contention","random":{"count":0,"keys":{"clocks.sram_mhz":{"uniform":[30,60]}}},"metrics":["words_lost"]})",
       "empty sweep"},
      {"unknown_field", R"({"command":"contention","gird":{"frames":[1]},"metrics":["words_lost"]})", "gird"},
      {"unknown_command", R"({"command":"match","grid":{"frames":[1]},"metrics":["words_lost"]})", "command"},
      {"twice", R"({"command":"contention","base":{"frames":1},"grid":{"frames":[1,2]},"metrics":["words_lost"]})",
       "frames"},
      {"cross_key", R"({"command":"contention","grid":{"memory.fifo_depth":[16,32],"memory.burst_length":[32]},"metrics":["words_lost"]})",
       "fifo_depth"},
      {"not_json", R"({"command":"contention",)", "not valid JSON"},
  };
  for (const BadSpec& c : cases) {
    const fs::path d = scratch(std::string("bad_") + c.name);
    const auto r = run_command(sweep(write_spec(d, c.spec), d / "out"), d);
    EXPECT_EQ(r.status, 2) << c.name << ": " << r.err;
    const auto err = lines(r.err);
    ASSERT_EQ(err.size(), 1u) << c.name << ": " << r.err;
    EXPECT_EQ(err[0].rfind("stereovp: error: ", 0), 0u) << c.name << ": " << r.err;
    EXPECT_NE(err[0].find(c.named), std::string::npos) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(d / "out")) << c.name;
  }
}

TEST(SweepCli, LocalSweepGivesTheBareRunsFigures) {
  const fs::path d = scratch("local");
  const auto r = run_command(sweep(kSmall, d / "out", "--jobs 2"), d);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = lines(slurp(d / "out" / "results.csv"));
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_EQ(rows[0],
            "id,memory.fifo_depth,memory.policy,clocks.sram_mhz,words_lost,ports.camera_left.high_water,data_lost,"
            "busy_fraction,exit_status,error,wall_s");
  for (const char* id : {"p00000", "p00011"}) {
    const fs::path pd = d / "out" / "points" / id;
    for (const char* f : {"config.json", "contention.json", "status.json", "stdout.txt", "stderr.txt"})
      EXPECT_TRUE(fs::exists(pd / f)) << id << " " << f;
    const auto status = nlohmann::json::parse(slurp(pd / "status.json"));
    const auto& s = status["settings"];
    const fs::path bare = d / (std::string(id) + ".json");
    const auto b = run_command(kBin + " contention --frames 1 --set memory.fifo_depth=" + s["memory.fifo_depth"].dump() +
                                   " --set memory.policy=" + s["memory.policy"].get<std::string>() +
                                   " --set clocks.sram_mhz=" + s["clocks.sram_mhz"].dump() + " --json " + bare.string(),
                               d);
    const auto j = nlohmann::json::parse(slurp(bare));
    std::string row;
    for (const auto& line : rows)
      if (line.rfind(std::string(id) + ",", 0) == 0) row = line;
    const std::string expect = std::string(id) + "," + s["memory.fifo_depth"].dump() + "," +
                               s["memory.policy"].get<std::string>() + "," + s["clocks.sram_mhz"].dump() + "," +
                               j["words_lost"].dump() + "," + j["ports"]["camera_left"]["high_water"].dump() + "," +
                               j["data_lost"].dump() + "," + j["busy_fraction"].dump() + "," + std::to_string(b.status) + ",,";
    EXPECT_EQ(row.substr(0, expect.size()), expect);
  }
  // The plots of the folder.
  const auto p = run_command("/usr/bin/python3 " + std::string(STEREOVP_SOURCE_DIR) + "/scripts/sweep_plot.py " +
                                 (d / "out").string(), d);
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_TRUE(fs::exists(d / "out" / "plots" / "index.html"));
  EXPECT_TRUE(fs::exists(d / "out" / "plots" / "plot_01_heatmap.png"));
}

TEST(SweepCli, ResumeRunsOnlyWhatIsMissingAfterAnInterruption) {
  const fs::path d = scratch("resume");
  const fs::path out = d / "out";
  // Interrupted with SIGINT once two points are done: exit 130, the finished points kept.
  const std::string script = sweep(kSmall, out, "--jobs 1") + " & p=$!; " +
                             "while [ $(ls " + out.string() + "/points/*/status.json 2>/dev/null | wc -l) -lt 2 ]; do sleep 0.05; done; " +
                             "kill -INT $p; wait $p";
  const auto r = run_command("sh -c '" + script + "'", d);
  EXPECT_EQ(r.status, 130) << r.err;
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  const std::size_t kept = lines(slurp(out / "results.csv")).size() - 1;
  EXPECT_GE(kept, 2u);
  EXPECT_LT(kept, 12u);
  // Without --resume the folder is refused; with a different spec too.
  EXPECT_EQ(run_command(sweep(kSmall, out), d).status, 2);
  const fs::path other = write_spec(d, slurp(kSmall).replace(slurp(kSmall).find("[16, 32, 64]"), 12, "[16, 32]"));
  EXPECT_EQ(run_command(sweep(other, out, "--resume"), d).status, 2);
  const auto r2 = run_command(sweep(kSmall, out, "--resume --jobs 2"), d);
  ASSERT_EQ(r2.status, 0) << r2.err;
  EXPECT_NE(r2.out.find("12 points, " + std::to_string(12 - kept) + " to run"), std::string::npos) << r2.out;
  // Same table as one uninterrupted sweep.
  const auto r3 = run_command(sweep(kSmall, d / "whole", "--jobs 2"), d);
  ASSERT_EQ(r3.status, 0) << r3.err;
  EXPECT_EQ(results_without_wall(out), results_without_wall(d / "whole"));
  // A removed result is run again, and only it.
  fs::remove(out / "points" / "p00005" / "status.json");
  const auto r4 = run_command(sweep(kSmall, out, "--resume"), d);
  ASSERT_EQ(r4.status, 0) << r4.err;
  EXPECT_NE(r4.out.find("12 points, 1 to run"), std::string::npos) << r4.out;
  EXPECT_EQ(results_without_wall(out), results_without_wall(d / "whole"));
}

TEST(SweepCli, RunSweepReadsStatsJsonAndRecordsFailedPoints) {
  const fs::path d = scratch("run");
  const auto spec = write_spec(d, R"({"command":"run",
    "base":{"frames":1,"input.scene_width":160,"input.scene_height":120,"vga.screenshots":false},
    "grid":{"pu.arch":[1,5],"input.scene_seed":[3]},
    "seed_keys":["camera.noise_seed"],
    "metrics":["pu.simulated_fps","data_lost","ports.vga.fifo.underflow.count","pu.per_frame.0.cycles"]})");
  const auto r = run_command(sweep(spec, d / "out", "--jobs 2"), d);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = lines(slurp(d / "out" / "results.csv"));
  ASSERT_EQ(rows.size(), 3u);
  const auto stats = nlohmann::json::parse(slurp(d / "out" / "points" / "p00001" / "stats.json"));
  const auto cfg = nlohmann::json::parse(slurp(d / "out" / "points" / "p00001" / "config.json"));
  const auto status = nlohmann::json::parse(slurp(d / "out" / "points" / "p00001" / "status.json"));
  EXPECT_EQ(cfg["pu"]["arch"], 5);
  EXPECT_EQ(cfg["camera"]["noise_seed"], status["seed"]);
  EXPECT_EQ(rows[2], "p00001,5,3," + stats["pu"]["simulated_fps"].dump() + ",false,0," +
                         stats["pu"]["per_frame"][0]["cycles"].dump() + ",0,," + rows[2].substr(rows[2].rfind(',') + 1));

  // Inputs that only the run itself finds missing: both points fail, recorded, exit status 1.
  const auto bad = write_spec(d, R"({"command":"run",
    "base":{"frames":1,"input.left":"/nonexistent/l.png","input.right":"/nonexistent/r.png"},
    "grid":{"pu.arch":[1,5]}, "metrics":["data_lost"]})");
  const auto f = run_command(sweep(bad, d / "bad"), d);
  EXPECT_EQ(f.status, 1) << f.err;
  const auto frows = lines(slurp(d / "bad" / "results.csv"));
  ASSERT_EQ(frows.size(), 3u);
  EXPECT_EQ(frows[1].substr(0, frows[1].rfind(',')),
            "p00000,1,,2,stereovp: error: left image '/nonexistent/l.png' does not exist");
  const auto fstatus = nlohmann::json::parse(slurp(d / "bad" / "points" / "p00001" / "status.json"));
  EXPECT_TRUE(fstatus["failed"].get<bool>());
  EXPECT_EQ(fstatus["exit_status"], 2);
}

TEST(SweepCli, SlurmDryRunWritesAJobArrayWhoseTasksRunTheirChunk) {
  const fs::path d = scratch("slurm_dry");
  const auto r = run_command(sweep(kSmall, d / "out", "--backend slurm --dry-run --jobs 2"), d);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string script = slurp(d / "out" / "slurm" / "sweep.sbatch");
  EXPECT_NE(script.find("#SBATCH --array=0-3%2\n"), std::string::npos) << script;  // 12 points, 3 per task
  EXPECT_NE(script.find("#SBATCH --mem=256M\n"), std::string::npos) << script;
  EXPECT_NE(script.find("--task \"$SLURM_ARRAY_TASK_ID\""), std::string::npos) << script;
  EXPECT_NE(script.find(fs::canonical(kBin).string()), std::string::npos) << script;
  EXPECT_FALSE(fs::exists(d / "out" / "results.csv"));
  // Without --jobs every task may run at once.
  const auto all = run_command(sweep(kSmall, d / "all", "--backend slurm --dry-run"), d);
  ASSERT_EQ(all.status, 0) << all.err;
  EXPECT_NE(slurp(d / "all" / "slurm" / "sweep.sbatch").find("#SBATCH --array=0-3%4\n"), std::string::npos);
  // What one array task does: its three points, nothing else, no results.csv.
  const auto t = run_command(kBin + " sweep " + (d / "out" / "spec.json").string() + " --out " + (d / "out").string() +
                                 " --resume --jobs 1 --task 1",
                             d);
  ASSERT_EQ(t.status, 0) << t.err;
  for (int i = 0; i < 12; ++i) {
    char id[16];
    std::snprintf(id, sizeof id, "p%05d", i);
    EXPECT_EQ(fs::exists(d / "out" / "points" / id / "status.json"), i >= 3 && i < 6) << id;
  }
  EXPECT_FALSE(fs::exists(d / "out" / "results.csv"));
}

}  // namespace
