// VGA scan-out (plain C++): the read schedule edge by edge, line-granular declaration, the FWFT
// read-edge convention against a real AsyncFifo, a producer that keeps the FIFO full (zero
// underflows, the screenshot is the source), producers that stop or pause (underflow count,
// positions and PNG exactly as predicted from the documented flag latency), display modes,
// false colour, stats JSON and configuration errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fifo/async_fifo.h"
#include "golden/errors.h"
#include "vga/vga_scanout.h"
#include "vga_clocks.h"
#include "vga_test_util.h"

using namespace stereovp::vga;
using namespace stereovp::vga::testing;
using stereovp::InputError;
using stereovp::mem::kNever;
using stereovp::mem::kNotYetKnown;

namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("stereovp_vga_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

AsyncFifo::Config fifo_cfg(const Clock& wclk, const Clock& rclk, unsigned depth = 32) {
  AsyncFifo::Config c;
  c.name = "vga_rd";
  c.depth = depth;
  c.wclk = wclk;
  c.rclk = rclk;
  return c;
}

ScanoutConfig gray_cfg(double mhz, ps_t phase, std::uint64_t start, std::uint64_t frames) {
  ScanoutConfig c;
  c.timing = VgaTiming::config_mhz(mhz, phase, start);
  c.mode = DisplayMode::kLeft;
  c.frames = frames;
  return c;
}

// Word slot of a read edge, computed by hand from the timing constants.
std::uint64_t slot_of_edge(std::uint64_t e, std::uint64_t start) {
  const std::uint64_t rel = e - start, r = rel % 420000;
  EXPECT_LT(r % 800, 640u);
  EXPECT_EQ(r % 4, 0u);
  return rel / 420000 * 76800 + (r / 800) * 160 + (r % 800) / 4;
}

UnderflowPos pos_of_slot(const VgaTiming& t, std::uint64_t slot) {
  const std::uint64_t f = slot / 76800, r = slot % 76800;
  const std::uint64_t e = t.config().start_edge + f * 420000 + (r / 160) * 800 + (r % 160) * 4;
  return UnderflowPos{f, static_cast<unsigned>(r / 160), static_cast<unsigned>(r % 160) * 4, e, t.clock().edge(e)};
}

TEST(VgaScanout, ReadRequestsAreOnePerWordAtTheFirstPixelEdge) {
  const std::uint64_t S = 321;
  VgaScanout sc(gray_cfg(25.175, 0, S, 2));
  sc.declare_all();
  std::vector<std::uint64_t> edges;
  for (std::uint64_t e = sc.next_request(0); e != kNever; e = sc.next_request(e + 1)) {
    ASSERT_NE(e, kNotYetKnown);
    edges.push_back(e);
  }
  ASSERT_EQ(edges.size(), 2u * 76800u);
  std::size_t i = 0;
  for (std::uint64_t f = 0; f < 2; ++f)
    for (std::uint64_t l = 0; l < 480; ++l)
      for (std::uint64_t w = 0; w < 160; ++w, ++i) ASSERT_EQ(edges[i], S + f * 420000 + l * 800 + 4 * w);
  EXPECT_FALSE(sc.hold());
  EXPECT_EQ(sc.horizon(), kNever);
}

TEST(VgaScanout, DeclarationIsLineGranularAndTheFifoRefusesToRunAhead) {
  const std::uint64_t S = 1000;
  VgaScanout sc(gray_cfg(25.175, 0, S, 0));
  const VgaTiming& t = sc.timing();
  EXPECT_EQ(sc.next_request(0), kNotYetKnown);  // nothing declared yet
  sc.declare_until(t.time(0, 10, 5));
  EXPECT_EQ(sc.declared_edge(), t.edge(0, 10, 799));
  EXPECT_EQ(sc.horizon(), t.edge(0, 10, 799));
  EXPECT_EQ(sc.next_request(0), S);
  EXPECT_EQ(sc.next_request(t.edge(0, 10, 633)), t.edge(0, 10, 636));
  EXPECT_EQ(sc.next_request(t.edge(0, 10, 637)), kNotYetKnown);  // line 11 not declared
  sc.declare_until(t.time(0, 3, 0));                              // never shrinks
  EXPECT_EQ(sc.declared_edge(), t.edge(0, 10, 799));
  sc.declare_until(t.time(0, 11, 0));
  EXPECT_EQ(sc.next_request(t.edge(0, 10, 637)), t.edge(0, 11, 0));
  // A bounded stream ends; its limit cannot cut into declared requests.
  sc.declare_through_line(525 + 75);  // frame 1, line 75
  EXPECT_THROW(sc.end_after_frames(1), std::logic_error);
  EXPECT_THROW(sc.end_after_frames(0), std::logic_error);
  sc.end_after_frames(2);
  EXPECT_THROW(sc.end_after_frames(3), std::logic_error);
  sc.declare_through_line(2 * 525);
  EXPECT_EQ(sc.horizon(), kNever);
  EXPECT_EQ(sc.next_request(t.edge(1, 479, 637)), kNever);

  // The FIFO evaluates an attached reader only within the declared horizon.
  VgaScanout sc2(gray_cfg(25.175, 0, S, 0));
  AsyncFifo fifo(fifo_cfg(Clock::mhz(50), sc2.timing().clock()));
  sc2.attach_to(fifo);
  sc2.declare_until(sc2.timing().time(0, 2, 0));
  KeepFullProducer prod{fifo, [](std::uint64_t n) { return std::uint32_t(n); }};
  prod.run_until(sc2.timing().time(0, 2, 700));  // within line 2: fine
  EXPECT_THROW(prod.run_until(sc2.timing().time(0, 4, 0)), std::logic_error);
}

// The convention pinned against the FIFO: word w is taken at edge(f, l, 4w); it is accepted iff
// the FIFO was not empty after the previous read edge, i.e. iff the word was written before
// tr(i - 3) (two synchronizer flops + the registered empty flag).
TEST(VgaScanout, FwftWordMustBeVisibleAtItsFirstPixelEdge) {
  const std::uint64_t S = 1000;
  for (int late : {0, 1}) {
    VgaScanout sc(gray_cfg(25.175, 777, S, 1));
    const Clock& rclk = sc.timing().clock();
    const ps_t tw = rclk.edge(S - 3) - 1 + static_cast<ps_t>(late);
    AsyncFifo fifo(fifo_cfg(Clock{50000000, tw}, rclk));
    sc.attach_to(fifo);
    sc.declare_all();
    ASSERT_TRUE(fifo.write_edge(0, 0x44332211u));
    fifo.advance_attached_to(sc.frame_complete_time(0));
    ASSERT_TRUE(sc.done());
    const cv::Mat& raw = sc.last_raw();
    const cv::Mat& lost = sc.last_lost();
    EXPECT_EQ(sc.stats().words_read, 1u);
    EXPECT_EQ(sc.stats().underflows, 76799u);
    EXPECT_EQ(fifo.stats().underflow.count, 76799u);
    const int x = late ? 4 : 0;  // a late word falls into the next slot
    EXPECT_EQ(raw.at<std::uint8_t>(0, x + 0), 0x11);
    EXPECT_EQ(raw.at<std::uint8_t>(0, x + 1), 0x22);
    EXPECT_EQ(raw.at<std::uint8_t>(0, x + 2), 0x33);
    EXPECT_EQ(raw.at<std::uint8_t>(0, x + 3), 0x44);
    EXPECT_EQ(lost.at<std::uint8_t>(0, x), 0);
    EXPECT_EQ(lost.at<std::uint8_t>(0, late ? 0 : 4), 255);
    ASSERT_TRUE(sc.stats().first_underflow);
    EXPECT_EQ(sc.stats().first_underflow->pixel, late ? 0u : 4u);
    EXPECT_EQ(sc.stats().first_underflow->edge, late ? S : S + 4);
  }
}

class FullFifo : public ::testing::TestWithParam<double> {};

TEST_P(FullFifo, ZeroUnderflowsAndTheScreenshotIsTheSource) {
  const fs::path dir = temp_dir("full");
  const cv::Mat src = random_frame(11);
  ScanoutConfig c = gray_cfg(GetParam(), 5678, 1000, 2);
  c.capture_frames = {0, 1};
  c.png_pattern = (dir / "vga_%04d.png").string();
  VgaScanout sc(c);
  AsyncFifo fifo(fifo_cfg(Clock::mhz(50, 1234), sc.timing().clock()));
  sc.attach_to(fifo);
  sc.declare_all();
  KeepFullProducer prod{fifo, [&](std::uint64_t n) { return frame_word(src, n); }};
  const ps_t end = sc.frame_complete_time(1);
  prod.run_until(end);
  fifo.advance_attached_to(end);
  ASSERT_TRUE(sc.done());
  EXPECT_EQ(sc.stats().frames_shown, 2u);
  EXPECT_EQ(sc.stats().words_read, 2u * 76800u);
  EXPECT_EQ(sc.stats().underflows, 0u);
  EXPECT_EQ(fifo.stats().underflow.count, 0u);
  EXPECT_FALSE(sc.stats().first_underflow);
  EXPECT_EQ(fifo.stats().high_water, 32u);
  EXPECT_EQ(count_diff(sc.last_raw(), src), 0u);
  EXPECT_EQ(cv::countNonZero(sc.last_lost()), 0);
  EXPECT_EQ(sc.stats().pngs_written, 2u);
  cv::Mat src_bgr;
  cv::cvtColor(src, src_bgr, cv::COLOR_GRAY2BGR);
  for (const char* name : {"vga_0000.png", "vga_0001.png"}) {
    const cv::Mat png = cv::imread((dir / name).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(png.empty()) << name;
    EXPECT_EQ(count_diff(png, src_bgr), 0u) << name;
  }
  EXPECT_EQ(count_diff(sc.capture(0), src_bgr), 0u);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Clocks, FullFifo, pixel_clocks_mhz(), pixel_clock_name);

TEST(VgaScanout, StoppedProducerUnderflowsEveryLaterWord) {
  const fs::path dir = temp_dir("stop");
  const cv::Mat src = random_frame(12);
  const std::uint64_t S = 2000, K = 76800 + 100 * 160 + 37;  // frame 1, line 100, word 37
  ScanoutConfig c = gray_cfg(25.175, 0, S, 2);
  c.capture_frames = {0, 1};
  c.png_pattern = (dir / "stop_%d.png").string();
  VgaScanout sc(c);
  AsyncFifo fifo(fifo_cfg(Clock::mhz(50, 999), sc.timing().clock()));
  sc.attach_to(fifo);
  sc.declare_all();
  KeepFullProducer prod{fifo, [&](std::uint64_t n) { return frame_word(src, n); }, K};
  const ps_t end = sc.frame_complete_time(1);
  prod.run_until(end);
  fifo.advance_attached_to(end);
  ASSERT_TRUE(sc.done());
  ASSERT_EQ(prod.n, K);
  const ScanoutStats& st = sc.stats();
  EXPECT_EQ(st.underflows, 2 * 76800 - K);
  EXPECT_EQ(fifo.stats().underflow.count, 2 * 76800 - K);
  EXPECT_EQ(st.words_read, K);
  ASSERT_TRUE(st.first_underflow && st.last_underflow);
  EXPECT_EQ(*st.first_underflow, pos_of_slot(sc.timing(), K));
  EXPECT_EQ(st.first_underflow->line, 100u);
  EXPECT_EQ(st.first_underflow->pixel, 148u);
  EXPECT_EQ(*st.last_underflow, pos_of_slot(sc.timing(), 2 * 76800 - 1));
  ASSERT_EQ(st.underflow_positions.size(), 256u);  // the bounded list
  for (std::uint64_t j = 0; j < 256; ++j) EXPECT_EQ(st.underflow_positions[j], pos_of_slot(sc.timing(), K + j));
  EXPECT_EQ(st.underflow_positions_dropped, st.underflows - 256);
  EXPECT_EQ(st.frames_with_underflow, 1u);
  ASSERT_EQ(st.underflow_frames.size(), 1u);
  EXPECT_EQ(st.underflow_frames[0], std::make_pair(std::uint64_t(1), 2 * 76800 - K));
  EXPECT_EQ(fifo.stats().underflow.first_ps, st.first_underflow->time_ps);
  EXPECT_EQ(fifo.stats().underflow.last_ps, st.last_underflow->time_ps);
  // The PNGs: frame 0 is the source; frame 1 shows magenta from the lost word on.
  auto srcmap = [&](std::uint64_t s) { return s < K ? std::int64_t(s) : std::int64_t(-1); };
  for (std::uint64_t f = 0; f < 2; ++f) {
    const cv::Mat png = cv::imread((dir / ("stop_" + std::to_string(f) + ".png")).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(png.empty());
    EXPECT_EQ(count_diff(png, expected_gray_frame(src, f, srcmap)), 0u) << "frame " << f;
  }
  // The stats JSON carries the same numbers.
  const nlohmann::json j = sc.to_json();
  EXPECT_EQ(j["underflows"].get<std::uint64_t>(), 2 * 76800 - K);
  EXPECT_EQ(j["underflow_pixels"].get<std::uint64_t>(), 4 * (2 * 76800 - K));
  EXPECT_EQ(j["first_underflow"]["frame"].get<std::uint64_t>(), 1u);
  EXPECT_EQ(j["first_underflow"]["line"].get<unsigned>(), 100u);
  EXPECT_EQ(j["first_underflow"]["pixel"].get<unsigned>(), 148u);
  EXPECT_EQ(j["underflow_positions"].size(), 256u);
  EXPECT_EQ(j["frames_shown"].get<std::uint64_t>(), 2u);
  EXPECT_EQ(j["words_read"].get<std::uint64_t>(), K);
  EXPECT_EQ(j["config"]["mode"].get<std::string>(), "left");
  EXPECT_EQ(j["config"]["pixel_clock_hz"].get<std::uint64_t>(), 25175000u);
  EXPECT_EQ(j["config"]["frame_clocks"].get<std::uint64_t>(), 420000u);
  fs::remove_all(dir);
}

// Two pauses of the producer: one inside frame 0, one across the frame 0/1 boundary. After a pause
// starting when n words were written, the slots go on consuming words until they run out; the
// first write after the pause (write edge at or after the resume time, tw) becomes readable at the
// first read edge i >= rclk.after(tw) + 3, so every slot in between is an underflow and the
// stream is shifted by that many slots from then on.
TEST(VgaScanout, PausedProducerUnderflowsExactlyAsPredicted) {
  const fs::path dir = temp_dir("pause");
  const cv::Mat src = random_frame(13);
  const std::uint64_t S = 1500;
  ScanoutConfig c = gray_cfg(25.175, 31, S, 2);
  c.capture_frames = {0, 1};
  c.max_underflow_positions = 1000000;
  VgaScanout sc(c);
  const VgaTiming& t = sc.timing();
  const Clock wclk = Clock::mhz(50, 4242);
  AsyncFifo fifo(fifo_cfg(wclk, t.clock()));
  sc.attach_to(fifo);
  sc.declare_all();
  KeepFullProducer prod{fifo, [&](std::uint64_t n) { return frame_word(src, n); }};
  struct Pause { ps_t from, to; std::uint64_t n_at = 0, first = 0, end = 0; };
  std::vector<Pause> pauses = {{t.time(0, 200, 100), t.time(0, 203, 321)}, {t.time(0, 470, 0), t.time(1, 5, 401)}};
  const auto always = [](ps_t) { return true; };
  std::uint64_t shift = 0;
  for (Pause& p : pauses) {
    prod.run_until(p.from);
    p.n_at = prod.n;
    prod.run_until(p.to, always);
    const ps_t tw = wclk.edge(wclk.at_or_after(p.to));  // first write after the pause
    const std::uint64_t i_ok = t.clock().after(tw) + 3;
    p.first = p.n_at + shift;
    p.end = slot_of_edge(t.next_word_edge(i_ok), S);
    ASSERT_GT(p.end, p.first);
    shift += p.end - p.first;
  }
  const ps_t end = sc.frame_complete_time(1);
  prod.run_until(end);
  fifo.advance_attached_to(end);
  ASSERT_TRUE(sc.done());

  auto srcmap = [&](std::uint64_t s) -> std::int64_t {
    std::uint64_t sh = 0;
    for (const Pause& p : pauses) {
      if (s < p.first) return std::int64_t(s - sh);
      if (s < p.end) return -1;
      sh += p.end - p.first;
    }
    return std::int64_t(s - sh);
  };
  std::vector<UnderflowPos> want;
  for (const Pause& p : pauses)
    for (std::uint64_t s = p.first; s < p.end; ++s) want.push_back(pos_of_slot(t, s));
  const ScanoutStats& st = sc.stats();
  EXPECT_EQ(st.underflows, shift);
  EXPECT_EQ(fifo.stats().underflow.count, shift);
  EXPECT_EQ(st.words_read, 2 * 76800 - shift);
  ASSERT_EQ(st.underflow_positions.size(), want.size());
  EXPECT_TRUE(st.underflow_positions == want);
  EXPECT_EQ(st.underflow_positions_dropped, 0u);
  EXPECT_EQ(*st.first_underflow, want.front());
  EXPECT_EQ(*st.last_underflow, want.back());
  // The first pause drains mid-line 200 and recovers in line 203; the second empties the rest of
  // frame 0 and recovers in line 5 of frame 1 (blanking has no reads to lose).
  EXPECT_EQ(st.first_underflow->frame, 0u);
  EXPECT_EQ(st.first_underflow->line, 200u);
  EXPECT_EQ(st.last_underflow->frame, 1u);
  EXPECT_EQ(st.last_underflow->line, 5u);
  EXPECT_EQ(st.frames_with_underflow, 2u);
  ASSERT_EQ(st.underflow_frames.size(), 2u);
  EXPECT_EQ(st.underflow_frames[0].second, (pauses[0].end - pauses[0].first) + (76800 - pauses[1].first));
  EXPECT_EQ(st.underflow_frames[1].second, pauses[1].end - 76800);
  for (std::uint64_t f = 0; f < 2; ++f) {
    const fs::path png = dir / ("pause_" + std::to_string(f) + ".png");
    sc.write_png(png.string(), f);
    const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty());
    EXPECT_EQ(count_diff(img, expected_gray_frame(src, f, srcmap)), 0u) << "frame " << f;
  }
  fs::remove_all(dir);
}

// Outcomes fed by hand (what the FIFO would call): frame assembly, byte order, lost words,
// out-of-range disparities, the order check.
TEST(VgaScanout, OutcomesAssembleTheFrameLittleEndian) {
  ScanoutConfig c;
  c.timing.start_edge = 10;
  c.num_disparities = 16;
  VgaScanout sc(c);
  const VgaTiming& t = sc.timing();
  std::uint64_t out_of_range = 0;
  for (std::uint64_t n = 0; n < 76800; ++n) {
    const bool lost = n % 1000 == 7;
    const std::uint32_t w = static_cast<std::uint32_t>(n * 2654435761u);
    if (!lost)
      for (int b = 0; b < 4; ++b) out_of_range += ((w >> (8 * b)) & 0xff) >= 16;
    sc.outcome(n, t.slot_edge(n), !lost, lost ? 0 : w);
  }
  ASSERT_EQ(sc.frames_shown(), 1u);
  EXPECT_EQ(sc.stats().underflows, 77u);
  EXPECT_EQ(sc.stats().disparity_out_of_range, out_of_range);
  for (std::uint64_t n : {0ull, 1ull, 7ull, 161ull, 76799ull}) {
    const int y = int(n / 160), x = int(n % 160) * 4;
    const std::uint32_t w = static_cast<std::uint32_t>(n * 2654435761u);
    for (int b = 0; b < 4; ++b) {
      if (n % 1000 == 7) {
        EXPECT_EQ(sc.last_lost().at<std::uint8_t>(y, x + b), 255);
      } else {
        EXPECT_EQ(sc.last_raw().at<std::uint8_t>(y, x + b), (w >> (8 * b)) & 0xff);
        EXPECT_EQ(sc.last_lost().at<std::uint8_t>(y, x + b), 0);
      }
    }
  }
  const cv::Mat img = sc.last_frame();
  EXPECT_EQ(img.at<cv::Vec3b>(0, 28), cv::Vec3b(255, 0, 255));  // slot 7 is magenta
  // An outcome for an edge that was not the next request is a model error, never ignored.
  EXPECT_THROW(sc.outcome(0, t.slot_edge(76801), true, 0), std::logic_error);
  EXPECT_THROW(sc.outcome(0, t.slot_edge(76800) + 1, true, 0), std::logic_error);
}

cv::Mat ramp() {
  cv::Mat raw(480, 640, CV_8UC1);
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) raw.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>((x + 3 * y) % 256);
  return raw;
}

cv::Mat lost_block() {
  cv::Mat lost = cv::Mat::zeros(480, 640, CV_8UC1);
  lost(cv::Rect(100, 50, 8, 3)).setTo(255);
  return lost;
}

TEST(VgaDisplay, DisparityIsScaledBy255OverDMinus1) {
  const cv::Mat raw = ramp(), lost = lost_block();
  for (unsigned D : {2u, 16u, 64u, 128u}) {
    ScanoutConfig c;
    c.num_disparities = D;
    VgaScanout sc(c);
    const cv::Mat img = sc.render(raw, lost);
    for (int y = 0; y < 480; ++y)
      for (int x = 0; x < 640; ++x) {
        const unsigned v = raw.at<std::uint8_t>(y, x);
        // round(v * 255 / (D - 1)), saturated; D - 1 odd here (or 1) so there are no .5 ties.
        const unsigned want = std::min(255u, (2 * v * 255 + (D - 1)) / (2 * (D - 1)));
        const cv::Vec3b px = img.at<cv::Vec3b>(y, x);
        if (lost.at<std::uint8_t>(y, x)) {
          ASSERT_EQ(px, cv::Vec3b(255, 0, 255));
        } else {
          ASSERT_EQ(px, cv::Vec3b(want, want, want)) << "D=" << D << " v=" << v;
        }
      }
    EXPECT_EQ(sc.display_value(static_cast<std::uint8_t>(D - 1)), 255);
    EXPECT_EQ(sc.display_value(0), 0);
  }
  // Same scaling as `stereovp match` writes its view (convertTo with 255/(D-1)).
  ScanoutConfig c;
  c.num_disparities = 60;
  VgaScanout sc(c);
  cv::Mat view;
  raw.convertTo(view, CV_8U, 255.0 / 59.0);
  cv::Mat gray;
  cv::cvtColor(sc.render(raw, cv::Mat::zeros(480, 640, CV_8UC1)), gray, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(count_diff(gray, view), 0u);
}

TEST(VgaDisplay, LeftAndRightAreGrayAsIs) {
  const cv::Mat raw = ramp(), lost = lost_block();
  for (DisplayMode m : {DisplayMode::kLeft, DisplayMode::kRight}) {
    ScanoutConfig c;
    c.mode = m;
    c.num_disparities = 1;  // irrelevant outside disparity mode
    VgaScanout sc(c);
    const cv::Mat img = sc.render(raw, lost);
    cv::Mat want;
    cv::cvtColor(raw, want, cv::COLOR_GRAY2BGR);
    want.setTo(cv::Scalar(255, 0, 255), lost);
    EXPECT_EQ(count_diff(img, want), 0u) << to_string(m);
  }
}

TEST(VgaDisplay, FalseColourIsJetOfTheScaledValueAndNeverMagenta) {
  const cv::Mat raw = ramp(), lost = lost_block();
  for (DisplayMode m : {DisplayMode::kDisparity, DisplayMode::kLeft}) {
    ScanoutConfig c;
    c.mode = m;
    c.num_disparities = 64;
    c.false_colour = true;
    VgaScanout sc(c);
    cv::Mat scaled = raw.clone();
    if (m == DisplayMode::kDisparity) raw.convertTo(scaled, CV_8U, 255.0 / 63.0);
    cv::Mat want;
    cv::applyColorMap(scaled, want, cv::COLORMAP_JET);
    want.setTo(cv::Scalar(255, 0, 255), lost);
    EXPECT_EQ(count_diff(sc.render(raw, lost), want), 0u) << to_string(m);
  }
  // The underflow colour is distinguishable from every JET (and gray) colour.
  cv::Mat all(1, 256, CV_8UC1);
  for (int v = 0; v < 256; ++v) all.at<std::uint8_t>(0, v) = static_cast<std::uint8_t>(v);
  cv::Mat jet;
  cv::applyColorMap(all, jet, cv::COLORMAP_JET);
  for (int v = 0; v < 256; ++v) EXPECT_NE(jet.at<cv::Vec3b>(0, v), cv::Vec3b(255, 0, 255));
}

TEST(VgaScanout, BadConfigurationIsAnInputError) {
  for (unsigned D : {0u, 1u, 257u}) {
    ScanoutConfig c;
    c.num_disparities = D;
    EXPECT_THROW(VgaScanout{c}, InputError) << D;
  }
  ScanoutConfig c;
  c.timing.pixel_hz = 0;
  EXPECT_THROW(VgaScanout{c}, InputError);
  c = ScanoutConfig{};
  c.mode = static_cast<DisplayMode>(7);
  EXPECT_THROW(VgaScanout{c}, InputError);
  EXPECT_EQ(parse_display_mode("disparity"), DisplayMode::kDisparity);
  EXPECT_EQ(parse_display_mode("left"), DisplayMode::kLeft);
  EXPECT_EQ(parse_display_mode("right"), DisplayMode::kRight);
  EXPECT_THROW(parse_display_mode("depth"), InputError);
  EXPECT_THROW(parse_display_mode("Left"), InputError);
  try {
    parse_display_mode("depth");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("depth"), std::string::npos);
  }
  for (const char* p : {"vga.png", "vga_%s.png", "vga_%d_%d.png", "vga_%"}) {
    c = ScanoutConfig{};
    c.png_pattern = p;
    EXPECT_THROW(VgaScanout{c}, InputError) << p;
  }
  c = ScanoutConfig{};
  c.png_pattern = "100%%_%05u.png";
  EXPECT_NO_THROW(VgaScanout{c});
  // The FIFO's read clock must be the pixel clock.
  VgaScanout sc;
  AsyncFifo other(fifo_cfg(Clock::mhz(50), Clock::mhz(25.0)));
  EXPECT_THROW(sc.attach_to(other), InputError);
  AsyncFifo phased(fifo_cfg(Clock::mhz(50), Clock::mhz(25.175, 1)));
  EXPECT_THROW(sc.attach_to(phased), InputError);
  // A frame that was not asked for cannot be written.
  EXPECT_THROW(sc.write_png("/tmp/never.png", 3), InputError);
}

}  // namespace
