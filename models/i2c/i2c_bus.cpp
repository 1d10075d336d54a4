#include "i2c/i2c_bus.h"

#include <stdexcept>

namespace stereovp::i2c {

void I2cBus::attach(I2cSlave* slave) {
  if (slave == nullptr) throw std::invalid_argument("I2cBus::attach: null slave");
  slaves_.push_back(slave);
}

void I2cBus::start() {
  ++counters_.starts;
  in_transfer_ = true;
  expect_address_ = true;
  addressed_.clear();  // a repeated START re-addresses: the old selection ends here
  for (I2cSlave* s : slaves_) s->start();
}

bool I2cBus::write_byte(uint8_t byte) {
  ++counters_.bytes_written;
  bool ack = false;
  if (expect_address_) {
    // Every slave must see the address byte, also to learn that it is not addressed.
    expect_address_ = false;
    ++counters_.transfers;
    if (counters_.transfers == faults_.nack_transfer) {
      if (faults_.acted) faults_.acted(0, now_ps_);
      ++counters_.address_nacks;
      ++counters_.nacks;
      return false;
    }
    for (I2cSlave* s : slaves_) {
      if (s->address(byte)) {
        addressed_.push_back(s);
        ack = true;
      }
    }
    if (!ack) ++counters_.address_nacks;
  } else {
    // No START yet, or nobody took the address: the byte goes nowhere and SDA stays high (NACK).
    for (I2cSlave* s : addressed_) ack = s->write_byte(byte) || ack;
  }
  if (!ack) ++counters_.nacks;
  return ack;
}

uint8_t I2cBus::read_byte(bool master_ack) {
  ++counters_.bytes_read;
  // A read where an address byte was due selects nobody; the pulled-up SDA reads 0xFF.
  expect_address_ = false;
  uint8_t byte = 0xFF;
  for (I2cSlave* s : addressed_) byte = uint8_t(byte & s->read_byte());  // open drain: wired AND
  for (I2cSlave* s : addressed_) s->master_ack(master_ack);
  return byte;
}

void I2cBus::stop() {
  ++counters_.stops;
  in_transfer_ = false;
  expect_address_ = false;
  addressed_.clear();
  for (I2cSlave* s : slaves_) s->stop();
}

}  // namespace stereovp::i2c
