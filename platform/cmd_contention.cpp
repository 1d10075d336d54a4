// stereovp contention: the thesis' traffic (two D5M cameras, processing unit, VGA) through the real
// FIFO / memory-controller / SSRAM models; per-port figures, conservation check, optional search
// for the lowest clean SRAM clock. Exit status 4 when words were lost (docs/contention.md).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "golden/errors.h"
#include "traffic/contention.h"

namespace stereovp::cli {

namespace {

constexpr int kExitWordsLost = 4;

struct ContentionOptions {
  std::string policy = "self-initiating", read_stop = "lookahead", json;
  double sram_mhz = 50.0, vga_mhz = 25.175, cam_mhz = 96.0, pu_mhz = 10.0;
  unsigned fifo_depth = 32, frames = 2;
  double cam_phase = 0.0;
  unsigned max_burst = 0, fp_length = 0;
  bool find_min = false;
};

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

void run(const ContentionOptions& o) {
  mem::ContentionConfig c;
  c.policy = mem::parse_policy(o.policy);
  c.read_stop = mem::parse_read_stop(o.read_stop);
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
  nlohmann::json out;
  int status = 0;
  if (o.find_min) {
    const mem::MinClockResult m = mem::find_min_clock(c, 1.0, std::max(1.1, o.sram_mhz), 0.1);
    for (const auto& [f, lost] : m.trace) out["search"].push_back({{"mhz", f}, {"words_lost", lost}});
    if (!m.found) {
      std::printf("no clean SRAM clock up to 400 MHz  [policy %s, read-stop %s]\n", o.policy.c_str(),
                  o.read_stop.c_str());
      for (const auto& [f, lost] : m.trace) std::printf("  %.1f MHz: %llu words lost\n", f, (unsigned long long)lost);
      out["min_clock_mhz"] = nullptr;
      if (!o.json.empty()) {
        std::ofstream f(o.json);
        if (!f) throw InputError("cannot write " + o.json);
        f << out.dump(2) << "\n";
      }
      command_status() = kExitWordsLost;
      return;
    }
    std::printf("lowest clean SRAM clock (0.1 MHz steps): %.1f MHz  [policy %s, read-stop %s]\n", m.min_mhz,
                o.policy.c_str(), o.read_stop.c_str());
    for (const auto& [f, lost] : m.trace) std::printf("  %.1f MHz: %llu words lost\n", f, (unsigned long long)lost);
    c.sram_mhz = m.min_mhz;
    out["min_clock_mhz"] = m.min_mhz;
  }
  const mem::ContentionResult r = mem::run_contention(c);
  print_result(r);
  out["run"] = r.to_json();
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    if (!f) throw InputError("cannot write " + o.json);
    f << out.dump(2) << "\n";
  }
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
  sub->footer("Example:\n  stereovp contention --policy request --sram-mhz 40 --frames 2 --json out/contention.json");
  sub->callback([o] { run(*o); });
}

}  // namespace stereovp::cli
