// stereovp match: one stereo pair through the disparity core, outside the platform.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "golden/arch.h"
#include "golden/camera_gray.h"
#include "golden/errors.h"
#include "golden/evaluator.h"
#include "golden/image_io.h"
#include "golden/matcher.h"
#include "golden/output_files.h"
#include "pu/pu_rtl_direct.h"

namespace stereovp::cli {

namespace {

struct MatchOptions {
  std::string left, right, out, display, gt, mask_dir;
  std::optional<int> arch, window, range;
  int threshold = 10;
  std::optional<double> gt_scale;
  double bad_threshold = 1.0;
  bool json = false;
  std::string impl = "golden";          // golden | rtl (the Verilated PU, issue 3)
  std::optional<uint64_t> stall_seed;   // rtl only: random empty/full stalls
  std::string vcd_rtl;                  // rtl only: the core's internal signals (VerilatedVcdC)
};

golden::MatchParams resolve_params(const MatchOptions& o, std::string& label) {
  golden::MatchParams p;
  if (o.arch) {
    if (o.window || o.range) throw InputError("give either --arch or --window/--range, not both");
    p = golden::params_for_arch(*o.arch, o.threshold);
    label = golden::describe(golden::arch_spec(*o.arch));
  } else {
    if (!o.window || !o.range) throw InputError("give --arch N, or both --window and --range");
    p = golden::MatchParams{*o.window, *o.range, o.threshold};
    label = std::to_string(p.window) + "x" + std::to_string(p.window) + ", D=" + std::to_string(p.range);
  }
  golden::validate(p);
  return p;
}

// Raw d scaled to 0..255 so the range is visible: d * 255 / (D - 1).
cv::Mat display_image(const cv::Mat& disparity, int range) {
  cv::Mat view;
  disparity.convertTo(view, CV_8U, range > 1 ? 255.0 / double(range - 1) : 1.0);
  return view;
}

// gt_scale from the meta.txt beside a ground truth (Middlebury sets here and `stereovp scene`
// write one); nothing when there is no such file or the file has no numeric gt_scale line.
std::optional<double> scale_from_meta(const std::string& gt_path) {
  const std::filesystem::path meta = std::filesystem::path(gt_path).parent_path() / "meta.txt";
  std::ifstream f(meta);
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("gt_scale=", 0) != 0) continue;
    try {
      size_t used = 0;
      const double v = std::stod(line.substr(9), &used);
      if (used == line.size() - 9) return v;
    } catch (const std::exception&) {
    }
    return std::nullopt;  // e.g. "float (gt.pfm ...)"
  }
  return std::nullopt;
}

void print_evaluation(const golden::Evaluation& e, bool json) {
  if (json) {
    nlohmann::json j;
    j["threshold"] = e.threshold;
    for (const auto& r : e.regions)
      j["regions"][r.region] = {{"bad_percent", r.percent()}, {"bad", r.bad}, {"total", r.total}};
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("bad pixels (|d - gt| > %g):", e.threshold);
  for (const auto& r : e.regions) std::printf("  %s %.2f %%", r.region.c_str(), r.percent());
  std::printf("\n");
}

}  // namespace

void add_match_command(CLI::App& app) {
  auto o = std::make_shared<MatchOptions>();
  CLI::App* cmd = app.add_subcommand("match", "Compute a disparity map with the golden matcher");
  cmd->add_option("--left", o->left, "Left (reference) image")->required();
  cmd->add_option("--right", o->right, "Right image")->required();
  cmd->add_option("--arch", o->arch, "Architecture 1..5 (sets window and range)")->default_str("none: give --arch or --window and --range");
  cmd->add_option("--window", o->window, "Window size w (odd)")->default_str("from --arch");
  cmd->add_option("--range", o->range, "Disparity range D (1..128)")->default_str("from --arch");
  cmd->add_option("--threshold", o->threshold, "Similarity threshold T (0..255)")->capture_default_str();
  cmd->add_option("--out", o->out, "Raw disparity PNG (value = d)")->required();
  cmd->add_option("--display", o->display, "Display PNG, d scaled to 0..255");
  cmd->add_option("--gt", o->gt, "Ground truth (PNG: d * scale; PFM: pixels) to evaluate against");
  cmd->add_option("--gt-scale", o->gt_scale, "Ground-truth scale s of a PNG ground truth (default: gt_scale in meta.txt beside it)");
  cmd->add_option("--mask-dir", o->mask_dir, "Directory with nonocc.png / all.png / disc.png");
  cmd->add_option("--bad-threshold", o->bad_threshold, "Bad-pixel threshold t in pixels")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print the evaluation as JSON");
  cmd->add_option("--impl", o->impl, "Disparity core: golden (C++ matcher) or rtl (Verilated PU, needs --arch)")
      ->check(CLI::IsMember({"golden", "rtl"}))
      ->capture_default_str();
  cmd->add_option("--stall-seed", o->stall_seed, "With --impl rtl: inject random input-empty/output-full stalls")
      ->default_str("no stalls");
  cmd->add_option("--vcd-rtl", o->vcd_rtl, "With --impl rtl: the Verilated core's internal signals as a VCD")
      ->type_name("FILE.vcd");
  cmd->footer("Example:\n  stereovp match --left left.png --right right.png --arch 5 --out disp.png --display view.png "
              "--gt gt.png --mask-dir .");
  cmd->callback([o] {
    std::string label;
    const golden::MatchParams params = resolve_params(*o, label);
    if (o->gt.empty() && (o->gt_scale || !o->mask_dir.empty()))
      throw InputError("--gt-scale and --mask-dir need --gt");
    // Everything that can fail on input is checked before any output is written.
    const cv::Mat left = golden::camera_gray(golden::read_image(o->left, "left"));
    const cv::Mat right = golden::camera_gray(golden::read_image(o->right, "right"));
    if (left.size() != right.size())
      throw InputError("left image is " + std::to_string(left.cols) + "x" + std::to_string(left.rows) +
                       ", right image " + std::to_string(right.cols) + "x" + std::to_string(right.rows));
    if (left.cols < params.window || left.rows < params.window)
      throw InputError("image " + std::to_string(left.cols) + "x" + std::to_string(left.rows) +
                       " is smaller than the " + std::to_string(params.window) + "x" + std::to_string(params.window) +
                       " window");
    if (o->impl == "rtl") {
      if (!o->arch) throw InputError("--impl rtl needs --arch N (the RTL implements the five architectures)");
      if (left.cols > pu::kPuMaxWidth)
        throw InputError("image width " + std::to_string(left.cols) + " exceeds the RTL's MAX_WIDTH " +
                         std::to_string(pu::kPuMaxWidth));
      if (left.rows > 65535) throw InputError("image height " + std::to_string(left.rows) + " exceeds 65535");
    } else if (o->stall_seed || !o->vcd_rtl.empty()) {
      throw InputError(std::string(o->stall_seed ? "--stall-seed" : "--vcd-rtl") + " needs --impl rtl");
    }
    std::optional<golden::GroundTruth> gt;
    std::optional<golden::Masks> masks;
    if (!o->gt.empty()) {
      const bool is_pfm = std::filesystem::path(o->gt).extension() == ".pfm";
      gt = golden::load_ground_truth(o->gt, o->gt_scale || is_pfm ? o->gt_scale : scale_from_meta(o->gt));
      if (gt->values.size() != left.size())
        throw InputError("ground truth '" + o->gt + "' is " + std::to_string(gt->values.cols) + "x" +
                         std::to_string(gt->values.rows) + ", the images " + std::to_string(left.cols) + "x" +
                         std::to_string(left.rows));
      masks = o->mask_dir.empty() ? golden::default_masks(*gt) : golden::load_masks(o->mask_dir, left.size());
    }
    golden::check_image_writable(o->out);
    if (!o->display.empty()) golden::check_image_writable(o->display);
    if (!o->vcd_rtl.empty()) golden::check_writable(o->vcd_rtl);

    // The disparity PNG, the display PNG and the waveform appear together when the match completes.
    OutputSet outputs;
    OutputFile vcd_rtl(o->vcd_rtl);
    cv::Mat disparity(left.size(), CV_8UC1);
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<pu::RtlFrameResult> rtl;
    if (o->impl == "rtl") {
      rtl = pu::run_frame(*o->arch, left, right, params.threshold, o->stall_seed, vcd_rtl.temp());
      disparity = rtl->disparity;
    } else {
      golden::match(left.data, right.data, left.cols, left.rows, static_cast<std::ptrdiff_t>(left.step), params,
                    disparity.data, static_cast<std::ptrdiff_t>(disparity.step));
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

    golden::write_image(o->out, disparity);
    if (!o->display.empty()) golden::write_image(o->display, display_image(disparity, params.range));
    vcd_rtl.done();
    outputs.commit();
    if (!o->json)
      std::printf("matched %dx%d, %s, T=%d: %s %.2f ms -> %s\n", left.cols, left.rows, label.c_str(),
                  params.threshold, o->impl.c_str(), ms, o->out.c_str());
    if (rtl && !o->json)
      std::printf("rtl: cycles %llu, stall cycles %llu\n", static_cast<unsigned long long>(rtl->cycles),
                  static_cast<unsigned long long>(rtl->stall_cycles));
    if (gt) print_evaluation(golden::evaluate(disparity, *gt, *masks, o->bad_threshold), o->json);
  });
}

}  // namespace stereovp::cli
