#include "d5m.h"

#include <stddef.h>

#include "i2c.h"

/* PLL limits (MT9P001 data sheet), as camera::pll_settings_for() applies them. */
#define D5M_PLL_M_MIN 16u
#define D5M_PLL_M_MAX 255u
#define D5M_PLL_N_MAX 64u
#define D5M_PLL_P1_MAX 32u
#define D5M_PLL_VCO_MIN_HZ 180000000ull
#define D5M_PLL_VCO_MAX_HZ 360000000ull
#define D5M_PLL_LOCK_US 1000u

void d5m_default_config(struct d5m_config *cfg, uint16_t width, uint16_t height) {
  if (!cfg) return;
  cfg->width = width;
  cfg->height = height;
  cfg->binning = 2;
  cfg->vertical_offset = 0;
  cfg->xclkin_hz = 25000000u;
  cfg->pixclk_hz = 96000000u;
  cfg->shutter_width = 0x0300u;
  cfg->gain_green1 = cfg->gain_blue = cfg->gain_red = cfg->gain_green2 = D5M_GAIN_UNITY;
  cfg->mirror_row = cfg->mirror_column = false;
}

int d5m_row_start_for(uint8_t binning, int16_t vertical_offset, uint16_t *row_start) {
  if (binning != 1 && binning != 2 && binning != 4) return DRV_ERR_ARG;
  const int32_t r = (int32_t)D5M_ROW_START_RESET + 2 * (int32_t)binning * vertical_offset;
  if (r < 0 || r > (int32_t)D5M_ROW_START_MAX) return DRV_ERR_ARG;
  if (row_start) *row_start = (uint16_t)r;
  return DRV_OK;
}

int d5m_pll_settings(uint32_t xclkin_hz, uint32_t pixclk_hz, uint16_t *config1, uint16_t *config2) {
  if (xclkin_hz == 0 || pixclk_hz == 0) return DRV_ERR_ARG;
  for (uint32_t n = 1; n <= D5M_PLL_N_MAX; ++n)
    for (uint32_t p1 = 1; p1 <= D5M_PLL_P1_MAX; ++p1) {
      /* f_PIXCLK = f_XCLKIN * M / (N * P1): M must be an integer. */
      const uint64_t num = (uint64_t)pixclk_hz * n * p1;
      if (num % xclkin_hz) continue;
      const uint64_t m = num / xclkin_hz;
      if (m < D5M_PLL_M_MIN || m > D5M_PLL_M_MAX) continue;
      const uint64_t vco_n = (uint64_t)xclkin_hz * m; /* VCO * N */
      if (vco_n < D5M_PLL_VCO_MIN_HZ * n || vco_n > D5M_PLL_VCO_MAX_HZ * n) continue;
      if (config1) *config1 = (uint16_t)(m << D5M_PLL_CONFIG1_M_SHIFT | ((n - 1u) & D5M_PLL_CONFIG1_N_MASK));
      if (config2) *config2 = (uint16_t)((p1 - 1u) & D5M_PLL_CONFIG2_P1_MASK);
      return DRV_OK;
    }
  return DRV_ERR_ARG;
}

int d5m_read_chip_version(uint32_t i2c_base, uint16_t *version) {
  return i2c_read16(i2c_base, D5M_I2C_ADDR, D5M_REG_CHIP_VERSION, version);
}

int d5m_write_verified(uint32_t i2c_base, uint8_t reg, uint16_t value) {
  uint16_t back;
  DRV_TRY(i2c_write16(i2c_base, D5M_I2C_ADDR, reg, value));
  DRV_TRY(i2c_read16(i2c_base, D5M_I2C_ADDR, reg, &back));
  return back == value ? DRV_OK : DRV_ERR_VERIFY;
}

int d5m_set_row_start(uint32_t i2c_base, uint16_t row_start) {
  if (row_start > D5M_ROW_START_MAX) return DRV_ERR_ARG;
  return d5m_write_verified(i2c_base, D5M_REG_ROW_START, row_start);
}

int d5m_configure(uint32_t i2c_base, const struct d5m_config *cfg) {
  if (!cfg || cfg->width == 0 || cfg->height == 0) return DRV_ERR_ARG;
  const uint32_t b = cfg->binning;
  uint16_t row_start, pll1, pll2;
  DRV_TRY(d5m_row_start_for(cfg->binning, cfg->vertical_offset, &row_start));
  const uint32_t row_size = 2u * cfg->height * b - 1u, column_size = 2u * cfg->width * b - 1u;
  if (row_size > D5M_ROW_SIZE_MAX || column_size > D5M_COLUMN_SIZE_MAX) return DRV_ERR_ARG;
  /* Skip = binning - 1; bin field 3 for 4x (2 is not a valid binning). */
  const uint16_t mode = (uint16_t)((b - 1u) | ((b == 4u ? 3u : b - 1u) << D5M_ADDRESS_MODE_BIN_SHIFT));
  const uint16_t gains[4] = {cfg->gain_green1, cfg->gain_blue, cfg->gain_red, cfg->gain_green2};
  for (unsigned i = 0; i < 4; ++i)
    if (gains[i] & (uint16_t)~D5M_GAIN_MASK) return DRV_ERR_ARG; /* reserved bits read back 0 */
  DRV_TRY(d5m_pll_settings(cfg->xclkin_hz, cfg->pixclk_hz, &pll1, &pll2));

  uint16_t v;
  DRV_TRY(d5m_read_chip_version(i2c_base, &v));
  if (v != D5M_CHIP_VERSION_VALUE) return DRV_ERR_HW;

  /* Read Mode 2: only the mirror bits change, the reserved ones keep their values. */
  DRV_TRY(i2c_read16(i2c_base, D5M_I2C_ADDR, D5M_REG_READ_MODE2, &v));
  v = (uint16_t)(v & ~(D5M_READ_MODE2_MIRROR_ROW | D5M_READ_MODE2_MIRROR_COLUMN));
  if (cfg->mirror_row) v |= D5M_READ_MODE2_MIRROR_ROW;
  if (cfg->mirror_column) v |= D5M_READ_MODE2_MIRROR_COLUMN;
  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_READ_MODE2, v));

  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_SHUTTER_WIDTH_UPPER, 0));
  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_SHUTTER_WIDTH_LOWER, cfg->shutter_width));

  /* PLL: power on, configure, let it lock, then switch PIXCLK to it. */
  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_PLL_CONTROL, D5M_PLL_CONTROL_POWER_ON));
  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_PLL_CONFIG1, pll1));
  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_PLL_CONFIG2, pll2));
  hal_delay_us(D5M_PLL_LOCK_US);
  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_PLL_CONTROL, D5M_PLL_CONTROL_POWER_ON | D5M_PLL_CONTROL_USE_PLL));

  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_ROW_START, row_start));
  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_COLUMN_START, D5M_COLUMN_START_RESET));
  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_ROW_SIZE, (uint16_t)row_size));
  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_COLUMN_SIZE, (uint16_t)column_size));
  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_ROW_ADDRESS_MODE, mode));
  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_COLUMN_ADDRESS_MODE, mode));

  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_GREEN1_GAIN, cfg->gain_green1));
  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_BLUE_GAIN, cfg->gain_blue));
  DRV_TRY(d5m_write_verified(i2c_base, D5M_REG_RED_GAIN, cfg->gain_red));
  return d5m_write_verified(i2c_base, D5M_REG_GREEN2_GAIN, cfg->gain_green2);
}
