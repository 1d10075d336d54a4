#pragma once
// The trace options of `stereovp run` and `stereovp contention` (docs/observability.md):
// --trace FILE, --trace-window T0:T1, --trace-tracks LIST, --trace-detail lines, --vcd FILE.
#include <string>

#include <CLI/CLI.hpp>

#include "board_trace.h"

namespace stereovp::cli {

struct TraceCli {
  std::string timeline, window, tracks, detail, vcd;
  std::string vcd_rtl;  // --vcd-rtl (platform/rtl_waveform.h): the window applies to it too
};

void add_trace_options(CLI::App& cmd, TraceCli& o);
// The request (InputError for a bad window, track group, detail or path), checked before the run
// writes anything. other_data: what the files' otherData carries besides the run's own figures.
platform::TraceRequest trace_request(const TraceCli& o, nlohmann::json other_data);

}  // namespace stereovp::cli
