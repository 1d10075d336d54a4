#include "memctrl.h"

#include <stddef.h>

#define MC(reg) (SVP_MEMCTRL_BASE + (reg))

static int memctrl_write_verified(uint32_t addr, uint32_t value) {
  uint32_t back;
  DRV_TRY(drv_write(addr, value));
  DRV_TRY(drv_read(addr, &back));
  return back == value ? DRV_OK : DRV_ERR_VERIFY;
}

int memctrl_port_setup(unsigned port, const struct memctrl_port_cfg *cfg) {
  if (port >= SVP_MEMCTRL_PORT_COUNT || !cfg) return DRV_ERR_ARG;
  if (cfg->base > DRV_FIELD_MAX(SVP_MEMCTRL_PORT_BASE_ADDR)) return DRV_ERR_ARG;
  if (cfg->words_per_line == 0 || cfg->words_per_line >= MEMCTRL_SRAM_WORDS || cfg->lines == 0) return DRV_ERR_ARG;
  if (cfg->lines > 1 && cfg->stride < cfg->words_per_line) return DRV_ERR_ARG;
  const uint64_t end = (uint64_t)cfg->base + (uint64_t)cfg->stride * (cfg->lines - 1u) + cfg->words_per_line;
  if (end > MEMCTRL_SRAM_WORDS) return DRV_ERR_ARG;

  DRV_TRY(drv_clear_bits(MC(SVP_MEMCTRL_PORT_CTRL(port)), SVP_MEMCTRL_PORT_CTRL_ENABLE_MASK));
  DRV_TRY(memctrl_write_verified(MC(SVP_MEMCTRL_PORT_BASE(port)), DRV_FIELD_PREP(SVP_MEMCTRL_PORT_BASE_ADDR, cfg->base)));
  DRV_TRY(memctrl_write_verified(MC(SVP_MEMCTRL_PORT_WORDS_PER_LINE(port)), cfg->words_per_line));
  DRV_TRY(memctrl_write_verified(MC(SVP_MEMCTRL_PORT_STRIDE(port)), cfg->stride));
  DRV_TRY(memctrl_write_verified(MC(SVP_MEMCTRL_PORT_LINES(port)), cfg->lines));
  return drv_set_bits(MC(SVP_MEMCTRL_PORT_CTRL(port)), SVP_MEMCTRL_PORT_CTRL_ENABLE_MASK);
}

int memctrl_port_disable(unsigned port) {
  if (port >= SVP_MEMCTRL_PORT_COUNT) return DRV_ERR_ARG;
  return drv_clear_bits(MC(SVP_MEMCTRL_PORT_CTRL(port)), SVP_MEMCTRL_PORT_CTRL_ENABLE_MASK);
}

int memctrl_set_base(unsigned port, uint32_t base) {
  if (port >= SVP_MEMCTRL_PORT_COUNT || base > DRV_FIELD_MAX(SVP_MEMCTRL_PORT_BASE_ADDR)) return DRV_ERR_ARG;
  return drv_write(MC(SVP_MEMCTRL_PORT_BASE(port)), DRV_FIELD_PREP(SVP_MEMCTRL_PORT_BASE_ADDR, base));
}

int memctrl_set_policy(unsigned policy) {
  uint32_t v;
  if (policy > MEMCTRL_POLICY_FIXED_PRIORITY) return DRV_ERR_ARG; /* 3 is a bus error */
  DRV_TRY(drv_read(MC(SVP_MEMCTRL_CTRL), &v));
  v = (v & ~SVP_MEMCTRL_CTRL_POLICY_MASK) | DRV_FIELD_PREP(SVP_MEMCTRL_CTRL_POLICY, policy);
  return drv_write(MC(SVP_MEMCTRL_CTRL), v);
}

int memctrl_errors(uint32_t *err_status) {
  if (!err_status) return DRV_ERR_ARG;
  return drv_read(MC(SVP_MEMCTRL_ERR_STATUS), err_status);
}

int memctrl_clear_errors(uint32_t mask) {
  if (mask & ~MEMCTRL_ERR_ALL) return DRV_ERR_ARG;
  return drv_write(MC(SVP_MEMCTRL_ERR_CLEAR), mask);
}

int memctrl_port_words(unsigned port, uint32_t *words) {
  if (port >= SVP_MEMCTRL_PORT_COUNT || !words) return DRV_ERR_ARG;
  return drv_read(MC(SVP_MEMCTRL_PORT_WORDS(port)), words);
}

int memctrl_port_frames(unsigned port, uint32_t *frames) {
  if (port >= SVP_MEMCTRL_PORT_COUNT || !frames) return DRV_ERR_ARG;
  return drv_read(MC(SVP_MEMCTRL_PORT_FRAMES(port)), frames);
}

int memctrl_port_high_water(unsigned port, uint32_t *level) {
  if (port >= SVP_MEMCTRL_PORT_COUNT || !level) return DRV_ERR_ARG;
  return drv_read(MC(SVP_MEMCTRL_PORT_HIGH_WATER(port)), level);
}

int memctrl_cycles(uint32_t *cycles, uint32_t *busy_cycles) {
  DRV_TRY(drv_read_opt(MC(SVP_MEMCTRL_CYCLES), cycles));
  return drv_read_opt(MC(SVP_MEMCTRL_BUSY_CYCLES), busy_cycles);
}
