// The local backend: a bounded pool of child `stereovp` processes (posix_spawn), one per point,
// each writing into its own folder; the progress bar; interruption that leaves a resumable state.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <sstream>

#include "cmd_sweep.h"
#include "golden/errors.h"

extern char** environ;

namespace stereovp::sweep {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

volatile sig_atomic_t g_stop = 0;
void on_stop_signal(int) { g_stop = 1; }

std::string hms(double s) {
  char b[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, t / 60 % 60);
  else std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  return b;
}

// First "stereovp: error:" line of a point's stderr, else its first line.
std::string first_error_line(const fs::path& err_file) {
  std::istringstream in(read_text(err_file));
  std::string line, first;
  while (std::getline(in, line)) {
    if (line.rfind("stereovp: error:", 0) == 0) return line;
    if (first.empty() && !line.empty()) first = line;
  }
  return first;
}

}  // namespace

Progress::Progress(std::size_t total, std::size_t already_done)
    : total_(total), base_(already_done), start_(Clock::now()), last_draw_(start_), tty_(isatty(2) != 0) {}

void Progress::point_finished(bool failed) {
  ++done_;
  failed_ += failed ? 1 : 0;
  draw(false);
}

void Progress::set_done(std::size_t done, std::size_t failed) {
  if (done == done_ + base_ && failed == failed_) return;
  done_ = done >= base_ ? done - base_ : 0;
  failed_ = failed;
  draw(false);
}

void Progress::finish() {
  draw(true);
  if (tty_) std::fputc('\n', stderr);
}

void Progress::draw(bool force) {
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::size_t done = base_ + done_, todo = total_ - base_;
  const int decile = total_ ? static_cast<int>(10 * done / total_) : 10;
  // A terminal gets a redrawn bar (at most 10 per second); a log gets a line per tenth.
  if (!force && (tty_ ? now - last_draw_ < std::chrono::milliseconds(100) : decile == last_decile_)) return;
  if (!tty_ && force && done == last_printed_) return;  // finish() after the last line of a log
  last_printed_ = done;
  last_draw_ = now;
  last_decile_ = decile;
  const double eta = done_ ? elapsed / double(done_) * double(todo - done_) : 0;
  char bar[31];
  const std::size_t fill = total_ ? 30 * done / total_ : 30;
  for (std::size_t i = 0; i < 30; ++i) bar[i] = i < fill ? '#' : '.';
  bar[30] = 0;
  std::fprintf(stderr, "%s[%s] %zu/%zu done, %zu failed, %s elapsed, ETA %s%s", tty_ ? "\r" : "", bar, done, total_,
               failed_, hms(elapsed).c_str(), done_ ? hms(eta).c_str() : "?", tty_ ? "   " : "\n");
  std::fflush(stderr);
}

std::string self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("cannot find the stereovp binary (/proc/self/exe): " + ec.message());
  return p.string();
}

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking waitpid returns to look at the flag
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &sa, nullptr);
}

bool stop_requested() { return g_stop != 0; }

int spawn(const std::vector<std::string>& argv, const fs::path& out_file, const fs::path& err_file) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  return pid;
}

bool run_pool(std::size_t count, unsigned jobs, const std::function<int(std::size_t)>& start,
              const std::function<void(std::size_t, int)>& done) {
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  while (!running.empty() || (!stop_requested() && next < count)) {
    while (!stop_requested() && next < count && running.size() < jobs) {
      const std::size_t i = next++;
      running[start(i)] = i;
    }
    if (stop_requested())
      for (const auto& r : running) kill(r.first, SIGTERM);  // only the children this pool started
    int raw = 0;
    const pid_t pid = waitpid(-1, &raw, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t i = it->second;
    running.erase(it);
    done(i, raw);
  }
  return !stop_requested();
}

bool run_local(const Spec& spec, const std::vector<Point>& todo, const fs::path& out, unsigned jobs,
               Progress& progress) {
  const std::string exe = self_exe();
  std::vector<Clock::time_point> started(todo.size());
  auto start = [&](std::size_t i) {
    const Point& p = todo[i];
    const fs::path dir = point_dir(out, p);
    fs::remove_all(dir);  // what an interrupted attempt left
    fs::create_directories(dir);
    if (spec.command == "contention") write_atomically(dir / "config.json", point_config(spec, p).dump(2) + "\n");
    std::vector<std::string> argv = point_args(spec, p, dir);
    argv.insert(argv.begin(), exe);
    started[i] = Clock::now();
    return spawn(argv, dir / "stdout.txt", dir / "stderr.txt");
  };
  auto done = [&](std::size_t i, int raw) {
    const bool signalled = WIFSIGNALED(raw);
    const int sig = signalled ? WTERMSIG(raw) : 0;
    // A point stopped by the interruption (or by SIGINT/SIGTERM from outside) is not a result: it
    // stays missing and --resume runs it again.
    if (stop_requested() || sig == SIGINT || sig == SIGTERM) return;
    PointStatus s;
    s.exit_status = signalled ? 128 + sig : WEXITSTATUS(raw);
    s.failed = !(s.exit_status == 0 || s.exit_status == 4);
    if (s.exit_status != 0)
      s.error = signalled ? "killed by signal " + std::to_string(sig) : first_error_line(point_dir(out, todo[i]) / "stderr.txt");
    s.wall_s = std::chrono::duration<double>(Clock::now() - started[i]).count();
    write_status(out, todo[i], s);
    progress.point_finished(s.failed);
  };
  return run_pool(todo.size(), jobs, start, done);
}

}  // namespace stereovp::sweep
