// The D5M two-wire slave's protocol (models/i2c/d5m_i2c_slave.h) on the byte-level bus, with two
// sensors on one bus (SADDR low and high) as two cameras on one header would be. Input: a program
// of bus operations, one byte each (START, STOP, write a byte -- mostly the sensors' address
// bytes --, read with ACK, read with NACK). Each sensor is checked against a reference of the
// protocol as its header documents it, run on a shadow register file: every ACK the master
// samples, every byte it reads, the register pointer, the register files and the counters agree
// after each operation. Nothing the master does may crash the slave or change a register
// outside a documented write.
#include <array>
#include <optional>
#include <string>

#include "camera/d5m_registers.h"
#include "fuzz_input.h"
#include "i2c/d5m_i2c_slave.h"
#include "i2c/i2c_bus.h"

namespace {

using stereovp::fuzz::broken;
namespace camera = stereovp::camera;
namespace i2c = stereovp::i2c;

// The protocol as d5m_i2c_slave.h states it, for one sensor.
struct Reference {
  enum State { kIdle, kAddress, kRegAddress, kMsb, kLsb, kReadMsb, kReadLsb, kReadDone } state = kIdle;
  uint8_t address7;
  uint8_t pointer = 0, msb = 0;
  uint16_t word = 0;
  camera::D5mRegisters regs;
  uint64_t writes = 0, unimplemented_writes = 0, reads = 0, unimplemented_reads = 0, nacks = 0;

  explicit Reference(uint8_t a) : address7(a) {}
  void start() { state = kAddress; }
  void stop() { state = kIdle; }
  // The ACK this sensor drives for a written byte (false: it leaves SDA high); `address_byte`:
  // the first byte after START.
  bool write(uint8_t b, bool address_byte) {
    if (address_byte) {
      const bool me = state == kAddress && (b >> 1) == address7;
      state = !me ? kIdle : (b & 1) ? kReadMsb : kRegAddress;
      return me;
    }
    switch (state) {
      case kRegAddress: pointer = b; state = kMsb; return true;
      case kMsb: msb = b; state = kLsb; return true;
      case kLsb: {
        const bool ok = regs.read(pointer).has_value();
        if (ok) { regs.write(pointer, uint16_t(msb << 8 | b)); ++writes; } else { ++unimplemented_writes; ++nacks; }
        ++pointer;
        state = kMsb;
        return ok;
      }
      case kReadMsb: case kReadLsb: case kReadDone: ++nacks; return false;
      default: return false;
    }
  }
  // The byte this sensor drives on a read (0xFF: released), then the master's ACK.
  uint8_t read(bool master_ack) {
    uint8_t out = 0xFF;
    if (state == kReadMsb) {
      const std::optional<uint16_t> v = regs.read(pointer);
      if (!v) ++unimplemented_reads;
      word = v.value_or(0);
      ++reads;
      out = uint8_t(word >> 8);
      state = kReadLsb;
    } else if (state == kReadLsb) {
      out = uint8_t(word & 0xFF);
      ++pointer;
      state = kReadMsb;
    } else {
      return 0xFF;
    }
    if (!master_ack) state = kReadDone;
    return out;
  }
  bool addressed() const { return state != kIdle && state != kAddress; }
};

struct Sensor {
  camera::D5mRegisters regs;
  i2c::D5mI2cSlave slave;
  Reference ref;
  explicit Sensor(uint8_t a) : slave(regs, a), ref(a) {}
};

void compare(const Sensor& s, const std::string& after) {
  const auto& c = s.slave.counters();
  const Reference& r = s.ref;
  if (s.slave.register_pointer() != r.pointer) broken(after + ": register pointer differs from the protocol's");
  if (c.writes != r.writes || c.unimplemented_writes != r.unimplemented_writes || c.reads != r.reads ||
      c.unimplemented_reads != r.unimplemented_reads || c.nacks != r.nacks)
    broken(after + ": slave counters differ from the protocol's");
  for (const auto& d : camera::d5m_register_table())
    if (s.regs.value(d.address) != r.regs.value(d.address))
      broken(after + ": register " + d.name + " differs from the protocol's");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  stereovp::fuzz::Bytes in(data, size);
  Sensor low(i2c::kD5mAddress), high(i2c::kD5mAddressSaddrHigh);  // the slave keeps a reference to regs
  const std::array<Sensor*, 2> sensor{&low, &high};
  i2c::I2cBus bus;
  for (Sensor* s : sensor) bus.attach(&s->slave);
  bool address_due = false;  // the next byte written is the address byte (right after START)
  uint64_t step = 0;
  while (!in.empty()) {
    const uint8_t op = in.u8();
    const std::string after = "operation " + std::to_string(step++) + " (byte " + std::to_string(op) + ")";
    switch (op % 8) {
      case 0: bus.start(); for (Sensor* s : sensor) s->ref.start(); address_due = true; break;
      case 1: bus.stop(); for (Sensor* s : sensor) s->ref.stop(); address_due = false; break;
      case 2: case 3: {  // an address byte of either sensor, read or write, or a stray one
        static const uint8_t kAddressBytes[] = {0xBA, 0xBB, 0x90, 0x91, 0xBA, 0xBB, 0x90, 0x00};
        const uint8_t b = (op >> 3) < 8 ? kAddressBytes[op >> 3] : in.u8();
        bool expect = false;
        for (Sensor* s : sensor) expect = s->ref.write(b, address_due) || expect;
        address_due = false;
        if (bus.write_byte(b) != expect) broken(after + ": the ACK of a written byte differs from the protocol's");
        break;
      }
      case 4: case 5: {  // a data byte
        const uint8_t b = in.u8();
        bool expect = false;
        for (Sensor* s : sensor) expect = s->ref.write(b, address_due) || expect;
        address_due = false;
        if (bus.write_byte(b) != expect) broken(after + ": the ACK of a written byte differs from the protocol's");
        break;
      }
      default: {  // a read, the master ACKing (6) or NACKing (7) it
        const bool ack = op % 8 == 6;
        uint8_t expect = 0xFF;
        for (Sensor* s : sensor) if (!address_due) expect &= s->ref.read(ack);
        if (address_due) for (Sensor* s : sensor) s->ref.state = Reference::kIdle;  // a read selects nobody
        address_due = false;
        if (bus.read_byte(ack) != expect) broken(after + ": the byte read differs from the protocol's");
        break;
      }
    }
    for (const Sensor* s : sensor) compare(*s, after);
  }
  return 0;
}
