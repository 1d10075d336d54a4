// stereovp scene: write the built-in synthetic stereo pair with its ground truth.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "golden/output_files.h"
#include "golden/scene.h"

namespace stereovp::cli {

void add_scene_command(CLI::App& app) {
  struct Options {
    std::string out;
    golden::SceneParams scene;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("scene", "Write the built-in synthetic stereo scene (left, right, gt, masks)");
  cmd->add_option("--out", opt->out, "Output directory (created)")->required();
  cmd->add_option("--seed", opt->scene.seed, "Generator seed")->capture_default_str();
  cmd->add_option("--width", opt->scene.width, "Image width")->capture_default_str();
  cmd->add_option("--height", opt->scene.height, "Image height")->capture_default_str();
  cmd->add_option("--range", opt->scene.range, "Disparity range D (disparities 1..D-1)")->capture_default_str();
  cmd->footer("Example:\n  stereovp scene --out out/scene --seed 7 --width 320 --height 240 --range 32");
  cmd->callback([opt] {
    const golden::Scene s = golden::make_scene(opt->scene);
    OutputSet outputs(opt->out);  // the six files appear together, or none of them
    golden::write_scene(s, opt->out);
    outputs.commit();
    std::printf("scene %dx%d seed %llu: %d objects, disparities up to %d, gt_scale %d -> %s\n", s.params.width,
                s.params.height, static_cast<unsigned long long>(s.params.seed), s.objects, s.max_disparity,
                s.gt_scale, opt->out.c_str());
  });
}

}  // namespace stereovp::cli
