/* spare_port_traffic: while the stereo system streams, the copy engine on the spare ports
 * (R3 -> W3) adds memory traffic, faster step by step: PERIOD = 64, 32, 16, 12, 10, 8, 7, 6,
 * 5, 4, 3, 2 controller cycles per word (each word is read and written: 2 / PERIOD of the
 * SSRAM's word slots). Each step runs for one processing-unit frame; the firmware then reads the
 * controller's loss flags and the copy engine's counters. The first step with a loss is where
 * the memory budget ends; the firmware stops the copy traffic there, clears the flags and checks
 * that the system streams clean again. The run lost data on purpose (exit status 4). */
#include "board.h"
#include "drv_status.h"
#include "fw_check.h"
#include "memctrl.h"
#include "spare.h"
#include "stereo_app.h"

static const uint32_t kPeriods[] = {64, 32, 16, 12, 10, 8, 7, 6, 5, 4, 3, 2};
#define STEPS (sizeof kPeriods / sizeof kPeriods[0])

struct sweep {
  unsigned step;
  int loss_step; /* -1 until a loss is seen */
  uint32_t words_at_loss;
};

static int after_frame(struct stereo_app *app, uint32_t frame, void *ctx) {
  (void)app;
  struct sweep *s = (struct sweep *)ctx;
  if (s->loss_step >= 0) return DRV_OK; /* recovery frames */
  uint32_t err = 0, words = 0, under = 0, over = 0, cycles = 0, busy = 0;
  DRV_TRY(memctrl_errors(&err));
  DRV_TRY(spare_counters(&words, &under, &over));
  DRV_TRY(memctrl_cycles(&cycles, &busy));
  hal_log(HAL_LOG_INFO, "spare: frame %u, PERIOD %u: %u words copied, %u underruns, %u overruns, ERR_STATUS 0x%04X",
          frame, kPeriods[s->step], words, under, over, err);
  if (err) {
    s->loss_step = (int)s->step;
    s->words_at_loss = words;
    hal_log(HAL_LOG_INFO, "spare: loss begins at PERIOD %u (the copy takes %u %% of the controller's word slots)",
            kPeriods[s->step], 200u / kPeriods[s->step]);
    DRV_TRY(spare_stop());
    DRV_TRY(memctrl_clear_errors(MEMCTRL_ERR_ALL));
    return DRV_OK;
  }
  if (s->step + 1 >= STEPS) return DRV_OK;
  ++s->step;
  DRV_TRY(spare_stop());
  return spare_start(kPeriods[s->step]);
}

int scenario_spare_port_traffic(void) {
  struct stereo_app app;
  FW_REQUIRE(stereo_boot(&app, 0) == 0, "boot failed");
  /* Copy 100 lines of 160 words from just after the six frame buffers to the next 16000 words. */
  const struct memctrl_port_cfg src = {app.spare_base, 160u, 160u, 100u};
  const struct memctrl_port_cfg dst = {app.spare_base + 16000u, 160u, 160u, 100u};
  FW_REQUIRE(memctrl_port_setup(MEMCTRL_PORT_SPARE_READ, &src) == DRV_OK, "spare read port");
  FW_REQUIRE(memctrl_port_setup(MEMCTRL_PORT_SPARE_WRITE, &dst) == DRV_OK, "spare write port");
  struct sweep s = {0u, -1, 0u};
  FW_REQUIRE(spare_start(kPeriods[0]) == DRV_OK, "copy engine start");
  /* Two frames to settle, one per step, then two clean frames after the stop. */
  FW_REQUIRE(stereo_stream(&app, 2, 0, 0, 0, 200000u) == 0, "streaming failed");
  uint32_t target = 2;
  while (s.loss_step < 0 && s.step + 1 < STEPS) {
    ++target;
    FW_REQUIRE(stereo_stream(&app, target, 0, after_frame, &s, 200000u) == 0, "streaming failed");
  }
  FW_REQUIRE(s.loss_step >= 0, "no loss up to PERIOD %u: the budget holds even then", kPeriods[STEPS - 1]);
  FW_REQUIRE(spare_stop() == DRV_OK, "copy engine stop");
  FW_REQUIRE(memctrl_clear_errors(MEMCTRL_ERR_ALL) == DRV_OK, "clear");
  FW_REQUIRE(stereo_stream(&app, target + 2, 0, 0, 0, 200000u) == 0, "streaming failed after the stop");
  uint32_t err = 0;
  FW_CHECK(memctrl_errors(&err) == DRV_OK && err == 0, "loss continues after the copy stopped: 0x%04X", err);
  hal_log(HAL_LOG_INFO, "spare_port_traffic: clean at PERIOD %u, loss at PERIOD %u", s.loss_step > 0 ? kPeriods[s.loss_step - 1] : 0u,
          kPeriods[s.loss_step]);
  return FW_RESULT();
}
