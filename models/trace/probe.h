#pragma once
// The trace seam (docs/observability.md): what the memory models report while a trace or waveform
// is being written. A model holds a probe pointer that is null when tracing is off, so the cost
// when off is one predictable branch per burst or per accepted word -- never a virtual call.
// Both controller engines (step, batch) and the FIFO call these same hooks at the same edges; the
// writers (Perfetto JSON, VCD) live behind them and never reach back into the models.
#include <cstdint>
#include <string>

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

// The probes of the slower models (a few calls per frame or per register access), for the
// timeline's camera, PU, VGA and firmware tracks and the waveforms' signals of those blocks.

// A D5M frame: FVAL from start_ps to end_ps; row r's LVAL from edge first_edge + r * row_pixclks
// for width_pixclks PIXCLK periods (pixclk: the camera's clock).
struct CameraFrame {
  std::uint64_t frame = 0;
  ps_t start_ps = 0, end_ps = 0;
  const char* outcome = "undecided";  // then: captured | dropped | skipped | bad_config
  std::uint64_t first_edge = 0, row_pixclks = 0, width_pixclks = 0;
  int rows = 0;
  timing::Clock pixclk;  // the camera's own, as it ran: drift in hz, jitter in its edges
};

class CameraProbe {
 public:
  virtual ~CameraProbe() = default;
  virtual void frame(const CameraFrame& f) = 0;  // at FVAL rising (declared ahead of time)
  // The capture gate's decision for that frame, at its start (FVAL rising).
  virtual void decided(std::uint64_t frame, const char* outcome) = 0;
};

class PuProbe {
 public:
  virtual ~PuProbe() = default;
  // A finished frame: started (start sampled) at start_ps, done at the edge done_ps.
  virtual void frame(std::uint64_t index, ps_t start_ps, ps_t done_ps, std::uint64_t cycles, std::uint64_t stalls) = 0;
  // One stall cycle, [t0, t1) (consecutive ones are one interval).
  virtual void stall(ps_t t0, ps_t t1) = 0;
};

class VgaProbe {
 public:
  virtual ~VgaProbe() = default;
  // A refused read of the VGA's FIFO: the word at (x, y) of frame `frame` shows the underflow colour.
  virtual void underflow(std::uint64_t frame, unsigned x, unsigned y, ps_t t) = 0;
};

// The firmware side: the runner's bus accesses and log lines, the interrupt controller's lines,
// the I2C masters' commands.
class FirmwareProbe {
 public:
  virtual ~FirmwareProbe() = default;
  // A register access issued at t (the firmware's local time); value read or written.
  virtual void bus(ps_t t, std::uint32_t addr, bool write, std::uint32_t value, const std::string& response) = 0;
  virtual void log(ps_t t, int level, const std::string& msg) = 0;
};

class IrqProbe {
 public:
  virtual ~IrqProbe() = default;
  virtual void raised(int line, ps_t t) = 0;             // latched into PENDING at t
  virtual void acked(std::uint32_t lines, ps_t t) = 0;   // ACK write clearing these pending lines
};

class I2cProbe {
 public:
  virtual ~I2cProbe() = default;
  // One byte-controller command on the bus from t0 to t1: START / STOP conditions, a byte written
  // (ack: the slave's) or read (ack: the master's).
  virtual void command(ps_t t0, ps_t t1, bool start, bool stop, bool write, bool read, std::uint8_t byte, bool ack) = 0;
};

}  // namespace stereovp::trace
