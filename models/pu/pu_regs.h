#pragma once
// The processing unit's register block (register map type "pu"): CTRL (START, CONTINUOUS), the
// start checks, THRESHOLD/WIDTH/HEIGHT, STATUS and its error bits, the frame counters and CAPS.
//
// The block owns the PU's frame releases: frame n may start from release_time(n) -- a START, or
// each frame in continuous mode -- with WIDTH/HEIGHT checked against the PU's memory-controller
// ports and latched then. It installs the driver's frame parameters (the latched geometry,
// THRESHOLD as it was at the start edge); the board gives release_time() to the PU's one start
// gate (pu_start_gate.h: a release seen through the core's 3-cycle synchronizer, the same gate as
// without firmware) and to the PU read ports' frame_ready hooks, so the controller fetches a
// frame's input only once it is released.
#include <cstdint>
#include <vector>

#include "bus/block_context.h"
#include "bus/history.h"
#include "bus/register.h"
#include "golden/arch.h"
#include "memctrl/engine.h"
#include "pu/pu_fifo_driver.h"

namespace stereovp::pu {

class PuRegs {
 public:
  using ps_t = timing::ps_t;
  // Memory-controller ports the PU streams through; START checks they are enabled with its geometry.
  struct Ports {
    int left, right, disparity;
  };
  PuRegs(sc_core::sc_module_name name, PuFifoDriver& pu, const mem::Controller& engine, Ports ports,
         const mem::Clock& puclk, const golden::ArchSpec& spec, bus::CatchUp& sync, bus::Logger log = {});

  bus::RegisterBlock& block() { return block_; }
  const bus::RegisterBlock& block() const { return block_; }

  // Earliest time frame n may start (kNever: not released yet). In continuous mode the next
  // frame is released on demand, checked like a START (a failed check ends continuous mode).
  ps_t release_time(std::uint32_t n);
  // Earliest time the PU's done line can fire next (the interrupt controller's predictor).
  ps_t next_done_possible() const;
  // The firmware returned: nobody is left to end continuous mode, so no further frame is
  // released (the frame running still finishes). Logs a warning if it was on.
  void firmware_returned();
  // Every released frame is done and none can be released any more by itself.
  bool quiescent() const;

  std::uint64_t frames_released() const { return releases_.size(); }
  // STARTs the lazily clocked core had already been simulated past (their frame starts one edge later).
  std::uint64_t starts_late() const { return starts_late_; }

 private:
  struct Release {
    ps_t t;
    int width, height;
  };
  bool write_ctrl(std::uint32_t v, std::uint32_t old, ps_t t);
  void release(ps_t t);
  bool start_checks(ps_t t);  // START / CONTINUOUS checks; true if the PU may run
  bool geometry_ok();         // WIDTH/HEIGHT in range and the ports' line geometry; else ERR_GEOMETRY
  std::uint64_t frames_done_by(ps_t t) const;
  const PuFrameRecord* last_done(ps_t t);
  bool busy_at(ps_t t) const;

  bus::RegisterBlock block_;
  bus::Register& ctrl_;
  PuFifoDriver& pu_;
  const mem::Controller& engine_;
  Ports ports_;
  mem::Clock puclk_;
  golden::ArchSpec spec_;
  bus::CatchUp& sync_;
  bus::Logger log_;

  bus::History threshold_, width_, height_;
  std::vector<Release> releases_;
  ps_t continuous_since_ = mem::kNever;
  std::uint32_t errors_ = 0;
  std::uint64_t starts_late_ = 0;
};

}  // namespace stereovp::pu
