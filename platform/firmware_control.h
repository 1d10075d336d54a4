#pragma once
// The board run by a firmware program (docs/firmware.md): the FirmwareBoard's register blocks
// decide the frame bases, when the PU starts, whether the cameras capture and what the monitor
// shows; this control hands their decisions to the board and reports the firmware's outcome.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "board_config.h"
#include "board_control.h"
#include "board_firmware.h"

namespace stereovp::platform {

class FirmwareControl : public BoardControl {
 public:
  explicit FirmwareControl(const BoardConfig& cfg);
  ~FirmwareControl() override;

  // Every port comes out of reset disabled but the VGA's, the spare ports get FIFOs.
  void configure(De2_70Config& hw) const override;
  // Builds the firmware side (throws InputError for an unknown program).
  void attach(De2_70& board, const board::TornFrameCheck& torn) override;
  mem::PortHooks port_hooks(int port) override { return fw_->port_hooks(port); }
  mem::ps_t pu_release(uint64_t n) override { return fw_->pu_release(n); }
  board::TornFrameCheck::Expected handed_over() override { return {}; }  // the first-word rule
  uint64_t limit_step(uint64_t limit) override { return fw_->limit_step(limit); }
  void pu_frame_done(const pu::PuFrameRecord& f) override { fw_->pu_frame_done(f); }
  std::optional<DisparityFrame> disparity_frame(uint32_t n) override;
  void disparity_done(uint32_t) override {}
  bool finished(uint64_t frames_read_back) override;
  sc_core::sc_time time_limit() const override;
  bool completed() const override { return fw_->firmware_done(); }
  std::vector<std::string> losses() const override { return fw_->losses(); }
  std::optional<std::string> incomplete() const override { return std::nullopt; }  // exit 5 says it
  void report(BoardResult& res) const override;
  FirmwareBoard* firmware_board() override { return fw_.get(); }
  i2c::I2cBus* i2c_bus(int c) override { return &fw_->i2c_bus(c); }

 private:
  const BoardConfig& cfg_;
  De2_70* board_ = nullptr;
  std::unique_ptr<FirmwareBoard> fw_;
};

}  // namespace stereovp::platform
