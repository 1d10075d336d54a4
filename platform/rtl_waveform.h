#pragma once
// --vcd-rtl FILE: the Verilated PU's internal signals through Verilator's VerilatedVcdC
// (docs/rtl.md, "RTL waveform"), dumped over the simulated-time window --trace-window T0:T1
// that the board-level trace uses too.
#include <string>
#include <utility>

#include <CLI/CLI.hpp>

#include "board_config.h"
#include "time/time.h"

namespace stereovp::cli {

struct WaveformOptions {
  std::string vcd_rtl;
  std::string window;  // "T0:T1", empty: the whole run
};

// Adds --vcd-rtl and --trace-window to `stereovp run`.
void add_waveform_options(CLI::App& cmd, WaveformOptions& o);

// Simulated time with a unit -- s, ms, us, ns or ps ("150us", "1.5ms") -- in ps. Throws
// InputError naming `what` for a number without a unit or a unit not in the list.
timing::ps_t parse_sim_time(const std::string& text, const std::string& what);
// "T0:T1" -> {T0, T1}: the times in [T0, T1). Throws InputError unless T1 > T0.
std::pair<timing::ps_t, timing::ps_t> parse_window(const std::string& text);

// The run's waveform request: --vcd-rtl needs the rtl core and a writable path (checked, not
// created); the window applies to it.
platform::BoardConfig::Waveform resolve_waveform(const WaveformOptions& o, const platform::BoardConfig& cfg);

// Removes a file written during a run unless the run completed (keep()): a run that fails on
// bad input leaves no partial waveform behind.
class PartialOutput {
 public:
  explicit PartialOutput(std::string path) : path_(std::move(path)) {}
  PartialOutput(const PartialOutput&) = delete;
  PartialOutput& operator=(const PartialOutput&) = delete;
  ~PartialOutput();
  void keep() { path_.clear(); }

 private:
  std::string path_;
};

}  // namespace stereovp::cli
