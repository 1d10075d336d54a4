// Verilated PU figures (issue 3 §6): per architecture, the cycles of one 640x480 frame (built-in
// scene, camera gray, no stalls), the implied rate at the platform's 10 MHz core clock (fps and
// MPDS = W*H*D*f/cycles), and the simulation speed of the Verilated model, single thread
// (clock cycles per wall-clock second, best of a few frames). Prints figures; asserts nothing.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "golden/arch.h"
#include "golden/camera_gray.h"
#include "golden/matcher.h"
#include "golden/scene.h"
#include "pu/pu_rtl_direct.h"

using namespace stereovp;

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const double f_clk = 10e6;
  const golden::Scene scene = golden::make_scene({});
  const cv::Mat l = golden::camera_gray(scene.left), r = golden::camera_gray(scene.right);
  const int w = l.cols, h = l.rows;
  std::printf("Verilated PU, %dx%d built-in scene, T = 10, %d frame(s) per arch, single thread\n", w, h, frames);
  std::printf("(Mcyc/s: per wall-clock second; Mcyc/cpu-s: per second of this process' CPU time, which is\n"
              " the better figure on a loaded machine)\n");
  std::printf("%-5s %-18s %8s %8s %8s %9s %8s %11s %8s %s\n", "arch", "config", "cycles", "latency", "fps@10M",
              "MPDS@10M", "Mcyc/s", "Mcyc/cpu-s", "s/frame", "vs golden");
  for (int arch = 1; arch <= 5; ++arch) {
    const auto& spec = golden::arch_spec(arch);
    double best = 1e30, best_cpu = 1e30;
    pu::RtlFrameResult res;
    for (int i = 0; i < frames; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      res = pu::run_frame(arch, l, r, 10);
      best_cpu = std::min(best_cpu, double(std::clock() - c0) / CLOCKS_PER_SEC);
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    cv::Mat want(h, w, CV_8UC1);
    golden::match(l.ptr<uint8_t>(), r.ptr<uint8_t>(), w, h, std::ptrdiff_t(l.step),
                  golden::params_for_arch(arch, 10), want.ptr<uint8_t>(), std::ptrdiff_t(want.step));
    const bool same = cv::countNonZero(res.disparity != want) == 0;
    const double cyc = double(res.cycles);
    const double fps = f_clk / cyc;
    const double mpds = double(w) * h * spec.range * f_clk / cyc / 1e6;
    const std::string cfg = std::to_string(spec.window) + "x" + std::to_string(spec.window) + "/" +
                            std::to_string(spec.range) + (spec.data_reuse ? " reuse" : "") +
                            (spec.primary_line_buffer == golden::LineBuffer::Registers ? " REG" : " MEM");
    std::printf("%-5d %-18s %8llu %8d %8.2f %9.1f %8.3f %11.3f %8.3f %s\n", arch, cfg.c_str(),
                static_cast<unsigned long long>(res.cycles), pu::pu_latency(arch, w), fps, mpds, cyc / best / 1e6,
                cyc / best_cpu / 1e6, best, same ? "bit-exact" : "MISMATCH");
  }
  return 0;
}
