#include "camera/d5m_registers.h"

#include <stdexcept>

namespace stereovp::camera {

const std::vector<RegisterDesc>& d5m_register_table() {
  // Reset values from the TRDB-D5M hardware specification / MT9P001 data sheet.
  static const std::vector<RegisterDesc> table{
      {reg::kChipVersion, "Chip Version", reg::kChipVersionValue, 0x0000},
      {reg::kRowStart, "Row Start", 0x0036, 0x07FF},
      {reg::kColumnStart, "Column Start", 0x0010, 0x0FFF},
      {reg::kRowSize, "Row Size", 0x0797, 0x07FF},
      {reg::kColumnSize, "Column Size", 0x0A1F, 0x0FFF},
      {reg::kHorizontalBlank, "Horizontal Blank", 0x0000, 0x0FFF},
      {reg::kVerticalBlank, "Vertical Blank", 0x0019, 0x07FF},
      {reg::kOutputControl, "Output Control", 0x1F82, 0x1FFF},
      {reg::kShutterWidthUpper, "Shutter Width Upper", 0x0000, 0x000F},
      {reg::kShutterWidthLower, "Shutter Width Lower", 0x0797, 0xFFFF},
      {reg::kPixelClockControl, "Pixel Clock Control", 0x0000, 0x877F},
      {reg::kRestart, "Restart", 0x0000, 0x0007},
      {reg::kShutterDelay, "Shutter Delay", 0x0000, 0x1FFF},
      {reg::kReset, "Reset", 0x0000, 0x0001},
      {reg::kPllControl, "PLL Control", 0x0050, 0x0053},
      {reg::kPllConfig1, "PLL Config 1", 0x6404, 0xFF3F},
      {reg::kPllConfig2, "PLL Config 2", 0x0000, 0x001F},
      {reg::kReadMode1, "Read Mode 1", 0x4006, 0x3FFF | 0x4000},
      {reg::kReadMode2, "Read Mode 2", 0x0040, 0xE060},
      {reg::kRowAddressMode, "Row Address Mode", 0x0000, 0x0037},
      {reg::kColumnAddressMode, "Column Address Mode", 0x0000, 0x0037},
      {reg::kGreen1Gain, "Green1 Gain", 0x0008, 0x7F7F},
      {reg::kBlueGain, "Blue Gain", 0x0008, 0x7F7F},
      {reg::kRedGain, "Red Gain", 0x0008, 0x7F7F},
      {reg::kGreen2Gain, "Green2 Gain", 0x0008, 0x7F7F},
      {reg::kGlobalGain, "Global Gain", 0x0008, 0x7F7F},
      {reg::kTestPatternControl, "Test Pattern Control", 0x0000, 0x0079},
      {reg::kTestPatternGreen, "Test Pattern Green", 0x0000, 0x0FFF},
      {reg::kTestPatternRed, "Test Pattern Red", 0x0000, 0x0FFF},
      {reg::kTestPatternBlue, "Test Pattern Blue", 0x0000, 0x0FFF},
      {reg::kTestPatternBarWidth, "Test Pattern Bar Width", 0x0000, 0x0FFF},
      {reg::kChipVersionAlt, "Chip Version Alt", reg::kChipVersionValue, 0x0000},
  };
  return table;
}

D5mRegisters::D5mRegisters() {
  index_.fill(-1);
  const auto& t = d5m_register_table();
  for (size_t i = 0; i < t.size(); ++i) index_[t[i].address] = int16_t(i);
  reset();
}

void D5mRegisters::reset() {
  values_.clear();
  for (const auto& d : d5m_register_table()) values_.push_back(d.reset);
}

std::optional<uint16_t> D5mRegisters::read(uint8_t address) const {
  const int i = index(address);
  if (i < 0) return std::nullopt;
  return values_[size_t(i)];
}

bool D5mRegisters::write(uint8_t address, uint16_t value) {
  const int i = index(address);
  if (i < 0) return false;
  const RegisterDesc& d = d5m_register_table()[size_t(i)];
  const uint16_t old = values_[size_t(i)];
  const uint16_t now = uint16_t((value & d.writable) | (d.reset & ~d.writable));
  values_[size_t(i)] = now;
  if (address == reg::kReset && (now & 1)) {  // soft reset: every register back to its reset value
    reset();
    values_[size_t(i)] = now;
  }
  for (const auto& h : hooks_) h(address, old, now);
  return true;
}

uint16_t D5mRegisters::value(uint8_t address) const {
  const int i = index(address);
  if (i < 0) throw std::logic_error("D5M register 0x" + std::to_string(address) + " is not implemented");
  return values_[size_t(i)];
}

const char* D5mRegisters::name(uint8_t address) const {
  const int i = index(address);
  return i < 0 ? "unimplemented" : d5m_register_table()[size_t(i)].name;
}

}  // namespace stereovp::camera
