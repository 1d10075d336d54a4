#include "firmware_control.h"

#include <cstdio>

namespace stereovp::platform {

namespace port = mem::port;

FirmwareControl::FirmwareControl(const BoardConfig& cfg) : cfg_(cfg) {}
FirmwareControl::~FirmwareControl() = default;

void FirmwareControl::configure(De2_70Config& hw) const {
  // The controller may lag SystemC time (it never decides past the firmware's horizon), so the
  // VGA must not evaluate its FIFO at SystemC time; the controller's flag queries evaluate the
  // reads instead.
  hw.vga.flush = false;
  // R2 (VGA) comes out of reset scanning 640x480 from word 0, so the monitor shows the SSRAM from
  // power-up without underflowing; every other port waits for the firmware.
  for (int p = 0; p < mem::kPorts; ++p) hw.controller.ports[size_t(p)].enable = false;
  hw.controller.ports[size_t(port::kVga)] = mem::AddrGenConfig{
      0, vga::VgaTiming::kWordsPerLine, vga::VgaTiming::kWordsPerLine, vga::VgaTiming::kVActive, true};
  hw.spare_fifos = true;  // the copy engine's
}

void FirmwareControl::attach(De2_70& board, const board::TornFrameCheck& torn) {
  board_ = &board;
  const De2_70Config& hw = board.config();
  // SW[7:0] mirror pu.threshold (the thesis set T from the switches).
  const uint32_t switches = cfg_.board.switches | uint32_t(cfg_.pu.threshold);
  const int W = hw.pu.width, H = hw.pu.height;
  fw_ = std::make_unique<FirmwareBoard>(
      FirmwareBoardParts{board.sram(), {&board.camera(0), &board.camera(1)}, board.fifos(), board.memctrl(),
                         board.pu_module(), board.vga(), hw.ctrl, hw.puclk, W, H, golden::arch_spec(cfg_.pu.arch),
                         hw.camera[0].pixclk_hz, hw.camera[0].sensor.xclkin_hz, hw.camera[0].sensor, switches,
                         uint32_t(cfg_.frames), [&torn] { return torn.torn_frames(); }},
      cfg_.firmware.program, cfg_.firmware.quantum_us, cfg_.firmware.watchdog_s);
}

std::optional<DisparityFrame> FirmwareControl::disparity_frame(uint32_t n) {
  // As the PU wrote it: the port's base and line geometry when the frame began (a firmware
  // geometry that differs from the image is read back as is).
  const FirmwareBoard::DispFrame g = fw_->disparity_frame(n);
  return DisparityFrame{g.base, g.words_per_line, g.stride, g.lines};
}

bool FirmwareControl::finished(uint64_t frames_read_back) {
  return fw_->firmware_done() && fw_->quiescent() && frames_read_back >= board_->pu().frames_done();
}

sc_core::sc_time FirmwareControl::time_limit() const {
  return sc_core::sc_time(cfg_.firmware.time_limit_ms, sc_core::SC_MS);
}

void FirmwareControl::report(BoardResult& res) const {
  const std::string& program = cfg_.firmware.program;
  res.stats["firmware"] = fw_->stats();
  res.stats["firmware"]["program"] = program;
  res.firmware_failed = fw_->failed();
  res.firmware_exit = fw_->exit_code();
  if (!fw_->crash().empty()) {
    char at[64];
    std::snprintf(at, sizeof at, " in its own code at %.3f us simulated", fw_->finish_us());
    res.firmware_message = "firmware " + program + " crashed: " + fw_->crash() + at + "; the board stopped there";
  } else if (!fw_->firmware_done())
    res.firmware_message = "firmware " + program + " did not return before the simulated-time limit of " +
                           std::to_string(cfg_.firmware.time_limit_ms) + " ms";
  else if (fw_->exit_code() != 0)
    res.firmware_message = "firmware " + program + " returned " + std::to_string(fw_->exit_code());
}

}  // namespace stereovp::platform
