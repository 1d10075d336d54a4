/* myfw: boots the stereo board and streams two frames through the processing unit.
 *
 * Boot: board identity, both D5M sensors over I2C, the frame buffers on the memory-controller
 * ports, the processing unit (T from the switches, i.e. --threshold) and the VGA. Then the
 * streaming loop double-buffers on the camera frame-end interrupts, starts the processing unit
 * on each complete pair and shows each finished disparity frame on the monitor. */
#include <stereovp/firmware.h>

static int before_start(struct stereo_app *app, uint32_t frame, void *ctx) {
  (void)ctx;
  hal_log(HAL_LOG_INFO, "myfw: frame %u starts at %llu us (T = %u)", frame, (unsigned long long)hal_time_us(),
          app->threshold);
  return 0;
}

int stereovp_firmware_main(void) {
  struct stereo_app app;
  const struct stereo_boot_opts opts = {{0, 0}, 100000u}; /* no row offsets, I2C at 100 kHz */
  FW_REQUIRE(stereo_boot(&app, &opts) == 0, "boot failed");

  const uint32_t frames = 2;
  FW_REQUIRE(stereo_stream(&app, frames, before_start, 0, 0, 200000u) == 0, "streaming failed");

  uint32_t done = 0, cycles = 0, stalls = 0;
  FW_CHECK(pu_frame_count(&done) == 0 && done == frames, "PU.FRAME_COUNT %u, expected %u", done, frames);
  FW_CHECK(pu_last_frame(&cycles, &stalls) == 0 && cycles > 0, "PU.LAST_CYCLES unreadable");
  FW_CHECK(stereo_check_clean(&app) == 0, "loss flags set after streaming");
  hal_log(HAL_LOG_INFO, "myfw: %u frames streamed (last frame %u cycles, %u stalls)", done, cycles, stalls);
  return FW_RESULT();
}
