#pragma once
// One I2C master's register block (register map type "i2c"): PRESCALE, CTRL, TXR, RXR, CMD and
// STATUS map one to one onto the OpenCores core (i2c_master.h), which keeps the state and the
// timing; reads and writes pass the access time on, so STATUS.TIP and RXR answer for it.
#include "bus/register.h"
#include "i2c/i2c_master.h"

namespace stereovp::i2c {

class I2cRegs {
 public:
  I2cRegs(sc_core::sc_module_name name, I2cMasterCore& core);

  bus::RegisterBlock& block() { return block_; }
  const bus::RegisterBlock& block() const { return block_; }

 private:
  bus::RegisterBlock block_;
  I2cMasterCore& core_;
};

}  // namespace stereovp::i2c
