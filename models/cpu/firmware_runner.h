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
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include "irq/irq_controller.h"
#include "time/time.h"
#include "trace/probe.h"

namespace stereovp::cpu {

using timing::kNever;
using timing::ps_t;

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
    // Host code between two HAL calls cannot be preempted: a loop that never calls the HAL would
    // hang the process before any simulated-time limit. After this much wall time spent in
    // firmware code without a HAL call the process prints a message and exits with
    // kWatchdogExitStatus (0 = off). Time inside HAL calls (the simulation running) never counts.
    double watchdog_s = 0;
  };
  static constexpr int kWatchdogExitStatus = 5;  // the status of a failed firmware run (docs/firmware.md)
  FirmwareRunner(sc_core::sc_module_name name, Entry entry, const Config& cfg, irq::IrqController& irq);
  ~FirmwareRunner() override;

  // Earliest simulated time the firmware can next access the bus (kNever once it returned).
  ps_t horizon() const;
  bool finished() const { return finished_; }
  int exit_code() const { return exit_code_; }
  ps_t finish_ps() const { return finish_ps_; }
  // Empty unless the firmware's own code faulted (cpu/firmware_guard.h): then what it was, e.g.
  // "SIGSEGV (invalid memory access at 0x0)"; the runner stopped the simulation at that time.
  const std::string& crash() const { return crash_; }

  struct Stats {
    std::uint64_t reads = 0, writes = 0, bus_errors = 0, syncs = 0, irq_waits = 0, irq_timeouts = 0;
    std::uint64_t errors_logged = 0;
  };
  const Stats& stats() const { return stats_; }
  // Trace (docs/observability.md): bus accesses and log lines are reported; null = off.
  void set_probe(trace::FirmwareProbe* p) { probe_ = p; }

  // The HAL back end (sw/hal/hal_vp.cpp) calls these on the runner whose thread is running.
  static FirmwareRunner* current();
  int read32(std::uint32_t addr, std::uint32_t* value);
  int write32(std::uint32_t addr, std::uint32_t value);
  std::uint32_t wait_irq(std::uint32_t mask, std::uint32_t timeout_us);
  void delay_us(std::uint32_t us);
  std::uint64_t time_us();
  void log(int level, const std::string& msg);

 private:
  void run();  // the SC_THREAD: run_body() keeping an InputError (golden/errors.h)
  void run_body();
  void watchdog_loop();
  void stop_watchdog();
  // Marks the span of a HAL call (nested ones too: log() from run()); the watchdog counts only
  // wall time at depth 0, i.e. in firmware code. Only a call after which the firmware's time has
  // moved on counts as progress: a loop of hal_time_us(), hal_log() or hal_delay_us(0) never ends
  // either.
  struct HalCall {
    explicit HalCall(FirmwareRunner& r) : r_(r), start_ps_(r.local_ps()) { r_.hal_enter(); }
    ~HalCall() { r_.hal_leave(r_.local_ps() != start_ps_); }
    FirmwareRunner& r_;
    ps_t start_ps_;
  };
  void hal_enter();
  void hal_leave(bool progress);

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
  std::string crash_;
  Stats stats_;
  // Watchdog state, shared with its thread under wd_mutex_: wall time spent in firmware code since
  // the last HAL call that made progress (wd_code_, complete up to wd_left_; while wd_depth_ == 0
  // the stretch since wd_left_ adds to it). wd_depth_ is 0 only while firmware code runs.
  using WdClock = std::chrono::steady_clock;
  const bool wd_on_;
  int wd_depth_ = 1;
  WdClock::time_point wd_left_{};
  WdClock::duration wd_code_{};
  std::mutex wd_mutex_;
  std::condition_variable wd_cv_;
  bool wd_stop_ = false;
  std::thread watchdog_;
  trace::FirmwareProbe* probe_ = nullptr;
};

}  // namespace stereovp::cpu
