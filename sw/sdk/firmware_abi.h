/* The firmware ABI version, shared by the SDK (firmware.h) and the stereovp loader. Bump it when
 * the HAL's functions (hal.h) or the register map (stereovp_regs.h) change incompatibly: a
 * firmware built for another version is refused before it runs. */
#ifndef STEREOVP_FIRMWARE_ABI_H
#define STEREOVP_FIRMWARE_ABI_H

#define STEREOVP_FIRMWARE_ABI_VERSION 1u

/* The symbols stereovp looks up in a firmware shared object. */
#define STEREOVP_FIRMWARE_ENTRY_SYMBOL "stereovp_firmware_main"
#define STEREOVP_FIRMWARE_ABI_SYMBOL "stereovp_firmware_abi_version"

#endif /* STEREOVP_FIRMWARE_ABI_H */
