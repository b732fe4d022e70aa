// escort-bench-dds: the default mission over DDS (escort-launch: world, convoy, 8 scouts in
// lockstep) against the same mission in one process (MissionRunner), interleaved in one run; tick round-trip
// percentiles; resident memory per scout process; and whether 32 scouts complete a mission on this
// machine. With --security, the same DDS mission with DDS Security on (keys by escort-pki), each
// secure run beside a plain one, and what security costs per tick and per sample written. The last
// line of output is one JSON object.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "escort/app/report.hpp"
#include "escort/core/mission.hpp"

extern char** environ;
namespace fs = std::filesystem;

namespace {

// Starts @p argv with its output in @p log; its pid, or -1.
pid_t spawn(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

int run(const std::vector<std::string>& argv, const fs::path& log) {
  const pid_t pid = spawn(argv, log);
  if (pid < 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

struct Options {
  int domain = 90, runs = 3;
  bool big = true;        ///< also the 32-scout mission
  bool security = false;  ///< also the secure mission
  std::string spy;        ///< --spy CMD: each DDS run again with `escort-spy CMD` attached
};

// The command line; an exit code when the program should stop (--help, a bad argument).
std::optional<int> parseArgs(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--domain" && i + 1 < argc)
      o.domain = std::stoi(argv[++i]);
    else if (a == "--runs" && i + 1 < argc)
      o.runs = std::max(1, std::stoi(argv[++i]));
    else if (a == "--spy" && i + 1 < argc)
      o.spy = argv[++i];
    else if (a == "--no-32")
      o.big = false;
    else if (a == "--security")
      o.security = true;
    else if (a == "--help" || a == "-h") {
      std::cout << "escort-bench-dds [--domain D] [--runs N] [--no-32] [--security] [--spy CMD]: DDS lockstep vs one\n"
                   "process on the default mission (N DDS runs, default 3, each between two one-process runs; the\n"
                   "ratio of the medians), tick round trip, scout memory, 32 scouts; --security: also N secure DDS\n"
                   "runs, each after a plain one, and their ratio; --spy 'robots --json': each DDS run is followed by\n"
                   "one with `escort-spy CMD` watching it (spy_over_plain_ratio). The last line is a JSON object.\n";
      return 0;
    } else {
      std::cerr << "escort-bench-dds: unknown argument " << a << "\n";
      return 2;
    }
  }
  return std::nullopt;
}

// What the interleaved runs measured.
struct Samples {
  std::vector<double> sim_runs, dds_runs, dds_walls, rtt50, rtt99, rtt_mean, slow_share, spy_runs;
  std::vector<double> secure_runs, secure_rtt50, ticks;  // --security
  nlohmann::json sim_report;
  int rc = 0;
  bool identical = true;
  double scout_rss = 0;
};

void runSim(Samples& s) {
  std::fprintf(stderr, "escort-bench-dds: the default mission in one process ...\n");
  // Ticks only, like the DDS run's mission_s (tick 0 to the end): the map and the brains are built
  // before the clock starts in both (building them is 24 ms here, 90 ms on a cold first run).
  escort::MissionRunner sim(escort::Config{});
  const auto t0 = std::chrono::steady_clock::now();
  sim.run();
  s.sim_runs.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  s.sim_report = nlohmann::json::parse(escort::app::reportJson(sim));
}

// The secure run after DDS run @p r: escort-launch --security @p keys, its figures added to @p s.
void runSecure(const fs::path& bin, const fs::path& work, const fs::path& keys, int domain, int r, Samples& s) {
  std::fprintf(stderr, "escort-bench-dds: the same mission over DDS with DDS Security, run %d ...\n", r + 1);
  const int rc =
      run({(bin / "escort-launch").string(), "-q", "--domain", std::to_string(domain), "--security", keys.string(),
           "--report", (work / "secure.json").string(), "--stats", (work / "secure-stats.json").string(), "--logs",
           (work / ("logs-secure-" + std::to_string(r))).string()},
          work / "launch-secure.log");
  if (rc != 0) s.rc = rc;
  const auto stats = readJson(work / "secure-stats.json");
  if (stats.is_object()) {
    s.secure_runs.push_back(stats["mission_s"].get<double>());
    s.secure_rtt50.push_back(stats["tick_rtt_p50_us"].get<double>());
    s.ticks.push_back(stats["ticks"].get<double>());
  }
  s.identical = s.identical && readJson(work / "secure.json") == s.sim_report;
  fs::remove(work / "secure-stats.json");
  fs::remove(work / "secure.json");
}

// DDS run @p r (of @p runs): escort-launch with 8 scouts, its figures added to @p s.
void runDds(const fs::path& bin, const fs::path& work, int domain, int r, int runs, Samples& s) {
  std::fprintf(stderr, "escort-bench-dds: the same mission over DDS (escort-launch, 8 scouts), run %d of %d ...\n",
               r + 1, runs);
  const auto t1 = std::chrono::steady_clock::now();
  const int rc1 = run({(bin / "escort-launch").string(), "-q", "--domain", std::to_string(domain), "--report",
                       (work / "dds.json").string(), "--stats", (work / "stats.json").string(), "--rss",
                       (work / "rss.json").string(), "--logs", (work / ("logs8-" + std::to_string(r))).string()},
                      work / "launch8.log");
  s.dds_walls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
  if (rc1 != 0) s.rc = rc1;
  const auto stats = readJson(work / "stats.json");
  const auto rss = readJson(work / "rss.json");
  const auto dds_report = readJson(work / "dds.json");
  if (stats.is_object()) {
    s.dds_runs.push_back(stats["mission_s"].get<double>());
    s.rtt50.push_back(stats["tick_rtt_p50_us"].get<double>());
    s.rtt99.push_back(stats["tick_rtt_p99_us"].get<double>());
    s.rtt_mean.push_back(stats["tick_rtt_mean_us"].get<double>());
    s.slow_share.push_back(stats["ticks_over_1ms_s"].get<double>() / stats["mission_s"].get<double>());
  }
  if (rss.is_object())
    for (const auto& [name, mb] : rss.items())
      if (name.rfind("escort-scout", 0) == 0) s.scout_rss = std::max(s.scout_rss, mb.get<double>());
  runSim(s);
  s.identical = s.identical && dds_report == s.sim_report;
  fs::remove(work / "stats.json");
  fs::remove(work / "dds.json");
}

// The same DDS mission with `escort-spy CMD` attached from before the launch to the end: its
// mission_s goes to s.spy_runs.
void runWithSpy(const fs::path& bin, const fs::path& work, int domain, const std::string& cmd, Samples& s) {
  std::fprintf(stderr, "escort-bench-dds: the DDS mission with escort-spy %s attached ...\n", cmd.c_str());
  std::vector<std::string> spy_argv{(bin / "escort-spy").string(), "--domain", std::to_string(domain)};
  std::istringstream words(cmd);
  for (std::string w; words >> w;) spy_argv.push_back(w);
  const pid_t spy = spawn(spy_argv, work / "spy.log");
  const int rc = run({(bin / "escort-launch").string(), "-q", "--domain", std::to_string(domain), "--report",
                      (work / "dds-spy.json").string(), "--stats", (work / "stats-spy.json").string()},
                     work / "launch-spy.log");
  if (spy > 0) {
    kill(spy, SIGTERM);
    int status = 0;
    waitpid(spy, &status, 0);
  }
  if (rc != 0) s.rc = rc;
  const auto stats = readJson(work / "stats-spy.json");
  if (stats.is_object()) s.spy_runs.push_back(stats["mission_s"].get<double>());
  s.identical = s.identical && readJson(work / "dds-spy.json") == s.sim_report;
  fs::remove(work / "stats-spy.json");
  fs::remove(work / "dds-spy.json");
}

struct Big {
  bool completed = false;
  double wall_s = 0;
};

// Whether 32 scouts complete the default mission over DDS.
Big run32(const fs::path& bin, const fs::path& work, int domain) {
  std::fprintf(stderr, "escort-bench-dds: 32 scouts over DDS ...\n");
  const auto t2 = std::chrono::steady_clock::now();
  const int rc32 = run({(bin / "escort-launch").string(), "-q", "--domain", std::to_string(domain), "--scouts", "32",
                        "--report", (work / "dds32.json").string(), "--logs", (work / "logs32").string()},
                       work / "launch32.log");
  Big b;
  b.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
  const auto r32 = readJson(work / "dds32.json");
  b.completed = rc32 == 0 && r32.is_object() && r32["outcome"] == "goal_reached";
  return b;
}

nlohmann::ordered_json summary(const Samples& s, const Big& b) {
  const double sim_s = median(s.sim_runs), mission_s = median(s.dds_runs), dds_wall_s = median(s.dds_walls);
  nlohmann::ordered_json j;
  j["launch_exit_code"] = s.rc;
  j["identical_report"] = s.identical;
  j["sim_s"] = sim_s;
  j["sim_runs_s"] = s.sim_runs;
  j["dds_mission_s"] = mission_s;
  j["dds_runs_s"] = s.dds_runs;
  j["dds_wall_s"] = dds_wall_s;
  j["dds_over_sim_ratio"] = sim_s > 0 ? mission_s / sim_s : 0.0;
  j["dds_wall_over_sim_ratio"] = sim_s > 0 ? dds_wall_s / sim_s : 0.0;
  j["tick_rtt_p50_us"] = median(s.rtt50);
  j["tick_rtt_p99_us"] = median(s.rtt99);
  j["tick_rtt_mean_us"] = median(s.rtt_mean);
  j["slow_ticks_time_share"] = median(s.slow_share);  // ticks over 1 ms: their share of the mission
  j["scout_rss_mb"] = s.scout_rss;
  if (!s.spy_runs.empty()) {
    j["spy_mission_s"] = median(s.spy_runs);
    j["spy_runs_s"] = s.spy_runs;
    j["spy_over_plain_ratio"] = mission_s > 0 ? median(s.spy_runs) / mission_s : 0.0;
  }
  j["scouts32_completed"] = b.completed;
  j["scouts32_wall_s"] = b.wall_s;
  if (!s.secure_runs.empty()) {
    const double secure_s = median(s.secure_runs), ticks = median(s.ticks);
    // Samples written a tick in lockstep: the clock, 9 poses, 8 reports, the team (plans and status aside).
    constexpr double kSamplesPerTick = 1 + 9 + 8 + 1;
    const double extra_us_tick = ticks > 0 ? (secure_s - mission_s) / ticks * 1e6 : 0.0;
    j["secure_mission_s"] = secure_s;
    j["secure_runs_s"] = s.secure_runs;
    j["secure_over_dds_ratio"] = mission_s > 0 ? secure_s / mission_s : 0.0;
    j["secure_tick_rtt_p50_us"] = median(s.secure_rtt50);
    j["secure_extra_us_per_tick"] = extra_us_tick;
    j["secure_extra_us_per_sample"] = extra_us_tick / kSamplesPerTick;
  }
  return j;
}

// A key directory for the default mission (8 scouts) by escort-pki, beside this program.
fs::path makeKeys(const fs::path& bin, const fs::path& work) {
  const fs::path keys = work / "keys";
  if (run({(bin / "escort-pki").string(), "init", keys.string(), "--scouts", "8"}, work / "pki.log") != 0) {
    std::fprintf(stderr, "escort-bench-dds: escort-pki failed (%s)\n", (work / "pki.log").c_str());
    std::exit(1);
  }
  return keys;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (auto code = parseArgs(argc, argv, o)) return *code;
  const fs::path bin = fs::canonical("/proc/self/exe").parent_path();
  const fs::path work = fs::temp_directory_path() / ("escort-bench-dds-" + std::to_string(getpid()));
  fs::create_directories(work);

  // This shared machine's speed drifts within seconds (single one-process runs vary 0.19-0.44 s), so
  // the DDS mission runs `runs` times, each between two one-process runs, and the ratio is of the
  // medians.
  Samples s;
  runSim(s);
  const fs::path keys = o.security ? makeKeys(bin, work) : fs::path();
  for (int r = 0; r < o.runs; ++r) {
    runDds(bin, work, o.domain, r, o.runs, s);
    if (o.security) runSecure(bin, work, keys, o.domain + 2, r, s);
    if (!o.spy.empty()) runWithSpy(bin, work, o.domain + 4, o.spy, s);
  }
  const Big b = o.big ? run32(bin, work, o.domain + 1) : Big{};

  const auto j = summary(s, b);
  const bool ok = s.rc == 0 && s.identical && (!o.big || b.completed);
  if (ok)
    fs::remove_all(work);
  else
    std::fprintf(stderr, "escort-bench-dds: something failed; the logs are in %s\n", work.c_str());
  std::cout << j.dump() << std::endl;
  return ok ? 0 : 1;
}
