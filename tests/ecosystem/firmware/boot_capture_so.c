/* The built-in boot_capture scenario, built as a firmware shared object against the SDK: the
 * test compares its run with the built-in one's, output for output. */
#include <stereovp/firmware.h>

int scenario_boot_capture(void);

int stereovp_firmware_main(void) { return scenario_boot_capture(); }
