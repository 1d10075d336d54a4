/* rectify: vertical rectification by shifting lines (thesis 2.3.1). After the normal boot the
 * two cameras get different Row Start values over I2C (left +2, right -1 source lines); the
 * sensors apply them from their next frame, so the firmware waits for one frame of each camera
 * before streaming. The outputs must equal the golden matcher on the shifted inputs (test). */
#include "board.h"
#include "camif.h"
#include "d5m.h"
#include "fw_check.h"
#include "irq.h"
#include "stereo_app.h"

static const int16_t kOffset[2] = {2, -1};

int scenario_rectify(void) {
  struct stereo_app app;
  FW_REQUIRE(stereo_boot(&app, 0) == 0, "boot failed");
  const uint32_t i2c[2] = {SVP_I2C_LEFT_BASE, SVP_I2C_RIGHT_BASE};
  for (int c = 0; c < 2; ++c) {
    uint16_t rs = 0;
    FW_REQUIRE(d5m_row_start_for(2, kOffset[c], &rs) == 0, "row start for offset %d", kOffset[c]);
    FW_REQUIRE(d5m_set_row_start(i2c[c], rs) == 0, "Row Start write failed");
    hal_log(HAL_LOG_INFO, "rectify: camera %d Row Start 0x%04X (offset %d lines)", c, rs, kOffset[c]);
  }
  /* The frame in progress keeps its settings: let one frame of each camera start after the writes. */
  const uint32_t starts = SVP_IRQ_LINES_CAM_LEFT_FRAME_START | SVP_IRQ_LINES_CAM_RIGHT_FRAME_START;
  FW_REQUIRE(irq_ack(starts) == 0 && irq_enable(starts) == 0, "irq setup");
  uint32_t seen = 0;
  while (seen != starts) {
    const uint32_t l = irq_wait(starts, 200000u);
    FW_REQUIRE(l != 0, "no camera frame start within 200 ms");
    seen |= l;
  }
  FW_REQUIRE(irq_disable(starts) == 0, "irq disable");
  uint32_t frames = 0;
  FW_REQUIRE(board_frames(&frames) == 0 && frames > 0, "BOARD.FRAMES unreadable or 0");
  FW_REQUIRE(stereo_stream(&app, frames, 0, 0, 0, 200000u) == 0, "streaming failed");
  FW_CHECK(stereo_check_clean(&app) == 0, "loss flags set after streaming");
  return FW_RESULT();
}
