#pragma once
// The firmware side of a run's trace (docs/observability.md, pid 6 "firmware"): every register
// access of the runner with its register-map name, interrupt raise and clear, each I2C
// transaction from START to STOP, the firmware's log lines, and the spare-port copy engine's
// active segments as a waveform.
#include <array>
#include <memory>

#include "cpu/firmware_runner.h"
#include "i2c/i2c_master.h"
#include "irq/irq_controller.h"
#include "trace/recorder.h"
#include "traffic/copy_engine.h"

namespace stereovp::platform {

// What the trace watches on the firmware side (FirmwareBoard::trace_targets).
struct FirmwareTraceTargets {
  cpu::FirmwareRunner* runner = nullptr;
  irq::IrqController* irq = nullptr;
  std::array<i2c::I2cMasterCore*, 2> i2c{};
  const mem::CopyEngine* copy = nullptr;
  timing::Clock ctrl;
};

class FirmwareTrace {
 public:
  FirmwareTrace(trace::Recorder& rec, const FirmwareTraceTargets& t);
  ~FirmwareTrace();  // the probes off again
  void finish();     // what is known only at the end (the copy engine's segments)

 private:
  struct Probes;
  trace::Recorder& rec_;
  FirmwareTraceTargets t_;
  std::unique_ptr<Probes> probes_;
};

}  // namespace stereovp::platform
