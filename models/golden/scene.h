#pragma once
// The built-in synthetic stereo scene: a seeded, deterministic rectified pair with exact integer
// ground truth. A textured fronto-parallel background plane and several textured fronto-parallel
// objects (rectangles and discs) at distinct integer disparities; the nearer surface wins in each
// view, and left pixels whose surface point is hidden (or outside) in the right view are marked
// unknown in the ground truth. Textures live in surface coordinates, so a visible point has
// exactly the same colour in both views: right(x - d, y) = left(x, y).
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

namespace stereovp::golden {

struct SceneParams {
  uint64_t seed = 1;
  int width = 640;
  int height = 480;
  int range = 64;  // disparities lie in 1..range-1
};

struct Scene {
  SceneParams params;
  cv::Mat left, right;  // CV_8UC3, BGR
  cv::Mat gt;           // CV_8UC1, disparity * gt_scale, 0 = unknown (occluded or out of view)
  cv::Mat nonocc;       // CV_8UC1, 255 where gt is known
  cv::Mat disc;         // CV_8UC1, 255 where known and within 4 px of a depth discontinuity
  int gt_scale = 1;
  int max_disparity = 0;
  int objects = 0;
};

// Throws InputError for sizes below 16x16 or a range outside 2..128.
Scene make_scene(const SceneParams& params);

// Writes left.png, right.png, gt.png, nonocc.png, disc.png and meta.txt into dir (created).
void write_scene(const Scene& scene, const std::string& dir);

}  // namespace stereovp::golden
