#pragma once
// The three pixel clocks the VGA tests run at (VESA, Terasic's demo, the board's 28.636 MHz
// oscillator) and their test-name suffixes (25_175MHz, 25MHz, 28_636MHz).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "vga/vga_timing.h"

namespace stereovp::vga::testing {

inline auto pixel_clocks_mhz() {
  return ::testing::Values(VgaTiming::kVesaMHz, VgaTiming::kTerasicMHz, VgaTiming::kBoardOscMHz);
}

inline std::string pixel_clock_name(const ::testing::TestParamInfo<double>& info) {
  char text[32];
  std::snprintf(text, sizeof text, "%gMHz", info.param);
  std::string name = text;
  for (char& c : name)
    if (c == '.') c = '_';
  return name;
}

}  // namespace stereovp::vga::testing
