#include "vga.h"

#include <stddef.h>

int vga_set_display(unsigned source, bool false_colour, bool enable) {
  if (source > VGA_SOURCE_RIGHT) return DRV_ERR_ARG; /* 3 is a bus error */
  const uint32_t v = DRV_FIELD_PREP(SVP_VGA_DISPLAY_SOURCE, source) |
                     DRV_FIELD_PREP(SVP_VGA_DISPLAY_FALSE_COLOUR, false_colour ? 1u : 0u) |
                     DRV_FIELD_PREP(SVP_VGA_DISPLAY_ENABLE, enable ? 1u : 0u);
  return drv_write(SVP_VGA_BASE + SVP_VGA_DISPLAY, v);
}

int vga_frame_count(uint32_t *frames) {
  if (!frames) return DRV_ERR_ARG;
  return drv_read(SVP_VGA_BASE + SVP_VGA_FRAME_COUNT, frames);
}

int vga_underflows(uint32_t *words) {
  if (!words) return DRV_ERR_ARG;
  return drv_read(SVP_VGA_BASE + SVP_VGA_UNDERFLOWS, words);
}
