#pragma once
// The processing unit as a SystemC module: the PU (Verilated RTL or model core) on its three
// FIFOs, clocked at its own frequency by cycle counting in pu::PuFifoDriver. The FIFOs clock it
// on demand, whenever the memory controller needs its accesses; the module's one SC_THREAD only
// keeps it moving between such demands (every `period`, many cycles per wait) and turns finished
// frames into a SystemC event at the simulated instant the core raised `done` -- the frame-done
// interrupt line of the board. No event per cycle, no pin wiring.
#include <cstdint>
#include <memory>

#include <systemc>

#include "pu/pu_fifo_driver.h"

namespace stereovp::pu {

class PuModule : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(PuModule);
  PuModule(sc_core::sc_module_name name, const PuFifoDriver::Config& cfg, mem::AsyncFifo* left,
           mem::AsyncFifo* right, mem::AsyncFifo* out, sc_core::sc_time period = sc_core::sc_time(100, sc_core::SC_US));

  PuFifoDriver& driver() { return driver_; }
  // Notified at the simulated time of each frame's done (the core's sticky done rising).
  const sc_core::sc_event& frame_done_event() const { return frame_done_; }
  // Extra per-frame observer (called in the PU's time order, possibly ahead of SystemC time).
  void on_frame_done(std::function<void(const PuFrameRecord&)> f) { observer_ = std::move(f); }

 private:
  void run();  // the SC_THREAD: run_body() keeping an InputError (golden/errors.h)
  void run_body();
  PuFifoDriver driver_;
  sc_core::sc_time period_;
  sc_core::sc_event frame_done_;
  std::function<void(const PuFrameRecord&)> observer_;
};

}  // namespace stereovp::pu
