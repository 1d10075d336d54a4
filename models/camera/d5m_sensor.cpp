#include "camera/d5m_sensor.h"

#include <algorithm>
#include <cmath>

#include "golden/errors.h"

namespace stereovp::camera {

namespace {

int ceil_div(int a, int b) { return (a + b - 1) / b; }

// Gain register: analog [5:0] in 1/8 steps, x2 multiplier [6], digital [14:8] as 1 + d/8.
// The default 0x0008 is unity. Returns the numerator over 64.
uint32_t gain_times_64(uint16_t g) {
  const uint32_t analog = g & 0x3F, mult = (g >> 6) & 1, digital = (g >> 8) & 0x7F;
  return (8 + digital) * (1 + mult) * analog;
}

}  // namespace

D5mGeometry compute_geometry(const D5mRegisters& r) {
  D5mGeometry g;
  g.row_start = r.value(reg::kRowStart) & ~1;
  g.column_start = r.value(reg::kColumnStart) & ~1;
  g.row_size = r.value(reg::kRowSize);
  g.column_size = r.value(reg::kColumnSize);
  const uint16_t ram = r.value(reg::kRowAddressMode), cam = r.value(reg::kColumnAddressMode);
  g.row_skip = ram & 0x7;
  g.row_bin = (ram >> 4) & 0x3;
  g.column_skip = cam & 0x7;
  g.column_bin = (cam >> 4) & 0x3;
  const uint16_t rm2 = r.value(reg::kReadMode2);
  g.mirror_row = (rm2 & reg::kReadMode2MirrorRow) != 0;
  g.mirror_column = (rm2 & reg::kReadMode2MirrorColumn) != 0;
  g.width = 2 * ceil_div(g.column_size + 1, 2 * (g.column_skip + 1));
  g.height = 2 * ceil_div(g.row_size + 1, 2 * (g.row_skip + 1));
  g.hb = r.value(reg::kHorizontalBlank) + 1;
  // WDC for Column_Bin 0/1/3; 2 is not a valid binning and is taken as 3.
  const int wdc = g.column_bin == 0 ? 80 : g.column_bin == 1 ? 40 : 20;
  g.hbmin = 208 * (g.row_bin + 1) + 64 + wdc / 2;
  g.row_pixclks =
      2 * uint64_t(std::max(g.width / 2 + std::max(g.hb, g.hbmin), 41 + 208 * (g.row_bin + 1) + 99));
  g.vb = r.value(reg::kVerticalBlank) + 1;
  g.shutter_width = (uint32_t(r.value(reg::kShutterWidthUpper)) << 16) | r.value(reg::kShutterWidthLower);
  g.vbmin = int(std::max<int64_t>(8, int64_t(g.shutter_width) - g.height) + 1);
  g.frame_rows = uint64_t(g.height) + uint64_t(std::max(g.vb, g.vbmin));
  g.frame_pixclks = g.frame_rows * g.row_pixclks;
  return g;
}

double pixclk_hz(const D5mRegisters& r, double xclkin_hz) {
  double f = xclkin_hz;
  const uint16_t pll = r.value(reg::kPllControl);
  if ((pll & reg::kPllControlPowerOn) && (pll & reg::kPllControlUsePll)) {
    const uint16_t c1 = r.value(reg::kPllConfig1), c2 = r.value(reg::kPllConfig2);
    const double m = (c1 >> 8) & 0xFF, n = (c1 & 0x3F) + 1, p1 = (c2 & 0x1F) + 1;
    f = xclkin_hz * m / (n * p1);
  }
  const int div = r.value(reg::kPixelClockControl) & 0x7F;
  return div ? f / (2.0 * div) : f;
}

std::pair<uint16_t, uint16_t> pll_settings_for(double xclkin_hz, double target_hz) {
  for (int n = 1; n <= 64; ++n)
    for (int p1 = 1; p1 <= 32; ++p1) {
      const double m = target_hz * n * p1 / xclkin_hz;
      const int mi = int(std::lround(m));
      if (mi < 16 || mi > 255 || std::fabs(m - mi) > 1e-9) continue;
      const double vco = xclkin_hz * mi / n;
      if (vco < 180e6 || vco > 360e6) continue;
      return {uint16_t((mi << 8) | (n - 1)), uint16_t(p1 - 1)};
    }
  throw InputError("no PLL setting gives a PIXCLK of " + std::to_string(target_hz / 1e6) + " MHz from XCLKIN " +
                   std::to_string(xclkin_hz / 1e6) + " MHz");
}

D5mSensor::D5mSensor(const SensorOptions& options)
    : options_(options), noise_rng_(options.noise_seed), noise_(0.0, std::max(options.read_noise_sigma, 1e-12)) {
  if (options.read_noise_sigma < 0) throw InputError("camera read noise sigma must be >= 0");
  if (!(options.xclkin_hz > 0)) throw InputError("camera XCLKIN must be positive");
  latched_ = compute_geometry(regs_);
  latch();
}

void D5mSensor::latch() {
  l_.gain64[0] = gain_times_64(regs_.value(reg::kGreen1Gain));
  l_.gain64[1] = gain_times_64(regs_.value(reg::kRedGain));
  l_.gain64[2] = gain_times_64(regs_.value(reg::kBlueGain));
  l_.gain64[3] = gain_times_64(regs_.value(reg::kGreen2Gain));
  for (int slot = 0; slot < 4; ++slot)
    for (uint32_t v8 = 0; v8 < 256; ++v8)
      l_.sample_lut[slot][v8] = uint16_t(std::min<uint32_t>((v8 << 4) * l_.gain64[slot] / 64, 4095));
  l_.test_pattern = regs_.value(reg::kTestPatternControl);
  l_.tp_red = regs_.value(reg::kTestPatternRed);
  l_.tp_green = regs_.value(reg::kTestPatternGreen);
  l_.tp_blue = regs_.value(reg::kTestPatternBlue);
  l_.tp_bar_width = regs_.value(reg::kTestPatternBarWidth);
}

const D5mGeometry& D5mSensor::begin_frame() {
  latched_ = compute_geometry(regs_);
  latch();
  ++frames_started_;
  return latched_;
}

void D5mSensor::check_source_fits(const D5mGeometry& g, const SensorOptions& o, cv::Size source) {
  // Each source pixel is one output quad: 2 x 2 output samples, (2*(skip+1))^2 array pixels.
  const int64_t need_cols = int64_t(o.anchor_column) + int64_t(source.width) * 2 * (g.column_skip + 1);
  const int64_t need_rows = int64_t(o.anchor_row) + int64_t(source.height) * 2 * (g.row_skip + 1);
  // The active array starts at column 16, row 54 (the reset Column/Row Start).
  const int64_t have_cols = 16 + kArrayColumns, have_rows = 54 + kArrayRows;
  if (need_cols > have_cols || need_rows > have_rows)
    throw InputError("source " + std::to_string(source.width) + "x" + std::to_string(source.height) +
                     " is too large for the sensor at skip/bin " + std::to_string(g.column_skip + 1) + "x: it needs " +
                     std::to_string(need_cols) + "x" + std::to_string(need_rows) + " array pixels, the MT9P001 has " +
                     std::to_string(have_cols) + "x" + std::to_string(have_rows));
  if (source.width * 2 > g.width || source.height * 2 > g.height)
    throw InputError("source " + std::to_string(source.width) + "x" + std::to_string(source.height) +
                     " does not fit the " + std::to_string(g.width) + "x" + std::to_string(g.height) +
                     " readout window (each source pixel needs a 2x2 Bayer quad)");
}

uint16_t D5mSensor::sample(const cv::Mat& src, int row, int col) {
  const D5mGeometry& g = latched_;
  const bool odd_row = row & 1, odd_col = col & 1;
  // Bayer phase: G1 R / B G2. Colour index in BGR order; gain slot G1, R, B, G2.
  const int slot = (odd_row ? 2 : 0) + (odd_col ? 1 : 0);
  static constexpr int kChannel[4] = {1, 2, 0, 1};
  const int channel = kChannel[slot];
  uint32_t v12 = 0;
  const int pair_row = g.mirror_row ? g.height / 2 - 1 - row / 2 : row / 2;
  const int pair_col = g.mirror_column ? g.width / 2 - 1 - col / 2 : col / 2;
  if (l_.test_pattern & 1) {
    const int mode = (l_.test_pattern >> 3) & 0xF;
    const uint16_t field = channel == 2 ? l_.tp_red : channel == 1 ? l_.tp_green : l_.tp_blue;
    const int bar = int(l_.tp_bar_width) + 1;
    switch (mode) {
      case 1: v12 = uint32_t(pair_col * 2 * 4095 / std::max(1, g.width - 1)); break;        // horizontal gradient
      case 2: v12 = uint32_t(pair_row * 2 * 4095 / std::max(1, g.height - 1)); break;       // vertical gradient
      case 3: v12 = uint32_t((pair_row + pair_col) * 4095 / std::max(1, (g.width + g.height) / 2)); break;
      case 6: v12 = ((row / bar) & 1) ? field : 0; break;                                    // horizontal bars
      case 7: v12 = ((col / bar) & 1) ? field : 0; break;                                    // vertical bars
      default: v12 = field; break;                                                           // colour field
    }
    return uint16_t(std::min<uint32_t>(v12, 4095));
  }
  // Array position of this quad and the source pixel it sees.
  const int array_pair_row = g.row_start / 2 + pair_row * (g.row_skip + 1);
  const int array_pair_col = g.column_start / 2 + pair_col * (g.column_skip + 1);
  const int dy = array_pair_row - options_.anchor_row / 2, dx = array_pair_col - options_.anchor_column / 2;
  const int sy = dy >= 0 ? dy / (g.row_skip + 1) : -1, sx = dx >= 0 ? dx / (g.column_skip + 1) : -1;
  if (sy >= 0 && sx >= 0 && sy < src.rows && sx < src.cols) {
    const uint8_t* p = src.ptr<uint8_t>(sy) + sx * src.channels();
    const uint8_t v8 = src.channels() == 1 ? p[0] : p[channel];
    v12 = uint32_t(v8) << 4;
  }
  v12 = v12 * l_.gain64[slot] / 64;
  if (options_.read_noise_sigma > 0) {
    const double n = std::round(double(v12) + noise_(noise_rng_));
    v12 = uint32_t(std::clamp(n, 0.0, 4095.0));
  }
  return uint16_t(std::min<uint32_t>(v12, 4095));
}

void D5mSensor::read_row(const cv::Mat& source_bgr, int row, uint16_t* samples) {
  const D5mGeometry& g = latched_;
  if (l_.test_pattern & 1) {
    for (int c = 0; c < g.width; ++c) samples[c] = sample(source_bgr, row, c);
    return;
  }
  // sample() for the whole row: its row-invariant terms once, per column the same integer
  // arithmetic in the same column order (the noise draws keep their sequence).
  static constexpr int kChannel[4] = {1, 2, 0, 1};
  const int slot0 = (row & 1) ? 2 : 0;
  const int pair_row = g.mirror_row ? g.height / 2 - 1 - row / 2 : row / 2;
  const int dy = g.row_start / 2 + pair_row * (g.row_skip + 1) - options_.anchor_row / 2;
  const int sy = dy >= 0 ? dy / (g.row_skip + 1) : -1;
  const uint8_t* line = sy >= 0 && sy < source_bgr.rows ? source_bgr.ptr<uint8_t>(sy) : nullptr;
  const int channels = source_bgr.channels(), cols = source_bgr.cols;
  if (!(options_.read_noise_sigma > 0)) {
    read_row_noiseless(line, channels, cols, slot0, samples);
    return;
  }
  const int step = g.column_skip + 1, col0 = g.column_start / 2 - options_.anchor_column / 2;
  // Columns 2q and 2q + 1 are one quad column: one source pixel.
  for (int c0 = 0; c0 < g.width; c0 += 2) {
    const int pair_col = g.mirror_column ? g.width / 2 - 1 - c0 / 2 : c0 / 2;
    const int dx = col0 + pair_col * step;
    const uint8_t* p = nullptr;
    if (line && dx >= 0) {
      const int sx = step == 1 ? dx : dx / step;
      if (sx < cols) p = line + sx * channels;
    }
    for (int c = c0; c < std::min(c0 + 2, g.width); ++c) {
      const int slot = slot0 + (c & 1);
      uint32_t v12 = p ? uint32_t(channels == 1 ? p[0] : p[kChannel[slot]]) << 4 : 0;
      v12 = v12 * l_.gain64[slot] / 64;
      const double n = std::round(double(v12) + noise_(noise_rng_));
      v12 = uint32_t(std::clamp(n, 0.0, 4095.0));
      samples[c] = uint16_t(std::min<uint32_t>(v12, 4095));
    }
  }
}

// Without noise a sample depends only on its 8-bit source value and its slot: the latched
// tables give it, and the quads that see no source pixel are 0. W is even (2 * ceil(...)), so
// every quad column has both its samples.
void D5mSensor::read_row_noiseless(const uint8_t* line, int channels, int cols, int slot0, uint16_t* samples) const {
  const D5mGeometry& g = latched_;
  const int half = g.width / 2, step = g.column_skip + 1;
  std::fill(samples, samples + g.width, uint16_t(0));
  if (!line) return;
  // Quad pair_col sees source column dx / step with dx = col0 + pair_col * step (dx >= 0), which
  // is pair_col + floor(col0 / step); dx >= 0 exactly when that is >= 0.
  const int col0 = g.column_start / 2 - options_.anchor_column / 2;
  const int off = col0 >= 0 ? col0 / step : -((-col0 + step - 1) / step);
  const int lo = std::max(0, -off), hi = std::min(half, cols - off);  // pair columns that see a pixel
  if (lo >= hi) return;
  static constexpr int kChannel[4] = {1, 2, 0, 1};
  const int ch_even = channels == 1 ? 0 : kChannel[slot0], ch_odd = channels == 1 ? 0 : kChannel[slot0 + 1];
  const uint16_t* lut_even = l_.sample_lut[slot0];
  const uint16_t* lut_odd = l_.sample_lut[slot0 + 1];
  const uint8_t* p = line + size_t(lo + off) * size_t(channels);
  // Mirrored, pair column pc is quad half - 1 - pc: walk the output backwards.
  uint16_t* out = samples + 2 * (g.mirror_column ? half - 1 - lo : lo);
  const ptrdiff_t out_step = g.mirror_column ? -2 : 2;
  for (int pc = lo; pc < hi; ++pc, p += channels, out += out_step) {
    out[0] = lut_even[p[ch_even]];
    out[1] = lut_odd[p[ch_odd]];
  }
}

}  // namespace stereovp::camera
