#include "pu.h"

#include <stddef.h>

#define PU(reg) (SVP_PU_BASE + (reg))

int pu_setup(uint16_t width, uint16_t height, uint8_t threshold) {
  unsigned window;
  DRV_TRY(pu_caps(&window, NULL, NULL));
  if (width == 0 || height == 0 || width > PU_MAX_WIDTH || width < window || height < window) return DRV_ERR_ARG;
  DRV_TRY(drv_write(PU(SVP_PU_WIDTH), DRV_FIELD_PREP(SVP_PU_WIDTH_VALUE, width)));
  DRV_TRY(drv_write(PU(SVP_PU_HEIGHT), DRV_FIELD_PREP(SVP_PU_HEIGHT_VALUE, height)));
  return pu_set_threshold(threshold);
}

int pu_set_threshold(uint8_t threshold) {
  return drv_write(PU(SVP_PU_THRESHOLD), DRV_FIELD_PREP(SVP_PU_THRESHOLD_T, threshold));
}

int pu_start(void) {
  uint32_t ctrl, status;
  DRV_TRY(drv_write(PU(SVP_PU_ERR_CLEAR), PU_STATUS_ERRORS));
  DRV_TRY(drv_read(PU(SVP_PU_CTRL), &ctrl));
  DRV_TRY(drv_write(PU(SVP_PU_CTRL), ctrl | SVP_PU_CTRL_START_MASK));
  DRV_TRY(drv_read(PU(SVP_PU_STATUS), &status));
  return (status & PU_STATUS_ERRORS) ? DRV_ERR_HW : DRV_OK;
}

int pu_set_continuous(bool on) {
  uint32_t ctrl;
  DRV_TRY(drv_read(PU(SVP_PU_CTRL), &ctrl));
  ctrl &= ~(SVP_PU_CTRL_START_MASK | SVP_PU_CTRL_CONTINUOUS_MASK); /* no START with it */
  if (on) ctrl |= SVP_PU_CTRL_CONTINUOUS_MASK;
  return drv_write(PU(SVP_PU_CTRL), ctrl);
}

int pu_status(uint32_t *status) {
  if (!status) return DRV_ERR_ARG;
  return drv_read(PU(SVP_PU_STATUS), status);
}

int pu_clear_errors(uint32_t mask) {
  if (mask & ~PU_STATUS_ERRORS) return DRV_ERR_ARG;
  return drv_write(PU(SVP_PU_ERR_CLEAR), mask);
}

int pu_frame_count(uint32_t *frames) {
  if (!frames) return DRV_ERR_ARG;
  return drv_read(PU(SVP_PU_FRAME_COUNT), frames);
}

int pu_caps(unsigned *window, unsigned *range, unsigned *arch) {
  uint32_t caps;
  DRV_TRY(drv_read(PU(SVP_PU_CAPS), &caps));
  if (window) *window = DRV_FIELD_GET(caps, SVP_PU_CAPS_WINDOW);
  if (range) *range = DRV_FIELD_GET(caps, SVP_PU_CAPS_RANGE);
  if (arch) *arch = DRV_FIELD_GET(caps, SVP_PU_CAPS_ARCH);
  return DRV_OK;
}

int pu_last_frame(uint32_t *cycles, uint32_t *stalls) {
  DRV_TRY(drv_read_opt(PU(SVP_PU_LAST_CYCLES), cycles));
  return drv_read_opt(PU(SVP_PU_LAST_STALLS), stalls);
}
