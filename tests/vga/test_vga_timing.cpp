// VGA 640x480@60 timing: frame period = 800 x 525 pixel clocks at the three pixel clocks of the
// issue, sync/blanking intervals, edge <-> position, the closed-form read schedule, bad config.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "golden/errors.h"
#include "vga/vga_timing.h"
#include "vga_clocks.h"

using namespace stereovp::vga;
using stereovp::timing::kPsPerSecond;

namespace {

// Independent edge-time formula: floor(k * 1e12 / hz) + phase.
ps_t edge_time(std::uint64_t hz, ps_t phase, std::uint64_t k) {
  return phase + static_cast<ps_t>((static_cast<unsigned __int128>(k) * kPsPerSecond) / hz);
}

class FramePeriod : public ::testing::TestWithParam<double> {};

TEST_P(FramePeriod, Is800x525PixelClocks) {
  const double mhz = GetParam();
  const ps_t phase = 4321;
  const std::uint64_t start = 777;
  const VgaTiming t(VgaTiming::config_mhz(mhz, phase, start));
  const std::uint64_t hz = static_cast<std::uint64_t>(std::llround(mhz * 1e6));
  EXPECT_EQ(t.clock().hz, hz);
  for (std::uint64_t f : {0ull, 1ull, 59ull, 1000ull}) {
    EXPECT_EQ(t.edge(f + 1, 0, 0) - t.edge(f, 0, 0), 420000u);
    EXPECT_EQ(t.frame(f).begin_ps, edge_time(hz, phase, start + f * 420000));
    EXPECT_EQ(t.frame_period_ps(f),
              edge_time(hz, phase, start + (f + 1) * 420000) - edge_time(hz, phase, start + f * 420000));
    // Within a picosecond of 420000 / f.
    EXPECT_LT(std::fabs(double(t.frame_period_ps(f)) - 420000.0 * 1e12 / double(hz)), 1.0);
  }
  // No drift: 60 frames are exactly floor(60 * 420000 * 1e12 / hz) ps long, to the picosecond.
  EXPECT_EQ(t.frame(59).end_ps - t.frame(0).begin_ps,
            edge_time(hz, phase, start + 60 * 420000) - edge_time(hz, phase, start));
  EXPECT_NEAR(t.frame_rate_hz(), double(hz) / 420000.0, 1e-9);
  EXPECT_NEAR(t.line_rate_hz(), double(hz) / 800.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Clocks, FramePeriod, stereovp::vga::testing::pixel_clocks_mhz(),
                         stereovp::vga::testing::pixel_clock_name);

TEST(VgaTiming, KnownFrameRates) {
  EXPECT_NEAR(VgaTiming(VgaTiming::config_mhz(25.175)).frame_rate_hz(), 59.9405, 1e-3);
  EXPECT_NEAR(VgaTiming(VgaTiming::config_mhz(25.000)).frame_rate_hz(), 59.5238, 1e-3);
  EXPECT_NEAR(VgaTiming(VgaTiming::config_mhz(28.636)).frame_rate_hz(), 68.1810, 1e-3);
  // 25.175 MHz: a frame lasts 16.683 ms, a line 31.778 us.
  const VgaTiming t;
  EXPECT_EQ(t.clock().hz, 25175000u);
  EXPECT_NEAR(double(t.frame_period_ps()) * 1e-9, 16.6832, 1e-4);
  EXPECT_NEAR(double(t.line(0, 0).duration_ps()) * 1e-6, 31.7776, 1e-4);
}

TEST(VgaTiming, SyncAndBlankingIntervals) {
  const VgaTiming t(VgaTiming::config_mhz(25.175, 1000, 50));
  const std::uint64_t hz = t.clock().hz;
  auto clocks = [&](std::uint64_t n) { return double(n) * 1e12 / double(hz); };
  for (std::uint64_t f : {0ull, 3ull}) {
    for (unsigned l : {0u, 1u, 479u}) {
      const Interval line = t.line(f, l), act = t.active(f, l), hb = t.hblank(f, l), hs = t.hsync(f, l);
      EXPECT_EQ(act.begin_ps, line.begin_ps);
      EXPECT_EQ(act.end_ps, hb.begin_ps);
      EXPECT_EQ(hb.end_ps, line.end_ps);
      EXPECT_NEAR(double(act.duration_ps()), clocks(640), 1.0);
      EXPECT_NEAR(double(hs.begin_ps - act.end_ps), clocks(16), 1.0);   // front porch
      EXPECT_NEAR(double(hs.duration_ps()), clocks(96), 1.0);           // sync
      EXPECT_NEAR(double(line.end_ps - hs.end_ps), clocks(48), 1.0);    // back porch
      EXPECT_NEAR(double(line.duration_ps()), clocks(800), 1.0);
      EXPECT_EQ(hs.begin_ps, edge_time(hz, 1000, 50 + f * 420000 + l * 800 + 656));
    }
    const Interval va = t.vactive(f), vb = t.vblank(f), vs = t.vsync(f);
    EXPECT_EQ(va.begin_ps, t.frame(f).begin_ps);
    EXPECT_EQ(va.end_ps, vb.begin_ps);
    EXPECT_EQ(vb.end_ps, t.frame(f + 1).begin_ps);
    EXPECT_NEAR(double(va.duration_ps()), clocks(480 * 800), 1.0);
    EXPECT_NEAR(double(vs.begin_ps - va.end_ps), clocks(10 * 800), 1.0);
    EXPECT_NEAR(double(vs.duration_ps()), clocks(2 * 800), 1.0);
    EXPECT_NEAR(double(vb.end_ps - vs.end_ps), clocks(33 * 800), 1.0);
  }
  // The last line of a frame ends where the next frame begins.
  EXPECT_EQ(t.line(0, 524).end_ps, t.frame(1).begin_ps);
  EXPECT_THROW(t.active(0, 480), std::out_of_range);
  EXPECT_THROW(t.edge(0, 525, 0), std::out_of_range);
  EXPECT_THROW(t.edge(0, 0, 800), std::out_of_range);
}

TEST(VgaTiming, EdgeAndPositionAreInverse) {
  const VgaTiming t(VgaTiming::config_mhz(28.636, 0, 12345));
  std::mt19937_64 rng(7);
  for (int i = 0; i < 10000; ++i) {
    const PixelPos p{rng() % 1000, static_cast<unsigned>(rng() % 525), static_cast<unsigned>(rng() % 800)};
    const std::uint64_t e = t.edge(p.frame, p.line, p.pixel);
    EXPECT_EQ(e, 12345 + p.frame * 420000 + p.line * 800 + p.pixel);
    EXPECT_EQ(t.position(e), p);
  }
  EXPECT_THROW(t.position(12344), std::out_of_range);
}

TEST(VgaTiming, ReadScheduleClosedForm) {
  const std::uint64_t s = 100;
  const VgaTiming t(VgaTiming::config_mhz(25.175, 0, s));
  // Word w of active line l is read at the edge of its first pixel 4w.
  EXPECT_EQ(t.word_edge(0, 0, 0), s);
  EXPECT_EQ(t.word_edge(0, 0, 1), s + 4);
  EXPECT_EQ(t.word_edge(0, 0, 159), s + 636);
  EXPECT_EQ(t.word_edge(2, 17, 3), s + 2 * 420000 + 17 * 800 + 12);
  EXPECT_EQ(t.last_word_edge(1), s + 420000 + 479 * 800 + 636);
  EXPECT_THROW(t.word_edge(0, 480, 0), std::out_of_range);
  EXPECT_THROW(t.word_edge(0, 0, 160), std::out_of_range);
  EXPECT_EQ(t.slot_edge(0), s);
  EXPECT_EQ(t.slot_edge(161), s + 800 + 4);
  EXPECT_EQ(t.slot_edge(76800), s + 420000);
  // next_word_edge: before the start, inside a word, in the front porch, the last line, blanking.
  EXPECT_EQ(t.next_word_edge(0), s);
  EXPECT_EQ(t.next_word_edge(s), s);
  EXPECT_EQ(t.next_word_edge(s + 1), s + 4);
  EXPECT_EQ(t.next_word_edge(s + 636), s + 636);
  EXPECT_EQ(t.next_word_edge(s + 637), s + 800);
  EXPECT_EQ(t.next_word_edge(s + 700), s + 800);
  EXPECT_EQ(t.next_word_edge(t.edge(0, 479, 637)), t.edge(1, 0, 0));
  EXPECT_EQ(t.next_word_edge(t.edge(0, 500, 3)), t.edge(1, 0, 0));
  // Brute force over one frame: exactly the edges l*800 + 4w, 76800 of them.
  std::uint64_t n = 0;
  for (std::uint64_t e = t.next_word_edge(0); e < t.edge(1, 0, 0); e = t.next_word_edge(e + 1), ++n) {
    const std::uint64_t r = e - s;
    ASSERT_LT(r % 800, 640u);
    ASSERT_EQ(r % 4, 0u);
    ASSERT_LT(r / 800, 480u);
    ASSERT_EQ(e, t.slot_edge(n));
  }
  EXPECT_EQ(n, 76800u);
}

TEST(VgaTiming, BadClockIsAnInputError) {
  EXPECT_THROW(VgaTiming(TimingConfig{0, 0, 0}), stereovp::InputError);
  EXPECT_THROW(VgaTiming(TimingConfig{2000000000ULL, 0, 0}), stereovp::InputError);
  EXPECT_THROW(VgaTiming::config_mhz(0.0), stereovp::InputError);
  EXPECT_THROW(VgaTiming::config_mhz(-25.0), stereovp::InputError);
  EXPECT_THROW(VgaTiming::config_mhz(std::numeric_limits<double>::quiet_NaN()), stereovp::InputError);
  EXPECT_THROW(VgaTiming::config_mhz(1e-7), stereovp::InputError);  // rounds to 0 Hz
  EXPECT_THROW(VgaTiming::config_mhz(5000.0), stereovp::InputError);
  try {
    VgaTiming(TimingConfig{0, 0, 0});
  } catch (const stereovp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pixel clock"), std::string::npos);
  }
}

}  // namespace
