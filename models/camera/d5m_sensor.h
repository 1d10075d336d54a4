#pragma once
// The MT9P001 sensor of the TRDB-D5M: frame geometry and timing from its registers (the
// formulas of the hardware specification), and the Bayer readout of a source image.
//
// Time is counted in PIXCLK edges. Row r of a frame starts at frame_start + r * row_pixclks;
// sample j of the row is on the bus at that edge + j (LVAL high for `width` PIXCLKs), the rest
// of the row is horizontal blanking, and the rows after `height` are vertical blanking.
// FVAL/LVAL are these times, not signals.
#include <cstdint>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/d5m_registers.h"

namespace stereovp::camera {

struct D5mGeometry {
  int row_start = 0, column_start = 0;  // even (bit 0 is ignored, as in the sensor)
  int row_size = 0, column_size = 0;
  int row_skip = 0, row_bin = 0, column_skip = 0, column_bin = 0;
  bool mirror_row = false, mirror_column = false;
  int width = 0, height = 0;  // output samples per row, rows per frame
  int hb = 0, hbmin = 0, vb = 0, vbmin = 0;
  uint32_t shutter_width = 0;
  uint64_t row_pixclks = 0;     // t_ROW in PIXCLK periods
  uint64_t frame_rows = 0;      // H + max(VB, VBMIN)
  uint64_t frame_pixclks = 0;   // t_FRAME in PIXCLK periods
};

// The spec formulas (TRDB-D5M hardware specification, frame timing):
//   W = 2*ceil((Column_Size+1) / (2*(Column_Skip+1))), H likewise for rows;
//   HB = Horizontal_Blank+1, HBMIN = 208*(Row_Bin+1) + 64 + WDC/2, WDC = 80/40/20 for Column_Bin 0/1/3;
//   t_ROW = 2*max(W/2 + max(HB, HBMIN), 41 + 208*(Row_Bin+1) + 99) PIXCLK;
//   VB = Vertical_Blank+1, VBMIN = max(8, SW - H) + 1; t_FRAME = (H + max(VB, VBMIN)) * t_ROW.
D5mGeometry compute_geometry(const D5mRegisters& regs);

// PIXCLK from XCLKIN: f = f_XCLKIN * M / (N * P1) when the PLL is powered and used
// (M = R0x11[15:8], N = R0x11[5:0]+1, P1 = R0x12[4:0]+1), else f_XCLKIN; then divided by
// 2*R0x0A[6:0] when that field is non-zero.
double pixclk_hz(const D5mRegisters& regs, double xclkin_hz);

// PLL settings (R0x11, R0x12) that give exactly target_hz from xclkin_hz, within the PLL's
// limits (M 16..255, N 1..64, P1 1..128, VCO 180..360 MHz); throws InputError if none does.
std::pair<uint16_t, uint16_t> pll_settings_for(double xclkin_hz, double target_hz);

struct SensorOptions {
  double xclkin_hz = 25e6;
  double read_noise_sigma = 0.0;  // Gaussian read noise in 12-bit LSBs (0 = off)
  uint64_t noise_seed = 1;
  // Where the source image's top-left corner falls on the pixel array: the window origin at
  // which a source pixel maps to output quad (0, 0). Moving Row Start by 2*(Row_Skip+1)*k
  // shifts the image by k source lines (thesis §2.3.1: rectification through Row Start).
  int anchor_row = 0x0036, anchor_column = 0x0010;
};

class D5mSensor {
 public:
  explicit D5mSensor(const SensorOptions& options = {});

  D5mRegisters& registers() { return regs_; }
  const D5mRegisters& registers() const { return regs_; }
  const SensorOptions& options() const { return options_; }

  // Geometry writes take effect at the next frame: begin_frame() latches the registers.
  const D5mGeometry& begin_frame();
  const D5mGeometry& frame_geometry() const { return latched_; }
  uint64_t frames_started() const { return frames_started_; }

  // Output row `row` (0..height-1) of the latched frame as 12-bit samples, `width` of them:
  // rows alternate G1/R and B/G2 (Bayer phase kept under mirroring), one source pixel per quad.
  void read_row(const cv::Mat& source_bgr, int row, uint16_t* samples);

  // Source sizes that fit the latched window: throws InputError when the source needs more of
  // the pixel array than exists (2592 x 1944 active) at the chosen skip/bin.
  static void check_source_fits(const D5mGeometry& g, const SensorOptions& o, cv::Size source);

  static constexpr int kArrayColumns = 2592, kArrayRows = 1944;

 private:
  uint16_t sample(const cv::Mat& src, int row, int col);
  // Register values a frame reads per sample, latched with the geometry at frame start.
  struct Latched {
    uint32_t gain64[4] = {64, 64, 64, 64};  // G1, R, B, G2 (gain x 64)
    uint16_t sample_lut[4][256];             // per slot: the noiseless sample of an 8-bit value
    uint16_t test_pattern = 0, tp_red = 0, tp_green = 0, tp_blue = 0, tp_bar_width = 0;
  };
  void latch();
  void read_row_noiseless(const uint8_t* line, int channels, int cols, int slot0, uint16_t* samples) const;
  Latched l_;
  SensorOptions options_;
  D5mRegisters regs_;
  D5mGeometry latched_;
  uint64_t frames_started_ = 0;
  std::mt19937_64 noise_rng_;
  std::normal_distribution<double> noise_;
};

}  // namespace stereovp::camera
