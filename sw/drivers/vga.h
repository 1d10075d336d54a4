/* VGA output: what the monitor shows and the scan-out counters. */
#ifndef STEREOVP_DRV_VGA_H
#define STEREOVP_DRV_VGA_H

#include <stdbool.h>
#include <stdint.h>

#include "drv_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* DISPLAY.SOURCE values. */
#define VGA_SOURCE_DISPARITY 0u
#define VGA_SOURCE_LEFT 1u
#define VGA_SOURCE_RIGHT 2u

/* Source, JET colour map and output enable, sampled at the next VGA frame start. The pixels
 * come from memory-controller port MEMCTRL_PORT_VGA, whose base the caller sets. */
int vga_set_display(unsigned source, bool false_colour, bool enable);
int vga_frame_count(uint32_t *frames);
/* Words the scan-out found missing in its FIFO. */
int vga_underflows(uint32_t *words);

#ifdef __cplusplus
}
#endif

#endif /* STEREOVP_DRV_VGA_H */
