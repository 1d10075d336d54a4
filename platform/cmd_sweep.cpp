// stereovp sweep SPEC --out DIR [--jobs N] [--backend local|slurm] [--resume] [--dry-run]
// (docs/sweeps.md): checks the whole spec first (bad input: one error line, exit 2, nothing run or
// written), then runs the points that have no result yet and collects DIR/results.csv.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

#include "cmd_sweep.h"
#include "commands.h"
#include "golden/errors.h"
#include "golden/output_files.h"

namespace stereovp::cli {

namespace {

namespace fs = std::filesystem;
using sweep::Point;
using sweep::Spec;

constexpr int kExitPointsFailed = 1;   // some points failed or have no result (results.csv says which)
constexpr int kExitInterrupted = 130;  // stopped by a signal; --resume continues

struct SweepOptions {
  std::string spec, out, backend = "local";
  unsigned jobs = 0;
  bool resume = false, dry_run = false;
  int task = -1;  // Slurm array task: run only this chunk, collect nothing
};

std::string points_csv(const Spec& spec, const std::vector<Point>& points) {
  std::string csv = "id,seed";
  for (const auto& k : spec.swept_keys()) csv += "," + k;
  csv += "\n";
  for (const Point& p : points) {
    csv += p.id + "," + std::to_string(p.seed);
    for (const auto& k : spec.swept_keys()) csv += "," + (p.settings[k].is_string() ? p.settings[k].get<std::string>() : p.settings[k].dump());
    csv += "\n";
  }
  return csv;
}

// DIR is new (or empty): lay it out. DIR holds a sweep: only with --resume, and only this spec.
void prepare_dir(const Spec& spec, const std::vector<Point>& points, const SweepOptions& o) {
  const fs::path out = o.out, spec_copy = out / "spec.json";
  if (fs::exists(spec_copy)) {
    if (!o.resume) throw InputError("'" + o.out + "' already holds a sweep (--resume continues it, or choose another --out)");
    const auto before = sweep::ojson::parse(sweep::read_text(spec_copy), nullptr, false);
    if (before != spec.document)
      throw InputError("--resume: spec '" + o.spec + "' differs from " + spec_copy.string() + ", which '" + o.out +
                       "' was started with");
    return;
  }
  if (o.task >= 0) throw InputError("--task: '" + o.out + "' holds no sweep");
  std::error_code ec;
  if (fs::exists(out) && !fs::is_empty(out, ec)) throw InputError("'" + o.out + "' exists and is not a sweep folder");
  // The layout appears whole or not at all; from then on DIR is the sweep's state (--resume), each
  // point's status written atomically when the point finishes.
  OutputSet layout(out, OutputSet::kFolderIsOwned);
  fs::create_directories(out / "points", ec);
  if (!fs::is_directory(out / "points")) throw InputError("cannot create output directory '" + o.out + "'");
  sweep::write_atomically(out / "points.csv", points_csv(spec, points));
  sweep::write_atomically(spec_copy, spec.document.dump(2) + "\n");  // last: it marks DIR as a sweep
  layout.commit();
}

std::string command_line(const Spec& spec, const Point& p, const fs::path& out) {
  std::string line = "stereovp";
  for (const auto& a : sweep::point_args(spec, p, sweep::point_dir(out, p)))
    line += " " + (a.find_first_of(" \"'{}") == std::string::npos ? a : "'" + a + "'");
  return line;
}

// Slurm task mode: the chunk of points of array task o.task that has no result yet.
int run_task(const Spec& spec, const std::vector<Point>& points, const SweepOptions& o) {
  const std::size_t chunk = sweep::points_per_task(spec, points.size());
  std::vector<Point> todo;
  for (std::size_t i = o.task * chunk; i < std::min(points.size(), (o.task + 1) * chunk); ++i)
    if (!sweep::point_done(o.out, points[i])) todo.push_back(points[i]);
  std::fprintf(stderr, "sweep task %d: %zu of %zu points to run\n", o.task, todo.size(), chunk);
  sweep::Progress progress(todo.size(), 0);
  const bool complete = sweep::run_local(spec, todo, o.out, o.jobs, progress);
  progress.finish();
  return complete ? 0 : kExitInterrupted;
}

bool on_path(const std::string& tool) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (std::size_t b = 0; b <= dirs.size();) {
    const std::size_t e = std::min(dirs.find(':', b), dirs.size());
    if (e > b && access((dirs.substr(b, e - b) + "/" + tool).c_str(), X_OK) == 0) return true;
    b = e + 1;
  }
  return false;
}

int run_sweep(SweepOptions o) {
  const Spec spec = sweep::load_spec(o.spec);
  const std::vector<Point> points = sweep::expand(spec);
  sweep::validate_points(spec, points);
  if (o.backend == "slurm" && !o.dry_run && o.task < 0 && !on_path("sbatch"))
    throw InputError("--backend slurm: sbatch is not on PATH (Slurm's client commands; --dry-run only writes the script)");
  // Local workers default to the cores; Slurm's throttle (%M) defaults to none.
  if (o.jobs == 0 && (o.backend == "local" || o.task >= 0)) o.jobs = std::max(1u, std::thread::hardware_concurrency());
  prepare_dir(spec, points, o);
  sweep::install_stop_handlers();
  if (o.task >= 0) return run_task(spec, points, o);

  std::vector<Point> todo;
  for (const Point& p : points)
    if (!sweep::point_done(o.out, p)) todo.push_back(p);
  const fs::path out = o.out;
  std::printf("sweep: %zu points, %zu to run (%s backend)\n", points.size(), todo.size(), o.backend.c_str());
  if (o.dry_run && o.backend == "local") {
    std::string lines;
    for (const Point& p : todo) lines += command_line(spec, p, out) + "\n";
    sweep::write_atomically(out / "commands.txt", lines);
    std::printf("dry run: the points' command lines are in %s\n", (out / "commands.txt").c_str());
    return 0;
  }
  sweep::Progress progress(points.size(), points.size() - todo.size());
  bool complete = true;
  if (o.backend == "slurm") {
    const fs::path script = sweep::write_sbatch_script(spec, points.size(), out, o.jobs);
    if (o.dry_run) {
      std::printf("dry run: wrote %s\n  submit: sbatch %s\n  collect: stereovp sweep %s --out %s --resume\n",
                  script.c_str(), script.c_str(), (fs::absolute(out) / "spec.json").c_str(), o.out.c_str());
      return 0;
    }
    if (!todo.empty()) complete = sweep::run_slurm(script, points, out, progress);
  } else {
    complete = sweep::run_local(spec, todo, out, o.jobs, progress);
  }
  progress.finish();
  const auto [done, failed] = sweep::write_results(spec, points, out);
  std::printf("sweep: %zu of %zu points have results (%zu failed) -> %s\n", done, points.size(), failed,
              (out / "results.csv").c_str());
  if (!complete) {
    std::fprintf(stderr, "stereovp: sweep interrupted: %zu points missing; --resume runs them\n", points.size() - done);
    return kExitInterrupted;
  }
  if (done < points.size())
    std::fprintf(stderr, "stereovp: sweep: %zu points have no result; --resume runs them\n", points.size() - done);
  return failed || done < points.size() ? kExitPointsFailed : 0;
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* sub = app.add_subcommand("sweep", "Design-space sweep of contention or run points (docs/sweeps.md)");
  sub->add_option("spec", o->spec, "sweep specification (JSON)")->required();
  sub->add_option("--out", o->out, "sweep folder: results.csv, points/<id>/")->required();
  sub->add_option("--jobs", o->jobs, "local: worker processes (default: all cores); slurm: array tasks at once");
  sub->add_option("--backend", o->backend, "local | slurm")->check(CLI::IsMember({"local", "slurm"}))->capture_default_str();
  sub->add_flag("--resume", o->resume, "continue the sweep in --out: run only the points without a result");
  sub->add_flag("--dry-run", o->dry_run, "check the spec and write the plan (slurm: the sbatch script); run nothing");
  sub->add_option("--task", o->task, "internal: Slurm array task (runs its chunk of points)")->group("");
  sub->callback([o] { command_status() = run_sweep(*o); });
}

}  // namespace stereovp::cli
