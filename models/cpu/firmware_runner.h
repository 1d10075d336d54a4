#pragma once
// The CPU side of the board: runs one host-compiled firmware program (a C function built against
// sw/hal/hal.h) in an SC_THREAD and turns its HAL calls into TLM-2.0 b_transport calls on the
// MMIO bus, loosely timed: each access adds the delay the bus annotates to a quantum keeper's
// local time, and the thread yields when the quantum is used up. Firmware computation between
// accesses takes no simulated time; only bus accesses, delays and interrupt waits do.
//
// Temporal decoupling must not hide hardware events from the firmware, nor firmware writes from
// the hardware. So the runner synchronises (waits until SystemC time equals its local time)
//   - before every write (writes have side effects the models must see at their exact time),
//   - before reads of volatile registers (values the hardware changes: status, counters),
//   - in hal_wait_irq before looking at the interrupt status, and at every wake-up.
// Reads of configuration registers (only the firmware changes them) go without a sync.
//
// The other direction: horizon() is the earliest time at which the firmware may access the bus
// next. Models whose decisions depend on registers (the memory controller) never decide beyond
// it, so a firmware write is never "in the past" of a decision already taken (docs/firmware.md).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include "irq/irq_controller.h"

namespace stereovp::cpu {

using ps_t = std::uint64_t;
constexpr ps_t kNever = ~ps_t(0);

class FirmwareRunner : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<FirmwareRunner> socket;

  using Entry = int (*)(void);
  struct Config {
    std::string program;                                      // the scenario's name (messages)
    sc_core::sc_time quantum = sc_core::sc_time(1, sc_core::SC_US);
    std::function<bool(std::uint32_t addr)> volatile_read;    // reads that need a sync first
    std::uint32_t irq_status_addr = 0, timer_addr = 0;        // bus addresses the HAL uses
    std::function<void(int level, const std::string&)> log;   // firmware messages
  };
  FirmwareRunner(sc_core::sc_module_name name, Entry entry, const Config& cfg, irq::IrqController& irq);

  // Earliest simulated time the firmware can next access the bus (kNever once it returned).
  ps_t horizon() const;
  bool finished() const { return finished_; }
  int exit_code() const { return exit_code_; }
  ps_t finish_ps() const { return finish_ps_; }

  struct Stats {
    std::uint64_t reads = 0, writes = 0, bus_errors = 0, syncs = 0, irq_waits = 0, irq_timeouts = 0;
    std::uint64_t errors_logged = 0;
  };
  const Stats& stats() const { return stats_; }

  // The HAL back end (sw/hal/hal_vp.cpp) calls these on the runner whose thread is running.
  static FirmwareRunner* current();
  int read32(std::uint32_t addr, std::uint32_t* value);
  int write32(std::uint32_t addr, std::uint32_t value);
  std::uint32_t wait_irq(std::uint32_t mask, std::uint32_t timeout_us);
  void delay_us(std::uint32_t us);
  std::uint64_t time_us();
  void log(int level, const std::string& msg);

 private:
  void run();
  int transport(tlm::tlm_command cmd, std::uint32_t addr, std::uint32_t* data);
  void sync();
  ps_t local_ps() const;

  Entry entry_;
  Config cfg_;
  irq::IrqController& irq_;
  tlm_utils::tlm_quantumkeeper qk_;
  enum class State { kRunning, kSyncing, kWaitingIrq, kDone } state_ = State::kRunning;
  ps_t resume_ps_ = 0;          // kSyncing: the time the thread resumes
  std::uint32_t wait_mask_ = 0; // kWaitingIrq
  ps_t wait_deadline_ = 0;
  bool finished_ = false;
  int exit_code_ = -1;
  ps_t finish_ps_ = 0;
  Stats stats_;
};

}  // namespace stereovp::cpu
