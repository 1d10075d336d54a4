#include "trace_options.h"

#include "build_info.h"
#include "golden/errors.h"
#include "trace/writers.h"

namespace stereovp::cli {

void add_trace_options(CLI::App& cmd, TraceCli& o) {
  cmd.add_option("--trace", o.timeline,
                 "Write the run's timeline (Trace Event Format JSON, gzip if FILE ends in .gz) for the Perfetto UI")
      ->type_name("FILE.json|FILE.json.gz");
  cmd.add_option("--vcd", o.vcd, "Write the board-level waveforms as a VCD for GTKWave")->type_name("FILE.vcd");
  cmd.add_option("--trace-window", o.window,
                 "Keep only what happens in this window of simulated time, e.g. 1ms:2ms, 150us:400us")
      ->type_name("T0:T1");
  cmd.add_option("--trace-tracks", o.tracks, "Keep only these track groups: memctrl,fifos,cameras,pu,vga,firmware")
      ->type_name("LIST")
      ->default_str("all");
  cmd.add_option("--trace-detail", o.detail, "More detail in the timeline: lines (each camera line as a slice)")
      ->type_name("{lines}");
}

platform::TraceRequest trace_request(const TraceCli& o, nlohmann::json other_data) {
  platform::TraceRequest r;
  r.timeline = o.timeline;
  r.vcd = o.vcd;
  const bool any = r.enabled();
  if (!any && !o.window.empty() && o.vcd_rtl.empty())
    throw InputError("--trace-window needs --trace, --vcd or --vcd-rtl");
  if (!any && (!o.tracks.empty() || !o.detail.empty()))
    throw InputError("--trace-tracks and --trace-detail need --trace or --vcd");
  if (!o.window.empty()) r.options.window = trace::parse_window(o.window);
  if (!o.tracks.empty()) r.options.groups = trace::parse_groups(o.tracks);
  if (!o.detail.empty()) {
    if (o.detail != "lines") throw InputError("--trace-detail '" + o.detail + "' is not one of: lines");
    r.options.lines = true;
  }
  if (any) platform::check_trace_paths(r);
  other_data["stereovp"] = platform::version_text();
  r.other_data = std::move(other_data);
  return r;
}

}  // namespace stereovp::cli
