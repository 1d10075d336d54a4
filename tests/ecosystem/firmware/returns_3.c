/* A firmware that fails its own check: exit status 5, as a built-in's failure. */
#include <stereovp/firmware.h>

int stereovp_firmware_main(void) {
  FW_CHECK(board_check_id() == 0, "not a stereovp board");
  hal_log(HAL_LOG_INFO, "returns_3: returning 3");
  return 3;
}
