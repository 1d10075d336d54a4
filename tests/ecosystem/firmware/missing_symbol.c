/* Calls a HAL function stereovp does not have: refused when loaded, before the run. */
#include <stereovp/firmware.h>

void hal_no_such_function(void);

int stereovp_firmware_main(void) {
  hal_no_such_function();
  return 0;
}
