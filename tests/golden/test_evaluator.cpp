// The evaluator against published Middlebury v2 figures (PatchMatch, alg. 117) and its edge cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "golden/errors.h"
#include "golden/evaluator.h"
#include "golden/image_io.h"
#include "shared_data.h"

using namespace stereovp;

namespace {

std::string two_decimals(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

struct Published {
  std::string set;
  double scale, nonocc, all, disc;
};

class PatchMatch : public ::testing::TestWithParam<Published> {};

TEST_P(PatchMatch, ReproducesPublishedBadPixels) {
  const Published& p = GetParam();
  const auto dir = stereovp::testing::middlebury_dir(p.set);
  const auto gt = golden::load_ground_truth((dir / "gt.png").string(), p.scale);
  const cv::Mat result = golden::read_raw_image((dir / "patchmatch_alg117.png").string(), "result");
  const auto masks = golden::load_masks(dir.string(), gt.values.size());
  const auto ev = golden::evaluate_scaled(result, gt, masks, 1.0);
  ASSERT_EQ(ev.regions.size(), 3u);
  EXPECT_EQ(two_decimals(ev.find("nonocc")->percent()), two_decimals(p.nonocc));
  EXPECT_EQ(two_decimals(ev.find("all")->percent()), two_decimals(p.all));
  EXPECT_EQ(two_decimals(ev.find("disc")->percent()), two_decimals(p.disc));
}

INSTANTIATE_TEST_SUITE_P(Middlebury, PatchMatch,
                         ::testing::Values(Published{"tsukuba", 16, 2.09, 2.33, 9.31},
                                           Published{"venus", 8, 0.21, 0.39, 2.62},
                                           Published{"cones", 4, 2.47, 7.80, 7.11}),
                         [](const ::testing::TestParamInfo<Published>& i) { return i.param.set; });

TEST(Evaluator, ThresholdIsStrictAndScaled) {
  // gt scale 4: d=10 -> 40. |d*s - gt| > 1*s is bad, so gt 36 or 44 is still good, 35 is bad.
  golden::GroundTruth gt{cv::Mat(1, 4, CV_32F), 4.0};
  gt.values.at<float>(0, 0) = 36, gt.values.at<float>(0, 1) = 44, gt.values.at<float>(0, 2) = 35;
  gt.values.at<float>(0, 3) = 0;  // unknown: never counted
  cv::Mat d(1, 4, CV_8UC1, cv::Scalar(10));
  golden::Masks masks;
  masks.regions.emplace_back("all", cv::Mat(1, 4, CV_8UC1, cv::Scalar(255)));
  const auto ev = golden::evaluate(d, gt, masks);
  EXPECT_EQ(ev.regions[0].total, 3);
  EXPECT_EQ(ev.regions[0].bad, 1);
}

TEST(Evaluator, DefaultRegionDropsBorderAndUnknown) {
  golden::GroundTruth gt{cv::Mat(30, 40, CV_32F, cv::Scalar(8.0f)), 8.0};
  gt.values.at<float>(15, 20) = 0.0f;
  gt.values.at<float>(16, 20) = std::numeric_limits<float>::infinity();
  const auto masks = golden::default_masks(gt, 10);
  ASSERT_EQ(masks.regions.size(), 1u);
  EXPECT_EQ(masks.regions[0].first, "all");
  EXPECT_EQ(cv::countNonZero(masks.regions[0].second), (40 - 20) * (30 - 20) - 2);
}

TEST(Evaluator, LoadsFloatGroundTruthOfMotorcycle) {
  const auto dir = stereovp::testing::middlebury_dir("motorcycle");
  const auto gt = golden::load_ground_truth((dir / "gt.pfm").string(), std::nullopt);
  EXPECT_EQ(gt.scale, 1.0);
  EXPECT_EQ(gt.values.cols, 741);
  EXPECT_EQ(gt.values.rows, 500);
  double max_known = 0;
  long unknown = 0;
  for (int y = 0; y < gt.values.rows; ++y)
    for (int x = 0; x < gt.values.cols; ++x) {
      const float v = gt.values.at<float>(y, x);
      if (std::isfinite(v)) max_known = std::max(max_known, double(v)); else ++unknown;
    }
  EXPECT_NEAR(max_known, 59.909, 0.01);  // meta.txt gt_max_disparity
  EXPECT_GT(unknown, 0);
  EXPECT_THROW(golden::load_ground_truth((dir / "gt.pfm").string(), 4.0), InputError);
}

TEST(Evaluator, Errors) {
  const auto dir = stereovp::testing::middlebury_dir("tsukuba");
  EXPECT_THROW(golden::load_ground_truth((dir / "gt.png").string(), std::nullopt), InputError);
  EXPECT_THROW(golden::load_ground_truth((dir / "gt.png").string(), -1.0), InputError);
  EXPECT_THROW(golden::load_ground_truth("/nonexistent/gt.png", 16.0), InputError);
  EXPECT_THROW(golden::load_masks("/nonexistent", {384, 288}), InputError);
  EXPECT_THROW(golden::load_masks(dir.string(), {100, 100}), InputError);  // size mismatch
  const auto gt = golden::load_ground_truth((dir / "gt.png").string(), 16.0);
  EXPECT_THROW(golden::evaluate(cv::Mat(10, 10, CV_8UC1), gt, golden::default_masks(gt)), InputError);
}

}  // namespace
