#pragma once
// The TRDB-D5M (Micron MT9P001) register file: addresses, fields and reset values of the
// hardware specification. Registers are objects with a name, address, reset value, writable
// mask and an optional write callback, so the I2C slave and the platform's direct configuration
// go through one description.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace stereovp::camera {

namespace reg {
constexpr uint8_t kChipVersion = 0x00;
constexpr uint8_t kRowStart = 0x01;
constexpr uint8_t kColumnStart = 0x02;
constexpr uint8_t kRowSize = 0x03;
constexpr uint8_t kColumnSize = 0x04;
constexpr uint8_t kHorizontalBlank = 0x05;
constexpr uint8_t kVerticalBlank = 0x06;
constexpr uint8_t kOutputControl = 0x07;
constexpr uint8_t kShutterWidthUpper = 0x08;
constexpr uint8_t kShutterWidthLower = 0x09;
constexpr uint8_t kPixelClockControl = 0x0A;
constexpr uint8_t kRestart = 0x0B;
constexpr uint8_t kShutterDelay = 0x0C;
constexpr uint8_t kReset = 0x0D;
constexpr uint8_t kPllControl = 0x10;
constexpr uint8_t kPllConfig1 = 0x11;
constexpr uint8_t kPllConfig2 = 0x12;
constexpr uint8_t kReadMode1 = 0x1E;
constexpr uint8_t kReadMode2 = 0x20;
constexpr uint8_t kRowAddressMode = 0x22;
constexpr uint8_t kColumnAddressMode = 0x23;
constexpr uint8_t kGreen1Gain = 0x2B;
constexpr uint8_t kBlueGain = 0x2C;
constexpr uint8_t kRedGain = 0x2D;
constexpr uint8_t kGreen2Gain = 0x2E;
constexpr uint8_t kGlobalGain = 0x35;
constexpr uint8_t kTestPatternControl = 0xA0;
constexpr uint8_t kTestPatternGreen = 0xA1;
constexpr uint8_t kTestPatternRed = 0xA2;
constexpr uint8_t kTestPatternBlue = 0xA3;
constexpr uint8_t kTestPatternBarWidth = 0xA4;
constexpr uint8_t kChipVersionAlt = 0xFF;

constexpr uint16_t kChipVersionValue = 0x1801;
constexpr uint16_t kReadMode2MirrorRow = 1u << 15;
constexpr uint16_t kReadMode2MirrorColumn = 1u << 14;
constexpr uint16_t kPllControlPowerOn = 1u << 0;
constexpr uint16_t kPllControlUsePll = 1u << 1;
}  // namespace reg

struct RegisterDesc {
  uint8_t address;
  const char* name;
  uint16_t reset;
  uint16_t writable;  // bits a write can change; 0 = read-only
};

// Every implemented register, in address order.
const std::vector<RegisterDesc>& d5m_register_table();

class D5mRegisters {
 public:
  using WriteHook = std::function<void(uint8_t address, uint16_t old_value, uint16_t new_value)>;

  D5mRegisters();
  void reset();

  // The two-wire slave's view: nullopt for an address the sensor does not implement (NACK).
  std::optional<uint16_t> read(uint8_t address) const;
  // False for an unimplemented address (NACK). Read-only registers ACK and ignore the write,
  // as the sensor does. Bits outside the writable mask read back as their reset value.
  bool write(uint8_t address, uint16_t value);

  uint16_t value(uint8_t address) const;  // implemented addresses only (logic_error otherwise)
  void on_write(WriteHook hook) { hooks_.push_back(std::move(hook)); }
  const char* name(uint8_t address) const;

 private:
  int index(uint8_t address) const { return index_[address]; }
  std::array<int16_t, 256> index_{};  // address -> position in the table, -1 if unimplemented
  std::vector<uint16_t> values_;
  std::vector<WriteHook> hooks_;
};

}  // namespace stereovp::camera
