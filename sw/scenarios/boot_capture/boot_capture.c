/* boot_capture: the product's boot and capture path. Configure both cameras over I2C (the
 * chip version is checked and every register read back), program the frame buffers, read T
 * from the switches, start, and run BOARD.FRAMES processing-unit frames on the frame-done
 * interrupts; at the end no loss flag may be set. Finally the monitor is switched to the left
 * camera's buffer for two frames. The test (tests/firmware) compares the disparity frames the
 * board wrote with the golden matcher and the last monitor frame with the left gray image. */
#include "board.h"
#include "fw_check.h"
#include "memctrl.h"
#include "pu.h"
#include "stereo_app.h"
#include "vga.h"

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

  /* The left camera on the monitor: base and source are sampled at the VGA's next frame start. */
  uint32_t shown = 0, now = 0;
  FW_REQUIRE(memctrl_set_base(MEMCTRL_PORT_VGA, app.cam_buf[0][0]) == 0, "VGA base");
  FW_REQUIRE(vga_set_display(VGA_SOURCE_LEFT, false, true) == 0, "VGA display");
  FW_REQUIRE(vga_frame_count(&shown) == 0, "VGA frame count");
  for (int i = 0; i < 100 && now < shown + 2u; ++i) {
    hal_delay_us(1000);
    FW_REQUIRE(vga_frame_count(&now) == 0, "VGA frame count");
  }
  FW_CHECK(now >= shown + 2u, "the monitor showed %u frames in 100 ms", now - shown);
  uint32_t under = 0;
  FW_CHECK(vga_underflows(&under) == 0 && under == 0, "%u VGA underflows", under);
  return FW_RESULT();
}
