/* boot_capture: the product's boot and capture path. Configure both cameras over I2C (the
 * chip version is checked and every register read back), program the frame buffers, read T
 * from the switches, start, and run BOARD.FRAMES processing-unit frames on the frame-done
 * interrupts; at the end no loss flag may be set. The test (tests/firmware) compares the
 * disparity frames the board wrote with the golden matcher. */
#include "board.h"
#include "fw_check.h"
#include "pu.h"
#include "stereo_app.h"

int scenario_boot_capture(void) {
  struct stereo_app app;
  const struct stereo_boot_opts opts = {{0, 0}, 100000u};
  FW_REQUIRE(stereo_boot(&app, &opts) == 0, "boot failed");
  uint32_t frames = 0;
  FW_REQUIRE(board_frames(&frames) == 0 && frames > 0, "BOARD.FRAMES unreadable or 0");
  FW_REQUIRE(stereo_stream(&app, frames, 0, 0, 0, 200000u) == 0, "streaming failed");
  uint32_t done = 0, cycles = 0, stalls = 0;
  FW_CHECK(pu_frame_count(&done) == 0 && done == frames, "PU.FRAME_COUNT %u, expected %u", done, frames);
  FW_CHECK(pu_last_frame(&cycles, &stalls) == 0 && cycles > 0, "PU.LAST_CYCLES unreadable");
  hal_log(HAL_LOG_INFO, "boot_capture: %u frames, last %u cycles (%u stalls)", done, cycles, stalls);
  FW_CHECK(stereo_check_clean(&app) == 0, "loss flags set after streaming");
  uint32_t torn = 0;
  FW_CHECK(board_torn_frames(&torn) == 0 && torn == 0, "%u torn frames", torn);
  return FW_RESULT();
}
