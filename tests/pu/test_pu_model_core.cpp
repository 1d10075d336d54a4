// The fast core against the Verilated RTL, pin for pin and cycle for cycle: both cores get the
// same inputs every cycle (FIFO emulation with random empty/full stalls, driven by the RTL's
// rinc/winc) and every output -- rinc, winc, wdata, busy, done, counters -- must be equal.
#include <gtest/gtest.h>

#include <random>

#include "golden/matcher.h"
#include "pu/pu_cores.h"
#include "pu/pu_model_core.h"
#include "test_images.h"

using namespace stereovp;

namespace {

struct Case {
  int arch, width, height, threshold;
  double p_stall;
  uint32_t seed;
};

void expect_equal_pins(const pu::PuOutputs& a, const pu::PuOutputs& b, uint64_t cycle) {
  ASSERT_EQ(a.l_rinc, b.l_rinc) << "cycle " << cycle;
  ASSERT_EQ(a.r_rinc, b.r_rinc) << "cycle " << cycle;
  ASSERT_EQ(a.o_winc, b.o_winc) << "cycle " << cycle;
  if (a.o_winc) {
    ASSERT_EQ(a.o_wdata, b.o_wdata) << "cycle " << cycle;
  }
  ASSERT_EQ(a.busy, b.busy) << "cycle " << cycle;
  ASSERT_EQ(a.done, b.done) << "cycle " << cycle;
  ASSERT_EQ(a.frame_count, b.frame_count) << "cycle " << cycle;
  ASSERT_EQ(a.stall_count, b.stall_count) << "cycle " << cycle;
}

// Runs `frames` frames through both cores in lockstep; returns the output words of the last frame.
std::vector<uint32_t> lockstep(const Case& c, int frames) {
  std::mt19937 rng(c.seed);
  auto rtl = pu::make_pu_core(c.arch, "rtl");
  auto model = pu::make_pu_core(c.arch, "model");
  pu::PuInputs in;
  in.rst = true;
  for (int i = 0; i < 2; ++i) {
    rtl->set_inputs(in);
    model->set_inputs(in);
    rtl->clock();
    model->clock();
  }
  in.rst = false;
  std::bernoulli_distribution stall(c.p_stall);
  std::vector<uint32_t> out;
  uint64_t cycle = 0;
  for (int f = 0; f < frames; ++f) {
    const auto p = stereovp::testing::random_pair(rng, c.width, c.height, 40, f % 2 == 1);
    const cv::Mat l(c.height, c.width, CV_8UC1, const_cast<uint8_t*>(p.left.data()));
    const cv::Mat r(c.height, c.width, CV_8UC1, const_cast<uint8_t*>(p.right.data()));
    const auto lw = pu::pack_words(l), rw = pu::pack_words(r);
    size_t li = 0, ri = 0;
    out.clear();
    in.start = true;
    in.width = uint16_t(c.width);
    in.height = uint16_t(c.height);
    in.threshold = uint8_t(c.threshold);
    bool started = false;
    for (uint64_t guard = 0; guard < 20ull * uint64_t(c.width) * uint64_t(c.height) + 100000; ++guard, ++cycle) {
      // Words present in the input FIFOs, sometimes hidden (stalls); output sometimes full.
      in.l_empty = li >= lw.size() || stall(rng);
      in.r_empty = ri >= rw.size() || stall(rng);
      in.l_rdata = li < lw.size() ? lw[li] : 0;
      in.r_rdata = ri < rw.size() ? rw[ri] : 0;
      in.o_full = stall(rng);
      rtl->set_inputs(in);
      model->set_inputs(in);
      const auto a = rtl->outputs(), b = model->outputs();
      expect_equal_pins(a, b, cycle);
      if (::testing::Test::HasFatalFailure()) return out;
      if (a.l_rinc) ++li;
      if (a.r_rinc) ++ri;
      if (a.o_winc) out.push_back(a.o_wdata);
      rtl->clock();
      model->clock();
      if (in.start) {
        in.start = false;
        started = true;
        continue;
      }
      if (started && a.done) break;
    }
    EXPECT_TRUE(rtl->outputs().done) << "frame " << f << " did not finish";
  }
  return out;
}

class ModelCore : public ::testing::TestWithParam<Case> {};

TEST_P(ModelCore, PinsEqualRtlEveryCycle) {
  const Case& c = GetParam();
  const auto words = lockstep(c, 2);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  EXPECT_EQ(words.size(), size_t((c.width + 3) / 4) * size_t(c.height));
}

std::vector<Case> cases() {
  std::vector<Case> v;
  uint32_t seed = 1;
  for (int arch = 1; arch <= 5; ++arch) {
    const int w = arch == 5 ? 5 : 3;
    v.push_back({arch, 37, 11, 10, 0.0, seed++});
    v.push_back({arch, 64, 9, 0, 0.3, seed++});
    v.push_back({arch, 101, w, 255, 0.2, seed++});
    v.push_back({arch, 70, 16, 10, 0.05, seed++});
  }
  return v;
}

INSTANTIATE_TEST_SUITE_P(AllArchs, ModelCore, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           return "arch" + std::to_string(i.param.arch) + "_" + std::to_string(i.param.width) + "x" +
                                  std::to_string(i.param.height) + "_T" + std::to_string(i.param.threshold) + "_s" +
                                  std::to_string(int(i.param.p_stall * 100));
                         });

TEST(ModelCore, RejectsBadArchAndCore) {
  EXPECT_THROW(pu::PuModelCore(0), std::invalid_argument);
  EXPECT_THROW(pu::make_pu_core(1, "fast"), std::invalid_argument);
}

}  // namespace
