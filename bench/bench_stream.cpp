// The pixel-streaming matcher (the PU model core's datapath) on the built-in 640x480 scene:
// wall time per frame for each architecture and kernel, pushed in runs of `batch` pixels as the
// PU driver's run-ahead does (default 64; 1 = one call per pixel). Prints figures; asserts
// nothing. Under callgrind (`valgrind --tool=callgrind bench_stream 5 64 1`) the instruction
// count per pixel is the load-independent figure.
// Usage: bench_stream [ARCH (0 = all) [BATCH [FRAMES [KERNEL]]]]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "golden/camera_gray.h"
#include "golden/matcher.h"
#include "golden/pixel_stream_matcher.h"
#include "golden/scene.h"

using namespace stereovp;

int main(int argc, char** argv) {
  const int only = argc > 1 ? std::atoi(argv[1]) : 0;
  const size_t batch = argc > 2 ? size_t(std::max(1, std::atoi(argv[2]))) : 64;
  const int frames = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
  const golden::Scene scene = golden::make_scene({});
  const cv::Mat l = golden::camera_gray(scene.left), r = golden::camera_gray(scene.right);
  const size_t n = size_t(l.cols) * size_t(l.rows);
  std::printf("pixel-streaming matcher, built-in scene %dx%d, runs of %zu pixels, %d frames\n", l.cols, l.rows, batch,
              frames);
  for (const auto& k : golden::SadMatcher::available_kernels()) {
    if (argc > 4 && k != argv[4]) continue;
    golden::SadMatcher::select_kernel(k);
    for (const auto& a : golden::kArchitectures) {
      if (only && a.id != only) continue;
      golden::PixelStreamMatcher m(l.cols, l.rows, golden::params_for_arch(a.id));
      const auto t0 = std::chrono::steady_clock::now();
      for (int f = 0; f < frames; ++f) {
        m.reset();
        for (size_t i = 0; i < n; i += batch) m.push(l.data + i, r.data + i, std::min(batch, n - i));
      }
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / frames;
      std::printf("arch%d kernel %-8s %8.2f ms/frame\n", a.id, m.kernel_name(), ms);
    }
  }
  return 0;
}
