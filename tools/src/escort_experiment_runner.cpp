#include "escort_experiment_runner.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <optional>
#include <string>

#include "escort/core/map_generator.hpp"

namespace escort::experiment {
namespace {

volatile sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double cpuSeconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

bool writeAll(int fd, const void* data, std::size_t size) {
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const auto n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool readAll(int fd, void* data, std::size_t size) {
  auto* p = static_cast<char*>(data);
  while (size > 0) {
    const auto n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

std::string duration(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, t / 60 % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  return buf;
}

// The map of a mission, generated once for a run of missions that share it: missions go out in
// repeat order, and a study's cells differ in planner and team only, not in map keys.
class MapCache {
 public:
  explicit MapCache(bool reuse) : reuse_(reuse) {}
  TerrainMap mapFor(const Config& config) {
    const MapGeneratorParams p = mapGeneratorParams(config);
    if (!reuse_ || params_ != p) {
      map_ = generateMap(p);  // a generator error leaves the last pair as it was
      params_ = p;
    }
    return map_;
  }

 private:
  bool reuse_;
  MapGeneratorParams params_{.width = 0};  // what map_ came from; width 0: none yet (the generator takes >= 16)
  TerrainMap map_;
};

// The child's life: missions in, rows out ("R\t<other_s>\t<row>" or "E\t<message>"), until EOF.
[[noreturn]] void workerMain(int task_fd, int result_fd, const ExperimentSpec& spec, const std::vector<Cell>& cells,
                            bool reuse_maps) {
  std::uint64_t index = 0;
  MapCache maps(reuse_maps);
  while (readAll(task_fd, &index, sizeof index)) {
    const auto t0 = Clock::now();
    const auto id = missionAt(index, cells.size());
    std::string line;
    try {
      const auto& cell = cells.at(id.cell);
      const Config config = missionConfig(spec, cell, id.repeat);
      MissionRunner mission(config, maps.mapFor(config));
      mission.run();
      const double wall = since(t0);
      const auto row = missionRow(spec, cell, id.repeat, mission, wall);
      line = "R\t" + std::to_string(since(t0) - wall) + "\t" + row + "\n";
    } catch (const std::exception& e) {
      line = std::string("E\t") + e.what() + "\n";
      for (std::size_t i = 2; i + 1 < line.size(); ++i)
        if (line[i] == '\n') line[i] = ' ';
    }
    if (!writeAll(result_fd, line.data(), line.size())) break;
  }
  _exit(0);
}

// The progress bar (terminal) or progress lines (log file) on stderr.
class Progress {
 public:
  Progress(std::size_t total, std::size_t before, bool quiet)
      : total_(total), before_(before), quiet_(quiet), tty_(isatty(STDERR_FILENO)) {}
  void update(std::size_t done, bool last = false) {
    if (quiet_) return;
    const double t = since(start_);
    if (!tty_ && (last ? done == printed_ : done < next_line_ || done == 0)) return;
    if (tty_ && !last && t - shown_ < 0.2) return;
    printed_ = done;
    shown_ = t;
    next_line_ = done + std::max<std::size_t>(1, total_ / 20);
    const double rate = t > 0 ? static_cast<double>(done) / t : 0;
    const auto left = total_ - std::min(total_, before_ + done);
    const std::string eta = rate > 0 ? duration(static_cast<double>(left) / rate) : "?";
    const auto shown = before_ + done;
    if (tty_) {
      const int width = 30, full = total_ ? static_cast<int>(width * shown / total_) : width;
      std::fprintf(stderr, "\r[%s%s] %zu/%zu missions  %.2f/s  ETA %s   %s", std::string(full, '#').c_str(),
                   std::string(width - full, '.').c_str(), shown, total_, rate, eta.c_str(), last ? "\n" : "");
    } else {
      std::fprintf(stderr, "escort-experiment: %zu/%zu missions, %.2f/s, ETA %s\n", shown, total_, rate, eta.c_str());
    }
  }

 private:
  std::size_t total_, before_;
  bool quiet_, tty_;
  Clock::time_point start_ = Clock::now();
  double shown_ = -1;
  std::size_t next_line_ = 0;
  std::size_t printed_ = static_cast<std::size_t>(-1);
};

struct Worker {
  pid_t pid = -1;
  int task_fd = -1;    // parent -> worker: mission indices
  int result_fd = -1;  // worker -> parent: rows
  std::string buffer;
  std::optional<std::size_t> busy;  // the mission it runs
};

class WorkerPool {
 public:
  WorkerPool(const ExperimentSpec& spec, const std::vector<Cell>& cells, const std::vector<std::size_t>& todo,
             MissionsFile& out, Progress& progress, bool reuse_maps)
      : spec_(spec), cells_(cells), todo_(todo), out_(out), progress_(progress), reuse_maps_(reuse_maps) {}

  RunStats run(int jobs) {
    const auto t0 = Clock::now();
    const double cpu0 = cpuSeconds(RUSAGE_SELF), child0 = cpuSeconds(RUSAGE_CHILDREN);
    for (int i = 0; i < jobs && next_ < todo_.size(); ++i) spawn();
    while (live() > 0) {
      if (g_stop && !stats_.interrupted) stop();
      waitForLines();
    }
    stats_.elapsed_s = since(t0);
    stats_.parent_cpu_s = cpuSeconds(RUSAGE_SELF) - cpu0;
    stats_.workers_cpu_s = cpuSeconds(RUSAGE_CHILDREN) - child0;
    progress_.update(stats_.finished, true);
    return stats_;
  }

 private:
  std::size_t live() const {
    std::size_t n = 0;
    for (const auto& w : workers_) n += w.result_fd >= 0;
    return n;
  }

  void spawn() {
    int task[2], result[2];
    if (pipe(task) != 0 || pipe(result) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);  // a SIGKILLed parent takes its workers along
      if (getppid() == 1) _exit(0);
      for (int s : {SIGINT, SIGTERM, SIGPIPE}) signal(s, SIG_DFL);
      for (const auto& w : workers_)  // another worker's pipe ends would hide its EOF
        for (int fd : {w.task_fd, w.result_fd})
          if (fd >= 0) ::close(fd);
      ::close(task[1]);
      ::close(result[0]);
      workerMain(task[0], result[1], spec_, cells_, reuse_maps_);
    }
    ::close(task[0]);
    ::close(result[1]);
    workers_.push_back(Worker{pid, task[1], result[0], {}, std::nullopt});
    dispatch(workers_.back());
  }

  void dispatch(Worker& w) {
    if (w.task_fd < 0) return;
    if (next_ >= todo_.size() || stats_.interrupted) {
      ::close(w.task_fd);  // EOF: the worker exits
      w.task_fd = -1;
      return;
    }
    const std::uint64_t index = todo_[next_++];
    w.busy = index;
    if (!writeAll(w.task_fd, &index, sizeof index)) {
      ::close(w.task_fd);
      w.task_fd = -1;
    }
  }

  void waitForLines() {
    std::vector<pollfd> fds;
    std::vector<Worker*> who;
    for (auto& w : workers_)
      if (w.result_fd >= 0) {
        fds.push_back({w.result_fd, POLLIN, 0});
        who.push_back(&w);
      }
    const int n = poll(fds.data(), fds.size(), 1000);
    if (n < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    progress_.update(stats_.finished);
    if (n <= 0) return;
    for (std::size_t i = 0; i < fds.size(); ++i)
      if (fds[i].revents) readFrom(*who[i]);
  }

  void readFrom(Worker& w) {
    char buf[65536];
    const auto n = ::read(w.result_fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) return;
    if (n <= 0) return onExit(w);
    w.buffer.append(buf, static_cast<std::size_t>(n));
    for (std::size_t nl; (nl = w.buffer.find('\n')) != std::string::npos;) {
      const auto line = w.buffer.substr(0, nl);
      w.buffer.erase(0, nl + 1);
      onLine(w, line);
    }
  }

  void onLine(Worker& w, const std::string& line) {
    const auto id = missionAt(w.busy.value_or(0), cells_.size());
    w.busy.reset();
    if (line.rfind("R\t", 0) == 0) {
      const auto tab = line.find('\t', 2);
      const auto row = line.substr(tab + 1);
      out_.append(row);
      ++stats_.finished;
      stats_.worker_other_s += std::stod(line.substr(2, tab - 2));
      addTimings(splitCsv(row));
      progress_.update(stats_.finished);
    } else {
      ++stats_.failed;
      std::fprintf(stderr, "\nescort-experiment: mission (cell %zu, repeat %d) failed: %s\n", id.cell, id.repeat,
                   line.substr(2).c_str());
    }
    dispatch(w);
  }

  void addTimings(const std::vector<std::string>& f) {
    const auto n = f.size();  // wall_s and the six time.* columns end the row
    if (n < 7) return;
    stats_.missions_s += std::stod(f[n - 7]);
    auto& t = stats_.ticks;
    double* parts[] = {&t.scouts_s, &t.sensing_s, &t.fusion_s, &t.danger_s, &t.planning_s, &t.world_s};
    for (int i = 0; i < 6; ++i) *parts[i] += std::stod(f[n - 6 + static_cast<std::size_t>(i)]);
  }

  void onExit(Worker& w) {
    ::close(w.result_fd);
    w.result_fd = -1;
    if (w.task_fd >= 0) ::close(w.task_fd);
    w.task_fd = -1;
    int status = 0;
    while (waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!w.busy) return;
    const auto id = missionAt(*w.busy, cells_.size());
    w.busy.reset();
    if (stats_.interrupted || g_stop) return;  // Ctrl-C reached it first: its mission runs again on resume
    ++stats_.failed;
    std::fprintf(stderr, "\nescort-experiment: worker %d died (%s %d) in mission (cell %zu, repeat %d)\n", w.pid,
                 WIFSIGNALED(status) ? "signal" : "exit", WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status),
                 id.cell, id.repeat);
    if (next_ < todo_.size()) spawn();
  }

  // Running missions are dropped; rows already in the pipes are still read and written.
  void stop() {
    stats_.interrupted = true;
    for (auto& w : workers_) {
      if (w.task_fd >= 0) ::close(w.task_fd);
      w.task_fd = -1;
      if (w.result_fd >= 0) kill(w.pid, SIGTERM);
    }
  }

  const ExperimentSpec& spec_;
  const std::vector<Cell>& cells_;
  const std::vector<std::size_t>& todo_;
  MissionsFile& out_;
  Progress& progress_;
  bool reuse_maps_;
  std::deque<Worker> workers_;  // a deque: spawning keeps references to the others valid
  std::size_t next_ = 0;
  RunStats stats_;
};

// SIGINT / SIGTERM handlers for the run, the previous ones back afterwards.
class SignalScope {
 public:
  SignalScope() {
    struct sigaction sa {};
    sa.sa_handler = onSignal;  // no SA_RESTART: poll() returns at once
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ignore, &old_pipe_);  // a dead worker's pipe gives EPIPE, not death
  }
  ~SignalScope() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGPIPE, &old_pipe_, nullptr);
  }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{}, old_pipe_{};
};

}  // namespace

RunStats runMissions(const ExperimentSpec& spec, const std::vector<Cell>& cells, const std::vector<std::size_t>& todo,
                     const RunSettings& settings, MissionsFile& out) {
  const SignalScope signals;
  g_stop = 0;
  Progress progress(todo.size() + settings.already_done, settings.already_done, settings.quiet);
  WorkerPool pool(spec, cells, todo, out, progress, settings.reuse_maps);
  return pool.run(std::max(1, settings.jobs));
}

}  // namespace escort::experiment
