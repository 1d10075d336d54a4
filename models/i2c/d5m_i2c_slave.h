#pragma once
// The MT9P001 (TRDB-D5M) two-wire serial interface over the sensor's register file.
//
// Write: START, 0xBA, register address, data MSB, data LSB, [MSB, LSB]..., STOP. The register
//   is written when its LSB arrives; each further MSB/LSB pair goes to the next address
//   (auto-increment, 0xFF wraps to 0x00).
// Read:  START, 0xBA, register address, repeated START, 0xBB, then the sensor sends MSB, LSB of
//   the current register; a master ACK after the LSB continues with the next register, a NACK
//   (then STOP) ends the read. A read transfer without a preceding register address reads from
//   the current (auto-incremented) address, which the sensor keeps across transfers.
//
// Choices where the data sheet says nothing about an unimplemented address:
// - Write: the MSB is only buffered and is ACKed; the LSB, which would write an unimplemented
//   register, is NACKed (so the firmware's RxACK check catches a wrong address) and nothing
//   changes. The address still advances, so a master that carries on writes the next register.
// - Read: the sensor sends 0x0000 (the ACK bits on a read are the master's).
// Read-only registers (chip version) ACK a write and keep their value, as the sensor does.
// The register-address byte is always ACKed.
#include <cstdint>

#include "camera/d5m_registers.h"
#include "i2c/i2c_bus.h"

namespace stereovp::i2c {

// 7-bit addresses: SADDR low gives 0xBA/0xBB (the TRDB-D5M default), SADDR high 0x90/0x91.
constexpr uint8_t kD5mAddress = 0x5D;
constexpr uint8_t kD5mAddressSaddrHigh = 0x48;

class D5mI2cSlave : public I2cSlave {
 public:
  struct Counters {
    uint64_t writes = 0;              // register writes accepted (read-only ones included)
    uint64_t reads = 0;               // 16-bit register words sent
    uint64_t nacks = 0;               // bytes this slave NACKed while addressed
    uint64_t unimplemented_writes = 0;
    uint64_t unimplemented_reads = 0;
  };

  explicit D5mI2cSlave(camera::D5mRegisters& regs, uint8_t address7 = kD5mAddress);

  void start() override;
  bool address(uint8_t byte) override;
  bool write_byte(uint8_t byte) override;
  uint8_t read_byte() override;
  void master_ack(bool ack) override;
  void stop() override;

  uint8_t address7() const { return address7_; }
  uint8_t register_pointer() const { return pointer_; }
  const Counters& counters() const { return counters_; }

 private:
  enum class Phase {
    Idle,         // no transfer, or not addressed: ignore everything until START
    Address,      // START seen, the next byte is the device address
    RegAddress,   // addressed for write: the next byte is the register address
    WriteMsb,
    WriteLsb,
    ReadMsb,
    ReadLsb,
    ReadDone,     // master NACKed: SDA released until STOP / START
  };

  camera::D5mRegisters& regs_;
  uint8_t address7_;
  Phase phase_ = Phase::Idle;
  uint8_t pointer_ = 0;   // current register address
  uint8_t msb_ = 0;       // buffered write MSB
  uint16_t word_ = 0;     // register value latched at its MSB, so MSB and LSB belong together
  Counters counters_;
};

}  // namespace stereovp::i2c
