// One I2C master's register block (models/i2c/i2c_regs.h) through its TLM target socket, on the
// real OpenCores-style core and bus with a D5M sensor's two-wire slave: reset values, access
// rights, and a command whose transfer-in-progress and acknowledge are seen at their instants.
#include <gtest/gtest.h>

#include "camera/d5m_registers.h"
#include "i2c/d5m_i2c_slave.h"
#include "i2c/i2c_bus.h"
#include "i2c/i2c_regs.h"
#include "regmap_gen.h"
#include "tlm_initiator.h"

namespace {

using namespace stereovp;
using stereovp::testing::us;
namespace rm = regmap::i2c;

struct Rig {
  camera::D5mRegisters sensor;
  i2c::D5mI2cSlave slave{sensor};
  i2c::I2cBus bus;
  i2c::I2cMasterCore core{bus, 50e6};
  i2c::I2cRegs regs{"i2c_regs", core};
  stereovp::testing::TlmInitiator cpu{"cpu"};
  Rig() {
    bus.attach(&slave);
    cpu.socket.bind(regs.block().socket);
  }
};

TEST(I2cRegs, RegistersDriveTheCoreAtTheirAccessTime) {
  Rig r;
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  EXPECT_EQ(r.cpu.read(rm::PRESCALE), 0xFFFFu);
  EXPECT_EQ(r.cpu.read(rm::CTRL), 0u);
  EXPECT_EQ(r.cpu.read(rm::STATUS), 0u);
  uint32_t v = 0;
  EXPECT_EQ(r.cpu.rd(rm::TXR, &v), tlm::TLM_COMMAND_ERROR_RESPONSE);  // write-only
  EXPECT_EQ(r.cpu.rd(rm::CMD, &v), tlm::TLM_COMMAND_ERROR_RESPONSE);
  EXPECT_EQ(r.cpu.wr(rm::RXR, 1), tlm::TLM_COMMAND_ERROR_RESPONSE);   // read-only
  EXPECT_EQ(r.cpu.wr(rm::STATUS, 1), tlm::TLM_COMMAND_ERROR_RESPONSE);
  // 100 kHz (T = 10 us), enabled; START + write of the sensor's address 0xBA at 10 us.
  ASSERT_EQ(r.cpu.wr(rm::PRESCALE, 99, us(1)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.cpu.read(rm::PRESCALE, us(1)), 99u);
  EXPECT_DOUBLE_EQ(r.core.scl_hz(), 100e3);
  ASSERT_EQ(r.cpu.wr(rm::CTRL, rm::CTRL_EN_MASK, us(1)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.cpu.wr(rm::TXR, 0xBA, us(2)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.cpu.wr(rm::CMD, rm::CMD_STA_MASK | rm::CMD_WR_MASK, us(10)), tlm::TLM_OK_RESPONSE);
  // START (T) plus the byte (9 T): in progress until 110 us, then acknowledged by the sensor.
  EXPECT_EQ(r.cpu.read(rm::STATUS, us(109)) & rm::STATUS_TIP_MASK, rm::STATUS_TIP_MASK);
  const uint32_t done = r.cpu.read(rm::STATUS, us(110));
  EXPECT_EQ(done & rm::STATUS_TIP_MASK, 0u);
  EXPECT_EQ(done & rm::STATUS_RXACK_MASK, 0u);  // ACK
  EXPECT_EQ(done & rm::STATUS_IF_MASK, rm::STATUS_IF_MASK);
  EXPECT_EQ(done & rm::STATUS_BUSY_MASK, rm::STATUS_BUSY_MASK);  // no STOP yet
  EXPECT_EQ(r.core.counters().commands, 1u);
  EXPECT_EQ(r.regs.block().stats().command_errors, 4u);
}

}  // namespace
