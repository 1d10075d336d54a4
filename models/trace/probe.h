#pragma once
// The trace seam (docs/observability.md): what the memory models report while a trace or waveform
// is being written. A model holds a probe pointer that is null when tracing is off, so the cost
// when off is one predictable branch per burst or per accepted word -- never a virtual call.
// Both controller engines (step, batch) and the FIFO call these same hooks at the same edges; the
// writers (Perfetto JSON, VCD) live behind them and never reach back into the models.
#include <cstdint>

#include "time/time.h"

namespace stereovp::trace {

using timing::ps_t;

// One async FIFO. Each side's calls come in that side's own time order; the two sides may arrive
// interleaved out of global time order (the lazy evaluation runs one side ahead of the other), so
// a writer merges the two streams by time before it draws the occupancy.
class FifoProbe {
 public:
  enum Side { kWrite = 0, kRead = 1 };
  virtual ~FifoProbe() = default;
  // An accepted write (occupancy + 1) or read (occupancy - 1) at the edge at time t.
  virtual void accepted(Side side, ps_t t) = 0;
  // A refused access of a rigid side that loses its word: overflow (write) or underflow (read).
  virtual void lost(Side side, ps_t t) = 0;
};

// One burst of the multi-port memory controller, from its first to its last cycle.
struct BurstInfo {
  int port = -1;
  std::uint64_t start_cycle = 0;  // controller cycle of the first burst cycle (BurstRecord's)
  std::uint64_t cycles = 0;       // BurstRecord::cycles()
  std::uint32_t words = 0;
  std::uint32_t late = 0;
  ps_t first_ps = 0, last_ps = 0;  // times of the first and the last burst cycle
  std::uint32_t first_addr = 0;    // word address of the first access
  std::uint32_t frame = 0;         // the port's frame number at the first word
};

class ControllerProbe {
 public:
  virtual ~ControllerProbe() = default;
  virtual void burst(const BurstInfo& b) = 0;
  // Visits of `port` that found no work, `n` more of them (counted, not drawn).
  virtual void idle_visits(int port, std::uint64_t n) = 0;
};

}  // namespace stereovp::trace
