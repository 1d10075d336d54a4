// stereovp contention: the thesis' traffic (two D5M cameras, processing unit, VGA) through the real
// FIFO / memory-controller / SSRAM models; per-port figures, conservation check, optional search
// for the lowest clean SRAM clock. Exit status 4 when words were lost (docs/contention.md).
#include "contention_keys.h"

#include <chrono>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "golden/errors.h"
#include "golden/image_io.h"
#include "golden/output_files.h"
#include "trace/writers.h"
#include "trace_options.h"

namespace stereovp::cli {

namespace {

constexpr int kExitWordsLost = 4;

struct ContentionOptions {
  std::string policy = "self-initiating", read_stop = "lookahead", engine = "batch", json;
  double sram_mhz = 50.0, vga_mhz = 25.175, cam_mhz = 96.0, pu_mhz = 10.0;
  unsigned fifo_depth = 32, frames = 2;
  double cam_phase = 0.0;
  unsigned max_burst = 0, fp_length = 0;
  bool find_min = false;
  std::vector<std::string> sets;
  TraceCli trace;
};

// The stats.json names of the controller ports (platform/board.cpp), for the contention JSON's
// "ports" map: the same metric paths in a run's stats.json and here.
const char* board_port_name(const std::string& port) {
  static const char* const names[] = {"camera_left", "camera_right", "disparity", "spare_write",
                                      "pu_left",     "pu_right",     "vga",       "spare_read"};
  for (int p = 0; p < mem::kPorts; ++p)
    if (port == mem::port_name(p)) return names[p];
  return "unknown";
}

// Summary in the vocabulary of a run's stats.json: words_lost, data_lost, ports.<name>.<figure>.
void add_summary(nlohmann::json& out, const mem::ContentionResult& r) {
  out["words_lost"] = r.total_lost();
  out["data_lost"] = !r.clean();
  out["conserved"] = r.conserved();
  out["busy_fraction"] = r.busy_fraction;
  out["simulated_s"] = r.sim_time_s;
  for (const auto& p : r.ports)
    out["ports"][board_port_name(p.port)] = {
        {"produced", p.produced},     {"delivered", p.delivered},   {"lost", p.lost},
        {"overflows", p.overflows},   {"underflows", p.underflows}, {"bursts", p.bursts},
        {"words", p.words},           {"mean_burst", p.mean_burst}, {"max_burst", p.max_burst},
        {"mb_per_s", p.mbytes_per_s}, {"max_wait_us", p.max_wait_us}, {"high_water", p.high_water}};
}

void write_json(const std::string& path, const nlohmann::json& out) {
  if (!path.empty()) write_text_file(path, out.dump(2) + "\n");
}

void print_result(const mem::ContentionResult& r) {
  std::printf("policy %s, read-stop %s, SRAM %.1f MHz, FIFO depth %u, %u camera frames, %.2f ms simulated\n",
              mem::to_string(r.cfg.policy).c_str(), mem::to_string(r.cfg.read_stop).c_str(), r.cfg.sram_mhz,
              r.cfg.fifo_depth, r.cfg.frames, r.sim_time_s * 1e3);
  std::printf("%-4s %-13s %9s %9s %7s %5s %7s %7s %7s %6s %5s %7s %8s %3s %s\n", "port", "role", "produced",
              "delivered", "lost", "left", "ovf", "udf", "bursts", "mean", "max", "MB/s", "wait_us", "hw", "conserved");
  for (const auto& p : r.ports)
    std::printf("%-4s %-13s %9llu %9llu %7llu %5llu %7llu %7llu %7llu %6.1f %5llu %7.2f %8.2f %3u %s\n",
                p.port.c_str(), p.role.c_str(), (unsigned long long)p.produced, (unsigned long long)p.delivered,
                (unsigned long long)p.lost, (unsigned long long)p.residual, (unsigned long long)p.overflows,
                (unsigned long long)p.underflows, (unsigned long long)p.bursts, p.mean_burst,
                (unsigned long long)p.max_burst, p.mbytes_per_s, p.max_wait_us, p.high_water,
                p.conserved ? "yes" : "NO");
  std::printf("controller busy %.1f %%, %llu controller steps, wall %.3f s\n", 100.0 * r.busy_fraction,
              (unsigned long long)r.controller_steps, r.wall_s);
  if (!r.conserved()) std::printf("CONSERVATION VIOLATED: produced != delivered + lost + left in FIFO\n");
  if (r.total_lost()) std::printf("WORDS LOST: %llu (overflow + underflow)\n", (unsigned long long)r.total_lost());
  else std::printf("clean: no word lost\n");
}

// --set after the typed options; a key and its typed option given together are an error, not a
// precedence rule to remember.
void apply_sets(mem::ContentionConfig& c, const std::vector<std::string>& sets, const CLI::App& sub) {
  std::vector<std::pair<std::string, nlohmann::json>> kv;
  for (const auto& text : sets) kv.push_back(parse_set(text));
  // The phase is in µs at the camera clock: after clocks.camera_mhz, wherever it was given.
  std::stable_partition(kv.begin(), kv.end(), [](const auto& p) { return p.first != "camera.right.phase_us"; });
  for (const auto& [key, value] : kv) {
    for (const ContentionKey& k : contention_keys()) {
      if (key != k.key) continue;
      std::string opts = k.options;
      for (std::size_t b = 0; b < opts.size();) {
        const std::size_t e = std::min(opts.find(' ', b), opts.size());
        const std::string opt = opts.substr(b, e - b);
        if (sub.get_option(opt)->count() > 0)
          throw InputError("--set " + key + " and " + opt + " both given (they are the same setting)");
        b = e + 1;
      }
    }
    apply_contention_key(c, key, value, "--set " + key);
  }
}

void run(const ContentionOptions& o, const CLI::App& sub) {
  mem::ContentionConfig c;
  c.policy = mem::parse_policy(o.policy);
  c.read_stop = mem::parse_read_stop(o.read_stop);
  c.engine = mem::parse_engine(o.engine);
  c.sram_mhz = o.sram_mhz;
  c.vga_mhz = o.vga_mhz;
  c.cam_mhz = o.cam_mhz;
  c.pu_mhz = o.pu_mhz;
  c.fifo_depth = o.fifo_depth;
  c.frames = o.frames;
  c.cam_r_phase = o.cam_phase;
  c.max_burst = o.max_burst;
  c.fp_length = o.fp_length;
  c.validate();
  apply_sets(c, o.sets, sub);
  platform::TraceRequest trace = trace_request(o.trace, {{"command", "contention"}});
  if (trace.enabled() && (trace.options.groups & (trace::kMemctrl | trace::kFifos)) == 0)
    throw InputError("--trace-tracks: the contention study has only the memctrl and fifos groups");
  if (!o.json.empty()) golden::check_writable(o.json);
  // The trace and the JSON appear together when the study completes (golden/output_files.h).
  OutputSet outputs;
  nlohmann::json out;
  int status = 0;
  if (o.find_min) {
    const mem::MinClockResult m = mem::find_min_clock(c, 1.0, std::max(1.1, o.sram_mhz), 0.1);
    for (const auto& [f, lost] : m.trace) out["search"].push_back({{"mhz", f}, {"words_lost", lost}});
    if (!m.found) {
      std::printf("no clean SRAM clock up to 400 MHz  [policy %s, read-stop %s]\n", mem::to_string(c.policy).c_str(),
                  mem::to_string(c.read_stop).c_str());
      for (const auto& [f, lost] : m.trace) std::printf("  %.1f MHz: %llu words lost\n", f, (unsigned long long)lost);
      out["min_clock_mhz"] = nullptr;
      out["data_lost"] = true;  // every clock tried lost words
      write_json(o.json, out);
      outputs.commit();
      command_status() = kExitWordsLost;
      return;
    }
    std::printf("lowest clean SRAM clock (0.1 MHz steps): %.1f MHz  [policy %s, read-stop %s]\n", m.min_mhz,
                mem::to_string(c.policy).c_str(), mem::to_string(c.read_stop).c_str());
    for (const auto& [f, lost] : m.trace) std::printf("  %.1f MHz: %llu words lost\n", f, (unsigned long long)lost);
    c.sram_mhz = m.min_mhz;
    // The bisection's grid is 0.1 MHz: report the grid value (43.3, not 43.300000000000004).
    out["min_clock_mhz"] = std::round(m.min_mhz * 10.0) / 10.0;
  }
  trace::Recorder rec(trace.options);
  mem::ContentionObserver observe;
  if (trace.enabled())
    observe = [&rec](mem::Controller& ctrl, const std::array<mem::AsyncFifo*, mem::kPorts>& fifos) {
      platform::trace_memory(rec, ctrl, fifos);
    };
  const mem::ContentionResult r = mem::run_contention(c, observe);
  if (trace.enabled()) {
    rec.other_data = trace.other_data;
    rec.other_data["configuration"] = r.to_json()["config"];
    if (!trace.timeline.empty()) trace::write_timeline(rec, trace.timeline);
    if (!trace.vcd.empty()) trace::write_vcd(rec, trace.vcd);
  }
  print_result(r);
  out["run"] = r.to_json();
  add_summary(out, r);
  write_json(o.json, out);
  outputs.commit();
  if (!r.clean()) status = kExitWordsLost;
  command_status() = status;
}

}  // namespace

void add_contention_command(CLI::App& app) {
  auto o = std::make_shared<ContentionOptions>();
  CLI::App* sub = app.add_subcommand("contention", "Memory contention study on the thesis traffic (controller, FIFOs and SSRAM models)");
  sub->add_option("--policy", o->policy, "Arbitration policy")
      ->type_name("{self-initiating,request,fixed-priority}")
      ->capture_default_str();
  sub->add_option("--read-stop", o->read_stop, "Read-burst stop (thesis text: stop on wfull)")
      ->type_name("{lookahead,full}")
      ->capture_default_str();
  sub->add_option("--engine", o->engine, "Controller engine (the same results; step is the reference, batch does less work)")
      ->type_name("{batch,step}")
      ->capture_default_str();
  sub->add_option("--sram-mhz", o->sram_mhz, "SRAM / controller clock")->capture_default_str();
  sub->add_option("--fifo-depth", o->fifo_depth, "words per port FIFO (power of two)")->capture_default_str();
  sub->add_option("--frames", o->frames, "camera frames simulated")->capture_default_str();
  sub->add_option("--vga-mhz", o->vga_mhz, "VGA pixel clock")->capture_default_str();
  sub->add_option("--cam-mhz", o->cam_mhz, "camera PIXCLK")->capture_default_str();
  sub->add_option("--pu-mhz", o->pu_mhz, "processing-unit clock")->capture_default_str();
  sub->add_option("--cam-phase", o->cam_phase,
                  "right camera frame start after the left, in frames (0 = rows coincide: worst case)")
      ->capture_default_str();
  sub->add_option("--max-burst", o->max_burst, "request policy: burst limit in words (0 = FIFO depth)")
      ->capture_default_str();
  sub->add_option("--fp-length", o->fp_length, "fixed-priority LENGTH in words (0 = depth/2)")->capture_default_str();
  sub->add_option("--json", o->json, "write figures as JSON");
  sub->add_flag("--find-min-clock", o->find_min,
                "bisect the lowest SRAM clock with no overflow/underflow (0.1 MHz), then run it");
  sub->add_option("--set", o->sets,
                  "configuration key=value of docs/platform.md (repeatable; keys: docs/contention.md)");
  add_trace_options(*sub, o->trace);
  sub->footer("Example:\n  stereovp contention --policy request --sram-mhz 40 --frames 2 --json out/contention.json");
  sub->callback([o, sub] { run(*o, *sub); });
}

}  // namespace stereovp::cli
