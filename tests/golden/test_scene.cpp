// The built-in scene: deterministic, exact ground truth, and texture that the matcher can use.
#include <gtest/gtest.h>

#include "golden/camera_gray.h"
#include "golden/errors.h"
#include "golden/evaluator.h"
#include "golden/matcher.h"
#include "golden/scene.h"

using namespace stereovp;

namespace {

TEST(Scene, DeterministicPerSeed) {
  const auto a = golden::make_scene({7, 320, 240, 64});
  const auto b = golden::make_scene({7, 320, 240, 64});
  const auto c = golden::make_scene({8, 320, 240, 64});
  EXPECT_EQ(cv::norm(a.left, b.left, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(a.right, b.right, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(a.gt, b.gt, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a.left, c.left, cv::NORM_L1), 0);
}

TEST(Scene, GroundTruthIsExactCorrespondence) {
  for (int range : {16, 32, 64, 128}) {
    const auto s = golden::make_scene({3, 400, 300, range});
    EXPECT_GE(s.objects, 3);
    long known = 0;
    for (int y = 0; y < s.gt.rows; ++y)
      for (int x = 0; x < s.gt.cols; ++x) {
        const int g = s.gt.at<uint8_t>(y, x);
        ASSERT_EQ(g != 0, s.nonocc.at<uint8_t>(y, x) == 255);
        if (!g) continue;
        ++known;
        ASSERT_EQ(g % s.gt_scale, 0);
        const int d = g / s.gt_scale;
        ASSERT_GE(d, 1);
        ASSERT_LT(d, range);
        ASSERT_GE(x - d, 0);
        ASSERT_EQ(s.left.at<cv::Vec3b>(y, x), s.right.at<cv::Vec3b>(y, x - d)) << x << "," << y << " d=" << d;
      }
    EXPECT_GT(known, long(s.gt.total() * 7 / 10)) << "range " << range;
    EXPECT_LE(s.max_disparity * s.gt_scale, 255);
  }
}

TEST(Scene, Arch5GetsUnderFivePercentBadNonOccluded) {
  const auto s = golden::make_scene({});
  ASSERT_EQ(s.left.cols, 640);
  ASSERT_EQ(s.left.rows, 480);
  const cv::Mat l = golden::camera_gray(s.left), r = golden::camera_gray(s.right);
  cv::Mat d(l.size(), CV_8UC1);
  golden::match(l.data, r.data, l.cols, l.rows, l.cols, golden::params_for_arch(5), d.data, d.cols);
  golden::GroundTruth gt;
  s.gt.convertTo(gt.values, CV_32F);
  gt.scale = s.gt_scale;
  golden::Masks masks;
  masks.regions.emplace_back("nonocc", s.nonocc);
  masks.regions.emplace_back("disc", s.disc);
  const auto ev = golden::evaluate(d, gt, masks);
  EXPECT_LT(ev.find("nonocc")->percent(), 5.0);
  EXPECT_GT(ev.find("disc")->total, 0);
}

TEST(Scene, RejectsBadParameters) {
  EXPECT_THROW(golden::make_scene({1, 8, 480, 64}), InputError);
  EXPECT_THROW(golden::make_scene({1, 640, 480, 1}), InputError);
  EXPECT_THROW(golden::make_scene({1, 640, 480, 129}), InputError);
}

}  // namespace
