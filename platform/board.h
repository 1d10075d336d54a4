#pragma once
// The DE2-70 stereo system of the thesis (Fig 3.1) as one static SystemC assembly:
//
//   left camera  -> FIFO W0 \                        / R0 FIFO -> processing unit (left)
//   right camera -> FIFO W1  -> memory controller <->  R1 FIFO -> processing unit (right)
//   PU disparity -> FIFO W2 /      |                 \ R2 FIFO -> VGA
//                                SSRAM (512K x 32, shadow tags)
//
// plus the frame-buffer bookkeeping the hardware's address generators implement: which buffer
// each camera frame goes to, when a left/right pair is complete for the processing unit, which
// disparity buffer the VGA shows (docs/platform.md). Ports W3 and R3 are the spare ports.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "board_config.h"

namespace stereovp::platform {

struct BoardResult {
  nlohmann::json stats;               // the stats.json document (docs/stats.md)
  std::vector<cv::Mat> disparity;     // raw disparity of each processing-unit frame, read from SRAM
  bool data_lost = false;             // any overflow, underflow, torn frame or bus error
  std::vector<std::string> losses;    // what was lost, one line each
  bool firmware_failed = false;       // a firmware run whose program did not return 0 in time
  int firmware_exit = 0;
  std::string firmware_message;
};

// Runs the board on a typed configuration (board_config.h). Left/right sources come from
// cfg.input (files) or, when both are empty, the built-in scene. Writes nothing itself but the
// VGA screenshots (vga_png_pattern; empty: none).
// Throws InputError for inputs the board cannot take (sizes, sensor limits).
BoardResult run_board(const BoardConfig& cfg, const std::string& vga_png_pattern, bool progress);

}  // namespace stereovp::platform
