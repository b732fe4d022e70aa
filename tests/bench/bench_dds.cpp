// escort-bench-dds: the default mission over DDS (escort-launch: world, convoy, 8 scouts in
// lockstep) against the same mission in one process (MissionRunner), in one run; tick round-trip
// percentiles; resident memory per scout process; and whether 32 scouts complete a mission on this
// machine. The last line of output is one JSON object.
#include <algorithm>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "escort/core/mission.hpp"

extern char** environ;
namespace fs = std::filesystem;

namespace {

int run(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ) != 0) return -1;
  posix_spawn_file_actions_destroy(&fa);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
}

}  // namespace

int main(int argc, char** argv) {
  int domain = 90;
  bool big = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--domain" && i + 1 < argc)
      domain = std::stoi(argv[++i]);
    else if (a == "--no-32")
      big = false;
    else if (a == "--help" || a == "-h") {
      std::cout << "escort-bench-dds [--domain D] [--no-32]: DDS lockstep vs one process on the default mission,\n"
                   "tick round trip, scout memory, 32 scouts; the last line is a JSON object.\n";
      return 0;
    } else {
      std::cerr << "escort-bench-dds: unknown argument " << a << "\n";
      return 2;
    }
  }
  const fs::path bin = fs::canonical("/proc/self/exe").parent_path();
  const fs::path work = fs::temp_directory_path() / ("escort-bench-dds-" + std::to_string(getpid()));
  fs::create_directories(work);

  // The one-process baseline: this shared machine's speed drifts within seconds, so the mission
  // runs twice before and once after the DDS run, and the median is the baseline.
  std::vector<double> sim_runs;
  nlohmann::json sim_report;
  auto runSim = [&] {
    std::fprintf(stderr, "escort-bench-dds: the default mission in one process ...\n");
    const auto t0 = std::chrono::steady_clock::now();
    escort::MissionRunner sim(escort::Config{});
    sim.run();
    sim_runs.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    sim_report = nlohmann::json::parse(sim.report());
  };
  runSim();
  runSim();

  std::fprintf(stderr, "escort-bench-dds: the same mission over DDS (escort-launch, 8 scouts) ...\n");
  const auto t1 = std::chrono::steady_clock::now();
  const int rc = run({(bin / "escort-launch").string(), "-q", "--domain", std::to_string(domain), "--report",
                      (work / "dds.json").string(), "--stats", (work / "stats.json").string(), "--rss",
                      (work / "rss.json").string(), "--logs", (work / "logs8").string()},
                     work / "launch8.log");
  const double dds_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const auto stats = readJson(work / "stats.json");
  const auto rss = readJson(work / "rss.json");
  const auto dds_report = readJson(work / "dds.json");
  runSim();
  std::sort(sim_runs.begin(), sim_runs.end());
  const double sim_s = sim_runs[1];
  double scout_rss = 0;
  if (rss.is_object())
    for (const auto& [name, mb] : rss.items())
      if (name.rfind("escort-scout", 0) == 0) scout_rss = std::max(scout_rss, mb.get<double>());

  bool completed32 = false;
  double wall32 = 0;
  if (big) {
    std::fprintf(stderr, "escort-bench-dds: 32 scouts over DDS ...\n");
    const auto t2 = std::chrono::steady_clock::now();
    const int rc32 = run({(bin / "escort-launch").string(), "-q", "--domain", std::to_string(domain + 1), "--scouts",
                          "32", "--report", (work / "dds32.json").string(), "--logs", (work / "logs32").string()},
                         work / "launch32.log");
    wall32 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
    const auto r32 = readJson(work / "dds32.json");
    completed32 = rc32 == 0 && r32.is_object() && r32["outcome"] == "goal_reached";
  }

  const double mission_s = stats.is_object() ? stats["mission_s"].get<double>() : 0.0;
  nlohmann::ordered_json j;
  j["launch_exit_code"] = rc;
  j["identical_report"] = dds_report == sim_report;
  j["sim_s"] = sim_s;
  j["sim_runs_s"] = sim_runs;
  j["dds_mission_s"] = mission_s;
  j["dds_wall_s"] = dds_wall_s;
  j["dds_over_sim_ratio"] = sim_s > 0 ? mission_s / sim_s : 0.0;
  j["dds_wall_over_sim_ratio"] = sim_s > 0 ? dds_wall_s / sim_s : 0.0;
  j["tick_rtt_p50_us"] = stats.is_object() ? stats["tick_rtt_p50_us"].get<double>() : 0.0;
  j["tick_rtt_p99_us"] = stats.is_object() ? stats["tick_rtt_p99_us"].get<double>() : 0.0;
  j["scout_rss_mb"] = scout_rss;
  j["scouts32_completed"] = completed32;
  j["scouts32_wall_s"] = wall32;
  std::cout << j.dump() << std::endl;
  fs::remove_all(work);
  return rc == 0 ? 0 : 1;
}
