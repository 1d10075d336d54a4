// stereovp faults --campaign N --seed S --out DIR [--jobs J] [--firmware NAME] [--set k=v]...
// (docs/faults.md): checks everything first (bad input: one error line, exit 2, nothing written),
// runs the fault-free board, then N runs with one random fault each on J worker processes
// (children `stereovp run`), classifies each and writes DIR/campaign.csv, DIR/summary.csv and the
// table on stdout.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <thread>

#include "board_config.h"
#include "cmd_faults.h"
#include "cmd_sweep.h"
#include "commands.h"
#include "config.h"
#include "firmware_loader.h"
#include "golden/errors.h"
#include "golden/output_files.h"

namespace stereovp::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using campaign::Class;

constexpr int kExitRunsFailed = 1;     // a run crashed or failed to start (campaign.csv says which)
constexpr int kExitInterrupted = 130;  // stopped by a signal

struct FaultsOptions {
  unsigned campaign = 0, jobs = 0;
  uint64_t seed = 1;
  std::string out, firmware, types;
  std::vector<std::string> sets;
};

struct Job {
  std::string id;
  fs::path dir;
  std::vector<std::string> argv;
  int status = -1;  // the child's exit status, 128 + signal
};

// Runs the jobs on `workers` child processes (the sweep's pool); false when interrupted.
bool run_jobs(std::vector<Job>& jobs, unsigned workers, sweep::Progress* progress) {
  auto start = [&](size_t i) {
    Job& j = jobs[i];
    fs::remove_all(j.dir);
    fs::create_directories(j.dir);
    return sweep::spawn(j.argv, j.dir / "stdout.txt", j.dir / "stderr.txt");
  };
  auto done = [&](size_t i, int raw) {
    jobs[i].status = WIFSIGNALED(raw) ? 128 + WTERMSIG(raw) : WEXITSTATUS(raw);
    if (progress) progress->point_finished(false);
  };
  return sweep::run_pool(jobs.size(), workers, start, done);
}

std::vector<std::string> run_argv(const FaultsOptions& o, const fs::path& dir) {
  std::vector<std::string> a = {sweep::self_exe(), "run", "--quiet", "--out", dir.string()};
  if (!o.firmware.empty()) a.insert(a.end(), {"--firmware", o.firmware});
  for (const auto& s : o.sets) a.insert(a.end(), {"--set", s});
  return a;
}

// Whether the user's --set chose the controller engine (then a FIFO fault on batch is refused, exit 2).
bool sets_engine(const FaultsOptions& o) {
  return std::any_of(o.sets.begin(), o.sets.end(), [](const std::string& s) { return s.rfind("memory.engine=", 0) == 0; });
}

// --types, default every type the run can take (I2C faults need a firmware run).
std::vector<faults::Type> chosen_types(const std::string& list, bool firmware) {
  std::vector<faults::Type> v;
  const auto& names = faults::type_names();
  if (list.empty()) {
    for (size_t t = 0; t < names.size(); ++t)
      if (firmware || !faults::is_i2c(faults::Type(t))) v.push_back(faults::Type(t));
    return v;
  }
  size_t pos = 0;
  while (pos <= list.size()) {
    const size_t comma = std::min(list.find(',', pos), list.size());
    const std::string n = list.substr(pos, comma - pos);
    const auto it = std::find(names.begin(), names.end(), n);
    if (it == names.end()) throw InputError("--types: unknown fault type '" + n + "'");
    if (!firmware && faults::is_i2c(faults::Type(it - names.begin())))
      throw InputError("--types: " + n + " needs --firmware (the direct configuration sets the sensors without I2C)");
    v.push_back(faults::Type(it - names.begin()));
    pos = comma + 1;
  }
  return v;
}

// The fault-free run's figures that bound the random faults.
faults::Bounds bounds_of(const json& stats) {
  faults::Bounds b;
  b.run_us = stats.at("simulated_s").get<double>() * 1e6;
  b.camera_frames = stats.at("cameras").at("left").at("frames_started").get<uint64_t>();
  b.lines = stats.at("image").at("height").get<int>();
  b.pixels = stats.at("image").at("width").get<int>();
  const json t = sweep::metric_value(stats, "firmware.i2c.left.transfers");
  b.i2c_transfers = t.is_number() ? t.get<uint64_t>() : 0;
  const json depth = sweep::metric_value(stats, "ports.camera_left.fifo.depth");
  if (depth.is_number())
    for (b.pointer_bits = 1; (1ull << (b.pointer_bits - 1)) < depth.get<uint64_t>();) ++b.pointer_bits;
  return b;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

struct Row {
  std::string id;
  faults::Fault fault;
  json record;  // the run's faults[0]
  campaign::Verdict verdict;
  int status = 0;
};

void write_reports(const fs::path& out, const std::vector<Row>& rows, const std::vector<faults::Type>& types) {
  std::string csv = "id,type,place,time_us,applied,class,recovered,outputs_differ,differs_in,exit_status,detected_by,fifo_corrupted,fault\n";
  std::map<std::pair<int, int>, unsigned> counts;  // (type, class); class 3: recovered
  for (const Row& r : rows) {
    std::string by;
    for (const auto& d : r.verdict.detected_by) by += (by.empty() ? "" : "; ") + d;
    const json& t = r.record.is_object() ? r.record.value("time_us", json(nullptr)) : json(nullptr);
    const bool applied = r.record.is_object() && r.record.value("applied", false);
    csv += r.id + "," + faults::type_name(r.fault.type) + "," + csv_field(faults::place(r.fault)) + "," +
           (t.is_number() ? t.dump() : "") + "," + (applied ? "1" : "0") + "," + campaign::class_name(r.verdict.cls) +
           "," + (r.verdict.recovered ? "1" : "0") + "," + (r.verdict.outputs_differ ? "1" : "0") + "," + r.verdict.differs_in + "," + std::to_string(r.status) + "," + csv_field(by) + "," +
           std::to_string(r.verdict.fifo_corrupted) + "," + csv_field(faults::to_json(r.fault).dump()) + "\n";
    ++counts[{int(r.fault.type), int(r.verdict.cls)}];
    if (r.verdict.recovered) ++counts[{int(r.fault.type), 3}];
  }
  sweep::write_atomically(out / "campaign.csv", csv);
  std::string sum = "type,masked,detected,sdc,total,recovered\n";
  std::printf("%-20s %8s %8s %8s %8s %10s\n", "type", "masked", "detected", "sdc", "total", "recovered");
  unsigned col[4] = {0, 0, 0, 0};
  for (faults::Type t : types) {
    unsigned c[4];
    for (int k = 0; k < 4; ++k) col[k] += c[k] = counts[{int(t), k}];
    const unsigned total = c[0] + c[1] + c[2];
    sum += faults::type_name(t) + "," + std::to_string(c[0]) + "," + std::to_string(c[1]) + "," +
           std::to_string(c[2]) + "," + std::to_string(total) + "," + std::to_string(c[3]) + "\n";
    std::printf("%-20s %8u %8u %8u %8u %10u\n", faults::type_name(t).c_str(), c[0], c[1], c[2], total, c[3]);
  }
  std::printf("%-20s %8u %8u %8u %8zu %10u\n", "all", col[0], col[1], col[2], rows.size(), col[3]);
  sweep::write_atomically(out / "summary.csv", sum);
}

void add_options(CLI::App& cmd, FaultsOptions& o) {
  cmd.add_option("--campaign", o.campaign, "Runs, each with one random fault")->required()->check(CLI::Range(1u, 100000u));
  cmd.add_option("--seed", o.seed, "Seed of the random faults")->capture_default_str();
  cmd.add_option("--out", o.out, "Output directory (new or empty)")->required();
  cmd.add_option("--jobs", o.jobs, "Worker processes")->default_str("all cores");
  cmd.add_option("--firmware", o.firmware, "Run every board with this firmware (firmware.program)");
  cmd.add_option("--types", o.types, "Fault types to draw from, comma-separated")->default_str("all");
  cmd.add_option("--set", o.sets, "Configuration override key=value for every run (repeatable)")->type_name("KEY=VALUE");
  cmd.footer("Example:\n  stereovp faults --campaign 200 --seed 1 --out out/faults --set frames=2");
}

int campaign_main(const FaultsOptions& o) {
  // Everything checked before anything runs or is written.
  std::vector<std::string> sets = o.sets;
  if (!o.firmware.empty()) sets.push_back("firmware.program=" + o.firmware);
  const json cfg = platform::resolve_config("", sets);
  if (!cfg["faults"]["list"].empty()) throw InputError("--set faults.list: a campaign chooses the faults itself");
  if (!o.firmware.empty()) platform::find_firmware(o.firmware);
  const std::vector<faults::Type> types = chosen_types(o.types, !o.firmware.empty());
  const fs::path out = o.out;
  std::error_code ec;
  if (fs::exists(out) && !fs::is_empty(out, ec)) throw InputError("'" + o.out + "' exists and is not empty");
  // DIR was new or empty: a campaign that fails (the fault-free run, an error writing the reports)
  // leaves it as it was. Interrupted or with failed runs, it completes and reports what ran.
  OutputSet outputs(out, OutputSet::kFolderIsOwned);
  fs::create_directories(out / "runs", ec);
  if (!fs::is_directory(out / "runs")) throw InputError("cannot create output directory '" + o.out + "'");
  const unsigned workers = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  sweep::install_stop_handlers();

  std::vector<Job> base = {{"baseline", out / "baseline", run_argv(o, out / "baseline")}};
  if (!run_jobs(base, 1, nullptr)) {
    outputs.commit();
    return kExitInterrupted;
  }
  const campaign::RunOutcome base_outcome = campaign::read_outcome(base[0].dir, base[0].status);
  if (base_outcome.stats.is_null() || (base[0].status != 0 && base[0].status != 4))
    throw InputError("the fault-free run failed (exit " + std::to_string(base[0].status) + "): see " +
                     (base[0].dir / "stderr.txt").string());
  const faults::Bounds bounds = bounds_of(base_outcome.stats);

  std::mt19937_64 rng(o.seed);
  std::vector<Job> jobs;
  std::vector<Row> rows;
  for (unsigned i = 0; i < o.campaign; ++i) {
    char id[16];
    std::snprintf(id, sizeof id, "f%05u", i);
    Row r{id, faults::random_fault(rng, bounds, types), nullptr, {}, 0};
    const fs::path dir = out / "runs" / id;
    Job j{id, dir, run_argv(o, dir)};
    j.argv.insert(j.argv.end(), {"--set", "faults.list=" + json::array({faults::to_json(r.fault)}).dump()});
    // A FIFO fault needs the step engine (the batch engine assumes fault-free synchronizers); the
    // engines give the same outputs, so the fault-free run on the default engine stays the baseline.
    if (faults::is_fifo(r.fault.type) && !sets_engine(o)) j.argv.insert(j.argv.end(), {"--set", "memory.engine=step"});
    jobs.push_back(std::move(j));
    rows.push_back(std::move(r));
  }
  sweep::Progress progress(jobs.size(), 0);
  const bool complete = run_jobs(jobs, workers, &progress);
  progress.finish();
  bool failed = false;
  for (size_t i = 0; i < jobs.size(); ++i) {
    const campaign::RunOutcome run = campaign::read_outcome(jobs[i].dir, jobs[i].status);
    rows[i].status = jobs[i].status;
    rows[i].record = run.stats.is_object() && !run.stats["faults"].empty() ? run.stats["faults"][0] : json(nullptr);
    rows[i].verdict = campaign::classify(base[0].dir, base_outcome, jobs[i].dir, run);
    // A crash (signal, internal error) or a refused configuration is not an outcome class.
    failed |= jobs[i].status > 5 || jobs[i].status == 2 || jobs[i].status == 3;
  }
  write_reports(out, rows, types);
  outputs.commit();
  if (!complete) return kExitInterrupted;
  return failed ? kExitRunsFailed : 0;
}

}  // namespace

void add_faults_command(CLI::App& app) {
  auto o = std::make_shared<FaultsOptions>();
  CLI::App* cmd = app.add_subcommand("faults", "Fault-injection campaign: N runs with one random fault each, classified");
  add_options(*cmd, *o);
  cmd->callback([o] { command_status() = campaign_main(*o); });
}

}  // namespace stereovp::cli
