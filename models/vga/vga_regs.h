#pragma once
// The VGA's register block (register map type "vga"): DISPLAY (source: disparity, left or right
// camera; false colour; enable), the frames shown and the scan-out's underflows.
//
// The scan-out samples DISPLAY at each frame's first pixel, so the register keeps its write
// history and the block installs the scan-out's display selector that reads it for that instant.
#include "bus/block_context.h"
#include "bus/history.h"
#include "bus/register.h"
#include "vga/vga_scanout.h"

namespace stereovp::vga {

class VgaRegs {
 public:
  VgaRegs(sc_core::sc_module_name name, VgaScanout& scanout, bus::CatchUp& sync);

  bus::RegisterBlock& block() { return block_; }
  const bus::RegisterBlock& block() const { return block_; }
  // DISPLAY as it was at time t.
  std::uint32_t display_at(mem::ps_t t) const { return display_.at(t); }

 private:
  VgaScanout::FrameDisplay frame_display(std::uint64_t frame) const;

  bus::RegisterBlock block_;
  VgaScanout& scanout_;
  bus::CatchUp& sync_;
  VgaTiming timing_;
  bus::History display_;
};

}  // namespace stereovp::vga
