// The Slurm backend: one job-array task per chunk of points, each task the same binary running
// `stereovp sweep DIR/spec.json --out DIR --resume --task I` (the local backend on its chunk);
// submitted with `sbatch --wait`, progress from the points' status files, results collected as
// for a local sweep. No scheduler of our own: Slurm places, throttles and restarts the tasks.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>
#include <sstream>
#include <thread>

#include "cmd_sweep.h"
#include "golden/errors.h"

namespace stereovp::sweep {

namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int wait_child(pid_t pid, bool block) {
  int raw = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &raw, block ? 0 : WNOHANG);
    if (r == pid) return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    if (r == 0) return -1;  // still running
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  }
}

// The job id `sbatch --parsable` printed ("123" or "123;cluster"), empty before it has.
std::string job_id(const fs::path& sbatch_out) {
  std::string text = read_text(sbatch_out);
  const auto end = text.find_first_of(";\n");
  return end == std::string::npos ? std::string() : text.substr(0, end);
}

}  // namespace

unsigned points_per_task(const Spec& spec, std::size_t points) {
  if (spec.slurm.points_per_task) return spec.slurm.points_per_task;
  return static_cast<unsigned>(std::max<std::size_t>(1, (points + 99) / 100));
}

fs::path write_sbatch_script(const Spec& spec, std::size_t points, const fs::path& out, unsigned max_running) {
  const SlurmOptions& o = spec.slurm;
  const unsigned chunk = points_per_task(spec, points);
  const std::size_t tasks = (points + chunk - 1) / chunk;
  const fs::path dir = fs::absolute(out), slurm_dir = dir / "slurm";
  fs::create_directories(slurm_dir);
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# stereovp sweep as a Slurm job array (docs/sweeps.md): " << points << " points, " << chunk
    << " per task. Submit with `sbatch " << (slurm_dir / "sweep.sbatch").string() << "`, then collect with\n"
    << "# `stereovp sweep " << (dir / "spec.json").string() << " --out " << dir.string() << " --resume`.\n"
    << "#SBATCH --job-name=stereovp-sweep\n"
    << "#SBATCH --array=0-" << tasks - 1 << "%" << std::max<std::size_t>(1, max_running ? max_running : tasks) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n"
    << "#SBATCH --mem=" << o.mem_mb << "M\n"
    << "#SBATCH --time=" << o.time_min << "\n"
    << "#SBATCH --chdir=" << fs::current_path().string() << "\n"
    << "#SBATCH --output=" << (slurm_dir / "task_%A_%a.log").string() << "\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  for (const auto& a : o.sbatch_args) s << "#SBATCH " << a << "\n";
  s << "set -eu\n"
    << "exec " << shell_quote(self_exe()) << " sweep " << shell_quote((dir / "spec.json").string()) << " --out "
    << shell_quote(dir.string()) << " --resume --jobs " << o.cpus_per_task << " --task \"$SLURM_ARRAY_TASK_ID\"\n";
  const fs::path script = slurm_dir / "sweep.sbatch";
  write_atomically(script, s.str());
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  return script;
}

bool run_slurm(const fs::path& script, const std::vector<Point>& points, const fs::path& out, Progress& progress) {
  const fs::path sout = script.parent_path() / "sbatch.out", serr = script.parent_path() / "sbatch.err";
  const pid_t pid = spawn({"sbatch", "--parsable", "--wait", script.string()}, sout, serr);
  std::set<std::size_t> seen;
  std::size_t failed = 0;
  bool cancelled = false;
  int status = -1;
  for (;;) {
    status = wait_child(pid, false);
    for (const Point& p : points) {  // new status files since the last look
      if (seen.count(p.index) || !point_done(out, p)) continue;
      seen.insert(p.index);
      const auto j = nlohmann::json::parse(read_text(point_dir(out, p) / "status.json"), nullptr, false);
      failed += j.is_object() && j.value("failed", false) ? 1 : 0;
    }
    progress.set_done(seen.size(), failed);
    if (status >= 0) break;
    if (stop_requested() && !cancelled && !job_id(sout).empty()) {
      const pid_t c = spawn({"scancel", job_id(sout)}, script.parent_path() / "scancel.out",
                            script.parent_path() / "scancel.err");
      wait_child(c, true);
      cancelled = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  if (status != 0 && !cancelled) {
    std::string err = read_text(serr);
    if (const auto nl = err.find('\n'); nl != std::string::npos) err.resize(nl);
    std::fprintf(stderr, "stereovp: sweep: sbatch exited with %d%s%s (task logs: %s)\n", status, err.empty() ? "" : ": ",
                 err.c_str(), (script.parent_path() / "task_*.log").c_str());
  }
  return !cancelled;
}

}  // namespace stereovp::sweep
