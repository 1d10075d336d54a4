// One I2C master's register block (i2c_regs.h).
#include "i2c/i2c_regs.h"

namespace stereovp::i2c {

I2cRegs::I2cRegs(sc_core::sc_module_name name, I2cMasterCore& core)
    : block_(name, regmap::kType_i2c), core_(core) {
  using bus::ps_t;
  block_.reg("PRESCALE").on_write([this](uint32_t v, uint32_t, ps_t t) { core_.write_prescale(v, t); return true; });
  block_.reg("PRESCALE").on_read([this](ps_t) { return core_.read_prescale(); });
  block_.reg("CTRL").on_write([this](uint32_t v, uint32_t, ps_t t) { core_.write_ctrl(v, t); return true; });
  block_.reg("CTRL").on_read([this](ps_t) { return core_.read_ctrl(); });
  block_.reg("TXR").on_write([this](uint32_t v, uint32_t, ps_t t) { core_.write_txr(v, t); return true; });
  block_.reg("RXR").on_read([this](ps_t t) { return core_.read_rxr(t); });
  block_.reg("CMD").on_write([this](uint32_t v, uint32_t, ps_t t) { core_.write_cmd(v, t); return true; });
  block_.reg("STATUS").on_read([this](ps_t t) { return core_.read_status(t); });
}

}  // namespace stereovp::i2c
