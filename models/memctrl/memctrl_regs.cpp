// The memory controller's register block (memctrl_regs.h, docs/firmware.md).
#include "memctrl/memctrl_regs.h"

#include <algorithm>
#include <string>

#include "regmap_gen.h"
#include "sram/sram_array.h"
#include "time/sc_now.h"

namespace stereovp::mem {

namespace rm = regmap::memctrl;

namespace {

uint32_t policy_code(Policy p) { return p == Policy::kSelfInitiating ? 0 : p == Policy::kRequest ? 1 : 2; }

uint64_t frame_end(uint32_t base, const AddrGenConfig& g) {
  return uint64_t(base) + uint64_t(g.lines_per_frame ? g.lines_per_frame - 1 : 0) * g.line_stride + g.words_per_line;
}

}  // namespace

MemCtrlRegs::MemCtrlRegs(sc_core::sc_module_name name, Controller& engine, const std::array<AsyncFifo*, kPorts>& fifos,
                         bus::CatchUp& sync, bus::IrqOut error_irq, bus::Logger log)
    : block_(name, regmap::kType_memctrl), engine_(engine), fifos_(fifos), sync_(sync),
      error_irq_(std::move(error_irq)), log_(std::move(log)) {
  block_.reg("CTRL").set(policy_code(engine.config().policy));
  block_.reg("CTRL").on_write([this](uint32_t v, uint32_t, ps_t t) {
    const uint32_t pol = (v & rm::CTRL_POLICY_MASK) >> bus::Register::shift(rm::CTRL_POLICY_MASK);
    if (pol > 2) return false;
    sync_.catch_up(t);
    engine_.set_policy(pol == 0 ? Policy::kSelfInitiating : pol == 1 ? Policy::kRequest : Policy::kFixedPriority);
    return true;
  });
  block_.reg("ERR_STATUS").on_read([this](ps_t t) {
    sync_.catch_up(t);
    poll_losses();
    return err_sticky_;
  });
  block_.reg("ERR_CLEAR").on_write([this](uint32_t v, uint32_t, ps_t t) {
    sync_.catch_up(t);
    poll_losses();
    err_sticky_ &= ~v;
    return true;
  });
  block_.reg("CYCLES").on_read([this](ps_t t) {
    sync_.catch_up(t);
    return uint32_t(engine_.cycle());
  });
  block_.reg("BUSY_CYCLES").on_read([this](ps_t t) {
    sync_.catch_up(t);
    return uint32_t(engine_.busy_cycles());
  });
  for (int q = 0; q < kPorts; ++q) bind_port(q);
}

void MemCtrlRegs::bind_port(int q) {
  const std::string n = "PORT" + std::to_string(q) + "_";
  // A port enabled out of reset (R2, the VGA) shows its power-up geometry.
  const AddrGenConfig& power_up = engine_.config().ports[size_t(q)];
  if (power_up.enable) {
    block_.reg(n + "BASE").set(power_up.base);
    base_[size_t(q)] = bus::History(power_up.base);
    block_.reg(n + "WORDS_PER_LINE").set(power_up.words_per_line);
    block_.reg(n + "STRIDE").set(power_up.line_stride);
    block_.reg(n + "LINES").set(power_up.lines_per_frame);
    block_.reg(n + "CTRL").set(rm::PORT_CTRL_ENABLE_MASK);
  }
  block_.reg(n + "BASE").on_write([this, q](uint32_t v, uint32_t, ps_t t) {
    // An enabled port's next frame must stay inside the SSRAM with its latched geometry.
    const auto& g = engine_.config().ports[size_t(q)];
    if (g.enable && frame_end(v, g) > SramArray::kWords) {
      log_.warning("memctrl", "port " + port_name(q) + " BASE " + std::to_string(v) +
                                  " refused: its frame would leave the SSRAM");
      return false;
    }
    base_[size_t(q)].write(t, v);
    return true;
  });
  block_.reg(n + "CTRL").on_write([this, q](uint32_t v, uint32_t old, ps_t t) { return write_port_ctrl(q, v, old, t); });
  block_.reg(n + "WORDS").on_read([this, q](ps_t t) {
    sync_.catch_up(t);
    return uint32_t(engine_.port_stats()[size_t(q)].words);
  });
  block_.reg(n + "FRAMES").on_read([this, q](ps_t t) {
    sync_.catch_up(t);
    return engine_.addr_gen(q).frame();
  });
  block_.reg(n + "HIGH_WATER").on_read([this, q](ps_t t) {
    sync_.catch_up(t);
    AsyncFifo* f = fifos_[size_t(q)];
    return f ? uint32_t(f->stats().high_water) : 0u;
  });
}

bool MemCtrlRegs::write_port_ctrl(int q, uint32_t v, uint32_t old, ps_t t) {
  const bool en = v & rm::PORT_CTRL_ENABLE_MASK, was = old & rm::PORT_CTRL_ENABLE_MASK;
  if (en == was) return true;
  sync_.catch_up(t);
  if (!en) {
    engine_.disable_port(q);
    return true;
  }
  const std::string n = "PORT" + std::to_string(q) + "_";
  AddrGenConfig g;
  g.base = base_[size_t(q)].at(t);
  g.words_per_line = block_.reg(n + "WORDS_PER_LINE").value();
  g.line_stride = block_.reg(n + "STRIDE").value();
  g.lines_per_frame = block_.reg(n + "LINES").value();
  if (g.words_per_line == 0 || g.lines_per_frame == 0 || g.line_stride < g.words_per_line ||
      frame_end(g.base, g) > SramArray::kWords) {
    log_.warning("memctrl", "port " + port_name(q) + " enable refused: geometry (words/line " +
                                std::to_string(g.words_per_line) + ", stride " + std::to_string(g.line_stride) +
                                ", lines " + std::to_string(g.lines_per_frame) + ", base " + std::to_string(g.base) +
                                ") is empty or leaves the SSRAM");
    return false;
  }
  engine_.enable_port(q, g);
  return true;
}

void MemCtrlRegs::poll_losses() {
  for (int q = 0; q < kPorts; ++q) {
    AsyncFifo* f = fifos_[size_t(q)];
    if (!f) continue;
    const auto& st = f->stats();
    const bool rd = is_read_port(q);
    const LossCounter& lc = rd ? st.underflow : st.overflow;
    if (lc.count > seen_loss_[size_t(q)]) {
      seen_loss_[size_t(q)] = lc.count;
      err_sticky_ |= rd ? rm::ERR_STATUS_UNDERFLOW_MASK & (1u << (12 + q - 4)) : rm::ERR_STATUS_OVERFLOW_MASK & (1u << q);
      if (error_irq_) error_irq_(std::max(lc.last_ps, timing::now_ps()));
    }
  }
}

PortHooks MemCtrlRegs::base_hooks(int port) const {
  PortHooks h;
  h.base_of_frame = [this, port](uint32_t) { return base_now(port); };
  return h;
}

}  // namespace stereovp::mem
