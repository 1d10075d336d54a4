#pragma once
// One run of the DE2-70 stereo system of the thesis (Fig 3.1): the De2_70 module (de2_70.h) built
// from the typed configuration, run under its control -- the platform's direct configuration
// (direct_control.h) or a firmware program (firmware_control.h), behind one BoardControl seam
// (board_control.h) -- and reported as stats.json and a loss list (board_report.h).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <array>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "board_config.h"
#include "camera/image_source.h"
#include "golden/arch.h"
#include "trace_request.h"

namespace stereovp::platform {

struct BoardResult {
  nlohmann::json stats;               // the stats.json document (docs/stats.md)
  std::vector<cv::Mat> disparity;     // raw disparity of each processing-unit frame, read from SRAM
                                      // (empty when run_board handed them to on_disparity)
  bool data_lost = false;             // any overflow, underflow, torn frame or bus error
  std::vector<std::string> losses;    // what was lost, one line each
  bool firmware_failed = false;       // a firmware run whose program did not return 0 in time
  int firmware_exit = 0;
  std::string firmware_message;
};

// The two cameras' inputs: image files, or the built-in scene when cfg.input names none; checked
// against the PU (equal sizes, at least the window, at most the line buffers). Throws InputError.
struct BoardSources {
  std::array<std::unique_ptr<camera::ImageSource>, 2> src;
  std::array<std::string, 2> names;
  cv::Size size;
};
BoardSources open_board_sources(const BoardConfig::Input& in, const golden::ArchSpec& spec);

// Runs the board on a typed configuration (board_config.h). Left/right sources come from
// cfg.input (files) or, when both are empty, the built-in scene. Writes nothing itself but the
// VGA screenshots (vga_png_pattern; empty: none).
// Throws InputError for inputs the board cannot take (sizes, sensor limits).
// With trace.enabled(), the run's timeline and waveforms are written (board_trace.h) before it returns.
// on_disparity (optional) takes each disparity frame, in order (index 0, 1, ...), as soon as it is
// read back, instead of BoardResult::disparity keeping all of them: a long run's memory stays flat.
// An InputError it throws (a PNG that cannot be written) is rethrown after the simulation.
using DisparitySink = std::function<void(std::size_t index, cv::Mat frame)>;
BoardResult run_board(const BoardConfig& cfg, const std::string& vga_png_pattern, bool progress,
                      const TraceRequest& trace = {}, const DisparitySink& on_disparity = {});

}  // namespace stereovp::platform
