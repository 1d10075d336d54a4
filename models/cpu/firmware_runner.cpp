#include "cpu/firmware_runner.h"
#include "cpu/firmware_guard.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "golden/errors.h"
#include "time/sc_now.h"

namespace stereovp::cpu {

using timing::now_ps;
using timing::sc_ps;

namespace {
FirmwareRunner* g_current = nullptr;
}  // namespace

FirmwareRunner::FirmwareRunner(sc_core::sc_module_name name, Entry entry, const Config& cfg, irq::IrqController& irq)
    : sc_module(name), socket("socket"), entry_(entry), cfg_(cfg), irq_(irq), wd_on_(cfg.watchdog_s > 0) {
  tlm_utils::tlm_quantumkeeper::set_global_quantum(cfg_.quantum);
  qk_.reset();
  SC_HAS_PROCESS(FirmwareRunner);
  SC_THREAD(run);
}

FirmwareRunner::~FirmwareRunner() { stop_watchdog(); }

void FirmwareRunner::stop_watchdog() {
  if (!watchdog_.joinable()) return;
  {
    std::lock_guard<std::mutex> lk(wd_mutex_);
    wd_stop_ = true;
  }
  wd_cv_.notify_all();
  watchdog_.join();
}

void FirmwareRunner::hal_enter() {
  FirmwareGuard::enter_hal();
  if (!wd_on_) return;
  std::lock_guard<std::mutex> lk(wd_mutex_);
  if (wd_depth_++ == 0) wd_code_ += WdClock::now() - wd_left_;
}

void FirmwareRunner::hal_leave(bool progress) {
  if (wd_on_) {
    std::lock_guard<std::mutex> lk(wd_mutex_);
    if (progress) wd_code_ = WdClock::duration::zero();
    if (--wd_depth_ == 0) wd_left_ = WdClock::now();
  }
  FirmwareGuard::leave_hal();  // last: from here on a fault is the firmware's again
}

void FirmwareRunner::watchdog_loop() {
  const auto limit = std::chrono::duration_cast<WdClock::duration>(std::chrono::duration<double>(cfg_.watchdog_s));
  const auto poll = std::min<WdClock::duration>(limit / 4, std::chrono::milliseconds(250));
  std::unique_lock<std::mutex> lk(wd_mutex_);
  while (!wd_cv_.wait_for(lk, poll, [this] { return wd_stop_; })) {
    // Firmware code since the last progress; a HAL call still running (the rest of the board
    // simulating inside hal_wait_irq, say) adds nothing.
    const WdClock::duration code = wd_code_ + (wd_depth_ == 0 ? WdClock::now() - wd_left_ : WdClock::duration::zero());
    if (code < limit) continue;
    // The simulation thread is stuck in host code and cannot be unwound: report and leave.
    std::fprintf(stderr,
                 "stereovp: error: firmware %s ran %.1f s of wall time in its own code without a HAL call "
                 "that moves its time on (a loop that never reads a register, waits or delays?); stopped "
                 "(firmware.watchdog_s = %g)\n",
                 cfg_.program.c_str(), std::chrono::duration<double>(code).count(), cfg_.watchdog_s);
    std::fflush(stderr);
    std::_Exit(kWatchdogExitStatus);
  }
}

FirmwareRunner* FirmwareRunner::current() { return g_current; }

ps_t FirmwareRunner::local_ps() const { return static_cast<ps_t>(qk_.get_current_time().value()); }

ps_t FirmwareRunner::horizon() const {
  switch (state_) {
    case State::kRunning: return local_ps();
    case State::kSyncing: return resume_ps_;
    case State::kWaitingIrq:
      // It resumes its bus accesses when a line of its mask is set, at its deadline at the
      // latest, and never before now (other events wake the thread but cause no access).
      return std::max(now_ps(), std::min(wait_deadline_, irq_.earliest_possible(wait_mask_ & irq_.enable())));
    case State::kDone: return kNever;
  }
  return 0;
}

void FirmwareRunner::run() {
  run_keeping_input_errors([this] { run_body(); });
}

void FirmwareRunner::run_body() {
  g_current = this;
  log(1, "firmware " + cfg_.program + " starts");
  {
    // Firmware code runs from here until entry_ returns or throws (a model error under a HAL
    // call): the watchdog watches exactly that span.
    struct FirmwareCode {
      FirmwareRunner& r;
      explicit FirmwareCode(FirmwareRunner& runner) : r(runner) {
        if (!r.wd_on_) return;
        {
          std::lock_guard<std::mutex> lk(r.wd_mutex_);
          r.wd_depth_ = 0;
          r.wd_left_ = WdClock::now();
          r.wd_code_ = WdClock::duration::zero();
        }
        FirmwareRunner* runner_ptr = &r;  // not this: the firmware's stack may never unwind
        r.watchdog_ = std::thread([runner_ptr] { runner_ptr->watchdog_loop(); });
      }
      ~FirmwareCode() {
        if (!r.wd_on_) return;
        {
          std::lock_guard<std::mutex> lk(r.wd_mutex_);
          r.wd_depth_ = 1;
        }
        r.stop_watchdog();
      }
    } code(*this);
    // A fault in the firmware's own code ends the firmware there: the board stops at that time.
    FirmwareCrash crash;
    if (!FirmwareGuard::run(entry_, &exit_code_, &crash)) {
      crash_ = crash.describe();
      finish_ps_ = local_ps();
      state_ = State::kDone;
      log(3, "firmware " + cfg_.program + " crashed: " + crash_);
      g_current = nullptr;
      sc_core::sc_stop();
      return;
    }
  }
  sync();
  finish_ps_ = now_ps();
  finished_ = true;
  state_ = State::kDone;
  log(exit_code_ == 0 ? 1 : 3, "firmware " + cfg_.program + " returned " + std::to_string(exit_code_));
  g_current = nullptr;
}

void FirmwareRunner::sync() {
  ++stats_.syncs;
  resume_ps_ = local_ps();
  state_ = State::kSyncing;
  qk_.sync();  // waits the local offset, then the local time is SystemC time
  state_ = State::kRunning;
}

int FirmwareRunner::transport(tlm::tlm_command cmd, std::uint32_t addr, std::uint32_t* data) {
  tlm::tlm_generic_payload gp;
  gp.set_command(cmd);
  gp.set_address(addr);
  gp.set_data_ptr(reinterpret_cast<unsigned char*>(data));
  gp.set_data_length(4);
  gp.set_streaming_width(4);
  gp.set_byte_enable_ptr(nullptr);
  gp.set_dmi_allowed(false);
  gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  sc_core::sc_time delay = qk_.get_local_time();
  const ps_t issued = probe_ ? local_ps() : 0;
  socket->b_transport(gp, delay);
  if (probe_) probe_->bus(issued, addr, cmd == tlm::TLM_WRITE_COMMAND, *data, gp.get_response_string());
  qk_.set(delay);
  if (qk_.need_sync()) sync();
  if (gp.is_response_error()) {
    ++stats_.bus_errors;
    char buf[96];
    std::snprintf(buf, sizeof buf, "bus error (%s) on %s of 0x%05X", gp.get_response_string().c_str(),
                  cmd == tlm::TLM_READ_COMMAND ? "read" : "write", static_cast<unsigned>(addr));
    log(0, buf);
    return -1;
  }
  return 0;
}

int FirmwareRunner::read32(std::uint32_t addr, std::uint32_t* value) {
  const HalCall hal(*this);
  ++stats_.reads;
  if (cfg_.volatile_read && cfg_.volatile_read(addr)) sync();
  std::uint32_t v = 0;
  const int s = transport(tlm::TLM_READ_COMMAND, addr, &v);
  if (s == 0 && value) *value = v;
  return s;
}

int FirmwareRunner::write32(std::uint32_t addr, std::uint32_t value) {
  const HalCall hal(*this);
  ++stats_.writes;
  sync();
  return transport(tlm::TLM_WRITE_COMMAND, addr, &value);
}

std::uint32_t FirmwareRunner::wait_irq(std::uint32_t mask, std::uint32_t timeout_us) {
  const HalCall hal(*this);
  ++stats_.irq_waits;
  sync();
  const ps_t deadline = now_ps() + ps_t(timeout_us) * 1000000;
  for (;;) {
    std::uint32_t st = 0;
    if (transport(tlm::TLM_READ_COMMAND, cfg_.irq_status_addr, &st) != 0) return 0;
    sync();
    if (st & mask) return st & mask;
    if (now_ps() >= deadline) {
      ++stats_.irq_timeouts;
      return 0;
    }
    // Sleep without bus traffic until a line of the mask is set or the deadline. The interrupt
    // controller is asked directly first: an event latched since the status read, or raised
    // late for a time already past while this thread was synchronising, notified nobody.
    wait_mask_ = mask;
    wait_deadline_ = deadline;
    for (ps_t now = now_ps(); now < deadline && !(irq_.status_at(now) & mask); now = now_ps()) {
      state_ = State::kWaitingIrq;
      // Wake at the next scheduled event as well: sc_event drops a later notification while an
      // earlier one is pending, so the event alone can miss it.
      const ps_t wake = std::min(deadline, irq_.next_event_after(now));
      wait(sc_ps(wake - now), irq_.event());
      state_ = State::kRunning;
      qk_.reset();
    }
  }
}

void FirmwareRunner::delay_us(std::uint32_t us) {
  const HalCall hal(*this);
  qk_.inc(sc_ps(ps_t(us) * 1000000));
  if (qk_.need_sync()) sync();
}

std::uint64_t FirmwareRunner::time_us() {
  const HalCall hal(*this);
  return local_ps() / 1000000;
}

void FirmwareRunner::log(int level, const std::string& msg) {
  const HalCall hal(*this);
  if (level >= 3) ++stats_.errors_logged;
  char t[32];
  std::snprintf(t, sizeof t, "[%.3f us] ", static_cast<double>(local_ps()) / 1e6);
  if (cfg_.log) cfg_.log(level, t + msg);
  if (probe_) probe_->log(local_ps(), level, msg);
}

}  // namespace stereovp::cpu
