/* Multi-port memory controller: port geometry, arbitration policy, loss flags, counters. */
#ifndef STEREOVP_DRV_MEMCTRL_H
#define STEREOVP_DRV_MEMCTRL_H

#include <stdint.h>

#include "drv_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Ports 0..3 write (FIFO to SRAM), 4..7 read (SRAM to FIFO). */
#define MEMCTRL_PORT_CAM_LEFT 0u
#define MEMCTRL_PORT_CAM_RIGHT 1u
#define MEMCTRL_PORT_DISPARITY 2u
#define MEMCTRL_PORT_SPARE_WRITE 3u
#define MEMCTRL_PORT_PU_LEFT 4u
#define MEMCTRL_PORT_PU_RIGHT 5u
#define MEMCTRL_PORT_VGA 6u
#define MEMCTRL_PORT_SPARE_READ 7u
#define MEMCTRL_FIRST_READ_PORT MEMCTRL_PORT_PU_LEFT

/* CTRL.POLICY values. */
#define MEMCTRL_POLICY_SELF_INITIATING 0u
#define MEMCTRL_POLICY_REQUEST 1u
#define MEMCTRL_POLICY_FIXED_PRIORITY 2u

/* SRAM words a port can address (BASE.ADDR range). */
#define MEMCTRL_SRAM_WORDS (SVP_MEMCTRL_PORT_BASE_ADDR_MASK + 1u)

/* ERR_STATUS / ERR_CLEAR bit of a port: overflow of a write port, underflow of a read port. */
#define MEMCTRL_ERR_BIT(port)                                                          \
  ((port) < MEMCTRL_FIRST_READ_PORT ? (1u << (SVP_MEMCTRL_ERR_STATUS_OVERFLOW_SHIFT + (port))) \
                                    : (1u << (SVP_MEMCTRL_ERR_STATUS_UNDERFLOW_SHIFT + (port) - MEMCTRL_FIRST_READ_PORT)))
#define MEMCTRL_ERR_ALL (SVP_MEMCTRL_ERR_STATUS_OVERFLOW_MASK | SVP_MEMCTRL_ERR_STATUS_UNDERFLOW_MASK)

/* A frame: `lines` lines of `words_per_line` words, `stride` words apart, from word `base`. */
struct memctrl_port_cfg {
  uint32_t base, words_per_line, stride, lines;
};

/* Disables the port, writes and verifies its geometry, enables it (geometry is latched on
 * enable; the address generator restarts at a frame start). The frame must fit the SRAM and
 * stride >= words_per_line when lines > 1. */
int memctrl_port_setup(unsigned port, const struct memctrl_port_cfg *cfg);
int memctrl_port_disable(unsigned port);
/* New frame base, latched at the port's next frame start (double buffering). */
int memctrl_set_base(unsigned port, uint32_t base);
/* MEMCTRL_POLICY_*; used from the controller's next decision. */
int memctrl_set_policy(unsigned policy);
/* Sticky loss flags (ERR_STATUS). */
int memctrl_errors(uint32_t *err_status);
/* Clears ERR_STATUS bits (mask within MEMCTRL_ERR_ALL). */
int memctrl_clear_errors(uint32_t mask);
int memctrl_port_words(unsigned port, uint32_t *words);
int memctrl_port_frames(unsigned port, uint32_t *frames);
int memctrl_port_high_water(unsigned port, uint32_t *level);
/* Controller cycles decided and cycles in bursts (either pointer may be NULL). */
int memctrl_cycles(uint32_t *cycles, uint32_t *busy_cycles);

#ifdef __cplusplus
}
#endif

#endif /* STEREOVP_DRV_MEMCTRL_H */
