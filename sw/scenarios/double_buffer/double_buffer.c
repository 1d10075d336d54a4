/* double_buffer: ping-pong frame buffers switched on the camera frame-end and PU frame-done
 * interrupts give zero torn frames; with SW[17] set the same traffic runs in the thesis'
 * single-buffer layout, where the cameras (about 42 fps) overwrite lines the processing unit
 * (32.5 fps) has not read yet, and the torn-frame count (a simulation-only register fed by
 * the SSRAM shadow tags) must show it. */
#include "board.h"
#include "fw_check.h"
#include "stereo_app.h"

int scenario_double_buffer(void) {
  struct stereo_app app;
  FW_REQUIRE(stereo_boot(&app, 0) == 0, "boot failed");
  uint32_t frames = 0;
  FW_REQUIRE(board_frames(&frames) == 0 && frames > 0, "BOARD.FRAMES unreadable or 0");
  FW_REQUIRE(stereo_stream(&app, frames, 0, 0, 0, 200000u) == 0, "streaming failed");
  uint32_t torn = 0;
  FW_REQUIRE(board_torn_frames(&torn) == 0, "TORN_FRAMES unreadable");
  hal_log(HAL_LOG_INFO, "double_buffer: %s-buffered, %u frames, %u torn, %u+%u complete frames replaced",
          app.single_buffer ? "single" : "double", frames, torn, app.frames_dropped[0], app.frames_dropped[1]);
  if (app.single_buffer)
    FW_CHECK(torn > 0, "the single-buffer layout should tear frames");
  else
    FW_CHECK(torn == 0, "%u torn frames with double buffering", torn);
  return FW_RESULT();
}
