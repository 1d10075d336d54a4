#pragma once
// stereovp sweep (docs/sweeps.md): a declared design-space sweep -- grid x random points of
// configuration keys -- each point one child `stereovp contention|run` process with its own folder,
// run on local worker processes or as a Slurm job array, collected into DIR/results.csv.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace stereovp::sweep {

using ojson = nlohmann::ordered_json;  // specs keep the author's key order (columns, grid order)

struct Distribution {
  enum Kind { kUniform, kInteger, kChoice } kind = kUniform;
  double lo = 0, hi = 0, step = 0;  // kUniform: [lo, hi), rounded to step when step > 0
  ojson choices;                    // kChoice
};

struct SlurmOptions {
  unsigned points_per_task = 0;  // 0: ceil(points / 100)
  unsigned cpus_per_task = 1, mem_mb = 1024, time_min = 60;
  std::string partition;
  std::vector<std::string> sbatch_args;  // further #SBATCH lines, e.g. "--account=eda"
};

struct Spec {
  std::string command;  // "contention" or "run"
  std::vector<std::pair<std::string, ojson>> base;
  std::vector<std::pair<std::string, std::vector<ojson>>> grid;
  std::vector<std::pair<std::string, Distribution>> random;
  unsigned random_count = 0;
  std::uint64_t random_seed = 1;
  bool find_min_clock = false;
  std::vector<std::string> metrics;
  std::vector<std::string> seed_keys;  // run: keys set to each point's seed (e.g. camera.noise_seed)
  ojson plots = ojson::array();
  SlurmOptions slurm;
  ojson document;  // the spec as read, canonical form (DIR/spec.json; --resume compares it)

  std::vector<std::string> swept_keys() const;  // grid keys, then random keys
};

struct Point {
  std::size_t index = 0;
  std::string id;        // "p00042": zero-padded index
  std::uint64_t seed = 0;
  ojson settings = ojson::object();  // swept key -> value
};

// cmd_sweep_spec.cpp. InputError naming the spec entry at fault.
Spec load_spec(const std::string& path);
std::vector<Point> expand(const Spec& spec);
// Every point's configuration through the child command's own checks; nothing is run.
void validate_points(const Spec& spec, const std::vector<Point>& points);
// The child's arguments after the binary; `dir` is the point's folder.
std::vector<std::string> point_args(const Spec& spec, const Point& p, const std::filesystem::path& dir);
// The point's full configuration (contention: every contention key with its value; run: the
// swept and base keys), nested as config.json is.
nlohmann::json point_config(const Spec& spec, const Point& p);

// cmd_sweep_metrics.cpp: the metric paths each command's output has.
void check_metric(const std::string& command, const std::string& path, bool find_min_clock);
bool metric_known(const std::string& command, const std::string& path);
std::vector<std::string> metric_patterns(const std::string& command);
// A metric's value in an output document (null when absent).
nlohmann::json metric_value(const nlohmann::json& doc, const std::string& path);

// cmd_sweep_results.cpp
struct PointStatus {
  int exit_status = 0;   // the child's, or 128 + signal
  bool failed = false;   // not 0 and not 4 (data lost is a measured outcome)
  std::string error;     // first stereovp: line of its stderr (non-zero status)
  double wall_s = 0;
};
std::filesystem::path point_dir(const std::filesystem::path& out, const Point& p);
bool point_done(const std::filesystem::path& out, const Point& p);
void write_status(const std::filesystem::path& out, const Point& p, const PointStatus& s);
void write_atomically(const std::filesystem::path& path, const std::string& text);
std::string read_text(const std::filesystem::path& path);
// DIR/results.csv from the points' folders; returns (points with a result, of which failed).
std::pair<std::size_t, std::size_t> write_results(const Spec& spec, const std::vector<Point>& points,
                                                  const std::filesystem::path& out);

// cmd_sweep_local.cpp
class Progress {
 public:
  Progress(std::size_t total, std::size_t already_done);
  void point_finished(bool failed);
  void set_done(std::size_t done, std::size_t failed);  // polled counts (Slurm)
  void finish();
 private:
  void draw(bool force);
  std::size_t total_, base_, done_ = 0, failed_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool tty_;
  int last_decile_ = -1;
  std::size_t last_printed_ = static_cast<std::size_t>(-1);
};
std::string self_exe();
// Signals that end a sweep (SIGINT, SIGTERM, SIGHUP) set a flag instead of killing it.
void install_stop_handlers();
bool stop_requested();
// A bounded pool of child processes: start(i) starts job i (0 .. count-1) and returns its pid,
// done(i, wait status) is told when it ended, at most `jobs` run at once. False when interrupted
// (the running children get SIGTERM; done() is still told, with stop_requested() set).
bool run_pool(std::size_t count, unsigned jobs, const std::function<int(std::size_t)>& start,
              const std::function<void(std::size_t, int)>& done);
// Runs `todo` on `jobs` worker processes; false when interrupted (finished points are recorded,
// running ones are stopped and stay missing).
bool run_local(const Spec& spec, const std::vector<Point>& todo, const std::filesystem::path& out, unsigned jobs,
               Progress& progress);
// posix_spawnp of argv (PATH searched) with stdout/stderr to files; returns the pid.
int spawn(const std::vector<std::string>& argv, const std::filesystem::path& out_file,
          const std::filesystem::path& err_file);

// cmd_sweep_slurm.cpp
unsigned points_per_task(const Spec& spec, std::size_t points);
std::filesystem::path write_sbatch_script(const Spec& spec, std::size_t points, const std::filesystem::path& out,
                                          unsigned max_running);
// Submits with `sbatch --wait`, draws progress from the points' status files; false if interrupted
// (the job is cancelled).
bool run_slurm(const std::filesystem::path& script, const std::vector<Point>& points,
               const std::filesystem::path& out, Progress& progress);

}  // namespace stereovp::sweep
