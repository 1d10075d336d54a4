// The camera configuration path on the I2C side: the OpenCores master's register semantics
// and timing, the two-wire bus, and the D5M's slave protocol over its register file, driven
// with the byte sequences the firmware issues.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "camera/d5m_registers.h"
#include "i2c/d5m_i2c_slave.h"
#include "i2c/i2c_bus.h"
#include "i2c/i2c_master.h"

using namespace stereovp;
using namespace stereovp::i2c;
using namespace stereovp::i2c::bits;
namespace reg = stereovp::camera::reg;

namespace {

constexpr ps_t kUs = 1'000'000;  // ps per microsecond
constexpr ps_t kT100k = 10 * kUs;  // SCL period at 50 MHz, PRESCALE = 99

// One camera on its own bus behind a master at 50 MHz / 100 kHz, driven like the firmware:
// write TXR, write CMD, poll STATUS every microsecond until TIP clears, acknowledge IF.
struct Rig {
  camera::D5mRegisters regs;
  I2cBus bus;
  D5mI2cSlave cam;
  I2cMasterCore m;
  ps_t now = 0;

  explicit Rig(uint8_t addr7 = kD5mAddress) : cam(regs, addr7), m(bus, 50e6) {
    bus.attach(&cam);
    m.write_prescale(99, now);
    m.write_ctrl(kCtrlEn, now);
  }

  // Returns STATUS once the command has completed.
  uint32_t cmd(uint32_t c) {
    m.write_cmd(c, now);
    uint32_t s;
    while ((s = m.read_status(now)) & kStatusTip) now += kUs;
    m.write_cmd(kCmdIack, now);
    return s;
  }
  bool send(uint8_t byte, uint32_t c) {  // true = the slave ACKed
    m.write_txr(byte, now);
    return !(cmd(c) & kStatusRxAck);
  }
  uint8_t recv(uint32_t c) {
    cmd(c);
    return uint8_t(m.read_rxr(now));
  }

  // Firmware's register write: START, 0xBA, reg, MSB, LSB + STOP. False if any byte NACKed
  // (the firmware then sends a STOP and reports the failure).
  bool write_reg(uint8_t r, uint16_t v, uint8_t dev = kD5mAddress << 1) {
    const bool ok = send(dev, kCmdSta | kCmdWr) && send(r, kCmdWr) &&
                    send(uint8_t(v >> 8), kCmdWr) && send(uint8_t(v), kCmdWr | kCmdSto);
    if (!ok && (m.read_status(now) & kStatusBusy)) cmd(kCmdSto);
    return ok;
  }
  // Firmware's register read: START, 0xBA, reg, repeated START, 0xBB, MSB (ACK), LSB (NACK) + STOP.
  std::optional<uint16_t> read_reg(uint8_t r, uint8_t dev = kD5mAddress << 1) {
    if (!(send(dev, kCmdSta | kCmdWr) && send(r, kCmdWr) && send(dev | 1, kCmdSta | kCmdWr))) {
      cmd(kCmdSto);
      return std::nullopt;
    }
    const uint8_t msb = recv(kCmdRd);
    const uint8_t lsb = recv(kCmdRd | kCmdAck | kCmdSto);
    return uint16_t(msb << 8 | lsb);
  }
};

std::vector<uint16_t> snapshot(const camera::D5mRegisters& r) {
  std::vector<uint16_t> v;
  for (const auto& d : camera::d5m_register_table()) v.push_back(r.value(d.address));
  return v;
}

TEST(I2cMaster, ResetValues) {
  I2cBus bus;
  I2cMasterCore m(bus, 50e6);
  EXPECT_EQ(m.read_prescale(), 0xFFFFu);
  EXPECT_EQ(m.read_ctrl(), 0u);
  EXPECT_EQ(m.read_status(0), 0u);
  EXPECT_EQ(m.read_rxr(0), 0u);
  EXPECT_EQ(m.busy_until(), 0u);
  // 50 MHz / (5 * 65536) = 152.6 Hz: T = 6.5536 ms.
  EXPECT_EQ(m.scl_period_ps(), 6'553'600'000u);
  m.write_prescale(0x12345, 0);
  EXPECT_EQ(m.read_prescale(), 0x2345u);  // 16-bit field
  m.write_ctrl(0xFFFFFFFF, 0);
  EXPECT_EQ(m.read_ctrl(), kCtrlEn | kCtrlIen);
  m.reset();
  EXPECT_EQ(m.read_prescale(), 0xFFFFu);
  EXPECT_EQ(m.read_ctrl(), 0u);
}

TEST(I2cMaster, PrescaleGivesSclFrequency) {
  I2cBus bus;
  I2cMasterCore m(bus, 50e6);
  m.write_prescale(99, 0);
  EXPECT_DOUBLE_EQ(m.scl_hz(), 100e3);
  EXPECT_EQ(m.scl_period_ps(), kT100k);
  m.write_prescale(24, 0);
  EXPECT_DOUBLE_EQ(m.scl_hz(), 400e3);
  EXPECT_EQ(m.counters().prescale_changes_while_enabled, 0u);
  m.write_ctrl(kCtrlEn, 0);
  m.write_prescale(99, 0);  // allowed, but counted
  EXPECT_EQ(m.read_prescale(), 99u);
  EXPECT_EQ(m.counters().prescale_changes_while_enabled, 1u);
}

TEST(D5mI2c, FirmwareWritesReadMode2) {
  Rig r;
  ASSERT_EQ(r.regs.value(reg::kReadMode2), 0x0040);
  ASSERT_TRUE(r.write_reg(reg::kReadMode2, 0xC000));
  EXPECT_EQ(r.regs.value(reg::kReadMode2), 0xC000);  // mirror row and column
  EXPECT_EQ(r.cam.counters().writes, 1u);
  EXPECT_EQ(r.cam.counters().nacks, 0u);
  EXPECT_FALSE(r.m.read_status(r.now) & kStatusBusy);  // STOP sent
  EXPECT_FALSE(r.bus.busy());
  const auto& c = r.m.counters();
  EXPECT_EQ(c.commands, 4u);
  EXPECT_EQ(c.bytes_written, 4u);
  EXPECT_EQ(c.nacks, 0u);
  EXPECT_EQ(c.bus_time_ps, 10 * kT100k + 9 * kT100k + 9 * kT100k + 10 * kT100k);
}

TEST(D5mI2c, AutoIncrementWriteInOneTransfer) {
  Rig r;
  // START 0xBA R0x03 | 959 | 1279 STOP: the second pair lands in R0x04.
  ASSERT_TRUE(r.send(0xBA, kCmdSta | kCmdWr));
  ASSERT_TRUE(r.send(reg::kRowSize, kCmdWr));
  ASSERT_TRUE(r.send(959 >> 8, kCmdWr));
  ASSERT_TRUE(r.send(959 & 0xFF, kCmdWr));
  EXPECT_EQ(r.regs.value(reg::kRowSize), 959);        // written on its LSB
  EXPECT_EQ(r.regs.value(reg::kColumnSize), 0x0A1F);  // not yet
  ASSERT_TRUE(r.send(1279 >> 8, kCmdWr));
  EXPECT_EQ(r.regs.value(reg::kColumnSize), 0x0A1F);  // the MSB alone writes nothing
  ASSERT_TRUE(r.send(1279 & 0xFF, kCmdWr | kCmdSto));
  EXPECT_EQ(r.regs.value(reg::kRowSize), 959);
  EXPECT_EQ(r.regs.value(reg::kColumnSize), 1279);
  EXPECT_EQ(r.cam.counters().writes, 2u);
  EXPECT_EQ(r.cam.register_pointer(), reg::kHorizontalBlank);
}

TEST(D5mI2c, ReadChipVersionWithRepeatedStart) {
  Rig r;
  ASSERT_TRUE(r.send(0xBA, kCmdSta | kCmdWr));
  ASSERT_TRUE(r.send(reg::kChipVersion, kCmdWr));
  ASSERT_TRUE(r.send(0xBB, kCmdSta | kCmdWr));  // repeated START, read address
  EXPECT_TRUE(r.m.read_status(r.now) & kStatusBusy);  // a repeated START keeps the bus
  EXPECT_EQ(r.recv(kCmdRd), 0x18);                     // MSB, master ACK
  EXPECT_FALSE(r.m.read_status(r.now) & kStatusRxAck); // RxACK = the ACK the master sent
  EXPECT_EQ(r.recv(kCmdRd | kCmdAck | kCmdSto), 0x01); // LSB, master NACK, STOP
  EXPECT_TRUE(r.m.read_status(r.now) & kStatusRxAck);
  EXPECT_FALSE(r.m.read_status(r.now) & kStatusBusy);
  EXPECT_EQ(r.cam.counters().reads, 1u);
  EXPECT_EQ(r.m.counters().bytes_read, 2u);
  EXPECT_EQ(r.m.counters().nacks, 0u);  // a NACK the master sends is not a slave NACK
  EXPECT_EQ(r.bus.counters().transfers, 2u);
  EXPECT_EQ(r.read_reg(reg::kChipVersionAlt), reg::kChipVersionValue);
}

TEST(D5mI2c, AutoIncrementReadContinuesOnAck) {
  Rig r;
  ASSERT_TRUE(r.send(0xBA, kCmdSta | kCmdWr));
  ASSERT_TRUE(r.send(reg::kRowStart, kCmdWr));
  ASSERT_TRUE(r.send(0xBB, kCmdSta | kCmdWr));
  std::vector<uint8_t> b;
  for (int i = 0; i < 3; ++i) b.push_back(r.recv(kCmdRd));
  b.push_back(r.recv(kCmdRd | kCmdAck));  // NACK the last byte: the sensor lets SDA go
  EXPECT_EQ(r.recv(kCmdRd), 0xFF);        // nobody drives SDA any more
  r.cmd(kCmdSto);
  EXPECT_EQ(b, (std::vector<uint8_t>{0x00, 0x36, 0x00, 0x10}));  // R0x01, R0x02 reset values
  EXPECT_EQ(r.cam.counters().reads, 2u);
  // The pointer is kept: a read without register address continues at R0x03.
  ASSERT_TRUE(r.send(0xBB, kCmdSta | kCmdWr));
  const uint8_t msb = r.recv(kCmdRd), lsb = r.recv(kCmdRd | kCmdAck | kCmdSto);
  EXPECT_EQ(msb << 8 | lsb, 0x0797);
}

TEST(D5mI2c, UnimplementedRegisterWriteIsNackedAndChangesNothing) {
  Rig r;
  const uint8_t kHole = 0x0E;  // between Reset (0x0D) and PLL Control (0x10)
  ASSERT_FALSE(r.regs.read(kHole).has_value());
  const auto before = snapshot(r.regs);
  ASSERT_TRUE(r.send(0xBA, kCmdSta | kCmdWr));
  ASSERT_TRUE(r.send(kHole, kCmdWr));     // a register-address byte is always ACKed
  ASSERT_TRUE(r.send(0x12, kCmdWr));      // the MSB is only buffered
  EXPECT_FALSE(r.send(0x34, kCmdWr));     // the LSB would write it: NACK
  EXPECT_TRUE(r.m.read_status(r.now) & kStatusRxAck);
  r.cmd(kCmdSto);
  EXPECT_EQ(snapshot(r.regs), before);
  EXPECT_EQ(r.cam.counters().writes, 0u);
  EXPECT_EQ(r.cam.counters().nacks, 1u);
  EXPECT_EQ(r.cam.counters().unimplemented_writes, 1u);
  EXPECT_EQ(r.m.counters().nacks, 1u);
  EXPECT_FALSE(r.write_reg(kHole, 0x1234));  // the firmware's helper sees the failure
  EXPECT_EQ(snapshot(r.regs), before);
}

TEST(D5mI2c, UnimplementedRegisterReadsZero) {
  Rig r;
  EXPECT_EQ(r.read_reg(0x0E), 0x0000);
  EXPECT_EQ(r.cam.counters().unimplemented_reads, 1u);
}

TEST(D5mI2c, ReadOnlyChipVersionIsAckedButUnchanged) {
  Rig r;
  EXPECT_TRUE(r.write_reg(reg::kChipVersion, 0xBEEF));
  EXPECT_EQ(r.regs.value(reg::kChipVersion), reg::kChipVersionValue);
  EXPECT_EQ(r.read_reg(reg::kChipVersion), reg::kChipVersionValue);
  EXPECT_EQ(r.cam.counters().nacks, 0u);
}

TEST(D5mI2c, SoftResetThroughI2c) {
  Rig r;
  ASSERT_TRUE(r.write_reg(reg::kReadMode2, 0xC000));
  ASSERT_TRUE(r.write_reg(reg::kReset, 1));
  EXPECT_EQ(r.regs.value(reg::kReadMode2), 0x0040);
  ASSERT_TRUE(r.write_reg(reg::kReset, 0));
  EXPECT_EQ(r.read_reg(reg::kReadMode2), 0x0040);
}

TEST(D5mI2c, AbsentDeviceGivesRxAck) {
  Rig r;
  EXPECT_FALSE(r.send(0xA0, kCmdSta | kCmdWr));
  EXPECT_TRUE(r.m.read_status(r.now) & kStatusRxAck);
  EXPECT_FALSE(r.send(reg::kReadMode2, kCmdWr));  // the rest of the transfer goes nowhere
  r.cmd(kCmdSto);
  EXPECT_EQ(r.bus.counters().address_nacks, 1u);
  EXPECT_EQ(r.bus.counters().nacks, 2u);
  EXPECT_EQ(r.m.counters().nacks, 2u);
  EXPECT_EQ(r.cam.counters().nacks, 0u);  // the camera was never addressed
  EXPECT_FALSE(r.write_reg(reg::kReadMode2, 0xC000, 0xA0));
  EXPECT_EQ(r.regs.value(reg::kReadMode2), 0x0040);
  EXPECT_EQ(r.read_reg(reg::kChipVersion, 0xA0), std::nullopt);
  // The D5M at SADDR high (0x90) is not this board's camera either.
  EXPECT_FALSE(r.write_reg(reg::kReadMode2, 0xC000, kD5mAddressSaddrHigh << 1));
}

TEST(I2cMasterTiming, StartWriteTakesTenPeriods) {
  Rig r;
  const ps_t t0 = 1'234 * kUs;
  std::vector<ps_t> irqs;
  r.m.set_irq([&](ps_t when) { irqs.push_back(when); });
  r.m.write_ctrl(kCtrlEn | kCtrlIen, t0);
  r.m.write_txr(0xBA, t0);
  r.m.write_cmd(kCmdSta | kCmdWr, t0);
  EXPECT_EQ(r.m.busy_until(), t0 + 100 * kUs);
  ASSERT_EQ(irqs, std::vector<ps_t>{t0 + 100 * kUs});  // told at command time, when it ends
  EXPECT_EQ(r.m.read_status(t0), kStatusTip);
  EXPECT_FALSE(r.m.irq_line(t0));
  // BUSY rises with the START condition, at the end of the START phase.
  EXPECT_EQ(r.m.read_status(t0 + kT100k - 1), kStatusTip);
  EXPECT_EQ(r.m.read_status(t0 + kT100k), kStatusTip | kStatusBusy);
  EXPECT_EQ(r.m.read_status(t0 + 99'999'999), kStatusTip | kStatusBusy);  // 99.999999 us
  EXPECT_EQ(r.m.read_status(t0 + 100 * kUs), kStatusBusy | kStatusIf);
  EXPECT_TRUE(r.m.irq_line(t0 + 100 * kUs));
  r.m.write_cmd(kCmdIack, t0 + 101 * kUs);
  EXPECT_EQ(r.m.read_status(t0 + 101 * kUs), kStatusBusy);
  EXPECT_FALSE(r.m.irq_line(t0 + 101 * kUs));
  EXPECT_EQ(r.m.counters().bus_time_ps, 100 * kUs);
}

TEST(I2cMasterTiming, TipAtNinetyNinePointNineNineNineMicroseconds) {
  Rig r;
  const ps_t t0 = 5 * kUs;
  r.m.write_txr(0xBA, t0);
  r.m.write_cmd(kCmdSta | kCmdWr, t0);
  EXPECT_TRUE(r.m.read_status(t0 + 99'999 * 1000) & kStatusTip);  // t0 + 99.999 us
  EXPECT_FALSE(r.m.read_status(t0 + 99'999 * 1000) & kStatusIf);
  EXPECT_FALSE(r.m.read_status(t0 + 100 * kUs) & kStatusTip);
  EXPECT_TRUE(r.m.read_status(t0 + 100 * kUs) & kStatusIf);
}

TEST(I2cMasterTiming, PhaseDurations) {
  Rig r;
  auto run = [&](uint32_t c) {
    const ps_t t0 = r.now;
    r.m.write_cmd(c, t0);
    r.now = r.m.busy_until();
    return r.now - t0;
  };
  r.m.write_txr(0xBA, r.now);
  EXPECT_EQ(run(kCmdSta | kCmdWr | kCmdSto), 11 * kT100k);
  EXPECT_FALSE(r.m.read_status(r.now) & kStatusBusy);
  EXPECT_EQ(run(kCmdSta | kCmdWr), 10 * kT100k);
  EXPECT_EQ(run(kCmdWr), 9 * kT100k);
  EXPECT_EQ(run(kCmdSta | kCmdWr), 10 * kT100k);  // repeated START: also T
  EXPECT_EQ(run(kCmdRd), 9 * kT100k);
  EXPECT_EQ(run(kCmdRd | kCmdAck | kCmdSto), 10 * kT100k);
  EXPECT_EQ(run(kCmdSto), kT100k);                 // a bare STOP on an idle bus
  // BUSY falls at the end of the STOP phase.
  r.m.write_cmd(kCmdSta | kCmdWr, r.now);
  r.now = r.m.busy_until();
  const ps_t t0 = r.now;
  r.m.write_cmd(kCmdSto, t0);
  EXPECT_EQ(r.m.read_status(t0 + kT100k - 1), kStatusTip | kStatusBusy | kStatusIf);
  EXPECT_EQ(r.m.read_status(t0 + kT100k), kStatusIf);
  // PRESCALE = 24 (400 kHz): T = 2.5 us.
  r.m.write_prescale(24, r.now);
  EXPECT_EQ(run(kCmdSta | kCmdWr | kCmdSto), 11 * 2'500'000u);
  // A duration is fixed at command time: reprogramming PRESCALE mid-transfer does not move it.
  const ps_t t1 = r.now;
  r.m.write_cmd(kCmdSta | kCmdWr, t1);
  r.m.write_prescale(99, t1 + 1);
  EXPECT_EQ(r.m.busy_until(), t1 + 10 * 2'500'000u);
}

TEST(I2cMasterTiming, DurationsRoundOnceToPicoseconds) {
  I2cBus bus;
  I2cMasterCore m(bus, 33.333e6);  // not a divisor of 1 THz
  m.write_prescale(65, 0);         // 5 * 66 = 330 cycles: 9.9001 us
  m.write_ctrl(kCtrlEn, 0);
  m.write_cmd(kCmdSta | kCmdWr | kCmdSto, 0);
  EXPECT_EQ(m.busy_until(), 108'901'089u);  // 3630 cycles * 1e12 / 33.333e6, rounded
}

TEST(I2cMasterStatus, PreviousResultsVisibleUntilCompletion) {
  Rig r;
  EXPECT_FALSE(r.send(0xA0, kCmdSta | kCmdWr));  // RxACK = 1 from an absent device
  r.cmd(kCmdSto);
  ASSERT_TRUE(r.send(0xBA, kCmdSta | kCmdWr));
  ASSERT_TRUE(r.send(reg::kChipVersion, kCmdWr));
  ASSERT_TRUE(r.send(0xBB, kCmdSta | kCmdWr));
  EXPECT_EQ(r.recv(kCmdRd), 0x18);

  // The LSB read: RXR still 0x18 and IF still clear until the 9 T are over.
  const ps_t t0 = r.now;
  r.m.write_cmd(kCmdRd | kCmdAck | kCmdSto, t0);
  EXPECT_EQ(r.m.read_rxr(t0 + 10 * kT100k - 1), 0x18u);
  EXPECT_FALSE(r.m.read_status(t0 + 10 * kT100k - 1) & kStatusRxAck);  // the old ACK
  EXPECT_EQ(r.m.read_rxr(t0 + 10 * kT100k), 0x01u);
  EXPECT_TRUE(r.m.read_status(t0 + 10 * kT100k) & kStatusRxAck);       // the NACK it sent

  // A write the camera ACKs: RxACK shows the read's NACK until the end, then 0.
  const ps_t t1 = r.m.busy_until() + kUs;
  r.m.write_txr(0xBA, t1);
  r.m.write_cmd(kCmdSta | kCmdWr | kCmdSto | kCmdIack, t1);
  EXPECT_EQ(r.m.read_status(t1), kStatusTip | kStatusRxAck);  // IACK cleared IF at once
  EXPECT_EQ(r.m.read_status(t1 + 11 * kT100k - 1), kStatusTip | kStatusRxAck | kStatusBusy);
  EXPECT_EQ(r.m.read_status(t1 + 11 * kT100k), kStatusIf);
  // And a write to an absent device: 0 until the end, then 1.
  const ps_t t2 = t1 + 12 * kT100k;
  r.m.write_txr(0xA0, t2);
  r.m.write_cmd(kCmdSta | kCmdWr | kCmdSto | kCmdIack, t2);
  EXPECT_EQ(r.m.read_status(t2 + 11 * kT100k - 1) & kStatusRxAck, 0u);
  EXPECT_EQ(r.m.read_status(t2 + 11 * kT100k), kStatusRxAck | kStatusIf);
}

TEST(I2cMasterCmd, CommandWhileTipIsIgnored) {
  Rig r;
  const ps_t t0 = 0;
  r.m.write_txr(0xBA, t0);
  r.m.write_cmd(kCmdSta | kCmdWr, t0);
  const auto bus_before = r.bus.counters().bytes_written;
  r.m.write_txr(reg::kReadMode2, t0 + kUs);
  r.m.write_cmd(kCmdWr, t0 + 50 * kUs);            // still in progress: dropped
  r.m.write_cmd(kCmdWr | kCmdIack, t0 + 60 * kUs); // dropped whole, IACK included
  EXPECT_EQ(r.m.counters().ignored_commands, 2u);
  EXPECT_EQ(r.m.counters().commands, 1u);
  EXPECT_EQ(r.bus.counters().bytes_written, bus_before);
  EXPECT_EQ(r.m.busy_until(), t0 + 100 * kUs);
  EXPECT_EQ(r.m.read_status(t0 + 100 * kUs), kStatusBusy | kStatusIf);
  // At the end time exactly the core is free again.
  r.m.write_cmd(kCmdWr, t0 + 100 * kUs);
  EXPECT_EQ(r.m.counters().commands, 2u);
  EXPECT_EQ(r.cam.register_pointer(), reg::kReadMode2);
}

TEST(I2cMasterCmd, DisabledCoreIgnoresCommands) {
  Rig r;
  r.m.write_ctrl(0, 0);
  r.m.write_txr(0xBA, 0);
  r.m.write_cmd(kCmdSta | kCmdWr, 0);
  EXPECT_EQ(r.m.read_status(0), 0u);
  EXPECT_EQ(r.m.busy_until(), 0u);
  EXPECT_EQ(r.m.counters().ignored_commands, 1u);
  EXPECT_EQ(r.m.counters().commands, 0u);
  EXPECT_EQ(r.bus.counters().starts, 0u);
  // IEN without EN: still nothing, and no interrupt.
  int irqs = 0;
  r.m.set_irq([&](ps_t) { ++irqs; });
  r.m.write_ctrl(kCtrlIen, 0);
  r.m.write_cmd(kCmdSta | kCmdWr, 0);
  EXPECT_EQ(irqs, 0);
  EXPECT_EQ(r.m.counters().ignored_commands, 2u);
  // Enabled: it runs.
  r.m.write_ctrl(kCtrlEn | kCtrlIen, 0);
  r.m.write_cmd(kCmdSta | kCmdWr, 0);
  EXPECT_EQ(irqs, 1);
  EXPECT_EQ(r.m.counters().commands, 1u);
}

TEST(I2cMasterCmd, NoInterruptWithoutIen) {
  Rig r;
  int irqs = 0;
  r.m.set_irq([&](ps_t) { ++irqs; });
  EXPECT_TRUE(r.write_reg(reg::kReadMode2, 0xC000));
  EXPECT_EQ(irqs, 0);
  r.m.write_ctrl(kCtrlEn | kCtrlIen, r.now);
  EXPECT_TRUE(r.write_reg(reg::kReadMode2, 0x0000));
  EXPECT_EQ(irqs, 4);  // once per command
}

TEST(I2cMasterCmd, StartAloneLaunchesNothingAndStartStopWritesTxr) {
  Rig r;
  r.m.write_txr(0xBA, 0);
  r.m.write_cmd(kCmdSta, 0);  // the RTL waits for RD/WR/STO: nothing happens
  EXPECT_EQ(r.m.read_status(0), 0u);
  EXPECT_EQ(r.m.counters().start_only_commands, 1u);
  EXPECT_EQ(r.m.counters().commands, 0u);
  EXPECT_EQ(r.bus.counters().starts, 0u);
  r.m.write_cmd(kCmdSta | kCmdSto, 0);  // the RTL goes START -> WRITE -> STOP
  EXPECT_EQ(r.m.busy_until(), 11 * kT100k);
  EXPECT_EQ(r.bus.counters().transfers, 1u);
  EXPECT_EQ(r.m.read_status(11 * kT100k), kStatusIf);  // the camera ACKed 0xBA
}

TEST(I2cMasterSpeed, OverspeedNacksAndIsCounted) {
  Rig r;
  r.m.write_prescale(23, r.now);  // 50 MHz / 120 = 416.7 kHz > 400 kHz
  EXPECT_GT(r.m.scl_hz(), 400e3);
  EXPECT_FALSE(r.send(0xBA, kCmdSta | kCmdWr));
  EXPECT_TRUE(r.m.read_status(r.now) & kStatusRxAck);
  EXPECT_TRUE(r.m.read_status(r.now) & kStatusBusy);  // the master's own START still shows
  EXPECT_EQ(r.recv(kCmdRd | kCmdAck | kCmdSto), 0xFF);
  EXPECT_EQ(r.m.counters().overspeed_commands, 2u);
  EXPECT_EQ(r.m.counters().nacks, 1u);
  EXPECT_EQ(r.m.counters().bus_time_ps, 2 * (10 * 2'400'000u));  // T = 120 / 50 MHz
  EXPECT_EQ(r.bus.counters().starts, 0u);  // the slave saw nothing
  EXPECT_EQ(r.cam.counters().reads, 0u);
  // Exactly 400 kHz is within the limit.
  r.m.write_prescale(24, r.now);
  EXPECT_TRUE(r.write_reg(reg::kReadMode2, 0xC000));
  EXPECT_EQ(r.regs.value(reg::kReadMode2), 0xC000);
  EXPECT_EQ(r.m.counters().overspeed_commands, 2u);
}

TEST(I2cMasterSpeed, LimitIsAParameter) {
  camera::D5mRegisters regs;
  I2cBus bus;
  D5mI2cSlave cam(regs);
  bus.attach(&cam);
  I2cMasterCore m(bus, 50e6, 1e6);  // a faster slave
  m.write_prescale(11, 0);          // 833 kHz
  m.write_ctrl(kCtrlEn, 0);
  m.write_txr(0xBA, 0);
  m.write_cmd(kCmdSta | kCmdWr | kCmdSto, 0);
  EXPECT_EQ(m.read_status(m.busy_until()), kStatusIf);  // ACKed
  EXPECT_EQ(m.counters().overspeed_commands, 0u);
}

TEST(D5mI2c, TwoCamerasOnSeparateBuses) {
  Rig left, right;
  ASSERT_TRUE(left.write_reg(reg::kReadMode2, 0xC000));
  ASSERT_TRUE(right.write_reg(reg::kRowStart, 0x0040));
  EXPECT_EQ(left.regs.value(reg::kReadMode2), 0xC000);
  EXPECT_EQ(right.regs.value(reg::kReadMode2), 0x0040);
  EXPECT_EQ(left.regs.value(reg::kRowStart), 0x0036);
  EXPECT_EQ(right.regs.value(reg::kRowStart), 0x0040);
}

TEST(D5mI2c, TwoCamerasOnOneBusByAddress) {
  Rig r;  // camera at 0x5D
  camera::D5mRegisters regs2;
  D5mI2cSlave cam2(regs2, kD5mAddressSaddrHigh);
  r.bus.attach(&cam2);
  ASSERT_TRUE(r.write_reg(reg::kReadMode2, 0x8000, kD5mAddressSaddrHigh << 1));
  ASSERT_TRUE(r.write_reg(reg::kReadMode2, 0x4000));
  EXPECT_EQ(regs2.value(reg::kReadMode2), 0x8000);
  EXPECT_EQ(r.regs.value(reg::kReadMode2), 0x4000);
  EXPECT_EQ(r.read_reg(reg::kReadMode2, kD5mAddressSaddrHigh << 1), 0x8000);
  EXPECT_EQ(r.read_reg(reg::kReadMode2), 0x4000);
  EXPECT_EQ(cam2.counters().writes, 1u);
  EXPECT_EQ(r.cam.counters().writes, 1u);
}

// The bus alone, without the master: idle-line and wired-AND behaviour.
struct FixedSlave : I2cSlave {
  uint8_t addr7, data;
  bool addressed = false;
  FixedSlave(uint8_t a, uint8_t d) : addr7(a), data(d) {}
  void start() override { addressed = false; }
  bool address(uint8_t b) override { return addressed = (b >> 1) == addr7; }
  bool write_byte(uint8_t) override { return addressed; }
  uint8_t read_byte() override { return addressed ? data : 0xFF; }
  void master_ack(bool) override {}
  void stop() override { addressed = false; }
};

TEST(I2cBus, IdleLinesAndWiredAnd) {
  I2cBus bus;
  FixedSlave a(0x10, 0xF0), b(0x10, 0x3C), c(0x11, 0x00);
  bus.attach(&a);
  bus.attach(&b);
  bus.attach(&c);
  EXPECT_FALSE(bus.write_byte(0x20));  // no START: nobody listens
  EXPECT_EQ(bus.read_byte(false), 0xFF);
  EXPECT_FALSE(bus.busy());
  bus.start();
  EXPECT_TRUE(bus.busy());
  EXPECT_TRUE(bus.write_byte(0x10 << 1 | 1));  // a and b answer
  EXPECT_EQ(bus.read_byte(false), 0x30);       // 0xF0 & 0x3C: open drain
  bus.start();
  EXPECT_FALSE(bus.write_byte(0x7F << 1));     // nobody
  EXPECT_FALSE(bus.write_byte(0x00));
  EXPECT_EQ(bus.read_byte(false), 0xFF);
  bus.stop();
  EXPECT_FALSE(bus.busy());
  const auto& k = bus.counters();
  EXPECT_EQ(k.starts, 2u);
  EXPECT_EQ(k.stops, 1u);
  EXPECT_EQ(k.transfers, 2u);
  EXPECT_EQ(k.address_nacks, 1u);
  EXPECT_EQ(k.nacks, 3u);
  EXPECT_EQ(k.bytes_written, 4u);
  EXPECT_EQ(k.bytes_read, 3u);
  EXPECT_THROW(bus.attach(nullptr), std::invalid_argument);
}

}  // namespace
