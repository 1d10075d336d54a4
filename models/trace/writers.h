#pragma once
// The two files a trace is written to (docs/observability.md): the timeline in the Trace Event
// Format (JSON object form, gzip-compressed when the name ends in .gz) for the Perfetto UI and
// chrome://tracing, and the board-level waveforms as a VCD (IEEE 1364 value change dump) for
// GTKWave. Both keep only the recorder's window and track groups. Each file is written under a
// temporary name beside it and renamed at the end: no partial file is left behind.
#include <string>

#include "trace/recorder.h"

namespace stereovp::trace {

// Throws InputError when the file cannot be written.
void write_timeline(const Recorder& rec, const std::string& path);
void write_vcd(const Recorder& rec, const std::string& path);

// Simulated time with a unit ("150us", "1.5ms", "2 s", "40ns", "1000ps") in picoseconds;
// InputError naming `what` for a missing or unknown unit or a bad number.
ps_t parse_time(const std::string& text, const std::string& what);
// "T0:T1" (each with a unit; either may be empty: from the start / to the end).
Window parse_window(const std::string& text);
// Comma-separated group names (group_name); "all" for every group.
unsigned parse_groups(const std::string& text);
// Microseconds with the picoseconds as a fraction, exact ("24024.9", "0.000001").
std::string format_us(ps_t t);

}  // namespace stereovp::trace
