#pragma once
// The board's firmware side (docs/firmware.md): the MMIO router with one register block per
// instance of the register map (platform/regmap.rdl), the interrupt controller, the two I2C
// masters with their buses to the cameras' two-wire slaves, the spare-port copy engine, and the
// firmware runner executing one scenario from sw/scenarios/. Each block is a model in its own
// room (models/pu/pu_regs.h, models/memctrl/memctrl_regs.h, models/camera/camif_regs.h,
// models/i2c/i2c_regs.h, models/vga/vga_regs.h, models/traffic/copy_engine.h,
// models/board/board_regs.h); this class wires them to the board's parts and to the runner.
//
// With firmware, the registers -- not the platform's frame-buffer bookkeeping -- decide the
// frame bases, when the processing unit starts, what it samples, whether the cameras capture and
// what the monitor shows. Exactness across temporal decoupling rests on two rules:
//   1. The memory controller never decides beyond the firmware's horizon (the earliest time the
//      firmware can access the bus next): step_limit() enforces it.
//   2. A register access that needs the hardware's state at its time first runs the controller
//      (and with it the lazily clocked processing unit) up to that time: catch_up(t). Values the
//      hardware samples at an instant (bases, threshold, capture enable, display) keep a write
//      history and are read for that instant.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "camera/camera_module.h"
#include "fifo/async_fifo.h"
#include "firmware_trace.h"
#include "golden/arch.h"
#include "memctrl/memctrl.h"
#include "pu/pu_module.h"
#include "sram/ssram.h"
#include "vga/vga_module.h"

namespace stereovp::i2c {
class I2cBus;
}

namespace stereovp::platform {

struct FirmwareBoardParts {
  mem::Ssram& sram;
  std::array<camera::CameraModule*, 2> cam;
  std::array<mem::AsyncFifo*, mem::kPorts> fifo;  // W3/R3: the spare ports, driven by the copy engine
  mem::MemCtrl& memctrl;
  pu::PuModule& pu;
  vga::VgaModule& vga;
  mem::Clock ctrl, puclk;
  int width, height;
  const golden::ArchSpec& spec;
  double pixclk_hz, xclkin_hz;
  const camera::SensorOptions& sensor_options;
  uint32_t switches;
  uint32_t frames;
  std::function<uint64_t()> torn_frames;  // the board's torn-frame check (BOARD.TORN_FRAMES)
};

class FirmwareBoard {
 public:
  // Builds the MMIO side; its blocks install their gates on the cameras, PU and VGA. The
  // controller's port hooks are the board's to install (port_hooks()).
  // Throws InputError for an unknown program or a firmware that cannot be loaded (firmware_loader.h).
  // watchdog_s: wall seconds of firmware code without a HAL call that ends the process (0 = off).
  FirmwareBoard(const FirmwareBoardParts& parts, const std::string& program, double quantum_us, double watchdog_s);
  ~FirmwareBoard();

  // Narrows the controller's step limit to the firmware's horizon and notices new FIFO losses
  // (memory-controller error flags and interrupt). Called before every controller step.
  uint64_t limit_step(uint64_t limit);
  // The processing unit finished a frame (its done interrupt).
  void pu_frame_done(const pu::PuFrameRecord& f);
  // The hooks of controller port p: every frame's base from its BASE register as it was when
  // the frame's first word is decided (W2's recorded with the port's line geometry, for
  // disparity_frame()); the PU read ports start a frame once the PU released it.
  mem::PortHooks port_hooks(int port);
  // Time from which PU frame n may start: START or continuous mode (kNever: not released).
  mem::ps_t pu_release(uint64_t n);

  // Disparity frames as the PU wrote them: frame n's base, line geometry (for the dump).
  struct DispFrame {
    uint32_t base = 0, words_per_line = 0, stride = 0, lines = 0;
  };
  DispFrame disparity_frame(uint32_t n) const;

  bool firmware_done() const;
  int exit_code() const;
  // Empty unless the firmware's own code faulted (what it was); finish_us() is then its time.
  const std::string& crash() const;
  double finish_us() const;
  // Everything the firmware started has finished (the board may stop once the firmware is done).
  bool quiescent();
  nlohmann::json stats() const;
  std::vector<std::string> losses() const;  // bus-visible losses of the firmware side
  i2c::I2cBus& i2c_bus(int camera);           // for fault injection (models/faults)
  bool failed() const;                       // the firmware did not return 0
  // The parts a trace watches (firmware_trace.h).
  FirmwareTraceTargets trace_targets();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stereovp::platform
