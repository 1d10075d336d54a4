/* Assertions of firmware scenarios: a failed check is logged as an error with file and line
 * and counted; FW_REQUIRE also returns from the scenario (its exit code becomes the CTest
 * result through `stereovp run --firmware`). */
#ifndef STEREOVP_FW_CHECK_H
#define STEREOVP_FW_CHECK_H

#include "hal.h"

#ifdef __cplusplus
extern "C" {
#endif
extern int fw_check_failures;
#ifdef __cplusplus
}
#endif

#define FW_CHECK(cond, ...)                                                      \
  do {                                                                           \
    if (!(cond)) {                                                               \
      ++fw_check_failures;                                                       \
      hal_log(HAL_LOG_ERROR, "check failed at %s:%d: %s", __FILE__, __LINE__, #cond); \
      hal_log(HAL_LOG_ERROR, __VA_ARGS__);                                       \
    }                                                                            \
  } while (0)

#define FW_REQUIRE(cond, ...)          \
  do {                                 \
    if (!(cond)) {                     \
      FW_CHECK(cond, __VA_ARGS__);     \
      return 1;                        \
    }                                  \
  } while (0)

/* The scenario's exit code: 0 when no check failed. */
#define FW_RESULT() (fw_check_failures == 0 ? 0 : 1)

#endif /* STEREOVP_FW_CHECK_H */
