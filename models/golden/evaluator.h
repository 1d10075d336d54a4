#pragma once
// Middlebury v2 bad-pixel evaluation: a pixel is bad if |d*s - gt| > t*s (s = gt_scale, t the
// threshold in pixels), counted over the pixels where a mask is 255. Without masks the region
// "all" is gt > 0 minus a 10-pixel border (the protocol for sets without official masks).
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace stereovp::golden {

struct GroundTruth {
  cv::Mat values;  // CV_32F in gt units (d * scale); 0, NaN or +inf = unknown
  double scale = 1.0;
};

struct RegionScore {
  std::string region;  // "nonocc", "all", "disc"
  long long bad = 0;
  long long total = 0;
  double percent() const { return total ? 100.0 * double(bad) / double(total) : 0.0; }
};

struct Evaluation {
  double threshold = 1.0;
  std::vector<RegionScore> regions;  // in the order nonocc, all, disc (those available)
  const RegionScore* find(const std::string& region) const;
};

// PNG (disparity * scale, 0 = unknown; scale must be given) or PFM (pixels, +inf = unknown;
// scale 1). Throws InputError on unreadable files or a missing/invalid scale.
GroundTruth load_ground_truth(const std::string& path, std::optional<double> scale);

struct Masks {
  std::vector<std::pair<std::string, cv::Mat>> regions;  // CV_8U, 255 = evaluated
};

// Loads nonocc.png, all.png, disc.png from dir (those that exist; none at all is an error).
Masks load_masks(const std::string& dir, cv::Size expected);

// The protocol's fallback region: "all" = known gt minus a border of `border` pixels.
Masks default_masks(const GroundTruth& gt, int border = 10);

// disparity_scaled: disparity in gt units (d * scale for a raw d image, or a published result
// stored at the gt scale). Any numeric single-channel type.
Evaluation evaluate_scaled(const cv::Mat& disparity_scaled, const GroundTruth& gt, const Masks& masks,
                           double threshold = 1.0);

// Raw disparity image (value = d, as `stereovp match` writes it).
Evaluation evaluate(const cv::Mat& disparity, const GroundTruth& gt, const Masks& masks, double threshold = 1.0);

}  // namespace stereovp::golden
