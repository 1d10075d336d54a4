// stereovp run --trace / --vcd end to end: the timeline read back agrees with stats.json (bursts
// per port, the occupancy counter's maximum = high_water, overflow instants = the overflow count,
// PU frame slices with their cycles, camera frames), a lossy run shows its first loss at
// first_us, a window is respected, and bad trace options fail cleanly before anything is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "json_file.h"
#include "run_command.h"
#include "shared_data.h"
#include "time/time.h"
#include "trace_file.h"

namespace fs = std::filesystem;
using nlohmann::json;
using stereovp::testing::load_json;
using stereovp::testing::load_trace;
using stereovp::testing::run_command;
using stereovp::testing::us;
using stereovp::timing::ps_t;

namespace {

fs::path scratch(const std::string& name) { return stereovp::testing::scratch_dir("stereovp_trace", name); }
std::string bin() { return stereovp::testing::stereovp_binary().string(); }
ps_t to_ps(const json& v) { return ps_t(std::llround(us(v) * 1e6)); }

struct Traced {
  json stats, trace;
};

Traced run(const fs::path& dir, const std::string& args, const std::string& trace_name = "trace.json.gz") {
  const auto r = run_command(bin() + " run --quiet --out " + (dir / "out").string() + " --trace " +
                                 (dir / trace_name).string() + " " + args,
                             dir);
  EXPECT_TRUE(r.status == 0 || r.status == 4) << r.err;
  return {load_json(dir / "out" / "stats.json"), load_trace(dir / trace_name)};
}

std::vector<json> events(const json& t, const std::string& ph, int pid, const std::string& cat = "") {
  std::vector<json> v;
  for (const json& e : t["traceEvents"])
    if (e["ph"] == ph && e["pid"] == pid && (cat.empty() || e.value("cat", "") == cat)) v.push_back(e);
  return v;
}

// The whole run against stats.json, port by port and frame by frame.
void expect_matches_stats(const Traced& r) {
  const json& ports = r.stats["ports"];
  std::map<int, std::string> name;
  for (const json& m : events(r.trace, "M", 1))
    if (m["name"] == "thread_name") name[m["tid"].get<int>()] = m["args"]["name"];
  std::map<std::string, std::uint64_t> bursts;
  for (const json& b : events(r.trace, "X", 1, "burst")) {
    ++bursts[name.at(b["tid"].get<int>())];
    EXPECT_GT(us(b["dur"]), 0.0);
  }
  std::map<std::string, unsigned> level_max;
  std::map<std::string, std::uint64_t> overflows, underflows;
  for (const json& c : events(r.trace, "C", 2, "fifo")) {
    const std::string n = c["name"];
    level_max[n] = std::max(level_max[n], c["args"]["words"].get<unsigned>());
  }
  for (const json& i : events(r.trace, "i", 2, "fifo")) {
    const std::string n = i["name"];
    if (n.find(" overflow") != std::string::npos) ++overflows[n.substr(0, n.find(' '))];
    if (n.find(" underflow") != std::string::npos) ++underflows[n.substr(0, n.find(' '))];
  }
  for (const auto& [port, s] : ports.items()) {
    if (!s["bound"].get<bool>()) continue;
    SCOPED_TRACE(port);
    EXPECT_EQ(bursts[port], s["bursts"].get<std::uint64_t>());
    EXPECT_EQ(level_max[port], s["fifo"]["high_water"].get<unsigned>());
    EXPECT_EQ(overflows[port], s["fifo"]["overflow"]["count"].get<std::uint64_t>());
    EXPECT_EQ(underflows[port], s["fifo"]["underflow"]["count"].get<std::uint64_t>());
    EXPECT_EQ(r.trace["otherData"]["fifos"][port]["high_water"], s["fifo"]["high_water"]);
  }
  const std::vector<json> pu = events(r.trace, "X", 4, "pu");
  ASSERT_EQ(pu.size(), r.stats["pu"]["frames"].get<std::size_t>());
  for (std::size_t n = 0; n < pu.size(); ++n) {
    const json& f = r.stats["pu"]["per_frame"][n];
    EXPECT_EQ(pu[n]["args"]["cycles"], f["cycles"]);
    EXPECT_EQ(pu[n]["args"]["stalls"], f["stall_cycles"]);
    EXPECT_NEAR(us(pu[n]["ts"]), f["start_us"].get<double>(), 0.05);
  }
  std::uint64_t stall_cycles = 0;
  for (const json& s : events(r.trace, "X", 4, "pu_stall")) stall_cycles += s["args"]["cycles"].get<std::uint64_t>();
  EXPECT_EQ(stall_cycles, r.stats["pu"]["stall_cycles"].get<std::uint64_t>());
  for (int c = 0; c < 2; ++c) {
    std::uint64_t started = 0, captured = 0;
    for (const json& f : events(r.trace, "X", 3, "camera"))
      if (f["tid"] == c) ++started, captured += f["args"]["outcome"] == "captured";
    const json& cs = r.stats["cameras"][c == 0 ? "left" : "right"];
    EXPECT_EQ(started, cs["frames_started"].get<std::uint64_t>());
    EXPECT_EQ(captured, cs["frames_captured"].get<std::uint64_t>());
  }
  EXPECT_EQ(events(r.trace, "X", 5, "vga").size(), r.stats["vga"]["frames_shown"].get<std::size_t>());
  EXPECT_EQ(events(r.trace, "i", 5, "vga").size(), r.stats["vga"]["underflows"].get<std::size_t>());
}

TEST(TraceRun, DefaultRunAgreesWithStats) {
  const fs::path d = scratch("default");
  const Traced r = run(d, "--frames 2");
  EXPECT_EQ(r.trace["displayTimeUnit"], "ns");
  EXPECT_EQ(r.trace["otherData"]["configuration"]["frames"], 2);
  expect_matches_stats(r);
  fs::remove_all(d);
}

// The pid of the process named `name` (its process_name record), -1 when there is none.
int process_pid(const json& t, const std::string& name) {
  for (const json& e : t["traceEvents"])
    if (e["ph"] == "M" && e["name"] == "process_name" && e["args"]["name"] == name) return e["pid"].get<int>();
  return -1;
}

// Every applied fault is an instant on the faults track (type, place, time as stats.json lists
// them); a fault that did not act is not; a run without faults has no faults process at all.
TEST(TraceRun, FaultsAreInstantsOnTheFaultsTrack) {
  const fs::path d = scratch("faults");
  const std::string list =
      R"([{"type":"sram_flip","time_us":1000,"addr":5,"bit":1},)"
      R"({"type":"camera_pixclk_drift","camera":"right","ppm":50},)"
      R"({"type":"camera_drop_line","camera":"left","frame":0,"line":10},)"
      R"({"type":"camera_drop_line","camera":"left","frame":900,"line":10}])";
  const Traced r = run(d, "--frames 1 --set input.scene_width=160 --set input.scene_height=120 --set 'faults.list=" +
                              list + "'");
  const int pid = process_pid(r.trace, "faults");
  ASSERT_GT(pid, 0);
  const std::vector<json> inst = events(r.trace, "i", pid, "fault");
  const json& rec = r.stats["faults"];
  ASSERT_EQ(rec.size(), 4u);
  EXPECT_FALSE(rec[3]["applied"].get<bool>());  // frame 900 never comes
  ASSERT_EQ(inst.size(), 3u);
  for (std::size_t i = 0; i < inst.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(inst[i]["name"], rec[i]["type"]);
    EXPECT_EQ(inst[i]["args"]["place"], rec[i]["place"]);
    EXPECT_EQ(inst[i]["args"]["config"], rec[i]["config"]);
    EXPECT_NEAR(us(inst[i]["ts"]), rec[i]["time_us"].get<double>(), 1e-6);
  }
  EXPECT_NE(std::find(r.trace["otherData"]["tracks"].begin(), r.trace["otherData"]["tracks"].end(), "faults"),
            r.trace["otherData"]["tracks"].end());
  fs::remove_all(d);

  const fs::path clean = scratch("no_faults");
  const Traced c = run(clean, "--frames 1 --set input.scene_width=160 --set input.scene_height=120");
  EXPECT_EQ(process_pid(c.trace, "faults"), -1);
  fs::remove_all(clean);
}

// With camera_pixclk_jitter the camera runs on its jittered PIXCLK: each LVAL slice starts and
// ends at the jittered edge the camera used (timing::Clock's draw for that edge), not the nominal one.
TEST(TraceRun, CameraLinesAreAtTheEdgesTheCameraUsed) {
  const fs::path d = scratch("jitter");
  const std::string board =
      "--frames 1 --set input.scene_width=160 --set input.scene_height=120 --trace-tracks cameras --trace-detail lines";
  fs::create_directories(d / "clean");
  fs::create_directories(d / "jittered");
  const Traced clean = run(d / "clean", board);
  const Traced jittered =
      run(d / "jittered", board + R"( --set 'faults.list=[{"type":"camera_pixclk_jitter","camera":"left","jitter_ps":2000,"seed":7}]')");
  const auto line_edges = [](const json& t) {
    std::vector<std::pair<ps_t, ps_t>> v;
    for (const json& e : events(t, "X", 3, "camera_line"))
      if (e["tid"] == 0) v.emplace_back(to_ps(e["ts"]), to_ps(e["ts"]) + to_ps(e["dur"]));
    return v;
  };
  const auto nominal = line_edges(clean.trace), actual = line_edges(jittered.trace);
  ASSERT_FALSE(nominal.empty());
  ASSERT_EQ(actual.size(), nominal.size());
  const stereovp::timing::Clock ideal{96000000}, used{96000000, 0, 2000, 7};
  int moved = 0;
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    for (const auto& [n, a] : {std::pair{nominal[i].first, actual[i].first}, std::pair{nominal[i].second, actual[i].second}}) {
      const std::uint64_t k = ideal.at_or_after(n);
      ASSERT_EQ(ideal.edge(k), n) << "line " << i << ": not on a nominal PIXCLK edge";
      EXPECT_EQ(a, used.edge(k)) << "line " << i;
      moved += a != n;
    }
  }
  EXPECT_GT(moved, int(nominal.size()));  // nearly every edge moved
  fs::remove_all(d);
}

TEST(TraceRun, LossyRunShowsItsFirstLossAtFirstUs) {
  const fs::path d = scratch("lossy");
  const Traced r = run(d, "--frames 1 --set clocks.sram_mhz=38", "trace.json");
  expect_matches_stats(r);
  const json& cam = r.stats["ports"]["camera_left"]["fifo"]["overflow"];
  ASSERT_GT(cam["count"].get<std::uint64_t>(), 0u);
  double first = 1e30;
  for (const json& i : events(r.trace, "i", 2, "fifo"))
    if (i["name"] == "camera_left overflow") first = std::min(first, us(i["ts"]));
  EXPECT_NEAR(first, cam["first_us"].get<double>(), 0.006);
  fs::remove_all(d);
}

TEST(TraceRun, WindowKeepsOnlyItsEvents) {
  const fs::path d = scratch("window");
  const Traced r = run(d, "--frames 1 --trace-window 25ms:27.5ms --trace-tracks memctrl,fifos,pu");
  const double t0 = 25000, t1 = 27500;
  std::map<std::string, double> first_counter;
  std::size_t n = 0;
  for (const json& e : r.trace["traceEvents"]) {
    if (e["ph"] == "M") continue;
    ++n;
    EXPECT_GE(us(e["ts"]), t0);
    EXPECT_LE(us(e["ts"]) + (e.contains("dur") ? us(e["dur"]) : 0.0), t1 + 1e-9);
    EXPECT_TRUE(e["pid"] == 1 || e["pid"] == 2 || e["pid"] == 4) << e.dump();
    if (e["ph"] == "C" && !first_counter.count(e["name"])) first_counter[e["name"]] = us(e["ts"]);
  }
  EXPECT_GT(n, 1000u);
  for (const auto& [name, ts] : first_counter) EXPECT_EQ(ts, t0) << name;  // the value at T0 first
  EXPECT_EQ(r.trace["otherData"]["window"]["t0_us"], "25000");
  fs::remove_all(d);
}

// A firmware run: every register access of the runner (the router's transactions), interrupts,
// I2C transactions with their ACKs, and the firmware's log lines.
TEST(TraceRun, FirmwareRunShowsBusIrqAndI2c) {
  const fs::path d = scratch("firmware");
  const Traced r = run(d, "--firmware boot_capture --trace-tracks firmware,pu");
  const json& fw = r.stats["firmware"];
  EXPECT_EQ(events(r.trace, "i", 6, "bus").size(), fw["bus"]["transactions"].get<std::size_t>());
  std::size_t raises = 0;
  for (const json& e : events(r.trace, "i", 6, "irq")) raises += e["name"].get<std::string>().rfind("raise ", 0) == 0;
  std::size_t expected_raises = 0;
  for (const auto& [line, n] : fw["irq"].items()) expected_raises += n["raised"].get<std::size_t>();
  EXPECT_EQ(raises, expected_raises);
  const std::vector<json> i2c = events(r.trace, "X", 6, "i2c");
  ASSERT_FALSE(i2c.empty());
  for (const json& t : i2c) {
    EXPECT_EQ(t["args"]["device"], "0x5D");  // the D5M's 0xBA
    EXPECT_EQ(t["args"]["ack"], "ACK");
  }
  EXPECT_FALSE(events(r.trace, "i", 6, "log").empty());
  bool named = false;
  for (const json& b : events(r.trace, "i", 6, "bus")) named |= b["name"] == "PU.CTRL";
  EXPECT_TRUE(named);
  EXPECT_TRUE(events(r.trace, "X", 1).empty());  // memctrl not asked for
  fs::remove_all(d);
}

// stereovp contention --trace: the study's ports, bursts as its figures count them.
TEST(TraceRun, ContentionStudyTraces) {
  const fs::path d = scratch("contention");
  const auto c = run_command(bin() + " contention --frames 1 --sram-mhz 40 --json " + (d / "c.json").string() +
                                 " --trace " + (d / "c.json.gz").string(),
                             d);
  ASSERT_TRUE(c.status == 0 || c.status == 4) << c.err;
  const json res = load_json(d / "c.json"), t = load_trace(d / "c.json.gz");
  std::map<int, std::uint64_t> bursts;
  for (const json& b : events(t, "X", 1, "burst")) ++bursts[b["tid"].get<int>()];
  std::uint64_t overflows = 0, lost = 0;
  for (const json& i : events(t, "i", 2, "fifo")) overflows += i["name"].get<std::string>().find("overflow") != std::string::npos;
  for (const json& p : res["run"]["ports"]) {
    const int index = p["port"].get<std::string>()[1] - '0' + (p["port"].get<std::string>()[0] == 'R' ? 4 : 0);
    EXPECT_EQ(bursts[index], p["bursts"].get<std::uint64_t>()) << p["port"];
    lost += p["overflows"].get<std::uint64_t>();
  }
  EXPECT_EQ(overflows, lost);
  EXPECT_GT(lost, 0u);  // 40 MHz loses camera words
  EXPECT_EQ(t["otherData"]["command"], "contention");
  fs::remove_all(d);
}

TEST(TraceRun, BadTraceOptionsFailBeforeAnythingIsWritten) {
  const fs::path d = scratch("bad");
  const std::string out = (d / "out").string(), t = (d / "t.json").string();
  for (const std::string& args : std::vector<std::string>{"--trace " + t + " --trace-window 2ms:1ms", "--trace " + t + " --trace-window 1:2ms",
        "--trace " + t + " --trace-window 1ms", "--trace " + t + " --trace-tracks memctrl,bogus",
        "--trace " + t + " --trace-detail words", "--trace /nonexistent/dir/t.json", "--vcd " + d.string(),
        "--trace-window 1ms:2ms"}) {
    SCOPED_TRACE(args);
    const auto r = run_command(bin() + " run --quiet --frames 1 --out " + out + " " + args, d);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.rfind("stereovp: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(t));
  }
  fs::remove_all(d);
}

}  // namespace
