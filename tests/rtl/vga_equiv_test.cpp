// The VGA controller RTL (rtl/vga/vga_ctrl.v behind rtl/fifo, Verilated as tests/rtl/vga_tb.v)
// against the VGA model (models/vga: VgaTiming + VgaScanout behind the AsyncFifo model): the same
// writer on the controller's clock -- keeping the FIFO full, with pauses that drain it, one across
// a frame boundary -- must give identical FIFO read edges (accepted or refused, word read), and
// the DAC must show, pixel for pixel, the monitor image the model renders: disparity scaling,
// gray modes, video disabled, underflowed words magenta. Syncs and blanking against VgaTiming.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "Vvga_tb_a5_d64.h"
#include "Vvga_tb_a3_d32.h"
#include "fifo/async_fifo.h"
#include "verilated.h"
#include "vga/vga_scanout.h"
#include "vga/vga_timing.h"

using namespace stereovp;
using vga::VgaTiming;

namespace {

struct Read {
  uint64_t edge;
  bool accepted;
  uint32_t word;
  bool operator==(const Read& o) const { return edge == o.edge && accepted == o.accepted && word == o.word; }
};

// The scan-out as the FIFO's read side, with every outcome recorded on the way.
class RecordingScanout : public mem::SideSchedule {
 public:
  explicit RecordingScanout(vga::VgaScanout& s) : s_(s) {}
  uint64_t next_request(uint64_t e) override { return s_.next_request(e); }
  uint64_t horizon() const override { return s_.horizon(); }
  bool hold() const override { return s_.hold(); }
  void outcome(uint64_t seq, uint64_t edge, bool accepted, uint32_t word) override {
    reads.push_back({edge, accepted, accepted ? word : 0});
    s_.outcome(seq, edge, accepted, word);
  }
  std::vector<Read> reads;

 private:
  vga::VgaScanout& s_;
};

struct Case {
  uint64_t seed;
  unsigned asize, num_disparities;
  double wmhz, rmhz;
};

// Per frame: what the display shows it as.
struct FrameDisplay {
  vga::DisplayMode mode;
  bool enable;
};

// Wclk edges at which the writer pauses: a few random gaps per frame and one long one over the
// end of frame 1 (the stream then runs shifted by the lost words, as on the board).
std::vector<bool> writer_pattern(std::mt19937_64& rng, size_t n, uint64_t frame_edges, unsigned frames) {
  std::vector<bool> on(n, true);
  auto gap = [&](uint64_t at, uint64_t len) {
    for (uint64_t k = at; k < std::min<uint64_t>(n, at + len); ++k) on[size_t(k)] = false;
  };
  for (unsigned f = 0; f < frames; ++f)
    for (int g = 0; g < 3; ++g) gap(f * frame_edges + rng() % frame_edges, 20 + rng() % 4000);
  gap(2 * frame_edges - frame_edges / 50, frame_edges / 25);
  return on;
}

template <class Top>
void run_case(const Case& c) {
  std::mt19937_64 rng(c.seed);
  const unsigned frames = 3;
  const mem::Clock wclk = mem::Clock::mhz(c.wmhz, rng() % 100000);
  const vga::TimingConfig tc = VgaTiming::config_mhz(c.rmhz, rng() % 100000);
  const mem::Clock rclk = VgaTiming(tc).clock();
  const uint64_t nr = VgaTiming::kFrameClocks * frames + 10;  // read edges simulated
  const ps_t span = rclk.edge(nr);
  const size_t nw = size_t(wclk.at_or_after(span));
  const uint64_t wframe = uint64_t(double(VgaTiming::kFrameClocks) * c.wmhz / c.rmhz);
  const std::vector<bool> on = writer_pattern(rng, nw, wframe, frames);
  // Per frame display setting; the model asks at each frame's end, the RTL samples at its start.
  std::vector<FrameDisplay> show;
  const vga::DisplayMode modes[] = {vga::DisplayMode::kDisparity, vga::DisplayMode::kLeft,
                                    vga::DisplayMode::kRight};
  for (unsigned f = 0; f < frames; ++f) show.push_back({modes[(c.seed + f) % 3], f != 1 || c.seed % 2 == 0});
  show[0].mode = vga::DisplayMode::kDisparity;
  show[0].enable = true;

  vga::ScanoutConfig sc;
  sc.timing = tc;
  sc.num_disparities = c.num_disparities;
  sc.frames = frames;
  for (unsigned f = 0; f < frames; ++f) sc.capture_frames.insert(f);
  vga::VgaScanout scanout(sc);
  scanout.set_display_selector([&](uint64_t f) {
    return vga::VgaScanout::FrameDisplay{show[size_t(f)].mode, false, show[size_t(f)].enable};
  });
  scanout.declare_all();
  RecordingScanout rec(scanout);
  mem::AsyncFifo::Config fc;
  fc.name = "vga";
  fc.depth = 1u << c.asize;
  fc.wclk = wclk;
  fc.rclk = rclk;
  mem::AsyncFifo model(fc);
  model.attach(mem::AsyncFifo::kRead, &rec);

  auto ctx = std::make_unique<VerilatedContext>();
  auto top = std::make_unique<Top>(ctx.get());
  top->wclk = 0;
  top->rclk = 0;
  top->winc = 0;
  top->rst_n = 1;
  top->eval();
  top->rst_n = 0;
  top->eval();
  top->rst_n = 1;
  top->eval();

  // Words: mostly small values (disparities < D, some beyond it), any byte now and then.
  auto next_word = [&]() {
    uint32_t w = 0;
    for (int b = 0; b < 4; ++b) {
      const uint32_t v = rng() % 8 == 0 ? uint32_t(rng() % 256) : uint32_t(rng() % (c.num_disparities + 4));
      w |= v << (8 * b);
    }
    return w;
  };
  std::vector<Read> rtl_reads;
  std::vector<cv::Mat> shown(frames);
  for (auto& m : shown) m = cv::Mat(VgaTiming::kVActive, VgaTiming::kHActive, CV_8UC3, cv::Scalar(1, 2, 3));
  uint64_t underflow_pulses = 0, frame_done_pulses = 0, writes = 0;
  size_t kw = 0;
  uint64_t kr = 0;
  while (kr < nr && kw < nw) {
    const ps_t tw = wclk.edge(kw), tr = rclk.edge(kr);
    const ps_t t = std::min(tw, tr);
    const bool we = tw == t, re = tr == t;
    const bool wi = we && on[kw] && !top->wfull;
    const uint32_t wd = wi ? next_word() : 0;
    const vga::PixelPos pos = VgaTiming(tc).position(kr);
    if (re && pos.frame < frames) {
      top->mode = uint8_t(show[size_t(pos.frame)].mode == vga::DisplayMode::kDisparity ? 0
                          : show[size_t(pos.frame)].mode == vga::DisplayMode::kLeft  ? 1
                                                                                      : 2);
      top->video_en = show[size_t(pos.frame)].enable;
    }
    top->winc = wi;
    top->wdata = wd;
    top->eval();
    if (re && top->rinc && pos.frame < frames) rtl_reads.push_back({kr, !top->rempty, top->rempty ? 0u : top->rdata});
    if (wi) {
      ASSERT_TRUE(model.write_edge(kw, wd)) << "model FIFO full where the RTL's is not, write edge " << kw;
      ++writes;
    }
    if (we) top->wclk = 1;
    if (re) top->rclk = 1;
    top->eval();
    top->wclk = 0;
    top->rclk = 0;
    top->eval();
    if (re && pos.frame < frames) {
      // The pins now show pixel `pos` (registered at edge kr).
      const bool active = VgaTiming::is_active(pos);
      ASSERT_EQ(bool(top->vga_blank_n), active) << "edge " << kr;
      ASSERT_EQ(bool(top->vga_hs), !(pos.pixel >= VgaTiming::kHSyncBegin && pos.pixel < VgaTiming::kHSyncEnd))
          << "HSYNC at edge " << kr;
      ASSERT_EQ(bool(top->vga_vs), !(pos.line >= VgaTiming::kVSyncBegin && pos.line < VgaTiming::kVSyncEnd))
          << "VSYNC at edge " << kr;
      ASSERT_FALSE(top->vga_sync_n);
      ASSERT_NE(top->vga_clk, top->rclk);
      if (active) {
        for (uint16_t v : {top->vga_r, top->vga_g, top->vga_b}) ASSERT_EQ(v & 3, v >> 8) << "DAC LSBs, edge " << kr;
        shown[size_t(pos.frame)].at<cv::Vec3b>(int(pos.line), int(pos.pixel)) =
            cv::Vec3b(uint8_t(top->vga_b >> 2), uint8_t(top->vga_g >> 2), uint8_t(top->vga_r >> 2));
      } else {
        ASSERT_EQ(top->vga_r | top->vga_g | top->vga_b, 0) << "DAC in blanking, edge " << kr;
      }
      underflow_pulses += top->underflow;
      frame_done_pulses += top->frame_done;
    }
    if (we) ++kw;
    if (re) ++kr;
  }
  model.advance_attached_to(rclk.edge(kr));
  ASSERT_EQ(scanout.frames_shown(), frames);
  // Read edges, outcomes and words.
  ASSERT_FALSE(rec.reads.empty());
  for (size_t i = 0; i < std::min(rec.reads.size(), rtl_reads.size()); ++i)
    ASSERT_TRUE(rec.reads[i] == rtl_reads[i])
        << "read " << i << ": model edge " << rec.reads[i].edge << (rec.reads[i].accepted ? " word " : " refused ")
        << rec.reads[i].word << ", RTL edge " << rtl_reads[i].edge << (rtl_reads[i].accepted ? " word " : " refused ")
        << rtl_reads[i].word;
  ASSERT_EQ(rec.reads.size(), rtl_reads.size());
  ASSERT_EQ(rec.reads.size(), VgaTiming::kWordsPerFrame * frames);
  // Pixels: the DAC against the model's monitor image.
  for (unsigned f = 0; f < frames; ++f) {
    const cv::Mat& want = scanout.capture(f);
    cv::Mat diff;
    cv::compare(want, shown[f], diff, cv::CMP_NE);
    const int bad = cv::countNonZero(diff.reshape(1));
    if (bad) {
      for (int y = 0; y < want.rows; ++y)
        for (int x = 0; x < want.cols; ++x)
          ASSERT_EQ(want.at<cv::Vec3b>(y, x), shown[f].at<cv::Vec3b>(y, x))
              << "frame " << f << " pixel (" << x << ", " << y << ")";
    }
  }
  // Underflows: the model's count, the RTL's pulses, and the test must have made some.
  EXPECT_EQ(scanout.stats().underflows, underflow_pulses);
  EXPECT_EQ(model.stats().underflow.count, underflow_pulses);
  EXPECT_GT(underflow_pulses, 100u);
  EXPECT_LT(underflow_pulses, rec.reads.size() / 2);
  EXPECT_EQ(frame_done_pulses, frames);
  EXPECT_EQ(model.stats().writes, writes);
  ::testing::Test::RecordProperty("underflows", std::to_string(underflow_pulses));
}

class VgaEquiv : public ::testing::TestWithParam<Case> {};

TEST_P(VgaEquiv, SameReadEdgesAndPixels) {
  const Case& c = GetParam();
  if (c.asize == 5)
    run_case<Vvga_tb_a5_d64>(c);
  else
    run_case<Vvga_tb_a3_d32>(c);
}

std::vector<Case> cases() {
  return {
      {1, 5, 64, 50.0, 25.175},   // the board: 32-word FIFO, controller at 50 MHz, VESA pixel clock
      {2, 5, 64, 40.0, 25.0},     // Terasic's 25 MHz
      {3, 3, 32, 50.0, 28.636},   // 8 words, arch 1/2's D = 32, the board oscillator
      {4, 3, 32, 12.0, 25.175},   // a slower controller clock
  };
}

std::string case_name(const ::testing::TestParamInfo<Case>& i) {
  return "seed" + std::to_string(i.param.seed) + "_d" + std::to_string(1u << i.param.asize) + "_D" +
         std::to_string(i.param.num_disparities) + "_w" + std::to_string(int(i.param.wmhz)) + "MHz";
}

INSTANTIATE_TEST_SUITE_P(Writers, VgaEquiv, ::testing::ValuesIn(cases()), case_name);

}  // namespace
