/* Hardware abstraction layer of the stereovp firmware (C11).
 *
 * The same driver and scenario code builds against two back ends:
 *   hal_vp.cpp         the virtual platform: every access is a TLM-2.0 b_transport through the
 *                      board's MMIO router, issued from the firmware runner's SystemC thread;
 *   hal_baremetal.c    the board: volatile pointers into the MMIO window at SVP_MMIO_BASE, as on
 *                      a soft CPU next to the FPGA logic (compiled by the tests, not run).
 * Addresses are bus addresses inside the window: block base + register offset from
 * stereovp_regs.h, e.g. SVP_PU_BASE + SVP_PU_CTRL. */
#ifndef STEREOVP_HAL_H
#define STEREOVP_HAL_H

#include <stdint.h>

#include "stereovp_regs.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  HAL_OK = 0,
  HAL_BUS_ERROR = -1, /* the access ended with an error response (nothing was read/written) */
  HAL_TIMEOUT = -2
} hal_status_t;

/* One aligned 32-bit access. */
hal_status_t hal_read32(uint32_t addr, uint32_t *value);
hal_status_t hal_write32(uint32_t addr, uint32_t value);

/* Waits until one of the interrupt lines in `mask` is pending and enabled (IRQ.STATUS & mask),
 * or until `timeout_us` of simulated time passed. Returns those STATUS bits (0 on timeout); the
 * caller acknowledges them (IRQ.ACK). Lines must be enabled in IRQ.ENABLE to wake the CPU. */
uint32_t hal_wait_irq(uint32_t mask, uint32_t timeout_us);

/* Busy-waits `us` microseconds of (simulated) time. */
void hal_delay_us(uint32_t us);

/* Microseconds since power-up (the board timer BOARD.TIME_US, extended to 64 bits). */
uint64_t hal_time_us(void);

enum { HAL_LOG_DEBUG = 0, HAL_LOG_INFO = 1, HAL_LOG_WARNING = 2, HAL_LOG_ERROR = 3 };
/* printf-style message of the firmware, tagged with the simulated time on the VP. */
void hal_log(int level, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Read-modify-write helpers built on the two accesses. */
static inline hal_status_t hal_set_bits32(uint32_t addr, uint32_t bits) {
  uint32_t v;
  hal_status_t s = hal_read32(addr, &v);
  return s != HAL_OK ? s : hal_write32(addr, v | bits);
}
static inline hal_status_t hal_clear_bits32(uint32_t addr, uint32_t bits) {
  uint32_t v;
  hal_status_t s = hal_read32(addr, &v);
  return s != HAL_OK ? s : hal_write32(addr, v & ~bits);
}

#ifdef __cplusplus
}
#endif

#endif /* STEREOVP_HAL_H */
