/* continuous: the processing unit's continuous mode, as the thesis hardware ran it. One frame of
 * each camera is captured into buffer A and capture is stopped; then CTRL.CONTINUOUS makes the
 * processing unit start frame after frame on those buffers without START (its read ports
 * prefetch the next frame). START while it runs is refused with ERR_START_BUSY. Clearing
 * CONTINUOUS releases no further frame: the one already released (the read ports have prefetched
 * it by the time the previous frame is done) still finishes, so clearing it at the (N-1)th
 * frame-done interrupt gives exactly N = BOARD.FRAMES frames, each the golden result (test). */
#include "board.h"
#include "camif.h"
#include "drv_status.h"
#include "fw_check.h"
#include "irq.h"
#include "pu.h"
#include "stereo_app.h"

int scenario_continuous(void) {
  struct stereo_app app;
  FW_REQUIRE(stereo_boot(&app, 0) == 0, "boot failed");
  uint32_t frames = 0;
  FW_REQUIRE(board_frames(&frames) == 0 && frames >= 2, "BOARD.FRAMES must be at least 2");

  /* One captured frame per camera into buffer A, then capture off (before the next frame start). */
  const uint32_t ends = SVP_IRQ_LINES_CAM_LEFT_FRAME_END | SVP_IRQ_LINES_CAM_RIGHT_FRAME_END;
  FW_REQUIRE(irq_ack(ends) == 0 && irq_enable(ends) == 0, "irq setup");
  uint32_t seen[2];
  for (unsigned c = 0; c < 2; ++c) {
    struct camif_counters k;
    FW_REQUIRE(camif_counters(c, &k) == 0 && camif_capture(c, true) == 0, "capture on");
    seen[c] = k.captured;
  }
  unsigned have = 0;
  while (have != 3u) {
    const uint32_t l = irq_wait(ends, 200000u);
    FW_REQUIRE(l != 0, "no camera frame end within 200 ms");
    for (unsigned c = 0; c < 2; ++c) {
      if (!(l & (c == 0 ? SVP_IRQ_LINES_CAM_LEFT_FRAME_END : SVP_IRQ_LINES_CAM_RIGHT_FRAME_END))) continue;
      struct camif_counters k;
      FW_REQUIRE(camif_counters(c, &k) == 0, "counters");
      if (k.captured != seen[c]) {
        FW_REQUIRE(camif_capture(c, false) == 0, "capture off");
        have |= 1u << c;
      }
    }
  }
  FW_REQUIRE(irq_disable(ends) == 0, "irq disable");

  FW_REQUIRE(irq_ack(SVP_IRQ_LINES_PU_DONE) == 0 && irq_enable(SVP_IRQ_LINES_PU_DONE) == 0, "irq setup");
  FW_REQUIRE(pu_set_continuous(true) == 0, "continuous on");
  uint32_t st = 0;
  FW_CHECK(pu_status(&st) == 0 && (st & SVP_PU_STATUS_BUSY_MASK), "not busy in continuous mode: 0x%08X", st);
  FW_CHECK(pu_start() == DRV_ERR_HW, "START accepted while running continuously");
  FW_CHECK(pu_status(&st) == 0 && (st & SVP_PU_STATUS_ERR_START_BUSY_MASK), "ERR_START_BUSY not set: 0x%08X", st);
  FW_CHECK(pu_clear_errors(PU_STATUS_ERRORS) == 0, "clear");
  for (uint32_t done = 0; done < frames; ++done) {
    FW_REQUIRE(irq_wait(SVP_IRQ_LINES_PU_DONE, 100000u) != 0, "frame %u not done within 100 ms", done);
    if (done + 2u == frames) FW_REQUIRE(pu_set_continuous(false) == 0, "continuous off");
  }
  FW_CHECK(irq_wait(SVP_IRQ_LINES_PU_DONE, 60000u) == 0, "a frame after CONTINUOUS was cleared");
  uint32_t count = 0;
  FW_CHECK(pu_frame_count(&count) == 0 && count == frames, "FRAME_COUNT %u, expected %u", count, frames);
  FW_CHECK(pu_status(&st) == 0 && !(st & SVP_PU_STATUS_BUSY_MASK), "still busy: 0x%08X", st);
  FW_CHECK(stereo_check_clean(&app) == 0, "loss flags set");
  return FW_RESULT();
}
