#include "i2c/d5m_i2c_slave.h"

#include <stdexcept>

namespace stereovp::i2c {

D5mI2cSlave::D5mI2cSlave(camera::D5mRegisters& regs, uint8_t address7)
    : regs_(regs), address7_(address7) {
  if (address7 > 0x7F) throw std::invalid_argument("D5mI2cSlave: address must be 7-bit");
}

void D5mI2cSlave::start() { phase_ = Phase::Address; }

bool D5mI2cSlave::address(uint8_t byte) {
  if (phase_ != Phase::Address || (byte >> 1) != address7_) {
    phase_ = Phase::Idle;
    return false;
  }
  phase_ = (byte & 1) ? Phase::ReadMsb : Phase::RegAddress;
  return true;
}

bool D5mI2cSlave::write_byte(uint8_t byte) {
  switch (phase_) {
    case Phase::RegAddress:
      pointer_ = byte;
      phase_ = Phase::WriteMsb;
      return true;
    case Phase::WriteMsb:
      msb_ = byte;
      phase_ = Phase::WriteLsb;
      return true;
    case Phase::WriteLsb: {
      const bool ok = regs_.write(pointer_, uint16_t(msb_ << 8 | byte));
      if (ok) {
        ++counters_.writes;
      } else {
        ++counters_.unimplemented_writes;
        ++counters_.nacks;
      }
      ++pointer_;
      phase_ = Phase::WriteMsb;
      return ok;
    }
    case Phase::ReadMsb:
    case Phase::ReadLsb:
    case Phase::ReadDone:
      // Addressed for read: the sensor is transmitting and does not acknowledge master bytes.
      ++counters_.nacks;
      return false;
    case Phase::Idle:
    case Phase::Address:
      return false;  // not addressed (the bus only calls addressed slaves; kept for safety)
  }
  return false;
}

uint8_t D5mI2cSlave::read_byte() {
  switch (phase_) {
    case Phase::ReadMsb: {
      const auto v = regs_.read(pointer_);
      if (!v) ++counters_.unimplemented_reads;
      word_ = v.value_or(0x0000);
      ++counters_.reads;
      phase_ = Phase::ReadLsb;
      return uint8_t(word_ >> 8);
    }
    case Phase::ReadLsb:
      ++pointer_;  // the word is complete: the next MSB comes from the next register
      phase_ = Phase::ReadMsb;
      return uint8_t(word_ & 0xFF);
    default:
      return 0xFF;  // not transmitting: SDA released, the pull-up reads 1s
  }
}

void D5mI2cSlave::master_ack(bool ack) {
  const bool reading = phase_ == Phase::ReadMsb || phase_ == Phase::ReadLsb;
  if (reading && !ack) phase_ = Phase::ReadDone;
}

void D5mI2cSlave::stop() { phase_ = Phase::Idle; }

}  // namespace stereovp::i2c
