// stereovp run: the whole board on image files or the built-in scene.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "board.h"
#include "board_config.h"
#include "board_rtl.h"
#include "commands.h"
#include "config.h"
#include "firmware_loader.h"
#include "golden/errors.h"
#include "golden/image_io.h"
#include "golden/image_writer.h"
#include "golden/output_files.h"
#include "rtl_waveform.h"
#include "trace_options.h"

namespace stereovp::cli {

namespace {

// Exit status of a run that lost data (README.md, docs/stats.md).
constexpr int kExitDataLost = 4;  // as stereovp contention
// Exit status of a firmware run whose program failed: returned non-zero or did not return before
// firmware.time_limit_ms (takes precedence over 4).
constexpr int kExitFirmwareFailed = 5;

struct RunOptions {
  std::string config, left, right, out = "out";
  std::optional<int> arch, frames, threshold;
  std::optional<std::string> core, firmware;
  std::string board = "tlm";
  std::vector<std::string> sets;
  bool quiet = false;
  TraceCli trace;
};

// The options, each showing the configuration key it sets and that key's built-in default.
void add_run_options(CLI::App& cmd, RunOptions& o) {
  const nlohmann::json& d = platform::default_config();
  auto dflt = [&d](const char* section, const char* key) { return d[section][key].dump(); };
  cmd.add_option("--config", o.config,
                 "JSON configuration file (keys: docs/platform.md), e.g. the config.json of an earlier run");
  cmd.add_option("--left", o.left, "Left camera input: image, printf-pattern sequence, directory or video (input.left)")
      ->default_str("the built-in scene");
  cmd.add_option("--right", o.right, "Right camera input, same kinds (input.right)")->default_str("the built-in scene");
  cmd.add_option("--arch", o.arch, "Architecture 1..5 (pu.arch)")->default_str(dflt("pu", "arch"));
  cmd.add_option("--core", o.core, "Processing-unit core: rtl (Verilated) or model (golden) (pu.core)")
      ->type_name("{rtl,model}")
      ->default_str(d["pu"]["core"].get<std::string>());
  cmd.add_option("--frames", o.frames, "Processing-unit frames to run (frames)")->default_str(d["frames"].dump());
  cmd.add_option("--threshold", o.threshold, "Similarity threshold T (pu.threshold; with firmware: SW[7:0])")
      ->default_str(dflt("pu", "threshold"));
  std::string builtins;
  for (const auto& n : platform::firmware_programs()) builtins += (builtins.empty() ? "" : ",") + n;
  cmd.add_option("--firmware", o.firmware,
                 "Run a firmware on the board: a built-in program by name, or a firmware shared object built "
                 "against the SDK by path (firmware.program)")
      ->type_name("{" + builtins + "}|PATH.so")
      ->default_str("none");
  cmd.add_option("--board", o.board,
                 "The board: tlm (the SystemC/TLM models) or rtl (the Verilated de2_70_top on pin-level "
                 "cameras and SSRAM, docs/board.md)")
      ->check(CLI::IsMember({"tlm", "rtl"}))
      ->capture_default_str();
  cmd.add_option("--out", o.out, "Output directory (created)")->capture_default_str();
  cmd.add_option("--set", o.sets, "Configuration override key=value (repeatable; keys: docs/platform.md)")
      ->type_name("KEY=VALUE");
  cmd.add_flag("--quiet", o.quiet, "No summary on stdout");
  add_trace_options(cmd, o.trace);
  add_waveform_options(cmd, o.trace.vcd_rtl);
  cmd.footer(
      "Example:\n"
      "  stereovp run --arch 5 --core rtl --frames 2 --out out/run --set clocks.sram_mhz=40\n"
      "  stereovp run --config out/run/config.json --out out/again   # the same run again");
}

// disparity_NNNN.png of each frame, encoded on the writer's thread.
std::string disparity_path(const std::filesystem::path& out, size_t n) {
  char name[64];
  std::snprintf(name, sizeof name, "disparity_%04zu.png", n);
  return (out / name).string();
}

void submit_disparity(const std::filesystem::path& out, std::vector<cv::Mat>& frames, golden::ImageWriter& w) {
  for (size_t n = 0; n < frames.size(); ++n) w.submit(disparity_path(out, n), std::move(frames[n]));
}

void print_summary(const nlohmann::json& s, bool data_lost, const std::string& out) {
  std::printf("stereovp run: arch %d (%s core), %dx%d, %llu PU frames in %.1f ms simulated, %.2f s wall\n",
              s["pu"]["arch"].get<int>(), s["pu"]["core"].get<std::string>().c_str(),
              s["image"]["width"].get<int>(), s["image"]["height"].get<int>(),
              static_cast<unsigned long long>(s["pu"]["frames"].get<uint64_t>()), s["simulated_s"].get<double>() * 1e3,
              s["wall_s"].get<double>());
  std::printf("  PU %.2f fps simulated, %.1f MPDS; cameras %.2f fps, captured %llu/%llu left, %llu/%llu right\n",
              s["pu"]["simulated_fps"].get<double>(), s["pu"]["simulated_mpds"].get<double>(),
              s["cameras"]["left"]["fps"].get<double>(),
              static_cast<unsigned long long>(s["cameras"]["left"]["frames_captured"].get<uint64_t>()),
              static_cast<unsigned long long>(s["cameras"]["left"]["frames_started"].get<uint64_t>()),
              static_cast<unsigned long long>(s["cameras"]["right"]["frames_captured"].get<uint64_t>()),
              static_cast<unsigned long long>(s["cameras"]["right"]["frames_started"].get<uint64_t>()));
  std::printf("  %s -> %s\n", data_lost ? "DATA LOST" : "no data lost", out.c_str());
}

// The RTL board (platform/board_rtl.h) reports what its pins and counters show.
void print_rtl_summary(const nlohmann::json& s, bool data_lost, const std::string& out) {
  std::printf("stereovp run --board rtl: arch %d, %dx%d, %zu disparity frames in %.1f ms simulated, %.2f s wall\n",
              s["pu"]["arch"].get<int>(), s["image"]["width"].get<int>(), s["image"]["height"].get<int>(),
              s["pu"]["disparity_frames_read_back"].get<size_t>(), s["simulated_s"].get<double>() * 1e3,
              s["wall_s"].get<double>());
  std::printf("  %s -> %s\n", data_lost ? "DATA LOST" : "no data lost", out.c_str());
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Simulate the whole board (cameras, memory controller, PU, VGA)");
  add_run_options(*cmd, *o);
  cmd->callback([o] {
    // The typed options come last: --arch 3 wins over --set pu.arch=2.
    std::vector<platform::TypedOverride> typed;
    auto put = [&](const std::string& key, const nlohmann::json& v) {
      typed.push_back({key, v, "--" + key.substr(key.find('.') + 1)});
    };
    if (!o->left.empty()) put("input.left", o->left);
    if (!o->right.empty()) put("input.right", o->right);
    if (o->arch) put("pu.arch", *o->arch);
    if (o->core) put("pu.core", *o->core);
    if (o->frames) put("frames", *o->frames);
    if (o->threshold) put("pu.threshold", *o->threshold);
    if (o->firmware) put("firmware.program", *o->firmware);
    nlohmann::json cfg = platform::resolve_config(o->config, o->sets, typed);
    // A firmware shared object is loaded (and refused) before anything is written; config.json
    // records its absolute path, so the run can be repeated from another directory.
    const std::string program = cfg["firmware"]["program"];
    if (!program.empty()) {
      platform::find_firmware(program);
      if (platform::is_firmware_path(program))
        cfg["firmware"]["program"] = std::filesystem::absolute(program).lexically_normal().string();
    }
    platform::BoardConfig board_cfg = platform::board_config(cfg);
    const platform::TraceRequest trace = trace_request(o->trace, {{"command", "run"}, {"configuration", cfg}});
    board_cfg.waveform = resolve_waveform(o->trace.vcd_rtl, board_cfg, trace.options.window);
    if (o->board == "rtl") {  // refused before anything is written
      platform::check_board_rtl(board_cfg);
      if (trace.enabled() || !board_cfg.waveform.rtl_path.empty())
        throw InputError("--board rtl writes no trace or waveform yet (--trace, --vcd, --vcd-rtl are for --board tlm)");
    }

    namespace fs = std::filesystem;
    // What the board finds only once it is built (an image source that cannot be read, a sensor
    // limit, a screenshot that cannot be written, a bad later frame of a sequence) is bad input
    // too: every file is staged until the run completes, so a failed run leaves none of its files
    // and no folder it created (an existing folder keeps what it held).
    OutputSet outputs(o->out);
    golden::check_writable((fs::path(o->out) / "config.json").string());
    write_text_file(fs::path(o->out) / "config.json", cfg.dump(2) + "\n");

    // The PNGs (VGA screenshots during the run, disparity maps after it) are encoded on a second
    // thread; all are on disk, or the first write error thrown, before stats.json is written.
    golden::ImageWriter png_writer;
    const golden::ScopedImageWriter install(png_writer);
    OutputFile vcd_rtl(board_cfg.waveform.rtl_path);
    board_cfg.waveform.rtl_path = vcd_rtl.temp();
    const bool rtl = o->board == "rtl";
    // Each disparity map goes to the writer as soon as it is read back (a long run keeps none).
    const auto write_disparity = [&](std::size_t n, cv::Mat frame) {
      png_writer.submit(disparity_path(o->out, n), std::move(frame));
    };
    const std::string vga_pngs = (fs::path(o->out) / "vga_%04d.png").string();
    platform::BoardResult r = rtl ? platform::run_board_rtl(board_cfg, vga_pngs, /*progress=*/!o->quiet)
                                  : platform::run_board(board_cfg, vga_pngs, /*progress=*/true, trace, write_disparity);
    vcd_rtl.done();
    submit_disparity(o->out, r.disparity, png_writer);  // the RTL board's maps (the TLM board's went to the sink)
    png_writer.flush();
    write_text_file(fs::path(o->out) / "stats.json", r.stats.dump(2) + "\n");
    outputs.commit();
    if (!o->quiet) (rtl ? print_rtl_summary : print_summary)(r.stats, r.data_lost, o->out);
    for (const auto& l : r.losses) std::fprintf(stderr, "stereovp: lost: %s\n", l.c_str());
    if (r.data_lost) command_status() = kExitDataLost;
    if (r.firmware_failed) {
      std::fprintf(stderr, "stereovp: error: %s\n", r.firmware_message.c_str());
      command_status() = kExitFirmwareFailed;
    }
  });
}

}  // namespace stereovp::cli
