#include "board.h"

#include <stddef.h>

#define BOARD(reg) (SVP_BOARD_BASE + (reg))

int board_check_id(void) {
  uint32_t id, version;
  DRV_TRY(drv_read(BOARD(SVP_BOARD_ID), &id));
  DRV_TRY(drv_read(BOARD(SVP_BOARD_VERSION), &version));
  if (id != SVP_BOARD_ID_RESET || DRV_FIELD_GET(version, SVP_BOARD_VERSION_MAJOR) != DRV_FIELD_GET(SVP_REGMAP_VERSION, SVP_BOARD_VERSION_MAJOR))
    return DRV_ERR_HW;
  return DRV_OK;
}

int board_switches(uint32_t *sw) {
  if (!sw) return DRV_ERR_ARG;
  return drv_read(BOARD(SVP_BOARD_SWITCHES), sw);
}

int board_threshold_from_switches(uint8_t *threshold) {
  uint32_t sw;
  if (!threshold) return DRV_ERR_ARG;
  DRV_TRY(board_switches(&sw));
  *threshold = (uint8_t)DRV_FIELD_GET(sw, SVP_BOARD_SWITCHES_THRESHOLD);
  return DRV_OK;
}

int board_single_buffer_from_switches(bool *single) {
  uint32_t sw;
  if (!single) return DRV_ERR_ARG;
  DRV_TRY(board_switches(&sw));
  *single = DRV_FIELD_GET(sw, SVP_BOARD_SWITCHES_SINGLE_BUFFER) != 0;
  return DRV_OK;
}

int board_set_leds(uint32_t leds) {
  if (leds & ~SVP_BOARD_LEDS_RED_MASK) return DRV_ERR_ARG;
  return drv_write(BOARD(SVP_BOARD_LEDS), DRV_FIELD_PREP(SVP_BOARD_LEDS_RED, leds));
}

int board_scene_size(uint16_t *width, uint16_t *height) {
  uint32_t v;
  DRV_TRY(drv_read(BOARD(SVP_BOARD_SCENE_SIZE), &v));
  if (width) *width = (uint16_t)DRV_FIELD_GET(v, SVP_BOARD_SCENE_SIZE_WIDTH);
  if (height) *height = (uint16_t)DRV_FIELD_GET(v, SVP_BOARD_SCENE_SIZE_HEIGHT);
  return DRV_OK;
}

int board_frames(uint32_t *frames) {
  if (!frames) return DRV_ERR_ARG;
  return drv_read(BOARD(SVP_BOARD_FRAMES), frames);
}

int board_torn_frames(uint32_t *frames) {
  if (!frames) return DRV_ERR_ARG;
  return drv_read(BOARD(SVP_BOARD_TORN_FRAMES), frames);
}
