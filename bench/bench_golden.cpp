// Golden matcher speed on the built-in 640x480 scene, arch 1..5, beside OpenCV's StereoBM
// (numDisparities 64, blockSize 5), all single-threaded. Prints figures; asserts nothing.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "golden/camera_gray.h"
#include "golden/matcher.h"
#include "golden/scene.h"

using namespace stereovp;

namespace {

// Median wall time of one call, over at least `min_runs` runs and at least `min_seconds`.
double median_ms(const std::function<void()>& fn, int min_runs = 7, double min_seconds = 1.0) {
  fn();  // warm-up: caches, page faults, lazy initialisation
  std::vector<double> t;
  const auto start = std::chrono::steady_clock::now();
  while (int(t.size()) < min_runs ||
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < min_seconds) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(t.begin(), t.begin() + long(t.size() / 2), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main() {
  cv::setNumThreads(1);
  const golden::Scene scene = golden::make_scene({});
  const cv::Mat l = golden::camera_gray(scene.left), r = golden::camera_gray(scene.right);
  const int W = l.cols, H = l.rows;
  cv::Mat d(l.size(), CV_8UC1);
  std::printf("golden matcher, built-in scene %dx%d, kernel %s, one thread\n", W, H, golden::SadMatcher::kernel_name());
  std::printf("%-28s %10s %10s\n", "", "ms/frame", "MPDS");
  double arch5_mpds = 0;
  for (const auto& a : golden::kArchitectures) {
    const auto p = golden::params_for_arch(a.id);
    const double ms = median_ms([&] { golden::match(l.data, r.data, W, H, W, p, d.data, W); });
    const double mpds = double(W) * H * p.range / (ms * 1e-3) / 1e6;
    if (a.id == 5) arch5_mpds = mpds;
    std::printf("arch%d (%dx%d, D=%-3d)          %10.2f %10.0f\n", a.id, p.window, p.window, p.range, ms, mpds);
  }
  // The same arch 5 frame through every instruction-set variant of the kernel.
  for (const auto& k : golden::SadMatcher::available_kernels()) {
    golden::SadMatcher::select_kernel(k);
    const double ms = median_ms([&] { golden::match(l.data, r.data, W, H, W, golden::params_for_arch(5), d.data, W); });
    std::printf("arch5 with kernel %-10s   %10.2f %10.0f\n", k.c_str(), ms, double(W) * H * 64 / (ms * 1e-3) / 1e6);
  }
  auto bm = cv::StereoBM::create(64, 5);
  cv::Mat bm_out;
  const double bm_ms = median_ms([&] { bm->compute(l, r, bm_out); });
  const double bm_mpds = double(W) * H * 64 / (bm_ms * 1e-3) / 1e6;
  std::printf("cv::StereoBM (5x5, D=64)      %10.2f %10.0f\n", bm_ms, bm_mpds);
  std::printf("arch5 / StereoBM MPDS ratio: %.2f (goal >= 0.5)\n", arch5_mpds / bm_mpds);
  return 0;
}
