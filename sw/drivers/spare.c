#include "spare.h"

#include <stddef.h>

#define SPARE(reg) (SVP_SPARE_BASE + (reg))

int spare_start(uint32_t period_cycles) {
  if (period_cycles < SPARE_PERIOD_MIN || period_cycles > SPARE_PERIOD_MAX) return DRV_ERR_ARG;
  DRV_TRY(drv_clear_bits(SPARE(SVP_SPARE_CTRL), SVP_SPARE_CTRL_ENABLE_MASK));
  DRV_TRY(drv_write(SPARE(SVP_SPARE_PERIOD), DRV_FIELD_PREP(SVP_SPARE_PERIOD_CYCLES, period_cycles)));
  return drv_set_bits(SPARE(SVP_SPARE_CTRL), SVP_SPARE_CTRL_ENABLE_MASK);
}

int spare_stop(void) { return drv_clear_bits(SPARE(SVP_SPARE_CTRL), SVP_SPARE_CTRL_ENABLE_MASK); }

int spare_counters(uint32_t *words, uint32_t *underruns, uint32_t *overruns) {
  DRV_TRY(drv_read_opt(SPARE(SVP_SPARE_WORDS), words));
  DRV_TRY(drv_read_opt(SPARE(SVP_SPARE_UNDERRUNS), underruns));
  return drv_read_opt(SPARE(SVP_SPARE_OVERRUNS), overruns);
}
