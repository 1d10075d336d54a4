// The model core on its own: linked without the Verilated libraries (stereovp_pu_model only), a
// frame through first-word-fall-through input FIFOs with random stalls gives the golden matcher's
// image, in the frame cycles of the RTL's formula plus the core's stall count.
#include <gtest/gtest.h>

#include <random>

#include "golden/matcher.h"
#include "pu/pu_model_core.h"
#include "test_images.h"

using namespace stereovp;

namespace {

struct Frame {
  std::vector<uint32_t> words;
  uint64_t cycles = 0;  // the edge sampling start .. the edge setting done, inclusive
  uint32_t stalls = 0;
};

Frame run(pu::PuCore& core, const cv::Mat& l, const cv::Mat& r, int threshold, double p_stall, uint32_t seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution stall(p_stall);
  const auto lw = pu::pack_words(l), rw = pu::pack_words(r);
  pu::PuInputs in;
  in.rst = true;
  core.step(in);
  in.rst = false;
  in.start = true;
  in.width = uint16_t(l.cols);
  in.height = uint16_t(l.rows);
  in.threshold = uint8_t(threshold);
  Frame f;
  size_t li = 0, ri = 0;
  for (uint64_t guard = 0; guard < 50ull * lw.size() * 4 + 10000; ++guard) {
    in.l_empty = li >= lw.size() || stall(rng);
    in.r_empty = ri >= rw.size() || stall(rng);
    in.l_rdata = in.l_empty ? 0xDEADBEEFu : lw[li];
    in.r_rdata = in.r_empty ? 0xDEADBEEFu : rw[ri];
    in.o_full = stall(rng);
    const pu::PuOutputs o = core.step(in);
    in.start = false;
    ++f.cycles;
    if (o.l_rinc) ++li;
    if (o.r_rinc) ++ri;
    if (o.o_winc) f.words.push_back(o.o_wdata);
    if (core.outputs().done) break;
  }
  f.stalls = core.outputs().stall_count;
  EXPECT_EQ(li, lw.size());
  EXPECT_EQ(ri, rw.size());
  return f;
}

TEST(ModelCoreAlone, FrameEqualsGoldenInFormulaCycles) {
  std::mt19937 rng(7);
  for (int arch = 1; arch <= 5; ++arch) {
    for (const double p_stall : {0.0, 0.25}) {
      const auto p = stereovp::testing::random_pair(rng, 45, 13, 30, arch % 2 == 0);
      const cv::Mat l(p.height, p.width, CV_8UC1, const_cast<uint8_t*>(p.left.data()));
      const cv::Mat r(p.height, p.width, CV_8UC1, const_cast<uint8_t*>(p.right.data()));
      pu::PuModelCore core(arch);
      const Frame f = run(core, l, r, 10, p_stall, uint32_t(arch * 10 + (p_stall > 0)));
      const auto want = golden::match(p.left, p.right, p.width, p.height, golden::params_for_arch(arch, 10));
      const cv::Mat got = pu::unpack_words(f.words, p.width, p.height);
      ASSERT_EQ(std::vector<uint8_t>(got.begin<uint8_t>(), got.end<uint8_t>()), want) << "arch " << arch;
      EXPECT_EQ(f.cycles, pu::pu_frame_cycles(arch, p.width, p.height) + f.stalls) << "arch " << arch;
      if (p_stall > 0) {
        EXPECT_GT(f.stalls, 0u);
      }
    }
  }
}

TEST(ModelCoreAlone, GeometryFromGoldenTable) {
  for (const auto& a : golden::kArchitectures) {
    EXPECT_EQ(pu::pu_arch_spec(a.id).window, a.window);
    EXPECT_EQ(pu::pu_latency(a.id, 100), (a.window - 1) / 2 * 101 + 4);
  }
  EXPECT_THROW(pu::pu_arch_spec(6), std::invalid_argument);
  EXPECT_THROW(pu::PuModelCore(0), std::invalid_argument);
}

}  // namespace
