#pragma once
// The DE2-70 stereo system of the thesis (Fig 3.1) as one SystemC module:
//
//   left camera  -> FIFO W0 \                        / R0 FIFO -> processing unit (left)
//   right camera -> FIFO W1  -> memory controller <->  R1 FIFO -> processing unit (right)
//   PU disparity -> FIFO W2 /      |                 \ R2 FIFO -> VGA
//                                SSRAM (512K x 32, shadow tags)
//
// W3 and R3 are the spare ports (FIFOs only when a control drives them: the firmware's copy
// engine). The constructor builds and binds everything, as a platform's top does; who decides
// the frame bases, when the PU starts and whether a camera captures is a BoardControl
// (board_control.h), installed afterwards.
#include <array>
#include <memory>

#include <opencv2/core.hpp>
#include <systemc>

#include "board_config.h"
#include "camera/camera_module.h"
#include "camera/image_source.h"
#include "fifo/async_fifo.h"
#include "golden/arch.h"
#include "memctrl/memctrl.h"
#include "pu/pu_module.h"
#include "sram/ssram.h"
#include "vga/vga_module.h"

namespace stereovp::platform {

// Everything the constructor needs, from the typed configuration (de2_70_config); a control may
// change the power-up state before the board is built (BoardControl::configure).
struct De2_70Config {
  mem::Clock ctrl, puclk;
  std::array<camera::CameraModule::Config, 2> camera;
  unsigned fifo_depth = 32;
  mem::CtrlConfig controller;    // clock, policy and each port's power-up geometry
  bool spare_fifos = false;      // FIFOs on W3/R3
  mem::ps_t quantum_ps = 0;      // the controller's temporal decoupling (memory.quantum_us)
  pu::PuFifoDriver::Config pu;
  vga::VgaModuleConfig vga;
};

// The direct configuration's board: every image port at the layout's geometry (bases come from
// the port hooks), the VGA's 640x480 window, the spare ports disabled.
De2_70Config de2_70_config(const BoardConfig& cfg, const SramLayout& layout, cv::Size image,
                           const std::string& vga_png_pattern);

namespace detail {
// The board's models. De2_70 builds them before its own sc_module base, so their SystemC names
// stay top-level ("memctrl", "pu", "camera_left", ...) as in every run before: log lines name
// processes by them ("In process: memctrl.thread").
struct De2_70Models {
  De2_70Models(const De2_70Config& cfg, std::array<std::unique_ptr<camera::ImageSource>, 2> sources);
  ~De2_70Models();

  De2_70Config cfg_;
  std::array<std::unique_ptr<camera::ImageSource>, 2> sources_;
  mem::Ssram sram_;
  std::array<std::unique_ptr<camera::CameraModule>, 2> cam_;
  std::array<std::unique_ptr<mem::AsyncFifo>, mem::kPorts> owned_fifos_;
  std::array<mem::AsyncFifo*, mem::kPorts> fifos_{};
  std::unique_ptr<mem::MemCtrl> memctrl_;
  std::unique_ptr<pu::PuModule> pu_;
  std::unique_ptr<vga::VgaModule> vga_;
};
}  // namespace detail

class De2_70 : private detail::De2_70Models, public sc_core::sc_module {
 public:
  // Takes the two cameras' image sources. Throws InputError for a configuration a model refuses.
  De2_70(sc_core::sc_module_name name, const De2_70Config& cfg,
         std::array<std::unique_ptr<camera::ImageSource>, 2> sources);
  ~De2_70() override;

  const De2_70Config& config() const { return cfg_; }
  mem::Ssram& sram() { return sram_; }
  camera::CameraModule& camera(int c) { return *cam_[size_t(c)]; }
  // FIFO of a controller port (mem::port::...); null for an unbound spare port.
  mem::AsyncFifo* fifo(int port) const { return fifos_[size_t(port)]; }
  const std::array<mem::AsyncFifo*, mem::kPorts>& fifos() const { return fifos_; }
  mem::MemCtrl& memctrl() { return *memctrl_; }
  mem::Controller& engine() { return memctrl_->engine(); }
  pu::PuModule& pu_module() { return *pu_; }
  pu::PuFifoDriver& pu() { return pu_->driver(); }
  vga::VgaModule& vga() { return *vga_; }
  // Controller decision time (the edge of its current cycle).
  mem::ps_t controller_time() const { return ctrl_edges_.edge(memctrl_->engine().cycle()); }
  // The controller cycle its next step may not pass: idle jumps stop where the PU, a camera or
  // the VGA has not declared its accesses further. Asked before every step (moves the PU on first).
  uint64_t step_limit();

 private:
  // A horizon changes only when its module declares further (far less often than the controller
  // steps): each source keeps its last horizon and the limit computed from it.
  struct LimitMemo {
    uint64_t horizon = mem::kNever, limit = mem::kNever;  // kNever maps to kNever: a valid initial entry
  };
  // Asked for every source before every controller step: the unchanged-horizon case inline.
  uint64_t limit_from(LimitMemo& m, const mem::EdgeCalc& c, uint64_t horizon_edge) const {
    return horizon_edge == m.horizon ? m.limit : new_limit(m, c, horizon_edge);
  }
  uint64_t new_limit(LimitMemo& m, const mem::EdgeCalc& c, uint64_t horizon_edge) const;
  uint64_t pu_limit(uint64_t h) {
    if (!pu_linear_) return limit_from(memo_[0], pu_edges_, h);
    const uint64_t k = pu_k0_ + h * pu_step_;
    return k > 4 ? k - 4 : 0;
  }
  void init_pu_limit();

  mem::EdgeCalc ctrl_edges_;  // asked at every controller step: no divisions
  mem::EdgeCalc pu_edges_, vga_edges_;
  std::array<mem::EdgeCalc, 2> cam_edges_;
  std::array<LimitMemo, 4> memo_;  // PU, left camera, right camera, VGA
  bool pu_linear_ = false;         // the PU's limit in closed form: k0 + h * step
  uint64_t pu_k0_ = 0, pu_step_ = 0;
};

}  // namespace stereovp::platform
