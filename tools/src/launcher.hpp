#pragma once
/// @file launcher.hpp
/// @brief escort-launch's supervisor: starts escort-world, escort-convoy and the scouts as processes
/// on this machine, follows the mission on escort/status, kills scouts on schedule, reaps and stops
/// the processes, removes the shared-memory files they left and tells the outcome.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "escort/wire/dds.hpp"

namespace escort::tools {

/// @brief What escort-launch was asked for: its command line, checked.
struct LaunchOptions {
  int domain = 0;
  int scouts = 0;
  std::optional<long long> seed;                             ///< mission.seed for every process, when given
  std::optional<double> rate;                                ///< free-running ticks per second; lockstep when empty
  std::string config_file;                                   ///< --config, passed on to every process
  std::vector<std::string> sets;                             ///< --set key=value, passed on to every process
  std::filesystem::path logs;                                ///< directory of the processes' logs
  std::string report_file;                                   ///< where the world writes its report
  std::string picture_file, stats_file, rss_file, map_file;  ///< optional; empty: none
  std::map<int, long> kill_at;                               ///< scout id -> tick at which to SIGKILL it
  std::string sched;                                         ///< "batch", "other"; empty: batch in lockstep
  double wall_limit_s = 600;                                 ///< seconds the whole mission may take
  bool strict = false;                                       ///< exit 1 on any robot's death, goal or not
  std::string security_dir;                                  ///< --security, passed on; empty: none
  std::string discovery = "auto";                            ///< "auto", "simple" or "server"
  std::optional<double> wait_s;                              ///< --wait for every process; empty: joinWait()
  bool quiet = false;
};

/// @brief Teams larger than this get a discovery server with --discovery auto.
inline constexpr int kServerDiscoveryAbove = 32;
/// @brief The participants' lease (ESCORT_LEASE) with the launcher's discovery server, seconds.
inline constexpr int kServerLeaseS = 8;

/// @brief The seconds every process waits for the others before tick 0 for a team of @p scouts:
/// 30 up to 16 scouts, then 1.5 more per scout (a 64-scout team joins in 30-60 s on 2 cores).
double joinWait(int scouts);

/// @brief Whether @p discovery ("auto", "simple", "server") means a discovery server for @p scouts.
bool serverDiscovery(const std::string& discovery, int scouts);

/// @brief The part a process plays in the mission.
enum class Role { WORLD, CONVOY, SCOUT };

/// @brief One process the launcher started.
struct Child {
  Role role = Role::WORLD;
  int id = 0;        ///< the scout's id; 0 for the world and the convoy
  std::string name;  ///< "escort-world", "escort-convoy", "escort-scout-ID": also its log's name
  pid_t pid = -1;
  std::filesystem::path log;
  bool running = true;
  bool killed_by_us = false;
  long killed_at = -1;  ///< the mission's tick when the launcher SIGKILLed it
  bool lost = false;    ///< a robot that died of a signal from outside (not a crash): the mission goes on
  int status = 0;       ///< its waitpid() status, once it ended
  long peak_rss_kb = 0;
};

/// @brief One mission's processes, from start to clean-up. Each child gets SIGKILL when the launcher
/// dies (PR_SET_PDEATHSIG), so that none flies on as an orphan.
class Launcher {
 public:
  explicit Launcher(LaunchOptions options);
  /// @brief SIGKILLs any process still running (there is one only when run() did not finish).
  ~Launcher();
  Launcher(const Launcher&) = delete;
  Launcher& operator=(const Launcher&) = delete;

  /// @brief Runs the mission to its end (or a stop signal) and cleans up. Returns the exit code:
  /// the world's (kExitOk only when the convoy reached the goal), kExitFailure when another process
  /// failed, the world left no report or the launcher was stopped.
  int run();

 private:
  void prepareFiles();
  void setScheduling() const;
  std::vector<std::string> commonArgs() const;
  std::vector<std::string> worldArgs() const;
  void start(Role role, int id, std::vector<std::string> args);
  void startAll();
  /// @brief With serverDiscovery(): starts fast-discovery-server on loopback and points every
  /// process (this one's monitor too) at it, over UDP only.
  void startDiscoveryServer();
  void stopDiscoveryServer();
  /// @brief The process playing @p role (scout @p id); nullptr when there is none.
  Child* find(Role role, int id = 0);
  const Child* find(Role role, int id = 0) const;
  void openMonitor();
  void supervise();
  void readStatus();
  void killDue();
  void sampleRss();
  void reapEnded();
  /// @brief A world that exited kExitFailure and wrote its report ran a mission that failed: the
  /// outcome line says so, it is no process fault.
  bool missionFailed(const Child& c) const;
  /// @brief Sends @p sig (0: none) to every running process, then reaps them for at most @p grace.
  void stopAll(int sig, std::chrono::milliseconds grace);
  void cleanShm();
  /// @brief Marks the robots the launcher killed in the report's robots_lost ("killed_by_launcher").
  void annotateReport() const;
  /// @brief The "lost: ..." line of the robots that died, and whether any did.
  bool tellLosses() const;
  void writeRss() const;
  int result() const;

  LaunchOptions opt_;
  std::filesystem::path bin_;  // where escort-world, escort-convoy and escort-scout are
  std::set<std::string> shm_before_;
  std::vector<Child> children_;
  pid_t server_pid_ = -1;  // our fast-discovery-server, when running
  std::unique_ptr<wire::Participant> monitor_;  // only for progress lines and scheduled kills
  eprosima::fastdds::dds::DataReader* status_r_ = nullptr;
  long tick_ = -1;              // the mission's last tick seen on escort/status
  bool failed_ = false;         // a process failed that the launcher did not kill
  bool wall_exceeded_ = false;  // the mission outlived --wall-limit: stopped
  std::chrono::steady_clock::time_point last_print_, last_rss_, last_reap_;
};

/// @brief The Fast DDS shared-memory files in /dev/shm (the SHM transport's segments, ports and
/// their semaphores, and the data-sharing pools of bounded-type writers).
std::set<std::string> shmEntries();

/// @brief Removes the files of shmEntries() not in @p before that no live process maps or holds
/// open. Returns how many it removed.
int removeStaleShm(const std::set<std::string>& before);

}  // namespace escort::tools
