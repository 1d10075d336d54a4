#pragma once
// The processing unit's start gate (PuFifoDriver::set_start_gate): the core samples a frame's
// release through a 3-flop synchronizer, like the FIFO flags, so frame n starts at the first idle
// PU edge e whose synchronized view -- edge e - 3 -- lies after the release. Both ways of
// releasing a frame use it: the board's direct configuration (both input frames complete in the
// SSRAM) and the firmware's START / continuous mode (pu_regs.h).
#include <cstdint>
#include <functional>

#include "fifo/clock.h"

namespace stereovp::pu {

// released(n): the time from which frame n may start, kNever while it is not released.
inline std::function<bool(std::uint64_t edge, std::uint64_t frame)> start_gate(
    const mem::Clock& puclk, std::function<mem::ps_t(std::uint64_t frame)> released) {
  return [edges = mem::EdgeCalc(puclk), released = std::move(released)](std::uint64_t edge, std::uint64_t n) {
    if (edge < 3) return false;
    const mem::ps_t seen = edges.edge(edge - 3);
    const mem::ps_t r = released(n);
    return r != mem::kNever && r < seen;
  };
}

}  // namespace stereovp::pu
