#pragma once
// The memory controller's register block (register map type "memctrl"): CTRL (arbitration
// policy), the sticky loss flags ERR_STATUS/ERR_CLEAR with their interrupt, the cycle counters,
// and per port BASE / WORDS_PER_LINE / STRIDE / LINES / CTRL (enable) / WORDS / FRAMES /
// HIGH_WATER.
//
// BASE is sampled by the hardware at each frame start of the port's address generator, so it
// keeps its write history and base_at(port, t) answers for the frame's instant; base_hooks()
// gives the controller a port's base_of_frame hook from it. Enabling a port latches its line
// geometry into the controller (refused when it is empty or leaves the SSRAM). Ports the
// controller comes out of reset with enabled (the VGA's R2) show that state in their registers.
#include <array>
#include <cstdint>

#include "bus/block_context.h"
#include "bus/history.h"
#include "bus/register.h"
#include "memctrl/engine.h"

namespace stereovp::mem {

class MemCtrlRegs {
 public:
  // error_irq: the memory-controller error line (a FIFO lost a word).
  MemCtrlRegs(sc_core::sc_module_name name, Controller& engine, const std::array<AsyncFifo*, kPorts>& fifos,
              bus::CatchUp& sync, bus::IrqOut error_irq, bus::Logger log = {});

  bus::RegisterBlock& block() { return block_; }
  const bus::RegisterBlock& block() const { return block_; }

  // Notices FIFO losses since the last call: sets their ERR_STATUS bits and raises the error
  // line at max(the loss's time, now). Called before every controller step and on ERR_* access.
  void poll_losses();
  // A port's BASE register as it was at time t, and at the controller's decision time.
  std::uint32_t base_at(int port, ps_t t) const { return base_[size_t(port)].at(t); }
  std::uint32_t base_now(int port) const { return base_at(port, ctrl_time()); }
  // Hooks whose base_of_frame is the port's BASE at the controller's decision time (the
  // frame's first word is decided then); the caller may add the other hooks before set_hooks.
  PortHooks base_hooks(int port) const;

 private:
  ps_t ctrl_time() const { return engine_.config().clk.edge(engine_.cycle()); }
  void bind_port(int q);
  bool write_port_ctrl(int q, std::uint32_t v, std::uint32_t old, ps_t t);

  bus::RegisterBlock block_;
  Controller& engine_;
  std::array<AsyncFifo*, kPorts> fifos_;
  bus::CatchUp& sync_;
  bus::IrqOut error_irq_;
  bus::Logger log_;
  std::array<bus::History, kPorts> base_;
  std::array<std::uint64_t, kPorts> seen_loss_{};
  std::uint32_t err_sticky_ = 0;
};

}  // namespace stereovp::mem
