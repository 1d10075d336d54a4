// HAL back end of the virtual platform: forwards to the firmware runner whose SystemC thread is
// executing the firmware (models/cpu/firmware_runner.h).
#include <cstdarg>
#include <cstdio>
#include <stdexcept>

#include "cpu/firmware_runner.h"

extern "C" {
#include "hal.h"
}

namespace {
stereovp::cpu::FirmwareRunner& cpu() {
  auto* r = stereovp::cpu::FirmwareRunner::current();
  if (!r) throw std::logic_error("HAL called outside the firmware runner's thread");
  return *r;
}
}  // namespace

extern "C" {

hal_status_t hal_read32(uint32_t addr, uint32_t* value) {
  return cpu().read32(addr, value) == 0 ? HAL_OK : HAL_BUS_ERROR;
}
hal_status_t hal_write32(uint32_t addr, uint32_t value) {
  return cpu().write32(addr, value) == 0 ? HAL_OK : HAL_BUS_ERROR;
}
uint32_t hal_wait_irq(uint32_t mask, uint32_t timeout_us) { return cpu().wait_irq(mask, timeout_us); }
void hal_delay_us(uint32_t us) { cpu().delay_us(us); }
uint64_t hal_time_us(void) { return cpu().time_us(); }

void hal_log(int level, const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  cpu().log(level, buf);
}

}  // extern "C"
