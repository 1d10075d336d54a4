// The VGA controller RTL (rtl/vga/vga_ctrl.v behind rtl/fifo, Verilated as tests/rtl/vga_tb.v)
// against the VGA model (models/vga: VgaTiming + VgaScanout behind the AsyncFifo model): the same
// writer on the controller's clock -- keeping the FIFO full, with pauses that drain it, one across
// a frame boundary -- must give identical FIFO read edges (accepted or refused, word read), and
// the DAC must show, pixel for pixel, the monitor image the model renders: disparity scaling,
// gray modes, video disabled, underflowed words magenta. Syncs and blanking against VgaTiming.
// The display setting is written at a random instant of the frame before the one it is for, as a
// firmware writes the VGA block's DISPLAY: both sides must take it at that frame's first pixel
// (the RTL samples mode and video_en there; the model's selector reads the register history at
// that instant, VgaRegs' rule), so neither the frame being scanned nor the next one mixes settings.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "Vvga_tb_a5_d64.h"
#include "Vvga_tb_a3_d32.h"
#include "bus/history.h"
#include "fifo/async_fifo.h"
#include "verilated.h"
#include "vga/vga_scanout.h"
#include "vga/vga_timing.h"

using namespace stereovp;
using mem::ps_t;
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
  unsigned asize, num_disparities, reset_line;  // reset_line: the tb's RESET_LINE (CMake)
  double wmhz, rmhz;
};

// Per frame: what the display shows it as.
struct FrameDisplay {
  vga::DisplayMode mode;
  bool enable;
};

// Wclk edges at which the writer pauses: a few random gaps per frame and one long one over the
// end of frame 1 (the stream then runs shifted by the lost words, as on the board). Frame f
// starts near write edge first + f * frame_edges.
std::vector<bool> writer_pattern(std::mt19937_64& rng, size_t n, uint64_t first, uint64_t frame_edges,
                                 unsigned frames) {
  std::vector<bool> on(n, true);
  auto gap = [&](uint64_t at, uint64_t len) {
    for (uint64_t k = at; k < std::min<uint64_t>(n, at + len); ++k) on[size_t(k)] = false;
  };
  for (unsigned f = 0; f < frames; ++f)
    for (int g = 0; g < 3; ++g) gap(first + f * frame_edges + rng() % frame_edges, 20 + rng() % 4000);
  gap(first + 2 * frame_edges - frame_edges / 50, frame_edges / 25);
  return on;
}

const unsigned kFrames = 3;

uint8_t mode_pin(vga::DisplayMode m) {
  return m == vga::DisplayMode::kDisparity ? 0 : m == vga::DisplayMode::kLeft ? 1 : 2;
}

// The display settings, show[i] written at the instant of the register history's i-th write.
struct DisplayWrites {
  std::vector<FrameDisplay> show;
  bus::History reg;  // the index of the setting in force
  const FrameDisplay& at(ps_t t) const { return show[reg.at(t)]; }
};

// The model side: the scan-out (every frame captured, the display per frame) reading the FIFO model.
struct ModelSide {
  ModelSide(const Case& c, const vga::TimingConfig& tc, const mem::Clock& wclk, const DisplayWrites& display)
      : scanout(scanout_config(c, tc)), rec(scanout), fifo(fifo_config(c, wclk, scanout.timing().clock())) {
    // Asked once a frame is complete, for the setting at its first pixel (models/vga/vga_regs.cpp).
    scanout.set_display_selector([&display, timing = scanout.timing()](uint64_t f) {
      const FrameDisplay& d = display.at(timing.time(f, 0, 0));
      return vga::VgaScanout::FrameDisplay{d.mode, false, d.enable};
    });
    scanout.declare_all();
    fifo.attach(mem::AsyncFifo::kRead, &rec);
  }
  static vga::ScanoutConfig scanout_config(const Case& c, const vga::TimingConfig& tc) {
    vga::ScanoutConfig sc;
    sc.timing = tc;
    sc.num_disparities = c.num_disparities;
    sc.frames = kFrames;
    for (unsigned f = 0; f < kFrames; ++f) sc.capture_frames.insert(f);
    return sc;
  }
  static mem::AsyncFifo::Config fifo_config(const Case& c, const mem::Clock& wclk, const mem::Clock& rclk) {
    mem::AsyncFifo::Config fc;
    fc.name = "vga";
    fc.depth = 1u << c.asize;
    fc.wclk = wclk;
    fc.rclk = rclk;
    return fc;
  }
  vga::VgaScanout scanout;
  RecordingScanout rec;
  mem::AsyncFifo fifo;
};

// What the RTL did: its reads, the monitor image on its DAC pins, its pulses.
struct RtlRun {
  std::vector<Read> reads;
  std::vector<cv::Mat> shown;
  uint64_t underflow_pulses = 0, frame_done_pulses = 0, writes = 0;
};

// The pins after the edge that starts pixel `pos`: syncs and blanking against VgaTiming, the
// active pixel into the monitor image.
template <class Top>
void take_pixel(const Top& top, const vga::PixelPos& pos, uint64_t edge, RtlRun& run) {
  const bool active = VgaTiming::is_active(pos);
  ASSERT_EQ(bool(top.vga_blank_n), active) << "edge " << edge;
  ASSERT_EQ(bool(top.vga_hs), !(pos.pixel >= VgaTiming::kHSyncBegin && pos.pixel < VgaTiming::kHSyncEnd))
      << "HSYNC at edge " << edge;
  ASSERT_EQ(bool(top.vga_vs), !(pos.line >= VgaTiming::kVSyncBegin && pos.line < VgaTiming::kVSyncEnd))
      << "VSYNC at edge " << edge;
  ASSERT_FALSE(top.vga_sync_n);
  ASSERT_NE(top.vga_clk, top.rclk);
  if (active) {
    for (uint16_t v : {top.vga_r, top.vga_g, top.vga_b}) ASSERT_EQ(v & 3, v >> 8) << "DAC LSBs, edge " << edge;
    run.shown[size_t(pos.frame)].at<cv::Vec3b>(int(pos.line), int(pos.pixel)) =
        cv::Vec3b(uint8_t(top.vga_b >> 2), uint8_t(top.vga_g >> 2), uint8_t(top.vga_r >> 2));
  } else {
    ASSERT_EQ(top.vga_r | top.vga_g | top.vga_b, 0) << "DAC in blanking, edge " << edge;
  }
  run.underflow_pulses += top.underflow;
  run.frame_done_pulses += top.frame_done;
}

// Words: mostly small values (disparities < D, some beyond it), any byte now and then.
uint32_t random_word(std::mt19937_64& rng, unsigned num_disparities) {
  uint32_t w = 0;
  for (int b = 0; b < 4; ++b)
    w |= (rng() % 8 == 0 ? uint32_t(rng() % 256) : uint32_t(rng() % (num_disparities + 4))) << (8 * b);
  return w;
}

template <class Top>
void reset(Top& top) {
  top.wclk = top.rclk = top.winc = 0;
  for (int rst : {1, 0, 1}) {  // a real falling edge of the reset
    top.rst_n = uint8_t(rst);
    top.eval();
  }
}

// Both sides from one writer, edge by edge in time order, over kFrames frames (the model's stream
// ends there; the RTL would go on reading).
template <class Top>
void simulate(const Case& c, std::mt19937_64& rng, const vga::TimingConfig& tc, const mem::Clock& wclk,
              const DisplayWrites& display, mem::AsyncFifo& model, RtlRun& run) {
  const VgaTiming timing(tc);
  const mem::Clock& rclk = timing.clock();
  const uint64_t start = tc.start_edge, nr = start + VgaTiming::kFrameClocks * kFrames;
  const size_t nw = size_t(wclk.at_or_after(rclk.edge(nr)));
  const double w_per_r = c.wmhz / c.rmhz;
  const std::vector<bool> on = writer_pattern(rng, nw, uint64_t(double(start) * w_per_r),
                                              uint64_t(double(VgaTiming::kFrameClocks) * w_per_r), kFrames);
  auto ctx = std::make_unique<VerilatedContext>();
  auto top = std::make_unique<Top>(ctx.get());
  reset(*top);
  run.shown.assign(kFrames, cv::Mat());
  for (auto& m : run.shown) m = cv::Mat(VgaTiming::kVActive, VgaTiming::kHActive, CV_8UC3, cv::Scalar(1, 2, 3));
  size_t kw = 0;
  for (uint64_t kr = 0; kr < nr && kw < nw;) {
    const ps_t tw = wclk.edge(kw), tr = rclk.edge(kr), t = std::min(tw, tr);
    const bool we = tw == t, re = tr == t;
    const bool wi = we && on[kw] && !top->wfull;
    const uint32_t wd = wi ? random_word(rng, c.num_disparities) : 0;
    // Before the first frame: the lines of vertical blanking the RTL starts in after reset.
    const vga::PixelPos pos = kr >= start ? timing.position(kr)
                                          : vga::PixelPos{0, unsigned(c.reset_line + kr / VgaTiming::kHTotal),
                                                          unsigned(kr % VgaTiming::kHTotal)};
    // The display register's value now; the RTL samples it at each frame's first pixel.
    const FrameDisplay& now = display.at(t);
    top->mode = mode_pin(now.mode);
    top->video_en = now.enable;
    top->winc = wi;
    top->wdata = wd;
    top->eval();
    if (re && top->rinc) run.reads.push_back({kr, !top->rempty, top->rempty ? 0u : top->rdata});
    if (wi) {
      ASSERT_TRUE(model.write_edge(kw, wd)) << "model FIFO full where the RTL's is not, write edge " << kw;
      ++run.writes;
    }
    top->wclk = we;
    top->rclk = re;
    top->eval();
    top->wclk = top->rclk = 0;
    top->eval();
    if (re) {
      if (kr >= start) {
        ASSERT_EQ(top->frame_mode, mode_pin(display.show[size_t(pos.frame)].mode)) << "frame_mode at edge " << kr;
      }
      take_pixel(*top, pos, kr, run);
      if (::testing::Test::HasFatalFailure()) return;
    }
    kw += we;
    kr += re;
  }
  model.advance_attached_to(rclk.edge(nr));
}

void compare(ModelSide& m, const RtlRun& run) {
  ASSERT_EQ(m.scanout.frames_shown(), kFrames);
  // Read edges, outcomes and words.
  const std::vector<Read>& want = m.rec.reads;
  for (size_t i = 0; i < std::min(want.size(), run.reads.size()); ++i)
    ASSERT_TRUE(want[i] == run.reads[i])
        << "read " << i << ": model edge " << want[i].edge << (want[i].accepted ? " word " : " refused ")
        << want[i].word << ", RTL edge " << run.reads[i].edge << (run.reads[i].accepted ? " word " : " refused ")
        << run.reads[i].word;
  ASSERT_EQ(want.size(), run.reads.size());
  ASSERT_EQ(want.size(), VgaTiming::kWordsPerFrame * kFrames);
  // Pixels: the DAC against the model's monitor image.
  for (unsigned f = 0; f < kFrames; ++f) {
    const cv::Mat& img = m.scanout.capture(f);
    cv::Mat diff;
    cv::compare(img, run.shown[f], diff, cv::CMP_NE);
    if (cv::countNonZero(diff.reshape(1)) == 0) continue;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x)
        ASSERT_EQ(img.at<cv::Vec3b>(y, x), run.shown[f].at<cv::Vec3b>(y, x))
            << "frame " << f << " pixel (" << x << ", " << y << ")";
  }
  // Underflows: the model's count, the RTL's pulses, and the test must have made some.
  EXPECT_EQ(m.scanout.stats().underflows, run.underflow_pulses);
  EXPECT_EQ(m.fifo.stats().underflow.count, run.underflow_pulses);
  EXPECT_GT(run.underflow_pulses, 100u);
  EXPECT_LT(run.underflow_pulses, want.size() / 2);
  EXPECT_EQ(run.frame_done_pulses, kFrames);
  EXPECT_EQ(m.fifo.stats().writes, run.writes);
  ::testing::Test::RecordProperty("underflows", std::to_string(run.underflow_pulses));
}

template <class Top>
void run_case(const Case& c) {
  std::mt19937_64 rng(c.seed);
  const mem::Clock wclk = mem::Clock::mhz(c.wmhz, rng() % 100000);
  // The model's first frame starts where the RTL's scan reaches line 0 after reset.
  const uint64_t start_edge = uint64_t((VgaTiming::kVTotal - c.reset_line) % VgaTiming::kVTotal) * VgaTiming::kHTotal;
  const vga::TimingConfig tc = VgaTiming::config_mhz(c.rmhz, rng() % 100000, start_edge);
  // Per frame display setting: frame f's written at a random instant of frame f - 1 (lines 1..519,
  // 1 ps after a pixel-clock edge), its own random stream so the writer's pattern stays the same.
  const vga::DisplayMode modes[] = {vga::DisplayMode::kDisparity, vga::DisplayMode::kLeft,
                                    vga::DisplayMode::kRight};
  DisplayWrites display{{{vga::DisplayMode::kDisparity, true}}, bus::History(0)};
  std::mt19937_64 when(c.seed + 1000);
  const VgaTiming timing(tc);
  for (unsigned f = 1; f < kFrames; ++f) {
    display.show.push_back({modes[(c.seed + f) % 3], f != 1 || c.seed % 2 == 0});
    display.reg.write(timing.time(f - 1, 1 + unsigned(when() % 519), unsigned(when() % VgaTiming::kHTotal)) + 1, f);
  }
  ModelSide model(c, tc, wclk, display);
  RtlRun run;
  simulate<Top>(c, rng, tc, wclk, display, model.fifo, run);
  if (::testing::Test::HasFatalFailure()) return;
  compare(model, run);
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
      // 32-word FIFO, D = 64, RESET_LINE 480: the board (controller at 50 MHz, VESA pixel clock)
      {1, 5, 64, 480, 50.0, 25.175},
      {2, 5, 64, 480, 40.0, 25.0},     // Terasic's 25 MHz
      // 8 words, arch 1/2's D = 32, RESET_LINE 0
      {3, 3, 32, 0, 50.0, 28.636},     // the board's 28.636 MHz oscillator
      {4, 3, 32, 0, 12.0, 25.175},     // a slower controller clock
  };
}

std::string case_name(const ::testing::TestParamInfo<Case>& i) {
  return "seed" + std::to_string(i.param.seed) + "_d" + std::to_string(1u << i.param.asize) + "_D" +
         std::to_string(i.param.num_disparities) + "_w" + std::to_string(int(i.param.wmhz)) + "MHz";
}

INSTANTIATE_TEST_SUITE_P(Writers, VgaEquiv, ::testing::ValuesIn(cases()), case_name);

}  // namespace
