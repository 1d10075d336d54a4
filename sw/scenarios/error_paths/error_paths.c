/* error_paths: every error the firmware can meet is seen by it, and none changes state.
 *   - an unmapped address, a misaligned one, a write to a read-only register and a read of a
 *     write-only one end with a bus error (HAL_BUS_ERROR);
 *   - values the hardware refuses (memory-controller policy 3, VGA source 3, a port geometry
 *     that leaves the SSRAM) end with a bus error and leave the register as it was;
 *   - I2C to an absent device address is NACKed (STATUS.RXACK), the D5M NACKs a write to a
 *     register it does not implement;
 *   - starting the processing unit with no buffers configured sets STATUS.ERR_NO_BUFFERS, with
 *     a geometry its ports do not hold ERR_GEOMETRY, and ERR_CLEAR clears them. */
#include "board.h"
#include "d5m.h"
#include "drv_status.h"
#include "fw_check.h"
#include "i2c.h"
#include "memctrl.h"
#include "pu.h"

int scenario_error_paths(void) {
  uint32_t v = 0;

  /* Bus errors. */
  FW_CHECK(hal_read32(0x7F000u, &v) == HAL_BUS_ERROR, "unmapped read not refused");
  FW_CHECK(hal_write32(SVP_PU_BASE + 0xFFCu, 1u) == HAL_BUS_ERROR, "write to a hole in a block not refused");
  FW_CHECK(hal_read32(SVP_PU_BASE + SVP_PU_THRESHOLD + 2u, &v) == HAL_BUS_ERROR, "misaligned read not refused");
  FW_CHECK(hal_write32(SVP_BOARD_BASE + SVP_BOARD_ID, 0u) == HAL_BUS_ERROR, "write to read-only ID not refused");
  FW_CHECK(hal_read32(SVP_BOARD_BASE + SVP_BOARD_ID, &v) == HAL_OK && v == SVP_BOARD_ID_RESET, "ID changed: 0x%08X", v);
  FW_CHECK(hal_read32(SVP_I2C_LEFT_BASE + SVP_I2C_TXR, &v) == HAL_BUS_ERROR, "read of write-only TXR not refused");
  FW_CHECK(hal_write32(SVP_MEMCTRL_BASE + SVP_MEMCTRL_CTRL, 3u) == HAL_BUS_ERROR, "policy 3 not refused");
  FW_CHECK(hal_read32(SVP_MEMCTRL_BASE + SVP_MEMCTRL_CTRL, &v) == HAL_OK && v == 0u, "policy changed to %u", v);
  FW_CHECK(hal_write32(SVP_VGA_BASE + SVP_VGA_DISPLAY, 3u | SVP_VGA_DISPLAY_ENABLE_MASK) == HAL_BUS_ERROR,
           "VGA source 3 not refused");
  /* A port whose frame would leave the SSRAM cannot be enabled. */
  const unsigned p = MEMCTRL_PORT_SPARE_WRITE;
  FW_CHECK(hal_write32(SVP_MEMCTRL_BASE + SVP_MEMCTRL_PORT_BASE(p), 0x7FF00u) == HAL_OK, "BASE write");
  FW_CHECK(hal_write32(SVP_MEMCTRL_BASE + SVP_MEMCTRL_PORT_WORDS_PER_LINE(p), 160u) == HAL_OK, "WPL write");
  FW_CHECK(hal_write32(SVP_MEMCTRL_BASE + SVP_MEMCTRL_PORT_STRIDE(p), 160u) == HAL_OK, "STRIDE write");
  FW_CHECK(hal_write32(SVP_MEMCTRL_BASE + SVP_MEMCTRL_PORT_LINES(p), 480u) == HAL_OK, "LINES write");
  FW_CHECK(hal_write32(SVP_MEMCTRL_BASE + SVP_MEMCTRL_PORT_CTRL(p), SVP_MEMCTRL_PORT_CTRL_ENABLE_MASK) == HAL_BUS_ERROR,
           "enabling a port beyond the SSRAM not refused");
  FW_CHECK(hal_read32(SVP_MEMCTRL_BASE + SVP_MEMCTRL_PORT_CTRL(p), &v) == HAL_OK && v == 0u, "port enabled anyway");
  /* Nor can an enabled port get a base that puts its next frame outside. */
  const struct memctrl_port_cfg ok = {0u, 160u, 160u, 10u};
  FW_CHECK(memctrl_port_setup(p, &ok) == DRV_OK, "spare port setup");
  FW_CHECK(hal_write32(SVP_MEMCTRL_BASE + SVP_MEMCTRL_PORT_BASE(p), 0x7FFF0u) == HAL_BUS_ERROR,
           "a base beyond the SSRAM accepted for an enabled port");
  FW_CHECK(hal_read32(SVP_MEMCTRL_BASE + SVP_MEMCTRL_PORT_BASE(p), &v) == HAL_OK && v == 0u, "BASE changed to 0x%X", v);
  FW_CHECK(memctrl_port_disable(p) == DRV_OK, "disable");

  /* I2C: absent device, unimplemented sensor register, and the real sensor answering. */
  FW_REQUIRE(i2c_init(SVP_I2C_LEFT_BASE, 100000u) == DRV_OK, "i2c init");
  FW_CHECK(i2c_probe(SVP_I2C_LEFT_BASE, 0x21u) == DRV_ERR_NACK, "absent I2C device 0x21 acknowledged");
  FW_CHECK(i2c_write16(SVP_I2C_LEFT_BASE, 0x21u, 0x01u, 0x1234u) == DRV_ERR_NACK, "write to absent device not NACKed");
  FW_CHECK(i2c_write16(SVP_I2C_LEFT_BASE, 0x5Du, 0xF0u, 0x1234u) == DRV_ERR_NACK,
           "write to an unimplemented D5M register not NACKed");
  uint16_t version = 0;
  FW_CHECK(d5m_read_chip_version(SVP_I2C_LEFT_BASE, &version) == DRV_OK && version == 0x1801u,
           "chip version 0x%04X", version);
  FW_CHECK(i2c_nack_count(SVP_I2C_LEFT_BASE) >= 3u, "NACKs not counted");

  /* Processing unit: no buffers, then a geometry the ports do not hold. */
  FW_CHECK(pu_setup(640u, 480u, 10u) == DRV_OK, "PU setup");
  FW_CHECK(pu_start() == DRV_ERR_HW, "PU started without buffers");
  uint32_t st = 0;
  FW_CHECK(pu_status(&st) == DRV_OK && (st & SVP_PU_STATUS_ERR_NO_BUFFERS_MASK), "ERR_NO_BUFFERS not set: 0x%08X", st);
  FW_CHECK(!(st & SVP_PU_STATUS_BUSY_MASK), "PU busy after a refused start");
  FW_CHECK(pu_clear_errors(SVP_PU_STATUS_ERR_NO_BUFFERS_MASK) == DRV_OK && pu_status(&st) == DRV_OK &&
               !(st & PU_STATUS_ERRORS),
           "ERR_CLEAR did not clear: 0x%08X", st);
  const struct memctrl_port_cfg small = {0u, 100u, 160u, 480u}; /* 400 pixels a line, not 640 */
  FW_CHECK(memctrl_port_setup(MEMCTRL_PORT_PU_LEFT, &small) == DRV_OK, "port setup");
  FW_CHECK(memctrl_port_setup(MEMCTRL_PORT_PU_RIGHT, &small) == DRV_OK, "port setup");
  FW_CHECK(memctrl_port_setup(MEMCTRL_PORT_DISPARITY, &small) == DRV_OK, "port setup");
  FW_CHECK(pu_start() == DRV_ERR_HW, "PU started on ports of another geometry");
  FW_CHECK(pu_status(&st) == DRV_OK && (st & SVP_PU_STATUS_ERR_GEOMETRY_MASK), "ERR_GEOMETRY not set: 0x%08X", st);
  for (unsigned q = MEMCTRL_PORT_PU_LEFT; q <= MEMCTRL_PORT_PU_RIGHT; ++q) FW_CHECK(memctrl_port_disable(q) == DRV_OK, "disable");
  FW_CHECK(memctrl_port_disable(MEMCTRL_PORT_DISPARITY) == DRV_OK, "disable");
  FW_CHECK(pu_clear_errors(PU_STATUS_ERRORS) == DRV_OK, "clear");
  hal_log(HAL_LOG_INFO, "error_paths: %d checks failed", fw_check_failures);
  return FW_RESULT();
}
