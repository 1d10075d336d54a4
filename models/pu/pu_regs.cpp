// The processing unit's register block (pu_regs.h, docs/firmware.md).
#include "pu/pu_regs.h"

#include <string>

#include "regmap_gen.h"

namespace stereovp::pu {

namespace rm = regmap::pu;

PuRegs::PuRegs(sc_core::sc_module_name name, PuFifoDriver& pu, const mem::Controller& engine, Ports ports,
               const mem::Clock& puclk, const golden::ArchSpec& spec, bus::CatchUp& sync, bus::Logger log)
    : block_(name, regmap::kType_pu), ctrl_(block_.reg("CTRL")), pu_(pu), engine_(engine), ports_(ports),
      puclk_(puclk), spec_(spec), sync_(sync), log_(std::move(log)) {
  ctrl_.on_write([this](uint32_t v, uint32_t old, ps_t t) { return write_ctrl(v, old, t); });
  block_.reg("THRESHOLD").on_write([this](uint32_t v, uint32_t, ps_t t) { threshold_.write(t, v); return true; });
  block_.reg("WIDTH").on_write([this](uint32_t v, uint32_t, ps_t t) { width_.write(t, v); return true; });
  block_.reg("HEIGHT").on_write([this](uint32_t v, uint32_t, ps_t t) { height_.write(t, v); return true; });
  block_.reg("STATUS").on_read([this](ps_t t) {
    sync_.catch_up(t);
    return (busy_at(t) ? rm::STATUS_BUSY_MASK : 0u) | errors_;
  });
  block_.reg("ERR_CLEAR").on_write([this](uint32_t v, uint32_t, ps_t) {
    errors_ &= ~v;
    return true;
  });
  block_.reg("FRAME_COUNT").on_read([this](ps_t t) {
    sync_.catch_up(t);
    return uint32_t(frames_done_by(t));
  });
  block_.reg("LAST_CYCLES").on_read([this](ps_t t) {
    const PuFrameRecord* f = last_done(t);
    return f ? uint32_t(f->done_edge - f->start_edge + 1) : 0u;
  });
  block_.reg("LAST_STALLS").on_read([this](ps_t t) {
    const PuFrameRecord* f = last_done(t);
    return f ? uint32_t(f->stall_cycles) : 0u;
  });
  block_.reg("CAPS").set(uint32_t(spec.window) | uint32_t(spec.range) << 8 | uint32_t(spec.id) << 16);

  // The core starts frame n once it is released, seen through a 3-cycle synchronizer (the
  // board's pu::start_gate on release_time()), and samples WIDTH/HEIGHT/THRESHOLD as they were
  // at that instant.
  pu_.set_frame_params([this](uint64_t edge, uint64_t n) {
    const ps_t t = puclk_.edge(edge >= 3 ? edge - 3 : 0);
    const Release& r = releases_.at(size_t(n));
    return PuFifoDriver::FrameParams{r.width, r.height, int(threshold_.at(t))};
  });
  pu_.set_frame_limit(0);
}

bool PuRegs::write_ctrl(uint32_t v, uint32_t old, ps_t t) {
  sync_.catch_up(t);
  const bool cont = v & rm::CTRL_CONTINUOUS_MASK, was = old & rm::CTRL_CONTINUOUS_MASK;
  uint32_t stored = v & rm::CTRL_CONTINUOUS_MASK;  // START reads 0
  if (cont && !was) {
    if (start_checks(t)) continuous_since_ = t;
    else stored = 0;
  } else if (!cont && was) {
    continuous_since_ = mem::kNever;
  }
  if ((v & rm::CTRL_START_MASK) && (cont || was)) {
    errors_ |= rm::STATUS_ERR_START_BUSY_MASK;  // continuous mode releases the frames itself
    log_.warning("pu", "START refused: the processing unit runs in continuous mode");
  } else if ((v & rm::CTRL_START_MASK) && start_checks(t)) {
    release(t);
  }
  ctrl_.set(stored);
  return true;
}

void PuRegs::release(ps_t t) {
  releases_.push_back({t, int(width_.last()), int(height_.last())});
  // The core sees the release through its synchronizer: at the first edge e with
  // t < edge(e - 3). If the PU was already simulated past that edge (it runs with the
  // controller's bursts, docs/firmware.md), the frame starts at its next edge: counted.
  const uint64_t e = puclk_.at_or_after(t + 1) + 3;
  if (pu_.next_edge() > e && !pu_.running()) {
    ++starts_late_;
    log_.debug("board", "PU START at " + std::to_string(double(t) / 1e6) + " us seen " +
                            std::to_string(pu_.next_edge() - e) + " PU cycles late");
  }
}

PuRegs::ps_t PuRegs::release_time(uint32_t n) {
  if (n < releases_.size()) return releases_[n].t;
  if (continuous_since_ != mem::kNever && n == releases_.size()) {
    // The next frame of continuous mode: checked like a START (a port re-enabled with another
    // geometry ends continuous mode with ERR_GEOMETRY).
    if (!geometry_ok()) {
      continuous_since_ = mem::kNever;
      ctrl_.set(0);
      return mem::kNever;
    }
    releases_.push_back({continuous_since_, int(width_.last()), int(height_.last())});
    return continuous_since_;
  }
  return mem::kNever;
}

bool PuRegs::geometry_ok() {
  const uint32_t w = width_.last(), h = height_.last();
  const uint32_t wpl = (w + 3) / 4;
  bool geom = int(w) >= spec_.window && w <= uint32_t(kPuMaxWidth) && int(h) >= spec_.window;
  for (int q : {ports_.left, ports_.right, ports_.disparity}) {
    const auto& g = engine_.config().ports[size_t(q)];
    geom = geom && g.enable && g.words_per_line == wpl && g.lines_per_frame == h;
  }
  if (!geom) {
    errors_ |= rm::STATUS_ERR_GEOMETRY_MASK;
    log_.warning("pu", "frame refused: WIDTH " + std::to_string(w) + " x HEIGHT " + std::to_string(h) +
                           " out of range or not the ports' line geometry");
  }
  return geom;
}

bool PuRegs::start_checks(ps_t t) {
  for (int q : {ports_.left, ports_.right, ports_.disparity})
    if (!engine_.config().ports[size_t(q)].enable) {
      errors_ |= rm::STATUS_ERR_NO_BUFFERS_MASK;
      log_.warning("pu", "START refused: port " + mem::port_name(q) + " has no buffer configured (not enabled)");
      return false;
    }
  if (!geometry_ok()) return false;
  if (busy_at(t)) {
    errors_ |= rm::STATUS_ERR_START_BUSY_MASK;
    log_.warning("pu", "START refused: a frame is running or about to start");
    return false;
  }
  return true;
}

bool PuRegs::busy_at(ps_t t) const {
  return releases_.size() > frames_done_by(t) || continuous_since_ != mem::kNever;
}

uint64_t PuRegs::frames_done_by(ps_t t) const {
  uint64_t n = 0;
  for (const auto& f : pu_.frames())
    if (puclk_.edge(f.done_edge) <= t) ++n;
  return n;
}

const PuFrameRecord* PuRegs::last_done(ps_t t) {
  sync_.catch_up(t);
  const uint64_t n = frames_done_by(t);
  return n ? &pu_.frames()[n - 1] : nullptr;
}

PuRegs::ps_t PuRegs::next_done_possible() const {
  const bool work = pu_.running() || releases_.size() > pu_.frames_started() || continuous_since_ != mem::kNever;
  return work ? puclk_.edge(pu_.next_edge()) : mem::kNever;
}

void PuRegs::firmware_returned() {
  if (continuous_since_ == mem::kNever) return;
  log_.warning("pu", "the firmware returned with the processing unit in continuous mode: no further frames");
  continuous_since_ = mem::kNever;
}

bool PuRegs::quiescent() const {
  return !pu_.running() && releases_.size() <= pu_.frames_done() && continuous_since_ == mem::kNever;
}

}  // namespace stereovp::pu
