#include "i2c.h"

#include <stddef.h>

/* Byte times a command may take before it counts as hung. */
#define I2C_TIMEOUT_BYTES 100u
/* SCL periods of a byte (8 data bits + ACK), of a START and of a STOP. */
#define I2C_BYTE_PERIODS 9u

struct i2c_state {
  uint32_t base;
  uint32_t period_ns; /* SCL period; 0 until known */
  uint32_t nacks;
};

static struct i2c_state i2c_states[2] = {{SVP_I2C_LEFT_BASE, 0, 0}, {SVP_I2C_RIGHT_BASE, 0, 0}};

static struct i2c_state *i2c_state_of(uint32_t base) {
  for (size_t i = 0; i < sizeof i2c_states / sizeof i2c_states[0]; ++i)
    if (i2c_states[i].base == base) return &i2c_states[i];
  return NULL;
}

/* 5 * (PRESCALE + 1) system clocks, in ns (32-bit arithmetic: no libgcc division). */
static uint32_t i2c_period_ns(uint32_t prescale) {
  return (prescale + 1u) * (uint32_t)(5000000000ull / I2C_SYS_CLOCK_HZ);
}

/* The block's state with its SCL period (from PRESCALE if i2c_init was not called). */
static int i2c_get(uint32_t base, struct i2c_state **out) {
  struct i2c_state *s = i2c_state_of(base);
  if (!s) return DRV_ERR_ARG;
  if (s->period_ns == 0) {
    uint32_t p;
    DRV_TRY(drv_read(base + SVP_I2C_PRESCALE, &p));
    s->period_ns = i2c_period_ns(DRV_FIELD_GET(p, SVP_I2C_PRESCALE_VALUE));
  }
  *out = s;
  return DRV_OK;
}

int i2c_init(uint32_t base, uint32_t scl_hz) {
  struct i2c_state *s = i2c_state_of(base);
  if (!s || scl_hz == 0 || scl_hz > I2C_MAX_SCL_HZ) return DRV_ERR_ARG;
  /* PRESCALE = f_sys / (5 * f_SCL) - 1, rounded up so f_SCL never exceeds scl_hz. */
  const uint32_t div = I2C_SYS_CLOCK_HZ / 5u;
  const uint32_t prescale = (div + scl_hz - 1u) / scl_hz - 1u;
  if (prescale > DRV_FIELD_MAX(SVP_I2C_PRESCALE_VALUE)) return DRV_ERR_ARG;
  /* PRESCALE may only change while the core is disabled. */
  DRV_TRY(drv_write(base + SVP_I2C_CTRL, 0));
  DRV_TRY(drv_write(base + SVP_I2C_PRESCALE, DRV_FIELD_PREP(SVP_I2C_PRESCALE_VALUE, prescale)));
  uint32_t back;
  DRV_TRY(drv_read(base + SVP_I2C_PRESCALE, &back));
  if (DRV_FIELD_GET(back, SVP_I2C_PRESCALE_VALUE) != prescale) return DRV_ERR_VERIFY;
  s->period_ns = i2c_period_ns(prescale);
  DRV_TRY(drv_write(base + SVP_I2C_CTRL, SVP_I2C_CTRL_EN_MASK));
  return drv_write(base + SVP_I2C_CMD, SVP_I2C_CMD_IACK_MASK);
}

/* Issues one command, waits for TIP to clear and acknowledges IF. *status: STATUS at the end. */
static int i2c_command(struct i2c_state *s, uint32_t cmd, uint32_t *status) {
  const uint32_t launch = SVP_I2C_CMD_RD_MASK | SVP_I2C_CMD_WR_MASK | SVP_I2C_CMD_STO_MASK;
  if (!(cmd & launch)) return DRV_ERR_ARG; /* STA alone launches nothing */
  uint32_t periods = 0;
  if (cmd & SVP_I2C_CMD_STA_MASK) periods += 1u;
  if (cmd & (SVP_I2C_CMD_RD_MASK | SVP_I2C_CMD_WR_MASK)) periods += I2C_BYTE_PERIODS;
  if (cmd & SVP_I2C_CMD_STO_MASK) periods += 1u;

  const uint32_t bit_us = s->period_ns >= 1000u ? s->period_ns / 1000u : 1u;
  const uint32_t timeout_us = I2C_TIMEOUT_BYTES * I2C_BYTE_PERIODS * ((s->period_ns + 999u) / 1000u);
  uint32_t waited = periods * s->period_ns / 1000u;

  DRV_TRY(drv_write(s->base + SVP_I2C_CMD, cmd));
  /* The command's own bus time first, then one poll per SCL period. */
  hal_delay_us(waited);
  uint32_t st;
  for (;;) {
    DRV_TRY(drv_read(s->base + SVP_I2C_STATUS, &st));
    if (!(st & SVP_I2C_STATUS_TIP_MASK)) break;
    if (waited >= timeout_us) return DRV_ERR_TIMEOUT;
    hal_delay_us(bit_us);
    waited += bit_us;
  }
  /* IF was acknowledged after the previous command: still 0 means the core ignored this one
   * (EN = 0). */
  if (!(st & SVP_I2C_STATUS_IF_MASK)) return DRV_ERR_HW;
  DRV_TRY(drv_write(s->base + SVP_I2C_CMD, SVP_I2C_CMD_IACK_MASK));
  if (st & SVP_I2C_STATUS_AL_MASK) return DRV_ERR_HW;
  *status = st;
  return DRV_OK;
}

/* STOP alone, to release the bus after a NACK. */
static int i2c_stop(struct i2c_state *s) {
  uint32_t st;
  return i2c_command(s, SVP_I2C_CMD_STO_MASK, &st);
}

/* Writes one byte with `cmd` (WR plus STA/STO); on a NACK releases the bus. */
static int i2c_tx(struct i2c_state *s, uint8_t byte, uint32_t cmd) {
  uint32_t st;
  DRV_TRY(drv_write(s->base + SVP_I2C_TXR, DRV_FIELD_PREP(SVP_I2C_TXR_DATA, byte)));
  DRV_TRY(i2c_command(s, cmd | SVP_I2C_CMD_WR_MASK, &st));
  if (st & SVP_I2C_STATUS_RXACK_MASK) {
    ++s->nacks;
    if (!(cmd & SVP_I2C_CMD_STO_MASK)) DRV_TRY(i2c_stop(s));
    return DRV_ERR_NACK;
  }
  return DRV_OK;
}

/* Reads one byte with `cmd` (RD plus ACK/STO). */
static int i2c_rx(struct i2c_state *s, uint32_t cmd, uint8_t *byte) {
  uint32_t st, v;
  DRV_TRY(i2c_command(s, cmd | SVP_I2C_CMD_RD_MASK, &st));
  DRV_TRY(drv_read(s->base + SVP_I2C_RXR, &v));
  *byte = (uint8_t)DRV_FIELD_GET(v, SVP_I2C_RXR_DATA);
  return DRV_OK;
}

int i2c_write16(uint32_t base, uint8_t addr7, uint8_t reg, uint16_t value) {
  return i2c_write16_seq(base, addr7, reg, &value, 1);
}

int i2c_write16_seq(uint32_t base, uint8_t addr7, uint8_t first_reg, const uint16_t *values, unsigned n) {
  struct i2c_state *s;
  if (addr7 > 0x7Fu || !values || n == 0) return DRV_ERR_ARG;
  DRV_TRY(i2c_get(base, &s));
  DRV_TRY(i2c_tx(s, I2C_ADDR_WRITE(addr7), SVP_I2C_CMD_STA_MASK));
  DRV_TRY(i2c_tx(s, first_reg, 0));
  for (unsigned i = 0; i < n; ++i) {
    DRV_TRY(i2c_tx(s, (uint8_t)(values[i] >> 8), 0));
    DRV_TRY(i2c_tx(s, (uint8_t)values[i], i + 1 == n ? SVP_I2C_CMD_STO_MASK : 0));
  }
  return DRV_OK;
}

int i2c_read16(uint32_t base, uint8_t addr7, uint8_t reg, uint16_t *value) {
  struct i2c_state *s;
  uint8_t msb, lsb;
  if (addr7 > 0x7Fu || !value) return DRV_ERR_ARG;
  DRV_TRY(i2c_get(base, &s));
  DRV_TRY(i2c_tx(s, I2C_ADDR_WRITE(addr7), SVP_I2C_CMD_STA_MASK));
  DRV_TRY(i2c_tx(s, reg, 0));
  DRV_TRY(i2c_tx(s, I2C_ADDR_READ(addr7), SVP_I2C_CMD_STA_MASK));
  DRV_TRY(i2c_rx(s, 0, &msb));                                             /* ACK */
  DRV_TRY(i2c_rx(s, SVP_I2C_CMD_ACK_MASK | SVP_I2C_CMD_STO_MASK, &lsb)); /* NACK, STOP */
  *value = (uint16_t)((uint16_t)msb << 8 | lsb);
  return DRV_OK;
}

int i2c_probe(uint32_t base, uint8_t addr7) {
  struct i2c_state *s;
  if (addr7 > 0x7Fu) return DRV_ERR_ARG;
  DRV_TRY(i2c_get(base, &s));
  return i2c_tx(s, I2C_ADDR_WRITE(addr7), SVP_I2C_CMD_STA_MASK | SVP_I2C_CMD_STO_MASK);
}

uint32_t i2c_nack_count(uint32_t base) {
  const struct i2c_state *s = i2c_state_of(base);
  return s ? s->nacks : 0;
}
