/* The monitor pointed at the disparity buffer the PU writes first (PORT6 base set to it before
 * frame 0 starts, where stereo_boot shows the other one): the monitor shows frame 0 while it is
 * being written, and the board counts those monitor frames as display tears
 * (docs/platform.md, "Frame buffers and hand-over"). */
#include <stereovp/firmware.h>

#include "drv_status.h"
#include "memctrl.h"
#include "stereo_app.h"

static int show_pu_output(struct stereo_app *app, uint32_t frame, void *ctx) {
  (void)ctx;
  return frame == 0u ? memctrl_set_base(MEMCTRL_PORT_VGA, app->disp_buf[0]) : DRV_OK;
}

int stereovp_firmware_main(void) {
  struct stereo_app app;
  const struct stereo_boot_opts opts = {{0, 0}, 100000u};
  if (stereo_boot(&app, &opts) != DRV_OK) return 1;
  if (stereo_stream(&app, 1u, show_pu_output, 0, 0, 200000u) != DRV_OK) return 1;
  return stereo_check_clean(&app) == 0 ? 0 : 1;
}
