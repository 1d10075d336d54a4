// The accuracy this spec and camera gray must give on Middlebury v2 (issue table), to the digit.
#include <gtest/gtest.h>

#include <cstdio>

#include "golden/evaluator.h"
#include "golden/matcher.h"
#include "test_images.h"

using namespace stereovp;

namespace {

struct Expected {
  std::string set;
  int arch;
  double gt_scale;
  std::vector<std::pair<std::string, double>> percent;
};

std::string two_decimals(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

class Accuracy : public ::testing::TestWithParam<Expected> {};

TEST_P(Accuracy, ReproducesPublishedTable) {
  const Expected& e = GetParam();
  const auto p = stereovp::testing::middlebury_pair(e.set);
  const auto dir = stereovp::testing::middlebury_dir(e.set);
  const auto disp = golden::match(p.left, p.right, p.width, p.height, golden::params_for_arch(e.arch));
  const cv::Mat d(p.height, p.width, CV_8UC1, const_cast<uint8_t*>(disp.data()));
  const auto gt = golden::load_ground_truth((dir / "gt.png").string(), e.gt_scale);
  const auto masks = golden::load_masks(dir.string(), d.size());
  const auto ev = golden::evaluate(d, gt, masks);
  for (const auto& [region, want] : e.percent) {
    const auto* got = ev.find(region);
    ASSERT_NE(got, nullptr) << region;
    EXPECT_EQ(two_decimals(got->percent()), two_decimals(want)) << e.set << " arch " << e.arch << " " << region;
  }
}

std::vector<Expected> table() {
  auto row = [](std::string set, double s, int arch, double n, double a, double d) {
    return Expected{set, arch, s, {{"nonocc", n}, {"all", a}, {"disc", d}}};
  };
  return {
      row("tsukuba", 16, 1, 24.56, 26.26, 25.43), row("tsukuba", 16, 2, 24.56, 26.26, 25.43),
      row("tsukuba", 16, 3, 26.06, 27.76, 27.31), row("tsukuba", 16, 4, 26.06, 27.76, 27.31),
      row("tsukuba", 16, 5, 15.64, 17.52, 23.71), row("venus", 8, 1, 37.61, 38.65, 36.63),
      row("venus", 8, 3, 39.63, 40.66, 38.13),    row("venus", 8, 5, 24.77, 26.08, 33.88),
      row("cones", 4, 1, 65.18, 68.98, 60.33),    row("cones", 4, 3, 35.39, 42.65, 39.16),
      row("cones", 4, 5, 21.25, 30.08, 30.16),
      Expected{"map", 5, 8, {{"nonocc", 3.64}, {"all", 9.06}}},
  };
}

INSTANTIATE_TEST_SUITE_P(Middlebury, Accuracy, ::testing::ValuesIn(table()),
                         [](const ::testing::TestParamInfo<Expected>& i) {
                           return i.param.set + "_arch" + std::to_string(i.param.arch);
                         });

}  // namespace
