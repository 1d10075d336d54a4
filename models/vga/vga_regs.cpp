// The VGA's register block (vga_regs.h, docs/firmware.md).
#include "vga/vga_regs.h"

#include "regmap_gen.h"

namespace stereovp::vga {

namespace rm = regmap::vga;

namespace {
uint32_t source_of(uint32_t display) { return (display & rm::DISPLAY_SOURCE_MASK) >> bus::Register::shift(rm::DISPLAY_SOURCE_MASK); }
}  // namespace

VgaRegs::VgaRegs(sc_core::sc_module_name name, VgaScanout& scanout, bus::CatchUp& sync)
    : block_(name, regmap::kType_vga), scanout_(scanout), sync_(sync), timing_(scanout.config().timing),
      display_(block_.reg("DISPLAY").value()) {
  using bus::ps_t;
  block_.reg("DISPLAY").on_write([this](uint32_t v, uint32_t, ps_t t) {
    if (source_of(v) > 2) return false;
    display_.write(t, v);
    return true;
  });
  block_.reg("FRAME_COUNT").on_read([this](ps_t t) {
    sync_.catch_up(t);
    return uint32_t(scanout_.frames_shown());
  });
  block_.reg("UNDERFLOWS").on_read([this](ps_t t) {
    sync_.catch_up(t);
    return uint32_t(scanout_.stats().underflows);
  });
  scanout_.set_display_selector([this](uint64_t f) { return frame_display(f); });
}

VgaScanout::FrameDisplay VgaRegs::frame_display(uint64_t f) const {
  const uint32_t v = display_.at(timing_.time(f, 0, 0));
  const uint32_t src = source_of(v);
  return VgaScanout::FrameDisplay{src == 0 ? DisplayMode::kDisparity : src == 1 ? DisplayMode::kLeft : DisplayMode::kRight,
                                  (v & rm::DISPLAY_FALSE_COLOUR_MASK) != 0, (v & rm::DISPLAY_ENABLE_MASK) != 0};
}

}  // namespace stereovp::vga
