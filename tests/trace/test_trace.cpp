// The recorder and writers on their own: a FIFO's merged occupancy and write-side level against
// the FIFO's own statistics, the command-line forms of window and groups, the exact time format,
// and a window's clipping in both files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fifo/async_fifo.h"
#include "golden/errors.h"
#include "trace/recorder.h"
#include "trace/writers.h"
#include "trace_file.h"

namespace fs = std::filesystem;
using namespace stereovp;
using trace::FifoTrack;

namespace {

// A FIFO with both sides driven directly, writes faster than reads: it fills, overflows, drains.
TEST(FifoTrack, LevelMaximumIsTheHighWaterAndLossesAreCounted) {
  mem::AsyncFifo f({"f", 8, 32, mem::Clock::mhz(100), mem::Clock::mhz(37)});
  FifoTrack t("f", 8, f.config().wclk);
  f.set_probe(&t);
  std::uint64_t k = 0, i = 0;
  for (int n = 0; n < 400; ++n) {
    const mem::ps_t tw = f.config().wclk.edge(k), tr = f.config().rclk.edge(i);
    if (tw <= tr) {
      if (n < 200) f.write_edge(k, std::uint32_t(n));
      ++k;
    } else {
      std::uint32_t d = 0;
      f.read_edge(i, &d);
      ++i;
    }
  }
  const std::vector<FifoTrack::Sample> s = t.samples();
  ASSERT_FALSE(s.empty());
  unsigned level = 0, stored = 0;
  for (std::size_t n = 0; n < s.size(); ++n) {
    level = std::max(level, s[n].level);
    stored = std::max(stored, s[n].stored);
    if (n > 0) {
      EXPECT_LT(s[n - 1].t, s[n].t);
    }
  }
  EXPECT_EQ(level, f.stats().high_water);
  EXPECT_LE(stored, level);
  EXPECT_EQ(s.back().overflow, f.stats().overflow.count);
  EXPECT_EQ(s.back().underflow, f.stats().underflow.count);
  EXPECT_GT(f.stats().overflow.count, 0u);
  EXPECT_GT(f.stats().underflow.count, 0u);
  EXPECT_EQ(s.back().stored, f.occupancy());
}

TEST(TraceOptions, TimesWindowsAndGroups) {
  EXPECT_EQ(trace::parse_time("150us", "t"), 150'000'000u);
  EXPECT_EQ(trace::parse_time("1.5ms", "t"), 1'500'000'000u);
  EXPECT_EQ(trace::parse_time("40ns", "t"), 40'000u);
  EXPECT_EQ(trace::parse_time("2 s", "t"), 2'000'000'000'000u);
  EXPECT_THROW(trace::parse_time("150", "t"), InputError);
  EXPECT_THROW(trace::parse_time("150 parsecs", "t"), InputError);
  EXPECT_THROW(trace::parse_time("ms", "t"), InputError);
  const trace::Window w = trace::parse_window("1ms:2ms");
  EXPECT_EQ(w.t0, 1'000'000'000u);
  EXPECT_EQ(w.t1, 2'000'000'000u);
  EXPECT_EQ(trace::parse_window("1ms:").t1, trace::kNever);
  EXPECT_THROW(trace::parse_window("2ms:1ms"), InputError);
  EXPECT_THROW(trace::parse_window("1ms:1ms"), InputError);
  EXPECT_THROW(trace::parse_window("1ms"), InputError);
  EXPECT_THROW(trace::parse_window(":"), InputError);
  EXPECT_EQ(trace::parse_groups("memctrl,pu"), unsigned(trace::kMemctrl | trace::kPu));
  EXPECT_EQ(trace::parse_groups("all"), unsigned(trace::kAllGroups));
  EXPECT_THROW(trace::parse_groups("memctrl,nope"), InputError);
  EXPECT_EQ(trace::format_us(24'024'900'000), "24024.9");
  EXPECT_EQ(trace::format_us(1), "0.000001");
  EXPECT_EQ(trace::format_us(0), "0");
}

// A recorder filled by hand, written with a window: slices clipped, instants and counters inside.
TEST(Writers, WindowClipsBothFiles) {
  trace::Options o;
  o.window = {2'000'000, 5'000'000};  // 2 us .. 5 us
  trace::Recorder rec(o);
  const mem::Clock clk = mem::Clock::mhz(100);
  trace::FifoTrack* f = rec.add_fifo(0, "camera_left", 8, clk);
  trace::ControllerTrack* c = rec.set_controller(clk, {"camera_left"});
  for (int k = 0; k < 600; ++k) f->accepted(trace::FifoProbe::kWrite, clk.edge(std::uint64_t(k)));
  trace::BurstInfo b;
  b.port = 0;
  b.start_cycle = 150;
  b.cycles = 200;  // 1.5 us .. 3.5 us
  b.first_ps = clk.edge(150);
  b.last_ps = clk.edge(349);
  c->burst(b);
  rec.add({trace::kPu, 0, 1'000'000, 9'000'000, false, "pu", "frame", {{"frame", 0}}});
  rec.add({trace::kVga, 1, 6'000'000, 6'000'000, true, "vga", "underflow", {}});
  rec.signal("pu", "busy").set(1'000'000, 1);
  rec.signal("pu", "busy").set(9'000'000, 0);
  const fs::path d = fs::temp_directory_path() / ("stereovp_trace_unit_" + std::to_string(::getpid()));
  fs::create_directories(d);
  trace::write_timeline(rec, (d / "t.json").string());
  trace::write_vcd(rec, (d / "t.vcd").string());
  const nlohmann::json t = stereovp::testing::load_trace(d / "t.json");
  int counters = 0, slices = 0, instants = 0;
  for (const auto& e : t["traceEvents"]) {
    if (e["ph"] == "M") continue;
    const double ts = e["ts"].get<double>(), end = ts + e.value("dur", 0.0);
    EXPECT_GE(ts, 2.0);
    EXPECT_LE(end, 5.0);
    counters += e["ph"] == "C";
    slices += e["ph"] == "X";
    instants += e["ph"] == "i";
    if (e["ph"] == "C" && counters == 1) {
      EXPECT_EQ(ts, 2.0);
      EXPECT_EQ(e["args"]["words"], 201);  // writes at 0, 0.01, .. 2.0 us: the value at T0
    }
  }
  EXPECT_EQ(counters, 301);      // the writes at 2.0, 2.01, .. 5.0 us
  EXPECT_EQ(slices, 2);          // the burst and the PU frame, clipped
  EXPECT_EQ(instants, 0);        // the underflow at 6 us lies outside
  std::ifstream v(d / "t.vcd");
  std::stringstream text;
  text << v.rdbuf();
  const std::string s = text.str();
  EXPECT_NE(s.find("$timescale 1ps $end"), std::string::npos);
  EXPECT_NE(s.find("#2000000\n$dumpvars"), std::string::npos);
  EXPECT_EQ(s.find("#9000000"), std::string::npos);  // after the window
  fs::remove_all(d);
}

}  // namespace
