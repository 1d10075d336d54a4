/* Claims an ABI version this stereovp does not run (no SDK header: written by hand). */
#include <stdint.h>

__attribute__((visibility("default"))) const uint32_t stereovp_firmware_abi_version = 999u;
__attribute__((visibility("default"))) int stereovp_firmware_main(void) { return 0; }
