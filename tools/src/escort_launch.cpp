// escort-launch: starts the world, the convoy and N scouts as separate processes on this machine,
// supervises them, kills scheduled scouts, shows progress, collects the report and cleans up.
#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "escort/app/cli.hpp"
#include "escort/core/error.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/dds.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using SteadyClock = std::chrono::steady_clock;

struct Child {
  std::string name;
  pid_t pid = -1;
  fs::path log;
  bool running = true;
  bool killed_by_us = false;
  int status = 0;
  long peak_rss_kb = 0;
};

pid_t spawn(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw escort::Error("cannot start " + argv[0] + ": " + std::strerror(rc));
  return pid;
}

long rssKb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return 0;
}

std::string tail(const fs::path& p, int lines) {
  std::ifstream in(p);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string out;
  for (std::size_t i = all.size() > static_cast<std::size_t>(lines) ? all.size() - lines : 0; i < all.size(); ++i)
    out += "    | " + all[i] + "\n";
  return out;
}

// The Fast DDS shared-memory files in /dev/shm: the SHM transport's segments, ports and their
// semaphores, and the data-sharing pools of writers of bounded types (escort/pose, escort/plan),
// which a SIGKILLed process leaves behind too and `fastdds shm clean` does not remove.
std::set<std::string> shmEntries() {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/dev/shm", ec)) {
    const auto name = e.path().filename().string();
    if (name.rfind("fastrtps_", 0) == 0 || name.rfind("sem.fastrtps_", 0) == 0 ||
        name.rfind("fast_datasharing_", 0) == 0)
      out.insert(name);
  }
  return out;
}

// Removes the Fast DDS files that appeared during the run and that no live process maps or holds
// open: a SIGKILLed participant cannot remove its own, and `fastdds shm clean` only knows some kinds.
int removeStaleShm(const std::set<std::string>& before) {
  std::set<std::string> candidates;
  for (const auto& n : shmEntries())
    if (!before.count(n)) candidates.insert(n);
  if (candidates.empty()) return 0;
  std::set<std::string> in_use;
  std::error_code ec;
  for (const auto& proc : fs::directory_iterator("/proc", ec)) {
    const auto pid = proc.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream maps(proc.path() / "maps");
    for (std::string line; std::getline(maps, line);) {
      const auto at = line.find("/dev/shm/");
      if (at != std::string::npos) in_use.insert(line.substr(at + 9));
    }
    std::error_code ec2;
    for (const auto& fd : fs::directory_iterator(proc.path() / "fd", ec2)) {
      std::error_code ec3;
      const auto target = fs::read_symlink(fd.path(), ec3).string();
      if (target.rfind("/dev/shm/", 0) == 0) in_use.insert(target.substr(9));
    }
  }
  int removed = 0;
  for (const auto& n : candidates) {
    if (in_use.count(n)) continue;
    std::error_code e;
    if (fs::remove(fs::path("/dev/shm") / n, e)) ++removed;
  }
  return removed;
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + strsignal(WTERMSIG(status));
  return "ended";
}

}  // namespace

int main(int argc, char** argv) {
  return escort::app::runMain("escort-launch", [&] {
    CLI::App app{
        "escort-launch: run a distributed escort mission on this machine: escort-world, escort-convoy\n"
        "and N escort-scout processes over Fast DDS. Exit 0 when the convoy reaches the goal, 1 when\n"
        "the mission ends otherwise or a process fails, 2 on bad input."};
    escort::app::ConfigOptions cfg;
    escort::app::addConfigOptions(app, cfg);
    int scouts = -1;
    std::optional<long long> seed;
    std::optional<int> domain;
    std::optional<double> rate;
    bool lockstep = false, quiet = false;
    std::string report_file, picture_file, stats_file, rss_file, map_file, log_dir;
    std::vector<std::string> kills;
    app.add_option("--scouts", scouts, "number of scouts (default: mission.scouts)")->check(CLI::Range(0, 64));
    app.add_option("--seed", seed, "mission seed (mission.seed)")->check(CLI::Range(0LL, 4294967295LL));
    app.add_option("--map", map_file, "8-bit terrain PNG instead of a generated map");
    app.add_option("--domain", domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
    auto* lk = app.add_flag("--lockstep", lockstep, "lockstep ticks: deterministic (the default)");
    app.add_option("--rate", rate, "free-running at this many ticks per second")
        ->excludes(lk)
        ->check(CLI::PositiveNumber);
    app.add_option("--report", report_file, "write the JSON report here (default: in the log directory)");
    app.add_option("--picture", picture_file, "write a picture of the finished mission (PNG)");
    app.add_option("--kill", kills, "SIGKILL scout ID when the mission reaches TICK (repeatable), e.g. --kill 3@200")
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    app.add_option("--logs", log_dir, "directory for the processes' logs (default: a new one in $TMPDIR)");
    app.add_option("--stats", stats_file, "write tick round-trip statistics (JSON) here");
    app.add_option("--rss", rss_file, "write each process's peak resident memory (JSON) here");
    app.add_flag("-q,--quiet", quiet, "no progress lines");
    std::string sched;
    app.add_option("--sched", sched,
                   "scheduling policy of the processes: batch (default in lockstep: fewer preemptions, more "
                   "throughput) or other (default with --rate: lowest latency)")
        ->check(CLI::IsMember({"batch", "other"}));
    bool clean_only = false;
    app.add_flag("--clean-shm", clean_only,
                 "only remove the Fast DDS shared-memory files in /dev/shm that no process holds, and exit");
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;
    if (clean_only) {
      const int removed = removeStaleShm({});
      if (!quiet) std::printf("removed %d stale shared-memory files\n", removed);
      return 0;
    }

    const auto config = cfg.load();  // validates --config and --set before anything starts
    if (scouts < 0) scouts = static_cast<int>(config.getInt("mission.scouts"));
    const int d = escort::wire::resolveDomain(domain);
    std::map<int, long> kill_at;  // scout id -> tick
    for (const auto& k : kills) {
      const auto at = k.find('@');
      try {
        if (at == std::string::npos) throw std::invalid_argument(k);
        const int id = std::stoi(k.substr(0, at));
        const long tick = std::stol(k.substr(at + 1));
        if (id < 1 || id > scouts || tick < 0) throw std::invalid_argument(k);
        kill_at[id] = tick;
      } catch (const std::exception&) {
        throw escort::UsageError("--kill " + k + ": expected ID@TICK with 1 <= ID <= " + std::to_string(scouts) +
                                 " and TICK >= 0");
      }
    }
    const fs::path bin = fs::canonical("/proc/self/exe").parent_path();
    const fs::path logs =
        log_dir.empty() ? fs::temp_directory_path() / ("escort-launch-" + std::to_string(getpid())) : fs::path(log_dir);
    fs::create_directories(logs);
    if (report_file.empty()) report_file = (logs / "report.json").string();
    fs::remove(report_file);

    std::vector<std::string> common = {"--domain", std::to_string(d)};
    if (!cfg.file.empty()) common.insert(common.end(), {"--config", cfg.file});
    for (const auto& s : cfg.sets) common.insert(common.end(), {"--set", s});
    common.insert(common.end(), {"--set", "mission.scouts=" + std::to_string(scouts)});
    if (seed) common.insert(common.end(), {"--set", "mission.seed=" + std::to_string(*seed)});

    // SCHED_BATCH (any user may choose it; the children inherit it) turns off wakeup preemption.
    // A lockstep tick is a burst of DDS hand-offs between ten processes on a few cores; under
    // SCHED_OTHER each hand-off preempts the thread that made it. Measured on this 2-core machine
    // (perf stat, default mission): 130 k context switches -> 59 k. (posix_spawnattr cannot set
    // SCHED_BATCH: glibc accepts only OTHER, FIFO and RR there.)
    if (sched.empty()) sched = rate ? "other" : "batch";
    if (sched == "batch") {
      sched_param sp{};
      if (sched_setscheduler(0, SCHED_BATCH, &sp) != 0 && !quiet)
        std::fprintf(stderr, "escort-launch: cannot switch to SCHED_BATCH (%s); going on\n", std::strerror(errno));
    }
    escort::wire::installStopSignals();
    const auto shm_before = shmEntries();
    std::vector<Child> children;
    auto start = [&](const std::string& name, std::vector<std::string> args) {
      args.insert(args.begin(), (bin / (name.rfind("escort-scout", 0) == 0 ? "escort-scout" : name)).string());
      args.insert(args.end(), common.begin(), common.end());
      Child c{name, -1, logs / (name + ".log")};
      c.pid = spawn(args, c.log);
      if (!quiet) std::printf("started %-16s pid %d\n", name.c_str(), c.pid);
      children.push_back(c);
    };
    std::vector<std::string> world_args = {"--report", report_file, "--scouts", std::to_string(scouts)};
    if (rate) world_args.insert(world_args.end(), {"--rate", std::to_string(*rate)});
    if (!picture_file.empty()) world_args.insert(world_args.end(), {"--picture", picture_file});
    if (!stats_file.empty()) world_args.insert(world_args.end(), {"--stats", stats_file});
    if (!map_file.empty()) world_args.insert(world_args.end(), {"--map", map_file});
    // The world publishes its status ten times a second (each sample wakes this process); scheduled
    // kills need to see every tick.
    if (!kill_at.empty()) world_args.insert(world_args.end(), {"--status-every", "1"});
    start("escort-world", world_args);
    start("escort-convoy", {});
    for (int id = 1; id <= scouts; ++id) start("escort-scout-" + std::to_string(id), {"--id", std::to_string(id)});
    if (!quiet) std::printf("domain %d, logs in %s\n", d, logs.c_str());
    std::fflush(stdout);

    // Progress from escort/status; the scheduled kills. Quiet and without kills, the launcher joins
    // no domain: one participant fewer announcing itself to every other (discovery traffic grows
    // with the square of the participants) and no status samples to wake it.
    std::unique_ptr<escort::wire::Participant> monitor_ptr;
    eprosima::fastdds::dds::DataReader* status_r = nullptr;
    if (!quiet || !kill_at.empty()) {
      monitor_ptr = std::make_unique<escort::wire::Participant>(d, "escort-launch");
      status_r = monitor_ptr->reader(monitor_ptr->topic<escort::msg::StatusPubSubType>(escort::wire::topic::kStatus));
    }
    escort::msg::Status st;
    eprosima::fastdds::dds::SampleInfo info;
    long tick = -1;
    bool failed = false;
    auto last_print = SteadyClock::now() - 10s;
    auto last_rss = SteadyClock::now(), last_wait = SteadyClock::now();
    while (children[0].running && !escort::wire::stopRequested()) {
      if (!status_r)
        std::this_thread::sleep_for(50ms);
      else
        status_r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
      while (status_r && status_r->take_next_sample(&st, &info) == ReturnCode_t::RETCODE_OK)
        if (info.valid_data) {
          tick = static_cast<long>(st.tick());
          if (!quiet && SteadyClock::now() - last_print > 1s) {
            std::printf("tick %5ld  to goal %7.1f cells  convoy contacts %3u  scout contacts %4u\n", tick,
                        st.distance_to_goal(), st.convoy_contacts(), st.scout_contacts());
            std::fflush(stdout);
            last_print = SteadyClock::now();
          }
        }
      for (auto it = kill_at.begin(); it != kill_at.end();) {
        if (tick >= it->second) {
          auto& c = children[1 + static_cast<std::size_t>(it->first)];
          if (c.running) {
            ::kill(c.pid, SIGKILL);
            c.killed_by_us = true;
            std::printf("killed %s (pid %d) at tick %ld\n", c.name.c_str(), c.pid, tick);
            std::fflush(stdout);
          }
          it = kill_at.erase(it);
        } else {
          ++it;
        }
      }
      if (SteadyClock::now() - last_rss > 500ms) {
        for (auto& c : children)
          if (c.running) c.peak_rss_kb = std::max(c.peak_rss_kb, rssKb(c.pid));
        last_rss = SteadyClock::now();
      }
      if (SteadyClock::now() - last_wait < 50ms) continue;  // reap children 20 times a second
      last_wait = SteadyClock::now();
      for (auto& c : children) {
        if (!c.running) continue;
        int status = 0;
        if (waitpid(c.pid, &status, WNOHANG) == c.pid) {
          c.running = false;
          c.status = status;
          const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
          if (!ok && !c.killed_by_us) {
            failed = true;
            std::printf("%s (pid %d) %s:\n%s", c.name.c_str(), c.pid, describe(status).c_str(), tail(c.log, 8).c_str());
            std::fflush(stdout);
          }
        }
      }
    }
    // The world has ended (or we were stopped): the robots follow its last clock; then make sure.
    auto stop_all = [&](int sig, std::chrono::milliseconds grace) {
      for (auto& c : children)
        if (c.running) {
          if (sig != 0 && !escort::wire::stopRequested())  // a process that outlives its mission is a defect: say so
            std::fprintf(stderr, "escort-launch: %s (pid %d) has not exited; sending %s (its log: %s)\n",
                         c.name.c_str(), c.pid, sig == SIGTERM ? "SIGTERM" : "SIGKILL", c.log.c_str());
          ::kill(c.pid, sig);
        }
      const auto until = SteadyClock::now() + grace;
      while (SteadyClock::now() < until) {
        bool any = false;
        for (auto& c : children) {
          if (!c.running) continue;
          int status = 0;
          if (waitpid(c.pid, &status, WNOHANG) == c.pid)
            c.running = false, c.status = status;
          else
            any = true;
        }
        if (!any) return;
        std::this_thread::sleep_for(20ms);
      }
    };
    stop_all(0, escort::wire::stopRequested() ? 0ms : 8000ms);  // signal 0: only wait
    stop_all(SIGTERM, 5000ms);
    stop_all(SIGKILL, 2000ms);
    // SIGKILL leaves Fast DDS shared-memory segments behind: remove the ones nobody holds.
    {
      const fs::path fastdds = "/usr/bin/fastdds";
      if (fs::exists(fastdds)) {
        const pid_t p = spawn({fastdds.string(), "shm", "clean"}, logs / "shm-clean.log");
        int s = 0;
        waitpid(p, &s, 0);
      }
      monitor_ptr.reset();  // our own participant goes too, then what nobody holds is stale
      const int removed = removeStaleShm(shm_before);
      if (!quiet && removed) std::printf("removed %d stale shared-memory files\n", removed);
    }
    if (!rss_file.empty()) {
      nlohmann::ordered_json j;
      for (const auto& c : children) j[c.name] = c.peak_rss_kb / 1024.0;
      std::ofstream(rss_file) << j.dump(2) << "\n";
    }
    const auto& world = children[0];
    if (escort::wire::stopRequested()) {
      std::printf("stopped; logs in %s\n", logs.c_str());
      return 1;
    }
    if (!(WIFEXITED(world.status) && WEXITSTATUS(world.status) == 0) || !fs::exists(report_file)) {
      std::printf("escort-world %s; no report. Logs in %s\n", describe(world.status).c_str(), logs.c_str());
      return 1;
    }
    std::ifstream in(report_file);
    const auto report = nlohmann::json::parse(in);
    std::printf(
        "outcome %s after %ld ticks: path %.1f cells, %ld street deviations, convoy exposure %ld (%ld contacts), "
        "scout exposure %ld (%ld contacts)\n",
        report["outcome"].get<std::string>().c_str(), report["ticks"].get<long>(),
        report["convoy_path_length"].get<double>(), report["street_deviations"].get<long>(),
        report["convoy_exposure"].get<long>(), report["convoy_contacts"].get<long>(),
        report["scout_exposure"].get<long>(), report["scout_contacts"].get<long>());
    std::printf("report: %s\n", report_file.c_str());
    if (!picture_file.empty()) std::printf("picture: %s\n", picture_file.c_str());
    return (report["outcome"] == "goal_reached" && !failed) ? 0 : 1;
  });
}
