/* HAL back end for the board: the MMIO window at SVP_MMIO_BASE through volatile pointers, as on
 * a soft CPU (e.g. a Nios II on the Avalon bus) beside the stereo logic. The tests compile this
 * file with the drivers and scenarios so that the seam stays honest; it is not run here.
 *
 * A bus error on such a CPU is a data-abort exception, not a return value: the trap handler
 * (hal_bus_error_trap, installed by the start-up code) counts it and returns past the faulting
 * instruction, and the accessors report HAL_BUS_ERROR when the count moved. */
#include <stdarg.h>
#include <stdint.h>

#include "hal.h"

static volatile uint32_t hal_bus_errors;
static uint32_t hal_time_high, hal_time_last;

void hal_bus_error_trap(void) { ++hal_bus_errors; }

static inline volatile uint32_t *reg(uint32_t addr) {
  return (volatile uint32_t *)(uintptr_t)(SVP_MMIO_BASE + addr);
}

hal_status_t hal_read32(uint32_t addr, uint32_t *value) {
  const uint32_t before = hal_bus_errors;
  const uint32_t v = *reg(addr);
  if (hal_bus_errors != before) return HAL_BUS_ERROR;
  if (value) *value = v;
  return HAL_OK;
}

hal_status_t hal_write32(uint32_t addr, uint32_t value) {
  const uint32_t before = hal_bus_errors;
  *reg(addr) = value;
  return hal_bus_errors != before ? HAL_BUS_ERROR : HAL_OK;
}

uint64_t hal_time_us(void) {
  const uint32_t t = *reg(SVP_BOARD_BASE + SVP_BOARD_TIME_US);
  if (t < hal_time_last) ++hal_time_high; /* called at least once per 71 minutes */
  hal_time_last = t;
  return ((uint64_t)hal_time_high << 32) | t;
}

void hal_delay_us(uint32_t us) {
  const uint64_t end = hal_time_us() + us;
  while (hal_time_us() < end) {
  }
}

uint32_t hal_wait_irq(uint32_t mask, uint32_t timeout_us) {
  const uint64_t end = hal_time_us() + timeout_us;
  for (;;) {
    const uint32_t st = *reg(SVP_IRQ_BASE + SVP_IRQ_STATUS) & mask;
    if (st) return st;
    if (hal_time_us() >= end) return 0;
  }
}

/* The board has no console here: messages go to the LEDs' neighbour, a JTAG UART, in a real
 * build; this back end keeps only the level of the last error on the red LEDs. */
void hal_log(int level, const char *fmt, ...) {
  (void)fmt;
  if (level >= HAL_LOG_ERROR) *reg(SVP_BOARD_BASE + SVP_BOARD_LEDS) = 0x3FFFFu;
}
