#pragma once
// Interrupt controller (register map block "irq"). Sources raise a line at an exact simulated
// time, which may lie ahead of SystemC time (models that run ahead, e.g. the processing unit
// finding its done edge, or a camera knowing when its frame will end) or slightly behind it. The
// event is latched into PENDING at that time: a register read at time t sees exactly the events
// raised for times <= t. An event on a line still pending sets the line's OVERRUN bit.
//
// For temporal decoupling the controller also answers "when could this set of lines fire next?"
// from per-line predictors (bus/firmware_runner.h uses it to tell the rest of the board how far
// the firmware is certainly idle).
#include <array>
#include <cstdint>
#include <functional>
#include <map>

#include <systemc>

#include "bus/register.h"
#include "time/time.h"
#include "trace/probe.h"

namespace stereovp::irq {

using timing::kNever;
using timing::ps_t;
constexpr int kLines = 32;

class IrqController : public sc_core::sc_module {
 public:
  explicit IrqController(sc_core::sc_module_name name);

  bus::RegisterBlock& block() { return block_; }
  const bus::RegisterBlock& block() const { return block_; }

  // Line `line` fires at time t (any order of t across calls).
  void raise(int line, ps_t t);
  // Earliest time line `line` can fire next, given what the board knows now (kNever: it cannot
  // fire until something else happens first, 0: at any time). Lines without a predictor: any time.
  void set_predictor(int line, std::function<ps_t()> f) { predict_.at(static_cast<std::size_t>(line)) = std::move(f); }
  ps_t earliest_possible(std::uint32_t mask) const;

  std::uint32_t pending_at(ps_t t);
  std::uint32_t status_at(ps_t t) { return pending_at(t) & enable_; }
  std::uint32_t enable() const { return enable_; }
  // Time of the first scheduled event after t (kNever if none). An sc_event keeps only its
  // earliest pending notification, so a waiter must also wake at this time itself.
  ps_t next_event_after(ps_t t) const {
    auto it = scheduled_.upper_bound(t);
    return it == scheduled_.end() ? kNever : it->first;
  }
  // Notified at the time of each latched event (the CPU's wake-up).
  const sc_core::sc_event& event() const { return event_; }

  struct Stats {
    std::array<std::uint64_t, kLines> raised{}, overruns{};
  };
  const Stats& stats() const { return stats_; }
  // Trace (docs/observability.md): raised and acknowledged lines are reported; null = off.
  void set_probe(trace::IrqProbe* p) { probe_ = p; }

 private:
  void apply_until(ps_t t);

  bus::RegisterBlock block_;
  std::multimap<ps_t, int> scheduled_;
  std::uint32_t pending_ = 0, overrun_ = 0, enable_ = 0;
  std::array<std::function<ps_t()>, kLines> predict_{};
  sc_core::sc_event event_;
  Stats stats_;
  trace::IrqProbe* probe_ = nullptr;
};

}  // namespace stereovp::irq
