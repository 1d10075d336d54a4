#include "irq.h"

#include <stddef.h>

#define IRQ(reg) (SVP_IRQ_BASE + (reg))

int irq_enable(uint32_t mask) {
  if (mask & ~IRQ_ALL_LINES) return DRV_ERR_ARG;
  return drv_set_bits(IRQ(SVP_IRQ_ENABLE), mask);
}

int irq_disable(uint32_t mask) {
  if (mask & ~IRQ_ALL_LINES) return DRV_ERR_ARG;
  return drv_clear_bits(IRQ(SVP_IRQ_ENABLE), mask);
}

int irq_ack(uint32_t mask) {
  if (mask & ~IRQ_ALL_LINES) return DRV_ERR_ARG;
  return drv_write(IRQ(SVP_IRQ_ACK), mask);
}

int irq_pending(uint32_t *pending) {
  if (!pending) return DRV_ERR_ARG;
  return drv_read(IRQ(SVP_IRQ_PENDING), pending);
}

int irq_overrun(uint32_t *overrun) {
  if (!overrun) return DRV_ERR_ARG;
  return drv_read(IRQ(SVP_IRQ_OVERRUN), overrun);
}

uint32_t irq_wait(uint32_t mask, uint32_t timeout_us) {
  const uint32_t lines = hal_wait_irq(mask & IRQ_ALL_LINES, timeout_us);
  if (lines) (void)drv_write(IRQ(SVP_IRQ_ACK), lines);
  return lines;
}
