/* Board identity, slide switches, LEDs and run parameters. */
#ifndef STEREOVP_DRV_BOARD_H
#define STEREOVP_DRV_BOARD_H

#include <stdbool.h>
#include <stdint.h>

#include "drv_status.h"

#ifdef __cplusplus
extern "C" {
#endif


/* DRV_ERR_HW unless ID reads "SVP1" and VERSION's major is this header's. */
int board_check_id(void);
int board_switches(uint32_t *sw);
/* SWITCHES.THRESHOLD: the T to program into the processing unit. */
int board_threshold_from_switches(uint8_t *threshold);
/* SWITCHES.SINGLE_BUFFER: the scenario option for the single-buffer layout. */
int board_single_buffer_from_switches(bool *single);
/* LEDR[17:0]; other bits are DRV_ERR_ARG. */
int board_set_leds(uint32_t leds);
int board_scene_size(uint16_t *width, uint16_t *height);
/* Processing-unit frames the run asks for. */
int board_frames(uint32_t *frames);
/* Simulation only: PU frames that read more than one camera frame. */
int board_torn_frames(uint32_t *frames);

#ifdef __cplusplus
}
#endif

#endif /* STEREOVP_DRV_BOARD_H */
