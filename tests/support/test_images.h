#pragma once
// Test inputs: random pairs (noisy or smooth, with a true shift so matching is meaningful) and
// the shared Middlebury pairs through the camera-gray path.
#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "golden/camera_gray.h"
#include "golden/image_io.h"
#include "shared_data.h"

namespace stereovp::testing {

struct GrayPair {
  int width = 0, height = 0;
  std::vector<uint8_t> left, right;
};

// Right = left shifted by a per-row-band disparity plus noise; smooth = low-amplitude gradients
// (many SAD ties, which exercises the tie rule), otherwise uniform noise.
inline GrayPair random_pair(std::mt19937& rng, int W, int H, int max_shift, bool smooth) {
  GrayPair p;
  p.width = W;
  p.height = H;
  p.left.resize(size_t(W) * size_t(H));
  p.right.resize(size_t(W) * size_t(H));
  std::uniform_int_distribution<int> byte(0, 255), small(-2, 2);
  std::uniform_int_distribution<int> shift(0, std::max(0, max_shift));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      p.left[size_t(y) * size_t(W) + size_t(x)] =
          smooth ? uint8_t(std::clamp((x * 3 + y * 2) / 4 % 32 + 100 + small(rng), 0, 255)) : uint8_t(byte(rng));
  int band_shift = shift(rng);
  for (int y = 0; y < H; ++y) {
    if (y % 8 == 0) band_shift = shift(rng);
    for (int x = 0; x < W; ++x) {
      const int sx = std::clamp(x + band_shift, 0, W - 1);
      const int v = p.left[size_t(y) * size_t(W) + size_t(sx)] + small(rng);
      p.right[size_t(y) * size_t(W) + size_t(x)] = uint8_t(std::clamp(v, 0, 255));
    }
  }
  return p;
}

inline GrayPair middlebury_pair(const std::string& set) {
  const auto dir = middlebury_dir(set);
  const cv::Mat l = golden::camera_gray(golden::read_image((dir / "left.png").string(), "left"));
  const cv::Mat r = golden::camera_gray(golden::read_image((dir / "right.png").string(), "right"));
  GrayPair p;
  p.width = l.cols;
  p.height = l.rows;
  p.left.assign(l.datastart, l.dataend);
  p.right.assign(r.datastart, r.dataend);
  return p;
}

}  // namespace stereovp::testing
