// The camera interface RTL (rtl/camif/camif.v, Verilated) against the camera model
// (models/camera: D5mSensor + CameraInterface): the same Bayer streams -- random images, binning
// 1/2/4, vertical offsets, mirroring, gains that saturate, read noise, geometry changes between
// frames, frames not captured -- must give identical FIFO words at identical PIXCLK edges.
// The RTL sees the sensor through D5mPinDriver (the pins, edge by edge); the model's words and
// edges come from CameraInterface::convert_line, as CameraModule pushes them to its FIFO.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "Vcamif.h"
#include "camera/camera_interface.h"
#include "camera/d5m_pins.h"
#include "camera/d5m_sensor.h"
#include "verilated.h"

using namespace stereovp::camera;

namespace {

struct Word {
  uint64_t edge;
  uint32_t data;
  bool operator==(const Word& o) const { return edge == o.edge && data == o.data; }
};

// One frame's sensor settings: a W x H source window read at skip = bin = b (the platform's
// direct configuration), Row Start moved by `offset` lines, and the rest random.
struct FrameSetup {
  int width, height, binning, offset;
  bool mirror_row, mirror_column;
  uint16_t hblank, gain[4];  // Green1, Red, Blue, Green2
  bool capture;
};

void apply(const FrameSetup& s, D5mRegisters& r) {
  using namespace reg;
  const int b = s.binning;
  const uint16_t mode = uint16_t((b - 1) | ((b == 4 ? 3 : b - 1) << 4));
  r.write(kRowSize, uint16_t(2 * s.height * b - 1));
  r.write(kColumnSize, uint16_t(2 * s.width * b - 1));
  r.write(kRowAddressMode, mode);
  r.write(kColumnAddressMode, mode);
  r.write(kRowStart, uint16_t(0x0036 + 2 * b * s.offset));
  r.write(kHorizontalBlank, s.hblank);
  // Short vertical blanking keeps a frame to tens of thousands of edges.
  r.write(kVerticalBlank, 0);
  r.write(kShutterWidthLower, 4);
  r.write(kReadMode2, uint16_t(0x0040 | (s.mirror_row ? kReadMode2MirrorRow : 0) |
                               (s.mirror_column ? kReadMode2MirrorColumn : 0)));
  r.write(kGreen1Gain, s.gain[0]);
  r.write(kRedGain, s.gain[1]);
  r.write(kBlueGain, s.gain[2]);
  r.write(kGreen2Gain, s.gain[3]);
}

cv::Mat random_bgr(int w, int h, std::mt19937_64& rng) {
  cv::Mat m(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < 3 * w; ++x) m.ptr<uint8_t>(y)[x] = uint8_t(rng());
  return m;
}

// The model: every frame's words and edges, from a sensor of its own with the same settings.
std::vector<Word> model_words(const std::vector<FrameSetup>& frames, const std::vector<cv::Mat>& images,
                              const SensorOptions& opt) {
  D5mSensor sensor(opt);
  CameraInterface ci;
  GrayLine line;
  std::vector<Word> out;
  std::vector<uint16_t> discard;
  uint64_t start = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    apply(frames[f], sensor.registers());
    const D5mGeometry& g = sensor.begin_frame();
    if (frames[f].capture) {
      for (int p = 0; p < g.height / 2; ++p) {
        ci.convert_line(sensor, images[f], p, start, line);
        for (size_t k = 0; k < line.words.size(); ++k) out.push_back({line.edges[k], line.words[k]});
      }
    } else {
      // The sensor reads every frame out on its pins; the model reads only captured frames.
      // Reading this one too keeps the read-noise draws aligned with the pins'.
      discard.resize(size_t(g.width));
      for (int r = 0; r < g.height; ++r) sensor.read_row(images[f], r, discard.data());
    }
    start += g.frame_pixclks;
  }
  return out;
}

struct RtlResult {
  std::vector<Word> words;
  uint64_t frame_starts = 0, frame_ends = 0;
  uint64_t offered_while_full = 0, overflow_pulses = 0;
  std::vector<unsigned> line_pixels;  // at each frame's end
  std::vector<bool> too_wide;         // at each frame's end
};

// The RTL: the pins of a sensor with the same settings, one PIXCLK at a time.
RtlResult rtl_words(const std::vector<FrameSetup>& frames, const std::vector<cv::Mat>& images,
                    const SensorOptions& opt, uint64_t blank_seed) {
  D5mSensor sensor(opt);
  D5mPinDriver pins(sensor, [&](uint64_t f) -> const cv::Mat& { return images[size_t(f)]; }, blank_seed);
  auto ctx = std::make_unique<VerilatedContext>();
  auto top = std::make_unique<Vcamif>(ctx.get());
  top->pixclk = 0;
  top->rst_n = 1;
  top->wfull = 0;
  top->eval();
  top->rst_n = 0;
  top->eval();
  top->rst_n = 1;
  top->eval();
  RtlResult res;
  uint64_t start = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    apply(frames[f], sensor.registers());  // before the frame's first pins(): latched there
    uint64_t end = start + 1;  // known once the frame has begun at its first pins()
    for (uint64_t k = start; k < end; ++k) {
      const D5mPins p = pins.pins(k);
      if (k == start) end = pins.next_frame_edge();
      // The falling edge before k: the sensor launches the pins; the board's gate is settled.
      top->fval = p.fval;
      top->lval = p.lval;
      top->d = p.d;
      top->capture_en = frames[f].capture;
      top->wfull = (k / 37) % 3 == 0;  // a FIFO full now and then: refused words are flagged
      top->eval();
      if (top->winc) {
        res.words.push_back({k, top->wdata});  // the FIFO writes at this edge (unless full)
        res.offered_while_full += top->wfull;
      }
      top->pixclk = 1;
      top->eval();
      top->pixclk = 0;
      top->eval();
      res.frame_starts += top->frame_start;
      res.frame_ends += top->frame_end;
      res.overflow_pulses += top->overflow;
    }
    res.line_pixels.push_back(top->line_pixels);
    res.too_wide.push_back(top->too_wide);
    start = end;
  }
  return res;
}

void expect_same(const std::vector<Word>& want, const std::vector<Word>& got) {
  ASSERT_FALSE(want.empty());
  for (size_t i = 0; i < std::min(want.size(), got.size()); ++i)
    ASSERT_TRUE(want[i] == got[i]) << "word " << i << ": model edge " << want[i].edge << " data 0x" << std::hex
                                   << want[i].data << ", RTL edge " << std::dec << got[i].edge << " data 0x"
                                   << std::hex << got[i].data;
  ASSERT_EQ(want.size(), got.size());
}

struct Case {
  uint64_t seed;
  int max_width, max_height;  // source size bounds
  double noise_sigma;
};

class CamifEquiv : public ::testing::TestWithParam<Case> {};

TEST_P(CamifEquiv, SameWordsAtSameEdges) {
  const Case& c = GetParam();
  std::mt19937_64 rng(c.seed);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int nframes = 4;
  std::vector<FrameSetup> frames;
  std::vector<cv::Mat> images;
  uint64_t captured = 0;
  for (int f = 0; f < nframes; ++f) {
    FrameSetup s{};
    // The window may change between frames (a new size, binning or offset takes effect at FVAL).
    s.width = uni(1, c.max_width);
    s.height = uni(1, c.max_height);
    s.binning = std::vector<int>{1, 2, 4}[size_t(uni(0, 2))];
    s.offset = uni(-3, 3);
    s.mirror_row = uni(0, 1);
    s.mirror_column = uni(0, 1);
    s.hblank = uint16_t(uni(0, 60));
    // Unity, 1.5x, 2x (8-bit 255 saturates the 12-bit sample) or 0.5x analog gain.
    for (uint16_t& g : s.gain) g = std::vector<uint16_t>{0x0008, 0x000C, 0x0010, 0x0004}[size_t(uni(0, 3))];
    s.capture = f == 0 || uni(0, 3) != 0;
    captured += s.capture;
    frames.push_back(s);
    images.push_back(random_bgr(s.width, s.height, rng));
  }
  SensorOptions opt;
  opt.read_noise_sigma = c.noise_sigma;
  opt.noise_seed = c.seed;
  const std::vector<Word> want = model_words(frames, images, opt);
  const RtlResult got = rtl_words(frames, images, opt, c.seed * 31 + 7);
  expect_same(want, got.words);
  EXPECT_EQ(got.frame_starts, captured);
  EXPECT_EQ(got.frame_ends, captured);
  EXPECT_GT(got.offered_while_full, 0u);
  EXPECT_EQ(got.overflow_pulses, got.offered_while_full);
  // The line width the interface measured: the last captured frame's (source width = gray pixels).
  unsigned width = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].capture) width = unsigned(frames[f].width);
    EXPECT_EQ(got.line_pixels[f], width) << "frame " << f;
    EXPECT_FALSE(got.too_wide[f]);
  }
  ::testing::Test::RecordProperty("words", std::to_string(want.size()));
}

std::vector<Case> cases() {
  std::vector<Case> v;
  for (uint64_t s = 1; s <= 10; ++s) v.push_back({s, 90, 12, 0.0});        // small, odd widths: padded last words
  for (uint64_t s = 11; s <= 14; ++s) v.push_back({s, 90, 12, 3.5});       // read noise: 12-bit LSBs differ
  v.push_back({21, 640, 16, 0.0});                                          // the thesis' line width
  return v;
}

std::string case_name(const ::testing::TestParamInfo<Case>& i) {
  return "seed" + std::to_string(i.param.seed) + (i.param.noise_sigma > 0 ? "_noise" : "") + "_w" +
         std::to_string(i.param.max_width);
}

INSTANTIATE_TEST_SUITE_P(RandomStreams, CamifEquiv, ::testing::ValuesIn(cases()), case_name);

// The thesis' configuration at full size: one 640x480 frame at binning 2 (Terasic's 1280x960
// readout), every word of it.
TEST(CamifEquivFull, Vga640x480Binning2) {
  std::mt19937_64 rng(99);
  const FrameSetup s{640, 480, 2, 0, false, false, 0, {0x0008, 0x0008, 0x0008, 0x0008}, true};
  const std::vector<FrameSetup> frames{s};
  const std::vector<cv::Mat> images{random_bgr(640, 480, rng)};
  const std::vector<Word> want = model_words(frames, images, SensorOptions{});
  ASSERT_EQ(want.size(), 480u * 160u);
  expect_same(want, rtl_words(frames, images, SensorOptions{}, 5).words);
}

// A line wider than the red-row buffer (MAX_PIXELS = 1024 gray pixels) is flagged for the frame;
// the next, narrower frame clears the flag.
TEST(CamifRtl, TooWideLineIsFlagged) {
  std::mt19937_64 rng(3);
  const FrameSetup wide{1100, 2, 1, 0, false, false, 0, {0x0008, 0x0008, 0x0008, 0x0008}, true};
  FrameSetup narrow = wide;
  narrow.width = 1024;
  const std::vector<FrameSetup> frames{wide, narrow};
  const std::vector<cv::Mat> images{random_bgr(1100, 2, rng), random_bgr(1024, 2, rng)};
  const RtlResult got = rtl_words(frames, images, SensorOptions{}, 1);
  EXPECT_TRUE(got.too_wide[0]);
  EXPECT_EQ(got.line_pixels[0], 1100u);
  EXPECT_FALSE(got.too_wide[1]);
  EXPECT_EQ(got.line_pixels[1], 1024u);
  // The narrower frame still fits and is converted exactly.
  const std::vector<Word> want = model_words(frames, images, SensorOptions{});
  const std::vector<Word> tail(got.words.end() - 2 * 256, got.words.end());
  expect_same(std::vector<Word>(want.end() - 2 * 256, want.end()), tail);
}

// The pin driver itself: FVAL, LVAL and D are the sensor model's timing and samples, frame after
// frame, a new geometry from the frame after the registers were written.
TEST(D5mPinDriver, PinsFollowTheSensorTiming) {
  std::mt19937_64 rng(7);
  const std::vector<cv::Mat> images{random_bgr(9, 3, rng), random_bgr(9, 3, rng)};
  D5mSensor sensor, reference;
  FrameSetup s{9, 3, 2, 1, false, true, 5, {0x0008, 0x0010, 0x0008, 0x000C}, true};
  apply(s, sensor.registers());
  apply(s, reference.registers());
  D5mPinDriver pins(sensor, [&](uint64_t f) -> const cv::Mat& { return images[size_t(f)]; });
  const D5mGeometry& g = reference.begin_frame();
  std::vector<uint16_t> row(size_t(g.width));
  for (uint64_t k = 0; k < g.frame_pixclks; ++k) {
    const D5mPins p = pins.pins(k);
    const uint64_t r = k / g.row_pixclks, c = k % g.row_pixclks;
    ASSERT_EQ(p.fval, r < uint64_t(g.height)) << "edge " << k;
    ASSERT_EQ(p.lval, r < uint64_t(g.height) && c < uint64_t(g.width)) << "edge " << k;
    if (p.lval && c == 0) reference.read_row(images[0], int(r), row.data());
    if (p.lval) {
      ASSERT_EQ(p.d, row[size_t(c)]) << "edge " << k;
    }
    ASSERT_LT(p.d, 4096);
  }
  EXPECT_EQ(pins.next_frame_edge(), g.frame_pixclks);
  // A geometry written during frame 0 holds from frame 1's first edge.
  sensor.registers().write(reg::kColumnSize, uint16_t(2 * 5 * 2 - 1));
  EXPECT_EQ(pins.geometry().width, 18);
  const D5mPins p = pins.pins(g.frame_pixclks);
  EXPECT_EQ(pins.frame(), 1u);
  EXPECT_EQ(pins.frame_start_edge(), g.frame_pixclks);
  EXPECT_EQ(pins.geometry().width, 10);
  EXPECT_TRUE(p.fval && p.lval);
  EXPECT_THROW(pins.pins(g.frame_pixclks - 1), std::logic_error);
}

}  // namespace
