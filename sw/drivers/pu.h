/* Processing unit (SAD disparity core): geometry, threshold, start, status and counters. */
#ifndef STEREOVP_DRV_PU_H
#define STEREOVP_DRV_PU_H

#include <stdbool.h>
#include <stdint.h>

#include "drv_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Widest image the line buffers hold (regmap: WIDTH is window size .. 1024). */
#define PU_MAX_WIDTH 1024u
/* STATUS error bits (ERR_CLEAR uses the same positions). */
#define PU_STATUS_ERRORS \
  (SVP_PU_STATUS_ERR_NO_BUFFERS_MASK | SVP_PU_STATUS_ERR_GEOMETRY_MASK | SVP_PU_STATUS_ERR_START_BUSY_MASK)

/* WIDTH (CAPS window .. PU_MAX_WIDTH), HEIGHT (>= CAPS window), THRESHOLD; all sampled at the
 * next frame start. */
int pu_setup(uint16_t width, uint16_t height, uint8_t threshold);
int pu_set_threshold(uint8_t threshold);
/* Clears the sticky error bits, writes CTRL.START (CONTINUOUS kept) and reads STATUS:
 * DRV_ERR_HW when the start was refused (the error bits stay set for pu_status). */
int pu_start(void);
/* Back-to-back frames on/off. */
int pu_set_continuous(bool on);
int pu_status(uint32_t *status);
/* Clears STATUS error bits (mask within PU_STATUS_ERRORS). */
int pu_clear_errors(uint32_t mask);
int pu_frame_count(uint32_t *frames);
/* The synthesized architecture; any pointer may be NULL. */
int pu_caps(unsigned *window, unsigned *range, unsigned *arch);
/* Cycles and stall cycles of the last frame done; either pointer may be NULL. */
int pu_last_frame(uint32_t *cycles, uint32_t *stalls);

#ifdef __cplusplus
}
#endif

#endif /* STEREOVP_DRV_PU_H */
