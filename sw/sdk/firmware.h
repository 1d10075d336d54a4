/* The stereovp firmware SDK: the one header a firmware built out of tree includes.
 *
 * A firmware is a shared object (e.g. libmyfw.so, built with CMake against
 * find_package(stereovp) and linked to stereovp::firmware) that defines
 *
 *     int stereovp_firmware_main(void)
 *
 * and is run with `stereovp run --firmware PATH/libmyfw.so`, exactly as a built-in program:
 * same HAL (hal.h), same bus timing, same watchdog and time limit; its return value is the
 * run's result (0 = passed; anything else = exit status 5). The HAL functions are provided by
 * the stereovp executable when it loads the firmware; the drivers (board.h, i2c.h, d5m.h,
 * memctrl.h, pu.h, vga.h, irq.h, camif.h, spare.h), the boot and streaming application
 * (stereo_app.h) and the checks (fw_check.h) are linked into the firmware itself.
 *
 * Including this header records in the shared object the ABI version it was built for; stereovp
 * refuses a firmware built for another one. The ABI is the HAL's functions and the register map
 * (stereovp_regs.h): it changes when either changes incompatibly. */
#ifndef STEREOVP_FIRMWARE_H
#define STEREOVP_FIRMWARE_H

#include <stdint.h>

#include "board.h"
#include "camif.h"
#include "d5m.h"
#include "drv_status.h"
#include "firmware_abi.h"
#include "fw_check.h"
#include "hal.h"
#include "i2c.h"
#include "irq.h"
#include "memctrl.h"
#include "pu.h"
#include "spare.h"
#include "stereo_app.h"
#include "stereovp_regs.h"
#include "vga.h"

#if defined(__GNUC__)
#define STEREOVP_FIRMWARE_EXPORT __attribute__((visibility("default")))
/* Weak: every file of the firmware that includes this header emits the same definition, and the
 * linker keeps one. Used: kept even when nothing in the firmware refers to it. */
#define STEREOVP_FIRMWARE_ABI_ATTRS __attribute__((weak, used, visibility("default")))
#else
#error "stereovp firmware is built with GCC or Clang (shared objects for Linux)"
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* The firmware's entry point: runs on the board's CPU from power-up; returns 0 when it passed. */
STEREOVP_FIRMWARE_EXPORT int stereovp_firmware_main(void);

/* What stereovp reads to check the ABI before it calls the entry point. (In C++ a const object
 * has internal linkage unless defined extern.) */
#ifdef __cplusplus
#define STEREOVP_FIRMWARE_ABI_STORAGE extern
#else
#define STEREOVP_FIRMWARE_ABI_STORAGE
#endif
STEREOVP_FIRMWARE_ABI_STORAGE STEREOVP_FIRMWARE_ABI_ATTRS const uint32_t stereovp_firmware_abi_version =
    STEREOVP_FIRMWARE_ABI_VERSION;

#ifdef __cplusplus
}
#endif

#endif /* STEREOVP_FIRMWARE_H */
