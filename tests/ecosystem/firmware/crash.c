/* Boots, streams one frame, then faults in its own code: CRASH_NULL dereferences NULL,
 * CRASH_DIV divides by zero, CRASH_STACK recurses without end. The run must end with exit
 * status 5, a message naming the firmware, and stats.json holding the frame measured. */
#include <stereovp/firmware.h>

static int *volatile g_null_pointer = 0; /* volatile: the compiler cannot see it is NULL */
static volatile int g_zero = 0, g_numerator = 100;

#if defined(CRASH_STACK)
static int recurse(volatile int depth) {
  volatile char frame[512];
  frame[depth % 512] = (char)depth;
  return recurse(depth + 1) + frame[0];
}
#endif

int stereovp_firmware_main(void) {
  struct stereo_app app;
  const struct stereo_boot_opts opts = {{0, 0}, 100000u};
  FW_REQUIRE(stereo_boot(&app, &opts) == 0, "boot failed");
  FW_REQUIRE(stereo_stream(&app, 1, 0, 0, 0, 200000u) == 0, "streaming failed");
  hal_log(HAL_LOG_INFO, "crash: one frame streamed, now faulting");
#if defined(CRASH_NULL)
  return *g_null_pointer;
#elif defined(CRASH_DIV)
  return g_numerator / g_zero;
#elif defined(CRASH_STACK)
  return recurse(0);
#else
#error "define CRASH_NULL, CRASH_DIV or CRASH_STACK"
#endif
}
