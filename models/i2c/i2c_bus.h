#pragma once
// A transaction-level two-wire (I2C) bus: byte-level operations instead of SCL/SDA edges.
// The master calls start / write_byte / read_byte / stop; every attached slave sees every
// START and STOP and is offered each address byte. The lines are open-drain, so when several
// slaves answer, ACK and data combine as a wired AND (a 0 from anyone wins), exactly as on the
// real lines; with one slave per address that never matters.
#include <cstdint>
#include <functional>
#include <vector>

namespace stereovp::i2c {

class I2cSlave {
 public:
  virtual ~I2cSlave() = default;
  virtual void start() = 0;                      // START or repeated START on the bus
  virtual bool address(uint8_t byte) = 0;        // first byte after START: addr7 << 1 | R/W; true = ACK
  virtual bool write_byte(uint8_t byte) = 0;     // a byte written by the master; true = ACK
  virtual uint8_t read_byte() = 0;               // the slave drives a byte (0xFF = releases SDA)
  virtual void master_ack(bool ack) = 0;         // the master's ACK (true) / NACK after read_byte
  virtual void stop() = 0;                       // STOP on the bus
};

class I2cBus {
 public:
  struct Counters {
    uint64_t starts = 0;         // START and repeated START conditions
    uint64_t stops = 0;
    uint64_t transfers = 0;      // address bytes sent (one per START that is followed by a byte)
    uint64_t address_nacks = 0;  // address bytes no slave acknowledged
    uint64_t nacks = 0;          // every byte written that was not acknowledged (address included)
    uint64_t bytes_written = 0;  // address bytes included
    uint64_t bytes_read = 0;
  };

  void attach(I2cSlave* slave);  // not owned; must outlive the bus

  void start();
  bool write_byte(uint8_t byte);      // returns the ACK the master samples
  uint8_t read_byte(bool master_ack); // master_ack: the ACK bit the master sends after the byte
  void stop();

  bool busy() const { return in_transfer_; }  // between START and STOP
  const Counters& counters() const { return counters_; }

  // Fault injection (models/faults). nack_transfer: the address byte of that transfer (1-based)
  // is answered by nobody, as if it were garbled on the wire; SDA held low in [from, to) ps: the
  // master loses arbitration there (I2cMasterCore::write_cmd) and no slave sees anything.
  // `acted(kind, t)` is told each time one of them changes a command (kind 0: NACK, 1: SDA).
  struct Faults {
    uint64_t nack_transfer = 0;  // 0: none
    uint64_t sda_low_from_ps = 0, sda_low_to_ps = 0;
    std::function<void(int kind, uint64_t t_ps)> acted;
  };
  void set_faults(Faults f) { faults_ = std::move(f); }
  bool sda_low_at(uint64_t t_ps) const { return t_ps >= faults_.sda_low_from_ps && t_ps < faults_.sda_low_to_ps; }
  void sda_low_acted(uint64_t t_ps) const {
    if (faults_.acted) faults_.acted(1, t_ps);
  }
  void set_time(uint64_t t_ps) { now_ps_ = t_ps; }  // the master's command time, for `acted`

 private:
  std::vector<I2cSlave*> slaves_;
  std::vector<I2cSlave*> addressed_;  // slaves that ACKed the current transfer's address byte
  bool in_transfer_ = false;
  bool expect_address_ = false;       // the next byte written is an address byte
  Counters counters_;
  Faults faults_;
  uint64_t now_ps_ = 0;
};

}  // namespace stereovp::i2c
