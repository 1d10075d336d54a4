#include "traffic/contention.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "fifo/async_fifo.h"
#include "golden/errors.h"
#include "memctrl/array_backend.h"
#include "memctrl/engine.h"
#include "sram/sram_array.h"
#include "traffic/line_schedule.h"

namespace stereovp::mem {

void ContentionConfig::validate() const {
  auto rng = [](double v, double lo, double hi, const char* name) {
    if (!(v >= lo && v <= hi))
      throw InputError(std::string(name) + " " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]");
  };
  rng(sram_mhz, 1.0, 1000.0, "--sram-mhz");
  rng(cam_mhz, 1.0, 200.0, "--cam-mhz");
  rng(pu_mhz, 1.0, 200.0, "--pu-mhz");
  rng(vga_mhz, 1.0, 200.0, "--vga-mhz");
  if (fifo_depth < 4 || fifo_depth > 65536 || (fifo_depth & (fifo_depth - 1)))
    throw InputError("--fifo-depth " + std::to_string(fifo_depth) + " must be a power of two in [4, 65536]");
  if (max_burst > fifo_depth) throw InputError("--max-burst exceeds --fifo-depth");
  if (fp_length > fifo_depth) throw InputError("--fp-length exceeds --fifo-depth");
  if (write_threshold > fifo_depth) throw InputError("memory.request_write_threshold exceeds --fifo-depth");
  if (read_threshold >= fifo_depth) throw InputError("memory.request_read_threshold must be below --fifo-depth");
  if (frames < 1 || frames > 1000) throw InputError("--frames " + std::to_string(frames) + " out of range [1, 1000]");
  rng(cam_r_phase, 0.0, 1.0, "--cam-phase");
}

std::uint64_t ContentionResult::total_lost() const {
  std::uint64_t n = 0;
  for (const auto& p : ports) n += p.overflows + p.underflows;
  return n;
}

bool ContentionResult::conserved() const {
  for (const auto& p : ports)
    if (!p.conserved) return false;
  return true;
}

nlohmann::json ContentionResult::to_json() const {
  nlohmann::json j;
  j["config"] = {{"policy", to_string(cfg.policy)},
                 {"read_stop", to_string(cfg.read_stop)},
                 {"sram_mhz", cfg.sram_mhz},
                 {"cam_mhz", cfg.cam_mhz},
                 {"pu_mhz", cfg.pu_mhz},
                 {"vga_mhz", cfg.vga_mhz},
                 {"fifo_depth", cfg.fifo_depth},
                 {"frames", cfg.frames},
                 {"cam_phase", cfg.cam_r_phase},
                 {"max_burst", cfg.max_burst},
                 {"fp_length", cfg.fp_length}};
  j["sim_time_s"] = sim_time_s;
  j["wall_s"] = wall_s;
  j["busy_fraction"] = busy_fraction;
  j["controller_steps"] = controller_steps;
  j["words_lost"] = total_lost();
  j["conserved"] = conserved();
  j["clean"] = clean();
  for (const auto& p : ports)
    j["ports"].push_back({{"port", p.port}, {"role", p.role}, {"produced", p.produced}, {"delivered", p.delivered},
                          {"lost", p.lost}, {"residual", p.residual}, {"overflows", p.overflows},
                          {"underflows", p.underflows}, {"first_loss_us", p.first_loss_us},
                          {"last_loss_us", p.last_loss_us}, {"bursts", p.bursts}, {"words", p.words},
                          {"mean_burst", p.mean_burst}, {"max_burst", p.max_burst}, {"mb_per_s", p.mbytes_per_s},
                          {"max_wait_us", p.max_wait_us}, {"fifo_high_water", p.high_water},
                          {"conserved", p.conserved}});
  return j;
}

namespace {

struct PortDef {
  int port;
  const char* role;
  LinePattern pat;
  Clock clk;
  std::uint32_t base;
};

// The thesis' traffic on the controller's ports, and the run's span.
struct Traffic {
  Clock sram;
  std::vector<PortDef> ports;
  ps_t t_run = 0;  // the left camera's frames; PU and VGA run throughout and stop with it
  ps_t t_end = 0;  // then the controller drains
};

Traffic make_traffic(const ContentionConfig& cfg) {
  Traffic tr;
  tr.sram = Clock::mhz(cfg.sram_mhz);
  const Clock cam = Clock::mhz(cfg.cam_mhz), pu = Clock::mhz(cfg.pu_mhz), vga = Clock::mhz(cfg.vga_mhz);
  const LinePattern cam_l0 = LinePattern::d5m_camera(cfg.frames, 1000, cfg.vblank_rows);
  const ps_t t_run = cam.edge(cam_l0.start + cfg.frames * cam_l0.frame_period);
  const ps_t t_cons = static_cast<ps_t>(cfg.consumer_start_us * 1e6);
  tr.t_run = t_run;
  tr.t_end = t_run + static_cast<ps_t>(cfg.drain_us * 1e6);

  LinePattern cl = cam_l0, cr = cam_l0;
  cr.start += static_cast<std::uint64_t>(cfg.cam_r_phase * static_cast<double>(cam_l0.frame_period));
  cl.stop = cr.stop = cam.at_or_after(t_run);
  cr.frames = cfg.frames + 1;
  const std::uint64_t pu_start = pu.at_or_after(t_cons);
  LinePattern pr = LinePattern::pu(1000000, pu_start);
  LinePattern pw = LinePattern::pu(1000000, pu_start + 2 * 640 + 100);  // disparity after ~2 lines of latency
  pr.stop = pw.stop = pu.at_or_after(t_run);
  LinePattern vg = LinePattern::vga(1000000, vga.at_or_after(t_cons));
  vg.stop = vga.at_or_after(t_run);

  const std::uint32_t kL = 0, kR = 76800, kD = 153600;
  tr.ports = {{0, "camera left", cl, cam, kL}, {1, "camera right", cr, cam, kR}, {2, "PU disparity", pw, pu, kD},
              {4, "PU left", pr, pu, kL},      {5, "PU right", pr, pu, kR},      {6, "VGA", vg, vga, kD}};
  return tr;
}

// One FIFO per used port between the SRAM clock and the port's, its traffic attached as the
// FIFO's producer or consumer side.
struct PortModels {
  std::array<AsyncFifo*, kPorts> fifos{};
  std::vector<std::unique_ptr<AsyncFifo>> own;
  std::vector<std::unique_ptr<PatternSchedule>> scheds;
};

PortModels make_port_models(const ContentionConfig& cfg, const Traffic& tr, CtrlConfig& cc) {
  PortModels m;
  for (const PortDef& d : tr.ports) {
    d.pat.validate(d.role);
    AsyncFifo::Config fc;
    fc.name = port_name(d.port);
    fc.depth = cfg.fifo_depth;
    const bool rd = is_read_port(d.port);
    fc.wclk = rd ? tr.sram : d.clk;
    fc.rclk = rd ? d.clk : tr.sram;
    m.own.push_back(std::make_unique<AsyncFifo>(fc));
    m.scheds.push_back(std::make_unique<PatternSchedule>(d.pat, static_cast<std::uint32_t>(d.port)));
    m.own.back()->attach(rd ? AsyncFifo::kRead : AsyncFifo::kWrite, m.scheds.back().get());
    m.fifos[d.port] = m.own.back().get();
    cc.ports[d.port].base = d.base;
  }
  return m;
}

PortResult port_result(const PortDef& d, const AsyncFifo& f, const PatternSchedule& s, const PortStats& ps,
                       double sim_time_s, double sram_mhz) {
  PortResult r;
  r.port = port_name(d.port);
  r.role = d.role;
  const bool rd = is_read_port(d.port);
  if (!rd) {  // producer -> FIFO -> controller -> SRAM
    r.produced = s.requests;
    r.delivered = ps.words;
    r.lost = s.refused;
  } else {    // SRAM -> controller -> FIFO -> consumer
    r.produced = ps.words;
    r.delivered = s.accepted;
    r.lost = ps.late;
  }
  r.residual = f.occupancy();
  r.overflows = f.stats().overflow.count;
  r.underflows = f.stats().underflow.count;
  const LossCounter& lc = f.stats().overflow.count ? f.stats().overflow : f.stats().underflow;
  r.first_loss_us = static_cast<double>(lc.first_ps) / 1e6;
  r.last_loss_us = static_cast<double>(lc.last_ps) / 1e6;
  // Independent sources: schedule outcomes, controller words, FIFO counters and pointers.
  r.conserved = r.produced == r.delivered + r.lost + r.residual &&
                (rd ? s.refused == r.underflows && ps.late == r.overflows
                    : s.refused == r.overflows && s.accepted == f.stats().writes);
  r.bursts = ps.bursts;
  r.words = ps.words;
  r.max_burst = ps.max_burst;
  r.mean_burst = ps.bursts ? static_cast<double>(ps.words) / static_cast<double>(ps.bursts) : 0.0;
  r.mbytes_per_s = 4.0 * static_cast<double>(ps.words) / sim_time_s / 1e6;
  r.max_wait_us = static_cast<double>(ps.max_wait_cycles) / sram_mhz;
  r.high_water = f.stats().high_water;
  return r;
}

}  // namespace

ContentionResult run_contention(const ContentionConfig& cfg, const ContentionObserver& observe) {
  cfg.validate();
  const auto wall0 = std::chrono::steady_clock::now();
  const Traffic tr = make_traffic(cfg);
  CtrlConfig cc;
  cc.clk = tr.sram;
  cc.policy = cfg.policy;
  cc.read_stop = cfg.read_stop;
  cc.engine = cfg.engine;
  cc.max_burst = cfg.max_burst;
  cc.fp_length = cfg.fp_length;
  cc.write_threshold = cfg.write_threshold;
  cc.read_threshold = cfg.read_threshold;
  PortModels m = make_port_models(cfg, tr, cc);
  SramArray mem(false);
  ArrayBackend backend(mem);
  Controller ctrl(cc, m.fifos, &backend);
  if (observe) observe(ctrl, m.fifos);
  ctrl.run(tr.sram.at_or_after(tr.t_end));
  const ps_t t_final = tr.sram.edge(ctrl.cycle());
  for (auto& f : m.own) f->advance_attached_to(tr.t_run + 1);

  ContentionResult res;
  res.cfg = cfg;
  res.sim_time_s = static_cast<double>(t_final) / 1e12;
  res.controller_steps = ctrl.decisions();
  res.busy_cycles = ctrl.busy_cycles();
  res.sram_cycles_check = backend.sram_cycles;
  res.busy_fraction = static_cast<double>(ctrl.busy_cycles()) / static_cast<double>(ctrl.cycle());
  for (std::size_t i = 0; i < tr.ports.size(); ++i)
    res.ports.push_back(port_result(tr.ports[i], *m.own[i], *m.scheds[i], ctrl.port_stats()[tr.ports[i].port],
                                    res.sim_time_s, cfg.sram_mhz));
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

MinClockResult find_min_clock(ContentionConfig cfg, double lo, double hi, double resolution) {
  MinClockResult m;
  auto lost_at = [&](double f) {
    cfg.sram_mhz = f;
    const ContentionResult r = run_contention(cfg);
    m.trace.emplace_back(f, r.total_lost());
    return r.clean();
  };
  // Work in integer steps of the resolution.
  auto step = [&](double f) { return static_cast<long>(std::llround(f / resolution)); };
  long l = step(lo), h = step(hi);
  while (!lost_at(static_cast<double>(h) * resolution)) {
    l = h;
    h *= 2;
    if (static_cast<double>(h) * resolution > 400.0) return m;
  }
  if (lost_at(static_cast<double>(l) * resolution)) {
    m.found = true;
    m.min_mhz = static_cast<double>(l) * resolution;
    return m;
  }
  while (h - l > 1) {  // invariant: l loses, h is clean
    const long mid = (l + h) / 2;
    if (lost_at(static_cast<double>(mid) * resolution)) h = mid;
    else l = mid;
  }
  m.found = true;
  m.min_mhz = static_cast<double>(h) * resolution;
  return m;
}

}  // namespace stereovp::mem
