// The metric paths of the two sweepable commands' outputs: a run's stats.json (docs/platform.md)
// and the contention JSON (docs/contention.md). A pattern segment is a name, {a,b,c} (any of
// them), * (any name) or # (an array index). tests/sweep/test_sweep_metrics.cpp checks these
// against real outputs, so a renamed field of stats.json fails a test instead of a sweep.
#include <sstream>

#include "cmd_sweep.h"
#include "golden/errors.h"

namespace stereovp::sweep {

namespace {

const char* const kPortFigures = "{port,bound,words,bursts,mean_burst,max_burst,late_words,mb_per_s,max_wait_us}";
const char* const kPorts = "{camera_left,camera_right,disparity,spare_write,pu_left,pu_right,vga,spare_read}";

std::vector<std::string> run_patterns() {
  const std::string ports = std::string("ports.") + kPorts;
  return {
      ports + "." + kPortFigures,
      ports + ".fifo.{depth,writes,reads,high_water,occupancy,write_stalls,read_stalls}",
      ports + ".fifo.{overflow,underflow}.{count,first_us,last_us}",
      "cameras.{left,right}.{fps,frame_pixclks,frames_captured,frames_dropped_by_design,frames_skipped_disabled,"
      "frames_started,frames_with_overflow,frames_malformed,lines_malformed,pixclk_mhz,row_pixclks,source,words_lost,"
      "words_written}",
      "pu.{arch,busy_cycles,core,cycles,frames,simulated_fps,simulated_mpds,stall_cycles,threshold,torn_frames}",
      "pu.per_frame.#.{cycles,frame,height,stall_cycles,start_us,threshold,torn_words,width}",
      "vga.{disparity_out_of_range,display_tears,first_underflow,last_underflow,frames_shown,frames_with_underflow,"
      "pngs_written,underflow_pixels,underflow_positions_dropped,underflows,words_read,words_requested}",
      "memory.{buffer_words,bus_errors,controller_busy_fraction,controller_cycles,controller_decisions,controller_engine,"
      "controller_waits,disparity_buffers,frame_bytes,layout,line_stride_words,policy,read_stop,sram_errors,"
      "timing_mismatches}",
      "image.{width,height}",
      "{data_lost,finished,simulated_s,wall_s,sim_to_wall}",
      "losses.#",
      "faults.#.{type,place,applied,time_us}",
      "faults.#.config.*",
      "firmware.{program,finished,exit_code,finish_us,reads,writes,bus_errors_seen,syncs,irq_waits,irq_timeouts,"
      "writes_behind_controller,errors_logged,leds,switches,pu_frames_released,pu_starts_late}",
      "firmware.bus.{transactions,unmapped}",
      "firmware.bus.blocks.*.{reads,writes,address_errors,burst_errors,byte_enable_errors,command_errors,"
      "refused_writes}",
      "firmware.irq.*.{raised,overruns}",
      "firmware.i2c.{left,right}.{address_nacks,bus_time_us,bytes_read,bytes_written,commands,ignored_commands,"
      "nacks,overspeed_commands,scl_khz,transfers}",
      "firmware.spare.{overruns,reads,segments,underruns,writes}",
      "firmware.camera_frames_bad_config.{left,right}",
  };
}

std::vector<std::string> contention_patterns() {
  return {
      "{min_clock_mhz,words_lost,data_lost,conserved,busy_fraction,simulated_s}",
      "ports.{camera_left,camera_right,disparity,pu_left,pu_right,vga}.{produced,delivered,lost,overflows,"
      "underflows,bursts,words,mean_burst,max_burst,mb_per_s,max_wait_us,high_water}",
      "run.{sim_time_s,wall_s,busy_fraction,controller_steps,words_lost,conserved,clean}",
      "run.ports.#.{port,role,produced,delivered,lost,residual,overflows,underflows,first_loss_us,last_loss_us,"
      "bursts,words,mean_burst,max_burst,mb_per_s,max_wait_us,fifo_high_water,conserved}",
      "search.#.{mhz,words_lost}",
      "run.config.{policy,read_stop,sram_mhz,cam_mhz,pu_mhz,vga_mhz,fifo_depth,frames,cam_phase,max_burst,fp_length}",
  };
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) out.push_back(part);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

// Pattern text split on the dots outside braces.
std::vector<std::string> segments(const std::string& pattern) {
  std::vector<std::string> out(1);
  int depth = 0;
  for (char ch : pattern) {
    if (ch == '{') ++depth;
    if (ch == '}') --depth;
    if (ch == '.' && depth == 0) out.emplace_back();
    else out.back() += ch;
  }
  return out;
}

bool segment_matches(const std::string& seg, const std::string& name) {
  if (seg == "*") return !name.empty();
  if (seg == "#") return !name.empty() && name.find_first_not_of("0123456789") == std::string::npos;
  if (seg.size() > 1 && seg.front() == '{') {
    for (const std::string& alt : split(seg.substr(1, seg.size() - 2), ','))
      if (alt == name) return true;
    return false;
  }
  return seg == name;
}

bool matches(const std::string& pattern, const std::string& path) {
  const std::vector<std::string> pat = segments(pattern), parts = split(path, '.');
  if (pat.size() != parts.size()) return false;
  for (std::size_t i = 0; i < pat.size(); ++i)
    if (!segment_matches(pat[i], parts[i])) return false;
  return true;
}

}  // namespace

std::vector<std::string> metric_patterns(const std::string& command) {
  return command == "run" ? run_patterns() : contention_patterns();
}

bool metric_known(const std::string& command, const std::string& path) {
  for (const std::string& p : metric_patterns(command))
    if (matches(p, path)) return true;
  return false;
}

void check_metric(const std::string& command, const std::string& path, bool find_min_clock) {
  if (!metric_known(command, path))
    throw InputError("unknown metric '" + path + "' (not a path of " +
                     (command == "run" ? "stats.json, docs/platform.md)" : "the contention JSON, docs/contention.md)"));
  if (command == "contention" && path == "min_clock_mhz" && !find_min_clock)
    throw InputError("metric 'min_clock_mhz' needs \"objective\": {\"find_min_clock\": true}");
}

nlohmann::json metric_value(const nlohmann::json& doc, const std::string& path) {
  const nlohmann::json* at = &doc;
  for (const std::string& part : split(path, '.')) {
    if (at->is_object() && at->contains(part)) at = &(*at)[part];
    else if (at->is_array() && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos &&
             std::stoul(part) < at->size())
      at = &(*at)[std::stoul(part)];
    else return nullptr;
  }
  return *at;
}

}  // namespace stereovp::sweep
