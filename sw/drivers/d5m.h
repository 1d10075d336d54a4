/* TRDB-D5M (Micron MT9P001) configuration over its camera's I2C block. */
#ifndef STEREOVP_DRV_D5M_H
#define STEREOVP_DRV_D5M_H

#include <stdbool.h>
#include <stdint.h>

#include "drv_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 7-bit two-wire address with SADDR low (address bytes 0xBA write / 0xBB read). */
#define D5M_I2C_ADDR 0x5Du
#define D5M_CHIP_VERSION_VALUE 0x1801u

/* Sensor register addresses (MT9P001 data sheet). */
enum d5m_reg {
  D5M_REG_CHIP_VERSION = 0x00,
  D5M_REG_ROW_START = 0x01,
  D5M_REG_COLUMN_START = 0x02,
  D5M_REG_ROW_SIZE = 0x03,
  D5M_REG_COLUMN_SIZE = 0x04,
  D5M_REG_HORIZONTAL_BLANK = 0x05,
  D5M_REG_VERTICAL_BLANK = 0x06,
  D5M_REG_OUTPUT_CONTROL = 0x07,
  D5M_REG_SHUTTER_WIDTH_UPPER = 0x08,
  D5M_REG_SHUTTER_WIDTH_LOWER = 0x09,
  D5M_REG_PIXEL_CLOCK_CONTROL = 0x0A,
  D5M_REG_RESTART = 0x0B,
  D5M_REG_RESET = 0x0D,
  D5M_REG_PLL_CONTROL = 0x10,
  D5M_REG_PLL_CONFIG1 = 0x11,
  D5M_REG_PLL_CONFIG2 = 0x12,
  D5M_REG_READ_MODE1 = 0x1E,
  D5M_REG_READ_MODE2 = 0x20,
  D5M_REG_ROW_ADDRESS_MODE = 0x22,
  D5M_REG_COLUMN_ADDRESS_MODE = 0x23,
  D5M_REG_GREEN1_GAIN = 0x2B,
  D5M_REG_BLUE_GAIN = 0x2C,
  D5M_REG_RED_GAIN = 0x2D,
  D5M_REG_GREEN2_GAIN = 0x2E,
  D5M_REG_GLOBAL_GAIN = 0x35
};

/* Register fields and reset values used here. */
#define D5M_READ_MODE2_MIRROR_ROW 0x8000u    /* R0x20[15] */
#define D5M_READ_MODE2_MIRROR_COLUMN 0x4000u /* R0x20[14] */
#define D5M_PLL_CONTROL_POWER_ON 0x0001u     /* R0x10[0] */
#define D5M_PLL_CONTROL_USE_PLL 0x0002u      /* R0x10[1] */
#define D5M_PLL_CONFIG1_M_SHIFT 8u           /* R0x11[15:8] = M */
#define D5M_PLL_CONFIG1_N_MASK 0x003Fu       /* R0x11[5:0] = N - 1 */
#define D5M_PLL_CONFIG2_P1_MASK 0x001Fu      /* R0x12[4:0] = P1 - 1 */
#define D5M_ADDRESS_MODE_BIN_SHIFT 4u        /* R0x22/R0x23: skip [2:0], bin [5:4] */
#define D5M_GAIN_MASK 0x7F7Fu                /* gain registers: digital [14:8], x2 [6], analog [5:0] */
#define D5M_GAIN_UNITY 0x0008u               /* reset value of the gains */
#define D5M_ROW_START_RESET 0x0036u          /* first active row */
#define D5M_COLUMN_START_RESET 0x0010u       /* first active column */
#define D5M_ROW_START_MAX 2004u
#define D5M_ROW_SIZE_MAX 0x07FFu
#define D5M_COLUMN_SIZE_MAX 0x0FFFu

struct d5m_config {
  uint16_t width, height;  /* gray output pixels (one per 2x2 Bayer quad) */
  uint8_t binning;         /* 1, 2 or 4: skip = bin = binning */
  int16_t vertical_offset; /* source lines: Row Start = 0x36 + 2 * binning * offset */
  uint32_t xclkin_hz, pixclk_hz;
  uint16_t shutter_width; /* Shutter Width Lower (Upper is 0) */
  uint16_t gain_green1, gain_blue, gain_red, gain_green2;
  bool mirror_row, mirror_column;
};

/* The platform's direct configuration (platform/board.cpp configure_sensor): binning 2, offset
 * 0, 25 MHz -> 96 MHz, shutter 0x0300, unity (reset) gains, no mirroring (Read Mode 2 at reset). */
void d5m_default_config(struct d5m_config *cfg, uint16_t width, uint16_t height);

/* Row Start for a vertical offset in source lines; DRV_ERR_ARG outside 0..D5M_ROW_START_MAX. */
int d5m_row_start_for(uint8_t binning, int16_t vertical_offset, uint16_t *row_start);

/* R0x11 / R0x12 giving exactly pixclk_hz from xclkin_hz, found as camera::pll_settings_for()
 * does (first N in 1..64, P1 in 1..32 with integer M 16..255 and VCO 180..360 MHz);
 * DRV_ERR_ARG when none does. 25 MHz -> 96 MHz gives 0xC018 / 0x0001 (M 192, N 25, P1 2). */
int d5m_pll_settings(uint32_t xclkin_hz, uint32_t pixclk_hz, uint16_t *config1, uint16_t *config2);

int d5m_read_chip_version(uint32_t i2c_base, uint16_t *version);

/* Checks the chip version (else DRV_ERR_HW), then writes in the Terasic I2C_CCD_Config order:
 * Read Mode 2 (mirror bits only), exposure, PLL power-on, PLL config, 1 ms lock, PLL use,
 * row/column start, sizes, address modes, gains. Blanking stays at reset. Every register
 * written is read back (DRV_ERR_VERIFY on a mismatch). Geometry applies from the next frame. */
int d5m_configure(uint32_t i2c_base, const struct d5m_config *cfg);

/* Writes and verifies Row Start (0..D5M_ROW_START_MAX), e.g. for rectification. */
int d5m_set_row_start(uint32_t i2c_base, uint16_t row_start);

/* One register write followed by its read-back. */
int d5m_write_verified(uint32_t i2c_base, uint8_t reg, uint16_t value);

#ifdef __cplusplus
}
#endif

#endif /* STEREOVP_DRV_D5M_H */
