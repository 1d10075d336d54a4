// D5M sensor: reset values, frame timing against the spec formulas and its own examples, PLL,
// Bayer readout of a source, mirroring, Row Start shifts, and the camera interface's gray words.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "camera/camera_interface.h"
#include "camera/d5m_sensor.h"
#include "camera/image_source.h"
#include "golden/camera_gray.h"
#include "golden/errors.h"

using namespace stereovp;
using namespace stereovp::camera;

namespace {

// Terasic's 1280x960 set-up: a 2560x1920 window read with 2x skip and 2x bin.
void terasic_1280x960(D5mRegisters& r) {
  r.write(reg::kRowSize, 1919);
  r.write(reg::kColumnSize, 2559);
  r.write(reg::kRowAddressMode, 0x0011);
  r.write(reg::kColumnAddressMode, 0x0011);
  r.write(reg::kShutterWidthLower, 0x0300);
}

TEST(D5mRegisters, ResetValuesAndAccess) {
  D5mRegisters r;
  EXPECT_EQ(r.read(reg::kChipVersion), 0x1801);
  EXPECT_EQ(r.read(reg::kRowStart), 0x0036);
  EXPECT_EQ(r.read(reg::kColumnStart), 0x0010);
  EXPECT_EQ(r.read(reg::kRowSize), 0x0797);
  EXPECT_EQ(r.read(reg::kColumnSize), 0x0A1F);
  EXPECT_EQ(r.read(reg::kHorizontalBlank), 0);
  EXPECT_EQ(r.read(reg::kVerticalBlank), 0x0019);
  EXPECT_EQ(r.read(reg::kShutterWidthUpper), 0);
  EXPECT_EQ(r.read(reg::kShutterWidthLower), 0x0797);
  EXPECT_EQ(r.read(reg::kReadMode2), 0x0040);
  EXPECT_EQ(r.read(reg::kGreen1Gain), 0x0008);
  EXPECT_FALSE(r.read(0x77).has_value());  // unimplemented: the slave NACKs
  EXPECT_FALSE(r.write(0x77, 1));
  EXPECT_TRUE(r.write(reg::kChipVersion, 0x1234));  // read-only: ACKed, ignored
  EXPECT_EQ(r.read(reg::kChipVersion), 0x1801);
  r.write(reg::kRowStart, 0x0100);
  int hooks = 0;
  r.on_write([&](uint8_t a, uint16_t, uint16_t) { hooks += a == reg::kReset; });
  r.write(reg::kReset, 1);  // soft reset
  EXPECT_EQ(hooks, 1);
  EXPECT_EQ(r.read(reg::kRowStart), 0x0036);
}

TEST(D5mTiming, FullResolutionExampleOfTheSpec) {
  D5mRegisters r;
  const D5mGeometry g = compute_geometry(r);
  EXPECT_EQ(g.width, 2592);
  EXPECT_EQ(g.height, 1944);
  EXPECT_EQ(g.hbmin, 312);
  EXPECT_EQ(g.row_pixclks, 3216u);  // spec: t_ROW = 3216 PIXCLK at full resolution
  EXPECT_EQ(g.frame_rows, 1944u + 26u);
  EXPECT_NEAR(96e6 / double(g.frame_pixclks), 15.15, 0.005);  // spec: 15.15 fps at 96 MHz
}

// The formulas of the spec, written out independently, for many settings.
TEST(D5mTiming, MatchesFormulasForManySettings) {
  std::mt19937 rng(3);
  for (int i = 0; i < 500; ++i) {
    D5mRegisters r;
    const int cs = std::uniform_int_distribution<int>(1, 2591)(rng), rs = std::uniform_int_distribution<int>(1, 1943)(rng);
    const int skip_c = std::uniform_int_distribution<int>(0, 3)(rng), skip_r = std::uniform_int_distribution<int>(0, 3)(rng);
    const int bin_c = std::vector<int>{0, 1, 3}[size_t(std::uniform_int_distribution<int>(0, 2)(rng))];
    const int bin_r = std::vector<int>{0, 1, 3}[size_t(std::uniform_int_distribution<int>(0, 2)(rng))];
    const int hb = std::uniform_int_distribution<int>(0, 2000)(rng), vb = std::uniform_int_distribution<int>(0, 2000)(rng);
    const uint32_t sw = std::uniform_int_distribution<uint32_t>(1, 4000)(rng);
    r.write(reg::kColumnSize, uint16_t(cs));
    r.write(reg::kRowSize, uint16_t(rs));
    r.write(reg::kColumnAddressMode, uint16_t(skip_c | bin_c << 4));
    r.write(reg::kRowAddressMode, uint16_t(skip_r | bin_r << 4));
    r.write(reg::kHorizontalBlank, uint16_t(hb));
    r.write(reg::kVerticalBlank, uint16_t(vb));
    r.write(reg::kShutterWidthLower, uint16_t(sw));
    const D5mGeometry g = compute_geometry(r);
    const int W = 2 * int(std::ceil((cs + 1) / (2.0 * (skip_c + 1))));
    const int H = 2 * int(std::ceil((rs + 1) / (2.0 * (skip_r + 1))));
    const int wdc = bin_c == 0 ? 80 : bin_c == 1 ? 40 : 20;
    const int HBMIN = 208 * (bin_r + 1) + 64 + wdc / 2;
    const long trow = 2L * std::max(W / 2 + std::max(hb + 1, HBMIN), 41 + 208 * (bin_r + 1) + 99);
    const long VBMIN = std::max(8L, long(sw) - H) + 1;
    const long tframe = (H + std::max(long(vb + 1), VBMIN)) * trow;
    ASSERT_EQ(g.width, W);
    ASSERT_EQ(g.height, H);
    ASSERT_EQ(long(g.row_pixclks), trow);
    ASSERT_EQ(long(g.frame_pixclks), tframe);
  }
}

TEST(D5mTiming, TerasicBinnedModeAt96MHz) {
  D5mRegisters r;
  terasic_1280x960(r);
  const D5mGeometry g = compute_geometry(r);
  EXPECT_EQ(g.width, 1280);
  EXPECT_EQ(g.height, 960);
  EXPECT_EQ(g.hbmin, 500);           // 208*2 + 64 + 40/2
  EXPECT_EQ(g.row_pixclks, 2280u);   // the thesis traffic figure
  EXPECT_EQ(g.frame_rows, 960u + 26u);
  EXPECT_NEAR(96e6 / double(g.frame_pixclks), 42.7, 0.05);
}

TEST(D5mPll, PixclkFromRegistersAndSettingsSearch) {
  D5mRegisters r;
  EXPECT_DOUBLE_EQ(pixclk_hz(r, 25e6), 25e6);  // PLL powered off at reset: bypass
  const auto [c1, c2] = pll_settings_for(25e6, 96e6);
  r.write(reg::kPllControl, 0x0051);
  r.write(reg::kPllConfig1, c1);
  r.write(reg::kPllConfig2, c2);
  EXPECT_DOUBLE_EQ(pixclk_hz(r, 25e6), 25e6);  // powered but not used yet
  r.write(reg::kPllControl, 0x0053);
  EXPECT_NEAR(pixclk_hz(r, 25e6), 96e6, 1e-3);
  const double m = (c1 >> 8), n = (c1 & 0x3F) + 1, p1 = (c2 & 0x1F) + 1;
  EXPECT_NEAR(25e6 * m / (n * p1), 96e6, 1e-3);
  r.write(reg::kPixelClockControl, 0x0002);  // divide by 2*2
  EXPECT_NEAR(pixclk_hz(r, 25e6), 24e6, 1e-3);
  EXPECT_THROW(pll_settings_for(25e6, 96.123457e6), InputError);
}

cv::Mat random_image(int w, int h, uint32_t seed) {
  cv::Mat m(h, w, CV_8UC3);
  std::mt19937 rng(seed);
  for (auto it = m.begin<cv::Vec3b>(); it != m.end<cv::Vec3b>(); ++it)
    *it = cv::Vec3b(uint8_t(rng()), uint8_t(rng()), uint8_t(rng()));
  return m;
}

// The camera path without noise gives exactly golden::camera_gray of the source.
TEST(CameraInterface, GrayEqualsGoldenCameraGray) {
  const cv::Mat src = random_image(64, 40, 1);
  D5mSensor s;
  D5mRegisters& r = s.registers();
  r.write(reg::kColumnSize, uint16_t(64 * 4 - 1));
  r.write(reg::kRowSize, uint16_t(40 * 4 - 1));
  r.write(reg::kRowAddressMode, 0x0011);
  r.write(reg::kColumnAddressMode, 0x0011);
  s.begin_frame();
  const cv::Mat want = golden::camera_gray(src);
  CameraInterface ci;
  GrayLine line;
  for (int p = 0; p < 40; ++p) {
    ci.convert_line(s, src, p, 1000, line);
    ASSERT_EQ(line.gray.size(), 64u);
    for (int x = 0; x < 64; ++x) ASSERT_EQ(line.gray[size_t(x)], want.at<uint8_t>(p, x)) << x << "," << p;
    ASSERT_EQ(line.words.size(), 16u);
    EXPECT_EQ(line.words[1] & 0xFF, line.gray[4]);
    EXPECT_EQ(line.words[1] >> 24, line.gray[7]);
    // Word k is written one PIXCLK after the G2 sample of its last quad, on the B/G2 row.
    const uint64_t row_edge = 1000 + uint64_t(2 * p + 1) * s.frame_geometry().row_pixclks;
    EXPECT_EQ(line.edges[0], row_edge + 8);
    EXPECT_EQ(line.edges[15], row_edge + 8 * 15 + 8);
  }
}

TEST(CameraInterface, PaddingMirrorAndRowStartShift) {
  const cv::Mat src = random_image(37, 20, 2);  // 37 gray pixels: 10 words, the last one padded
  const cv::Mat want = golden::camera_gray(src);
  D5mSensor s;
  D5mRegisters& r = s.registers();
  r.write(reg::kColumnSize, uint16_t(37 * 2 - 1));
  r.write(reg::kRowSize, uint16_t(20 * 2 - 1));
  s.begin_frame();
  CameraInterface ci;
  GrayLine line;
  ci.convert_line(s, src, 3, 0, line);
  ASSERT_EQ(line.words.size(), 10u);
  EXPECT_EQ(line.words[9] >> 8, 0u);  // pixel 36 only, zero padding above it
  EXPECT_EQ(line.words[9] & 0xFF, want.at<uint8_t>(3, 36));
  // Mirror column: the line reads back reversed (Bayer phase kept).
  r.write(reg::kReadMode2, 0x0040 | reg::kReadMode2MirrorColumn);
  s.begin_frame();
  ci.convert_line(s, src, 3, 0, line);
  for (int x = 0; x < 37; ++x) ASSERT_EQ(line.gray[size_t(x)], want.at<uint8_t>(3, 36 - x));
  // Row Start + 2*k (no skip) shifts the image up by k lines; lines past the source read black.
  r.write(reg::kReadMode2, 0x0040);
  r.write(reg::kRowStart, 0x0036 + 2 * 5);
  s.begin_frame();
  ci.convert_line(s, src, 3, 0, line);
  for (int x = 0; x < 37; ++x) ASSERT_EQ(line.gray[size_t(x)], want.at<uint8_t>(8, x));
  ci.convert_line(s, src, 17, 0, line);
  for (int x = 0; x < 37; ++x) ASSERT_EQ(line.gray[size_t(x)], 0);
}

TEST(D5mSensor, GeometryWritesTakeEffectAtTheNextFrame) {
  D5mSensor s;
  s.begin_frame();
  const int w0 = s.frame_geometry().width;
  s.registers().write(reg::kColumnSize, 639);
  EXPECT_EQ(s.frame_geometry().width, w0);
  s.begin_frame();
  EXPECT_EQ(s.frame_geometry().width, 640);
}

TEST(D5mSensor, NoiseIsSeededAndSourceSizeIsChecked) {
  const cv::Mat src = random_image(16, 8, 3);
  SensorOptions o;
  o.read_noise_sigma = 20;
  o.noise_seed = 9;
  D5mSensor a(o), b(o);
  for (D5mSensor* s : {&a, &b}) {
    s->registers().write(reg::kColumnSize, 31);
    s->registers().write(reg::kRowSize, 15);
    s->begin_frame();
  }
  std::vector<uint16_t> ra(32), rb(32);
  a.read_row(src, 1, ra.data());
  b.read_row(src, 1, rb.data());
  EXPECT_EQ(ra, rb);
  int differs = 0;
  for (int c = 0; c < 32; ++c) differs += ra[size_t(c)] != uint16_t(src.at<cv::Vec3b>(0, c / 2)[c % 2 ? 1 : 0] << 4);
  EXPECT_GT(differs, 16);
  D5mRegisters r;
  terasic_1280x960(r);
  const D5mGeometry g = compute_geometry(r);
  EXPECT_NO_THROW(D5mSensor::check_source_fits(g, SensorOptions{}, {640, 480}));
  EXPECT_THROW(D5mSensor::check_source_fits(g, SensorOptions{}, {741, 500}), InputError);  // motorcycle at 2x bin
  EXPECT_THROW(D5mSensor::check_source_fits(g, SensorOptions{}, {700, 480}), InputError);  // wider than the window
}

TEST(ImageSource, KindsAndErrors) {
  EXPECT_THROW(open_image_source("/nonexistent.png", "left"), InputError);
  EXPECT_THROW(open_image_source("/nonexistent_%04d.png", "left"), InputError);
  const std::string dir = ::testing::TempDir() + "/stereovp_seq";
  std::filesystem::create_directories(dir);
  for (int i = 0; i < 3; ++i)
    cv::imwrite(dir + "/f_" + std::to_string(1000 + i).substr(1) + ".png", random_image(8, 6, uint32_t(i)));
  auto seq = open_image_source(dir + "/f_%03d.png", "left");
  EXPECT_EQ(seq->size(), cv::Size(8, 6));
  const cv::Mat f2 = seq->frame(2).clone();
  EXPECT_EQ(cv::norm(f2, random_image(8, 6, 2), cv::NORM_INF), 0);
  seq->frame(4);  // loops
  EXPECT_EQ(seq->loops(), 1u);
  auto d = open_image_source(dir, "left");
  EXPECT_EQ(cv::norm(d->frame(1), random_image(8, 6, 1), cv::NORM_INF), 0);
  std::filesystem::remove_all(dir);
}

// A video file goes through cv::VideoCapture: frame n is the n-th decoded frame, the video loops
// at its end, and a file that is neither image nor video is an InputError. The video is written
// with OpenCV's own MJPEG encoder (always built in), so the test needs no codec library; frames
// are compared with an independent decode of the same file (MJPEG is lossy).
TEST(ImageSource, VideoFileFramesAndLoop) {
  const std::string dir = ::testing::TempDir() + "/stereovp_video";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/clip.avi";
  {
    cv::VideoWriter w(path, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(32, 24));
    ASSERT_TRUE(w.isOpened());
    for (int i = 0; i < 3; ++i) {
      cv::Mat f(24, 32, CV_8UC3, cv::Scalar(40 + 80 * i, 200 - 60 * i, 100));  // distinct flat frames
      w.write(f);
    }
  }
  std::vector<cv::Mat> decoded;
  {
    cv::VideoCapture cap;  // the backends the camera's source tries, in its order
    ASSERT_TRUE(cap.open(path, cv::CAP_FFMPEG) || cap.open(path, cv::CAP_OPENCV_MJPEG));
    for (cv::Mat m; cap.read(m) && !m.empty();) decoded.push_back(m.clone());
  }
  ASSERT_EQ(decoded.size(), 3u);
  auto v = open_image_source(path, "left");
  EXPECT_EQ(v->size(), cv::Size(32, 24));
  EXPECT_NE(v->describe().find("video"), std::string::npos);
  for (uint64_t n = 0; n < 3; ++n) EXPECT_EQ(cv::norm(v->frame(n), decoded[n], cv::NORM_INF), 0) << "frame " << n;
  EXPECT_LT(cv::norm(decoded[2], cv::Mat(24, 32, CV_8UC3, cv::Scalar(200, 80, 100)), cv::NORM_INF), 12);
  EXPECT_EQ(v->loops(), 0u);
  EXPECT_EQ(cv::norm(v->frame(4), decoded[1], cv::NORM_INF), 0);  // frame 4 = frame 1 of the second pass
  EXPECT_EQ(v->loops(), 1u);
  const std::string junk = dir + "/not_media.avi";
  { std::FILE* f = std::fopen(junk.c_str(), "w"); std::fputs("not a video", f); std::fclose(f); }
  EXPECT_THROW(open_image_source(junk, "left"), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
