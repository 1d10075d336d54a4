/* Polled master driver for one I2C block (OpenCores i2c_master semantics, see the regmap). */
#ifndef STEREOVP_DRV_I2C_H
#define STEREOVP_DRV_I2C_H

#include <stdint.h>

#include "drv_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The core's clock: f_SCL = I2C_SYS_CLOCK_HZ / (5 * (PRESCALE + 1)) (regmap, type i2c). */
#define I2C_SYS_CLOCK_HZ 50000000u
/* Fastest SCL the D5M accepts. */
#define I2C_MAX_SCL_HZ 400000u

/* Address byte of a 7-bit address: address << 1 | R/W. */
#define I2C_ADDR_WRITE(addr7) ((uint8_t)((addr7) << 1))
#define I2C_ADDR_READ(addr7) ((uint8_t)(((addr7) << 1) | 1u))

/* base: SVP_I2C_LEFT_BASE or SVP_I2C_RIGHT_BASE (anything else is DRV_ERR_ARG in every call). */

/* Disables the core, sets PRESCALE for at most scl_hz (1..400000; rounded down to the next
 * achievable rate), enables it with interrupts off. */
int i2c_init(uint32_t base, uint32_t scl_hz);

/* START, addr W, reg, MSB, LSB, STOP. A NACK sends STOP and returns DRV_ERR_NACK. */
int i2c_write16(uint32_t base, uint8_t addr7, uint8_t reg, uint16_t value);

/* Writes n (>= 1) words to first_reg, first_reg + 1, ... in one transfer (auto-increment). */
int i2c_write16_seq(uint32_t base, uint8_t addr7, uint8_t first_reg, const uint16_t *values, unsigned n);

/* START, addr W, reg, repeated START, addr R, MSB (ACK), LSB (NACK), STOP. */
int i2c_read16(uint32_t base, uint8_t addr7, uint8_t reg, uint16_t *value);

/* START, addr W, STOP: DRV_OK when a slave answered, DRV_ERR_NACK when none did. */
int i2c_probe(uint32_t base, uint8_t addr7);

/* NACKs seen on this block since power-up (probes included); 0 for an unknown base. */
uint32_t i2c_nack_count(uint32_t base);

#ifdef __cplusplus
}
#endif

#endif /* STEREOVP_DRV_I2C_H */
