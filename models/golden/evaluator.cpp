#include "evaluator.h"

#include <cmath>
#include <filesystem>

#include "errors.h"
#include "image_io.h"

namespace stereovp::golden {

namespace fs = std::filesystem;

const RegionScore* Evaluation::find(const std::string& region) const {
  for (const auto& r : regions)
    if (r.region == region) return &r;
  return nullptr;
}

GroundTruth load_ground_truth(const std::string& path, std::optional<double> scale) {
  cv::Mat raw = read_raw_image(path, "ground truth");
  GroundTruth gt;
  const bool is_float = raw.depth() == CV_32F || raw.depth() == CV_64F;
  if (is_float) {
    if (scale && *scale != 1.0)
      throw InputError("ground truth '" + path + "' stores disparities in pixels: --gt-scale must be 1 or omitted");
    gt.scale = 1.0;
  } else {
    if (!scale) throw InputError("ground truth '" + path + "' needs --gt-scale (see the set's meta.txt)");
    if (!(*scale > 0.0)) throw InputError("--gt-scale must be positive");
    gt.scale = *scale;
  }
  raw.convertTo(gt.values, CV_32F);
  return gt;
}

static bool known(float g) { return std::isfinite(g) && g > 0.0f; }

Masks load_masks(const std::string& dir, cv::Size expected) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError("mask directory '" + dir + "' does not exist");
  Masks m;
  for (const char* name : {"nonocc", "all", "disc"}) {
    const fs::path p = fs::path(dir) / (std::string(name) + ".png");
    if (!fs::exists(p, ec)) continue;
    cv::Mat mask = read_raw_image(p.string(), std::string("mask ") + name);
    if (mask.size() != expected)
      throw InputError("mask '" + p.string() + "' is " + std::to_string(mask.cols) + "x" +
                       std::to_string(mask.rows) + ", the disparity image " + std::to_string(expected.width) +
                       "x" + std::to_string(expected.height));
    if (mask.depth() != CV_8U) throw InputError("mask '" + p.string() + "' must be 8-bit");
    m.regions.emplace_back(name, mask);
  }
  if (m.regions.empty()) throw InputError("mask directory '" + dir + "' holds none of nonocc.png, all.png, disc.png");
  return m;
}

Masks default_masks(const GroundTruth& gt, int border) {
  cv::Mat all(gt.values.size(), CV_8UC1, cv::Scalar(0));
  for (int y = border; y < gt.values.rows - border; ++y) {
    const float* g = gt.values.ptr<float>(y);
    uint8_t* a = all.ptr<uint8_t>(y);
    for (int x = border; x < gt.values.cols - border; ++x) a[x] = known(g[x]) ? 255 : 0;
  }
  Masks m;
  m.regions.emplace_back("all", all);
  return m;
}

Evaluation evaluate_scaled(const cv::Mat& disparity_scaled, const GroundTruth& gt, const Masks& masks,
                           double threshold) {
  if (disparity_scaled.size() != gt.values.size())
    throw InputError("disparity image is " + std::to_string(disparity_scaled.cols) + "x" +
                     std::to_string(disparity_scaled.rows) + ", the ground truth " +
                     std::to_string(gt.values.cols) + "x" + std::to_string(gt.values.rows));
  if (disparity_scaled.channels() != 1) throw InputError("disparity image must be single-channel");
  cv::Mat d;
  disparity_scaled.convertTo(d, CV_64F);
  const double limit = threshold * gt.scale;
  Evaluation e;
  e.threshold = threshold;
  for (const auto& [name, mask] : masks.regions) {
    RegionScore s;
    s.region = name;
    for (int y = 0; y < d.rows; ++y) {
      const double* dp = d.ptr<double>(y);
      const float* gp = gt.values.ptr<float>(y);
      const uint8_t* mp = mask.ptr<uint8_t>(y);
      for (int x = 0; x < d.cols; ++x) {
        // Mask pixels without ground truth are not evaluable (the official masks never mark them).
        if (mp[x] != 255 || !known(gp[x])) continue;
        ++s.total;
        if (std::fabs(dp[x] - double(gp[x])) > limit) ++s.bad;
      }
    }
    e.regions.push_back(s);
  }
  return e;
}

Evaluation evaluate(const cv::Mat& disparity, const GroundTruth& gt, const Masks& masks, double threshold) {
  cv::Mat scaled;
  disparity.convertTo(scaled, CV_64F, gt.scale);
  return evaluate_scaled(scaled, gt, masks, threshold);
}

}  // namespace stereovp::golden
