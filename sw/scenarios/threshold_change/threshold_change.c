/* threshold_change: T changes between frames. Frame k is started with T = kThresholds[k % 6];
 * the processing unit samples THRESHOLD when a frame starts, so frame k must be the golden
 * matcher's result at that T (checked by the test against stats.json's per-frame threshold and
 * against this table). */
#include "board.h"
#include "fw_check.h"
#include "pu.h"
#include "stereo_app.h"

static const uint8_t kThresholds[6] = {10, 0, 40, 255, 3, 120};

static int set_threshold(struct stereo_app *app, uint32_t frame, void *ctx) {
  (void)app;
  (void)ctx;
  const uint8_t t = kThresholds[frame % 6u];
  hal_log(HAL_LOG_INFO, "threshold_change: frame %u with T = %u", frame, t);
  return pu_set_threshold(t);
}

int scenario_threshold_change(void) {
  struct stereo_app app;
  FW_REQUIRE(stereo_boot(&app, 0) == 0, "boot failed");
  uint32_t frames = 0;
  FW_REQUIRE(board_frames(&frames) == 0 && frames > 0, "BOARD.FRAMES unreadable or 0");
  FW_REQUIRE(stereo_stream(&app, frames, set_threshold, 0, 0, 200000u) == 0, "streaming failed");
  FW_CHECK(stereo_check_clean(&app) == 0, "loss flags set after streaming");
  return FW_RESULT();
}
