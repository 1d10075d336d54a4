/* Copy engine on the spare ports (R3 -> W3): adds rigid memory traffic. */
#ifndef STEREOVP_DRV_SPARE_H
#define STEREOVP_DRV_SPARE_H

#include <stdint.h>

#include "drv_status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SPARE_PERIOD_MIN 2u
#define SPARE_PERIOD_MAX 65535u

/* Stops the engine, sets PERIOD (2..65535 controller cycles per word; latched on enable) and
 * starts it. The spare ports (MEMCTRL_PORT_SPARE_READ/_WRITE) are the caller's to set up. */
int spare_start(uint32_t period_cycles);
int spare_stop(void);
/* Words copied, words due while R3 was empty, words lost while W3 was full (NULL skips). */
int spare_counters(uint32_t *words, uint32_t *underruns, uint32_t *overruns);

#ifdef __cplusplus
}
#endif

#endif /* STEREOVP_DRV_SPARE_H */
