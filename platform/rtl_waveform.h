#pragma once
// --vcd-rtl FILE: the Verilated PU's internal signals through Verilator's VerilatedVcdC
// (docs/rtl.md, "RTL waveform"), dumped over the trace's window (--trace-window T0:T1,
// trace_options.h) like the board-level files.
#include <string>

#include <CLI/CLI.hpp>

#include "board_config.h"
#include "trace/recorder.h"

namespace stereovp::cli {

// Adds --vcd-rtl to `stereovp run`.
void add_waveform_options(CLI::App& cmd, std::string& vcd_rtl);

// The run's waveform request: --vcd-rtl needs the rtl core and a writable path (checked, not
// created); the window is the trace's.
platform::BoardConfig::Waveform resolve_waveform(const std::string& vcd_rtl, const platform::BoardConfig& cfg,
                                                 const trace::Window& window);

}  // namespace stereovp::cli
