// escort-launch: starts the world, the convoy and N scouts as separate processes on this machine,
// supervises them, kills scheduled scouts, shows progress, collects the report and cleans up.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "escort/app/cli.hpp"
#include "escort/core/error.hpp"
#include "escort/wire/dds.hpp"
#include "escort/wire/security.hpp"
#include "launcher.hpp"

namespace {

namespace fs = std::filesystem;

/// The command line as given, before the defaults that need the configuration.
struct Args {
  escort::app::ConfigOptions cfg;
  int scouts = -1;
  std::optional<long long> seed;
  std::optional<int> domain;
  std::optional<double> rate;
  bool lockstep = false, quiet = false, clean_only = false, strict = false;
  std::string report_file, picture_file, stats_file, rss_file, map_file, log_dir, sched;
  std::vector<std::string> kills;
  double wall_limit = 600;
  std::optional<double> wait;
  std::string discovery = "auto";
  std::optional<std::string> security;
};

void addOptions(CLI::App& app, Args& a) {
  escort::app::addConfigOptions(app, a.cfg);
  app.add_option("--scouts", a.scouts, "number of scouts (default: mission.scouts)")->check(CLI::Range(0, 64));
  app.add_option("--seed", a.seed, "mission seed (mission.seed)")->check(CLI::Range(0LL, 4294967295LL));
  app.add_option("--map", a.map_file, "8-bit terrain PNG instead of a generated map");
  app.add_option("--domain", a.domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
  auto* lk = app.add_flag("--lockstep", a.lockstep, "lockstep ticks: deterministic (the default)");
  app.add_option("--rate", a.rate, "free-running at this many ticks per second")
      ->excludes(lk)
      ->check(CLI::PositiveNumber);
  app.add_option("--report", a.report_file, "write the JSON report here (default: in the log directory)");
  app.add_option("--picture", a.picture_file, "write a picture of the finished mission (PNG)");
  app.add_option("--kill", a.kills, "SIGKILL scout ID when the mission reaches TICK (repeatable), e.g. --kill 3@200")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--logs", a.log_dir, "directory for the processes' logs (default: a new one in $TMPDIR)");
  app.add_option("--stats", a.stats_file, "write tick round-trip statistics (JSON) here");
  app.add_option("--rss", a.rss_file, "write each process's peak resident memory (JSON) here");
  app.add_flag("-q,--quiet", a.quiet, "no progress lines");
  app.add_flag("--strict", a.strict,
               "exit 1 when any robot died during the mission (killed, stopped past its lease, crashed), "
               "even if the convoy reached the goal");
  app.add_option("--wall-limit", a.wall_limit, "seconds after which the launcher stops the mission and exits 1")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--sched", a.sched,
                 "scheduling policy of the processes: batch (default in lockstep: fewer preemptions, more "
                 "throughput) or other (default with --rate: lowest latency)")
      ->check(CLI::IsMember({"batch", "other"}));
  app.add_option("--discovery", a.discovery,
                 "DDS discovery: simple (multicast, every participant with every other), server (a "
                 "fast-discovery-server on 127.0.0.1 that this launcher starts and stops, every process "
                 "its client, UDP only; ROS_DISCOVERY_SERVER when set), or auto: server above " +
                     std::to_string(escort::tools::kServerDiscoveryAbove) + " scouts")
      ->check(CLI::IsMember({"auto", "simple", "server"}))
      ->capture_default_str();
  app.add_option("--wait", a.wait,
                 "seconds every process waits for the others before tick 0 (default: 30, and 1.5 more per "
                 "scout above 16)")
      ->check(CLI::PositiveNumber);
  escort::app::addSecurityOption(app, a.security);  // passed on; the launcher itself is the monitor
  app.add_flag("--clean-shm", a.clean_only,
               "only remove the Fast DDS shared-memory files in /dev/shm that no process holds, and exit");
}

/// Scout id -> tick from "ID@TICK" arguments. @throws escort::UsageError naming the bad one.
std::map<int, long> parseKills(const std::vector<std::string>& kills, int scouts) {
  std::map<int, long> kill_at;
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
  return kill_at;
}

/// The launch @p a asks for, its defaults filled in. @throws escort::Error on bad input.
escort::tools::LaunchOptions launchOptions(Args& a) {
  const auto config = a.cfg.load();  // validates --config and --set before anything starts
  escort::tools::LaunchOptions o;
  o.scouts = a.scouts >= 0 ? a.scouts : static_cast<int>(config.getInt("mission.scouts"));
  o.domain = escort::wire::resolveDomain(a.domain);
  o.kill_at = parseKills(a.kills, o.scouts);
  o.seed = a.seed;
  o.rate = a.rate;
  o.config_file = a.cfg.file;
  o.sets = a.cfg.sets;
  o.logs = a.log_dir.empty() ? fs::temp_directory_path() / ("escort-launch-" + std::to_string(getpid()))
                             : fs::path(a.log_dir);
  o.report_file = a.report_file.empty() ? (o.logs / "report.json").string() : a.report_file;
  o.picture_file = a.picture_file;
  o.stats_file = a.stats_file;
  o.rss_file = a.rss_file;
  o.map_file = a.map_file;
  o.sched = a.sched;
  o.wall_limit_s = a.wall_limit;
  o.strict = a.strict;
  o.quiet = a.quiet;
  o.discovery = a.discovery;
  o.wait_s = a.wait;
  escort::wire::enableSecurity(a.security, "monitor");  // checks the key directory before anything starts
  if (const auto& files = escort::wire::securityInUse()) o.security_dir = files->identity_ca.parent_path().string();
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  return escort::app::runMain("escort-launch", [&] {
    CLI::App app{
        "escort-launch: run a distributed escort mission on this machine: escort-world, escort-convoy\n"
        "and N escort-scout processes over Fast DDS. Exit 0 when the convoy reaches the goal, whoever\n"
        "died on the way (--strict: 1 on any death), 1 when the mission ends otherwise or a process\n"
        "crashes or fails, 2 on bad input."};
    Args args;
    addOptions(app, args);
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;
    if (args.clean_only) {
      const int removed = escort::tools::removeStaleShm({});
      if (!args.quiet) std::printf("removed %d stale shared-memory files\n", removed);
      return static_cast<int>(escort::app::kExitOk);
    }
    escort::tools::Launcher launcher(launchOptions(args));
    return launcher.run();
  });
}
