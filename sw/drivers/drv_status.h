/* Status codes and register-access helpers shared by the firmware drivers. */
#ifndef STEREOVP_DRV_STATUS_H
#define STEREOVP_DRV_STATUS_H

#include <stdint.h>

#include "hal.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Every driver function returns one of these (0 or negative). */
#define DRV_OK 0
#define DRV_ERR_BUS (-1)     /* a HAL access ended with a bus error */
#define DRV_ERR_NACK (-2)    /* an I2C slave did not acknowledge a byte */
#define DRV_ERR_TIMEOUT (-3) /* the hardware did not finish in time */
#define DRV_ERR_VERIFY (-4)  /* a register read back differently from what was written */
#define DRV_ERR_ARG (-5)     /* an argument is out of range */
#define DRV_ERR_HW (-6)      /* the hardware refused (error bit set, wrong identity) */

/* Name of a status code, for messages. */
static inline const char *drv_strerror(int status) {
  switch (status) {
    case DRV_OK: return "ok";
    case DRV_ERR_BUS: return "bus error";
    case DRV_ERR_NACK: return "I2C NACK";
    case DRV_ERR_TIMEOUT: return "timeout";
    case DRV_ERR_VERIFY: return "read-back mismatch";
    case DRV_ERR_ARG: return "invalid argument";
    case DRV_ERR_HW: return "hardware refused";
    default: return "unknown error";
  }
}

/* HAL status to driver status. */
static inline int drv_from_hal(hal_status_t s) {
  return s == HAL_OK ? DRV_OK : s == HAL_TIMEOUT ? DRV_ERR_TIMEOUT : DRV_ERR_BUS;
}

static inline int drv_read(uint32_t addr, uint32_t *value) { return drv_from_hal(hal_read32(addr, value)); }
static inline int drv_write(uint32_t addr, uint32_t value) { return drv_from_hal(hal_write32(addr, value)); }
static inline int drv_set_bits(uint32_t addr, uint32_t bits) { return drv_from_hal(hal_set_bits32(addr, bits)); }
static inline int drv_clear_bits(uint32_t addr, uint32_t bits) { return drv_from_hal(hal_clear_bits32(addr, bits)); }

/* Reads a register into *out; no access when out is NULL (optional outputs). */
static inline int drv_read_opt(uint32_t addr, uint32_t *out) { return out ? drv_read(addr, out) : DRV_OK; }

/* Returns from the calling function when `expr` is not DRV_OK. */
#define DRV_TRY(expr)                 \
  do {                                \
    const int drv_rc_ = (expr);       \
    if (drv_rc_ != DRV_OK) return drv_rc_; \
  } while (0)

/* Field access by the header's name stem, e.g. DRV_FIELD_GET(v, SVP_PU_CAPS_WINDOW). */
#define DRV_FIELD_GET(value, FIELD) (((uint32_t)(value) & FIELD##_MASK) >> FIELD##_SHIFT)
#define DRV_FIELD_PREP(FIELD, x) (((uint32_t)(x) << FIELD##_SHIFT) & FIELD##_MASK)
/* Largest value a field holds. */
#define DRV_FIELD_MAX(FIELD) (FIELD##_MASK >> FIELD##_SHIFT)

#ifdef __cplusplus
}
#endif

#endif /* STEREOVP_DRV_STATUS_H */
