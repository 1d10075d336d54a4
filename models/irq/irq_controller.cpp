#include "irq/irq_controller.h"

#include <algorithm>

#include "regmap_gen.h"
#include "time/sc_now.h"

namespace stereovp::irq {

using timing::now_ps;

IrqController::IrqController(sc_core::sc_module_name name)
    : sc_module(name), block_("regs", regmap::kType_irq) {
  block_.reg("PENDING").on_read([this](ps_t t) { return pending_at(t); });
  block_.reg("STATUS").on_read([this](ps_t t) { return status_at(t); });
  block_.reg("OVERRUN").on_read([this](ps_t t) {
    apply_until(t);
    return overrun_;
  });
  block_.reg("ENABLE").on_write([this](std::uint32_t v, std::uint32_t, ps_t t) {
    apply_until(t);
    enable_ = v;
    if (pending_ & enable_) event_.notify(sc_core::SC_ZERO_TIME);
    return true;
  });
  block_.reg("ACK").on_write([this](std::uint32_t v, std::uint32_t, ps_t t) {
    apply_until(t);
    if (probe_ && (pending_ & v)) probe_->acked(pending_ & v, t);
    pending_ &= ~v;
    overrun_ &= ~v;
    return true;
  });
}

void IrqController::apply_until(ps_t t) {
  while (!scheduled_.empty() && scheduled_.begin()->first <= t) {
    const int line = scheduled_.begin()->second;
    scheduled_.erase(scheduled_.begin());
    const std::uint32_t bit = 1u << line;
    // A repeat event is an overrun only on an enabled line: the CPU was meant to handle it.
    if ((pending_ & bit) && (enable_ & bit)) {
      overrun_ |= bit;
      ++stats_.overruns[static_cast<std::size_t>(line)];
    }
    pending_ |= bit;
  }
}

void IrqController::raise(int line, ps_t t) {
  ++stats_.raised.at(static_cast<std::size_t>(line));
  if (probe_) probe_->raised(line, t);
  scheduled_.emplace(t, line);
  const ps_t now = now_ps();
  if (t > now) event_.notify(timing::sc_ps(t - now));
  else event_.notify(sc_core::SC_ZERO_TIME);
}

std::uint32_t IrqController::pending_at(ps_t t) {
  apply_until(t);
  return pending_;
}

ps_t IrqController::earliest_possible(std::uint32_t mask) const {
  ps_t e = kNever;
  for (const auto& [t, line] : scheduled_)
    if (mask & (1u << line)) {
      e = t;
      break;
    }
  for (int l = 0; l < kLines; ++l) {
    if (!(mask & (1u << l))) continue;
    e = std::min(e, predict_[static_cast<std::size_t>(l)] ? predict_[static_cast<std::size_t>(l)]() : ps_t(0));
  }
  return e;
}

}  // namespace stereovp::irq
