#include "launcher.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sched.h>
#include <sys/socket.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "escort/app/cli.hpp"
#include "escort/app/outcome.hpp"
#include "escort/app/report.hpp"
#include "escort/core/error.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/take.hpp"
#include "escort/wire/watch.hpp"

extern char** environ;

namespace escort::tools {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using SteadyClock = std::chrono::steady_clock;

namespace {

// In the child between fork and exec: async-signal-safe calls only. Exits 127 when it cannot exec.
[[noreturn]] void execChild(char* const* args, const char* log, pid_t parent) {
  // A launcher SIGKILLed (no chance to clean up) takes its mission with it: posix_spawn cannot ask this.
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent) _exit(127);  // the parent is gone already
  const int out = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int in = open("/dev/null", O_RDONLY);
  if (out < 0 || in < 0 || dup2(out, STDOUT_FILENO) < 0 || dup2(out, STDERR_FILENO) < 0 || dup2(in, STDIN_FILENO) < 0)
    _exit(127);
  if (out > STDERR_FILENO) close(out);
  if (in > STDERR_FILENO) close(in);
  execve(args[0], args, environ);
  _exit(127);
}

pid_t spawn(const std::vector<std::string>& argv, const fs::path& log) {
  std::vector<char*> args;  // built before fork: the child may not allocate
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  if (access(args[0], X_OK) != 0) throw Error("cannot start " + argv[0] + ": " + std::strerror(errno));
  const std::string log_path = log.string();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw Error("cannot start " + argv[0] + ": " + std::strerror(errno));
  if (pid == 0) execChild(args.data(), log_path.c_str(), parent);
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

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + strsignal(WTERMSIG(status));
  return "ended";
}

bool exitedWith(int status, int code) { return WIFEXITED(status) && WEXITSTATUS(status) == code; }

// A signal whose default action dumps core: the process crashed (a defect), it was not killed.
bool crashed(int status) {
  constexpr int kCoreSignals[] = {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL, SIGTRAP, SIGSYS, SIGQUIT};
  return WIFSIGNALED(status) &&
         std::find(std::begin(kCoreSignals), std::end(kCoreSignals), WTERMSIG(status)) != std::end(kCoreSignals);
}

/// True when @p c has ended (and is reaped: its status recorded).
bool reaped(Child& c) {
  int status = 0;
  if (waitpid(c.pid, &status, WNOHANG) != c.pid) return false;
  c.running = false;
  c.status = status;
  return true;
}

// The /dev/shm files that live processes map or hold open.
std::set<std::string> shmInUse() {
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
  return in_use;
}

// A UDP port on loopback that nobody has bound now (the kernel's choice); 0 when it cannot tell.
int freeLoopbackPort() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return 0;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  int port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  ::close(fd);
  return port;
}

// True once some socket is bound to UDP @p port on loopback or any address (the server listens).
// Read from /proc/net/udp: a probe that binds the port itself could make the server's bind fail.
bool loopbackPortBound(int port) {
  std::ifstream table("/proc/net/udp");
  if (!table) return true;  // cannot tell: go on
  char want[8];
  std::snprintf(want, sizeof want, ":%04X", static_cast<unsigned>(port));
  std::string line;
  std::getline(table, line);  // the header
  while (std::getline(table, line)) {
    std::istringstream fields(line);
    std::string slot, local;
    fields >> slot >> local;  // "0100007F:2E3D": address and port in hex
    if (local.size() == 13 && local.compare(8, 5, want) == 0 &&
        (local.compare(0, 8, "0100007F") == 0 || local.compare(0, 8, "00000000") == 0))
      return true;
  }
  return false;
}

constexpr int kServerAttempts = 3;  // fast-discovery-server starts, each on a newly picked port

// The last non-empty line of @p file, or "no output".
std::string lastLine(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? "no output" : last;
}

std::optional<fs::path> inPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && access((fs::path(dir) / program).c_str(), X_OK) == 0) return fs::path(dir) / program;
  return std::nullopt;
}

}  // namespace

double joinWait(int scouts) { return scouts <= 16 ? 30.0 : 30.0 + 1.5 * (scouts - 16); }

bool serverDiscovery(const std::string& discovery, int scouts) {
  return discovery == "server" || (discovery == "auto" && scouts > kServerDiscoveryAbove);
}

// A SIGKILLed process leaves the data-sharing pools behind too, and `fastdds shm clean` does not
// remove them.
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

// A SIGKILLed participant cannot remove its own files, and `fastdds shm clean` only knows some kinds.
int removeStaleShm(const std::set<std::string>& before) {
  std::set<std::string> candidates;
  for (const auto& n : shmEntries())
    if (!before.count(n)) candidates.insert(n);
  if (candidates.empty()) return 0;
  const auto in_use = shmInUse();
  int removed = 0;
  for (const auto& n : candidates) {
    if (in_use.count(n)) continue;
    std::error_code e;
    if (fs::remove(fs::path("/dev/shm") / n, e)) ++removed;
  }
  return removed;
}

// A clean exit leaves a participant's port file behind when another process still has it open
// to write to: Fast DDS 2.9 caches every port it ever sent to until its participant ends (an
// escort-spy, an outsider), and no process removes it after that (`fastdds shm clean` looks only
// at ports with a lock file). Such a port has no listener, i.e. no "_el" lock file: remove the ones
// this mission created on its domain's ports, even while mapped (their writer can never be heard).
static int removeOrphanPorts(int domain, const std::set<std::string>& before) {
  const eprosima::fastrtps::rtps::PortParameters port;
  const unsigned first = port.portBase + port.domainIDGain * static_cast<unsigned>(domain);
  const unsigned last = first + port.domainIDGain - 1;
  const auto entries = shmEntries();
  int removed = 0;
  for (const auto& n : entries) {
    constexpr std::string_view kPrefix = "fastrtps_port";
    if (before.count(n) || n.rfind(kPrefix, 0) != 0 || n.size() == kPrefix.size()) continue;
    const std::string digits = n.substr(kPrefix.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 5) continue;
    const auto number = static_cast<unsigned>(std::stoul(digits));
    if (number < first || number > last || entries.count(n + "_el")) continue;
    std::error_code e;
    if (fs::remove(fs::path("/dev/shm") / n, e)) ++removed;
  }
  return removed;
}

Launcher::Launcher(LaunchOptions options)
    : opt_(std::move(options)), bin_(fs::canonical("/proc/self/exe").parent_path()) {}

Launcher::~Launcher() {
  for (auto& c : children_)
    if (c.running) {
      ::kill(c.pid, SIGKILL);
      waitpid(c.pid, nullptr, WNOHANG);
    }
  if (server_pid_ > 0) {
    ::kill(server_pid_, SIGKILL);
    waitpid(server_pid_, nullptr, 0);
  }
}

int Launcher::run() {
  prepareFiles();
  setScheduling();
  wire::installStopSignals();
  shm_before_ = shmEntries();
  startDiscoveryServer();
  startAll();
  openMonitor();
  supervise();
  // The world has ended (or we were stopped): the robots follow its last clock; then make sure.
  stopAll(0, wire::stopRequested() || wall_exceeded_ ? 0ms : 8000ms);
  stopAll(SIGTERM, 5000ms);
  stopAll(SIGKILL, 2000ms);
  stopDiscoveryServer();
  cleanShm();
  writeRss();
  return result();
}

void Launcher::prepareFiles() {
  fs::create_directories(opt_.logs);
  fs::remove(opt_.report_file);
}

void Launcher::setScheduling() const {
  // SCHED_BATCH (any user may choose it; children inherit it): no wakeup preemption at each of a
  // lockstep tick's hand-offs between processes. posix_spawnattr cannot set it (glibc: OTHER, FIFO, RR).
  const std::string sched = opt_.sched.empty() ? (opt_.rate ? "other" : "batch") : opt_.sched;
  if (sched != "batch") return;
  sched_param sp{};
  if (sched_setscheduler(0, SCHED_BATCH, &sp) != 0 && !opt_.quiet)
    std::fprintf(stderr, "escort-launch: cannot switch to SCHED_BATCH (%s); going on\n", std::strerror(errno));
}

std::vector<std::string> Launcher::commonArgs() const {
  std::vector<std::string> common = {"--domain", std::to_string(opt_.domain)};
  if (!opt_.config_file.empty()) common.insert(common.end(), {"--config", opt_.config_file});
  for (const auto& s : opt_.sets) common.insert(common.end(), {"--set", s});
  common.insert(common.end(), {"--set", "mission.scouts=" + std::to_string(opt_.scouts)});
  if (opt_.seed) common.insert(common.end(), {"--set", "mission.seed=" + std::to_string(*opt_.seed)});
  if (!opt_.security_dir.empty()) common.insert(common.end(), {"--security", opt_.security_dir});
  const double wait = opt_.wait_s.value_or(joinWait(opt_.scouts));
  if (wait != 30.0) {  // 30 s: every process's own default
    char text[32];
    std::snprintf(text, sizeof text, "%g", wait);
    common.insert(common.end(), {"--wait", text});
  }
  return common;
}

std::vector<std::string> Launcher::worldArgs() const {
  std::vector<std::string> args = {"--report", opt_.report_file, "--scouts", std::to_string(opt_.scouts)};
  if (opt_.rate) args.insert(args.end(), {"--rate", std::to_string(*opt_.rate)});
  if (!opt_.picture_file.empty()) args.insert(args.end(), {"--picture", opt_.picture_file});
  if (!opt_.stats_file.empty()) args.insert(args.end(), {"--stats", opt_.stats_file});
  if (!opt_.map_file.empty()) args.insert(args.end(), {"--map", opt_.map_file});
  // Status ten times a second is too coarse for kills at a given tick.
  if (!opt_.kill_at.empty()) args.insert(args.end(), {"--status-every", "1"});
  return args;
}

void Launcher::start(Role role, int id, std::vector<std::string> args) {
  const char* program = role == Role::WORLD ? "escort-world" : role == Role::CONVOY ? "escort-convoy" : "escort-scout";
  const std::string name = role == Role::SCOUT ? std::string(program) + "-" + std::to_string(id) : program;
  args.insert(args.begin(), (bin_ / program).string());
  const auto common = commonArgs();
  args.insert(args.end(), common.begin(), common.end());
  Child c{role, id, name, -1, opt_.logs / (name + ".log")};
  c.pid = spawn(args, c.log);
  if (!opt_.quiet) std::printf("started %-16s pid %d\n", name.c_str(), c.pid);
  children_.push_back(c);
}

// Simple discovery costs every pair of participants its announcements and endpoint exchange: at
// 64 scouts on 2 cores the team never got to tick 0. A server on loopback makes it one exchange per
// participant. Over UDP only: at 64 on shared memory no report reached the convoy in 5 s.
namespace {
void clientSettings() {
  if (const char* t = std::getenv("ESCORT_TRANSPORT"); !t || !*t) ::setenv("ESCORT_TRANSPORT", "udp", 1);
  // The server drops a client it has not heard for a lease: at 1 s and load 30 it dropped the convoy
  // and scouts over and over. The world sees deaths by the pose topic's own 1 s liveliness.
  ::setenv("ESCORT_LEASE", std::to_string(kServerLeaseS).c_str(), 0);
}
}  // namespace

void Launcher::startDiscoveryServer() {
  if (!serverDiscovery(opt_.discovery, opt_.scouts)) return;
  if (const char* given = std::getenv("ROS_DISCOVERY_SERVER"); given && *given) {
    clientSettings();
    if (!opt_.quiet) std::printf("discovery server %s (ROS_DISCOVERY_SERVER), UDP only\n", given);
    return;
  }
  const auto exe = inPath("fast-discovery-server");
  if (!exe) throw Error("--discovery server: fast-discovery-server (Fast DDS's tools) is not in PATH; use --discovery simple");
  // The port is free when picked, not when the server binds it: another socket can take it between.
  const auto log = opt_.logs / "fast-discovery-server.log";
  int port = 0;
  for (int attempt = 1; server_pid_ < 0; ++attempt) {
    port = freeLoopbackPort();
    if (port == 0) throw Error("--discovery server: no free UDP port on 127.0.0.1");
    server_pid_ = spawn({exe->string(), "-i", "0", "-l", "127.0.0.1", "-p", std::to_string(port)}, log);
    const auto until = SteadyClock::now() + 5s;
    // Bound, and still running a moment later: a server that lost the port to another socket exits.
    for (int bound = 0; bound < 5; bound += loopbackPortBound(port)) {
      int status = 0;
      if (waitpid(server_pid_, &status, WNOHANG) == server_pid_) {
        server_pid_ = -1;
        const std::string why = "fast-discovery-server on 127.0.0.1:" + std::to_string(port) + " " + describe(status) +
                                " (" + lastLine(log) + ")";
        if (attempt == kServerAttempts) throw Error(why + "; see " + log.string());
        std::fprintf(stderr, "escort-launch: %s; trying another port\n", why.c_str());
        break;
      }
      if (SteadyClock::now() > until) throw Error("fast-discovery-server did not listen on 127.0.0.1:" + std::to_string(port) + " in 5 s");
      std::this_thread::sleep_for(20ms);
    }
  }
  const std::string where = "127.0.0.1:" + std::to_string(port);
  ::setenv("ROS_DISCOVERY_SERVER", where.c_str(), 1);  // Fast DDS makes every participant its client
  clientSettings();
  if (!opt_.quiet) std::printf("discovery server on %s (pid %d), UDP only\n", where.c_str(), server_pid_);
}

void Launcher::stopDiscoveryServer() {
  if (server_pid_ <= 0) return;
  ::kill(server_pid_, SIGTERM);
  const auto until = SteadyClock::now() + 2s;
  while (waitpid(server_pid_, nullptr, WNOHANG) != server_pid_) {
    if (SteadyClock::now() > until) {
      ::kill(server_pid_, SIGKILL);
      waitpid(server_pid_, nullptr, 0);
      break;
    }
    std::this_thread::sleep_for(20ms);
  }
  server_pid_ = -1;
}

void Launcher::startAll() {
  start(Role::WORLD, 0, worldArgs());
  start(Role::CONVOY, 0, {});
  for (int id = 1; id <= opt_.scouts; ++id) start(Role::SCOUT, id, {"--id", std::to_string(id)});
  if (!opt_.quiet) std::printf("domain %d, logs in %s\n", opt_.domain, opt_.logs.c_str());
  std::fflush(stdout);
}

const Child* Launcher::find(Role role, int id) const {
  for (const auto& c : children_)
    if (c.role == role && c.id == id) return &c;
  return nullptr;
}

Child* Launcher::find(Role role, int id) {
  return const_cast<Child*>(static_cast<const Launcher*>(this)->find(role, id));
}

void Launcher::openMonitor() {
  // Quiet and without kills the launcher joins no domain: one participant fewer for all to discover.
  if (opt_.quiet && opt_.kill_at.empty()) return;
  monitor_ = std::make_unique<wire::Participant>(opt_.domain, "escort-launch");
  status_r_ = monitor_->reader(monitor_->topic<msg::StatusPubSubType>(wire::topic::kStatus));
}

void Launcher::supervise() {
  last_print_ = SteadyClock::now() - 10s;
  last_rss_ = last_reap_ = SteadyClock::now();
  const auto wall_end = SteadyClock::now() + std::chrono::duration<double>(opt_.wall_limit_s);
  const Child* world = find(Role::WORLD);
  while (world->running && !wire::stopRequested()) {
    if (SteadyClock::now() > wall_end) {  // no mission may hang its launcher for ever
      wall_exceeded_ = true;
      std::printf("escort-launch: the mission exceeded its wall limit of %.0f s (--wall-limit); stopping it\n",
                  opt_.wall_limit_s);
      std::fflush(stdout);
      return;
    }
    if (!status_r_)
      std::this_thread::sleep_for(50ms);
    else
      status_r_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
    readStatus();
    killDue();
    sampleRss();
    if (SteadyClock::now() - last_reap_ < 50ms) continue;  // reap 20 times a second
    last_reap_ = SteadyClock::now();
    reapEnded();
  }
}

void Launcher::readStatus() {
  if (!status_r_) return;
  msg::Status st;
  eprosima::fastdds::dds::SampleInfo info;
  for (wire::TakeStatus ts; (ts = wire::takeNext(status_r_, st, info)) != wire::TakeStatus::NONE;) {
    if (ts != wire::TakeStatus::OK) continue;  // an undecodable sample (consumed): not the world's
    tick_ = static_cast<long>(st.tick());
    if (opt_.quiet || SteadyClock::now() - last_print_ <= 1s) continue;
    std::printf("tick %5ld  to goal %7.1f cells  convoy contacts %3u  scout contacts %4u\n", tick_,
                st.distance_to_goal(), st.convoy_contacts(), st.scout_contacts());
    std::fflush(stdout);
    last_print_ = SteadyClock::now();
  }
}

void Launcher::killDue() {
  for (auto it = opt_.kill_at.begin(); it != opt_.kill_at.end();) {
    if (tick_ < it->second) {
      ++it;
      continue;
    }
    Child* c = find(Role::SCOUT, it->first);
    if (c && c->running) {
      ::kill(c->pid, SIGKILL);
      c->killed_by_us = true;
      c->killed_at = tick_;
      std::printf("killed %s (pid %d) at tick %ld\n", c->name.c_str(), c->pid, tick_);
      std::fflush(stdout);
    }
    it = opt_.kill_at.erase(it);
  }
}

void Launcher::sampleRss() {
  if (SteadyClock::now() - last_rss_ <= 500ms) return;
  for (auto& c : children_)
    if (c.running) c.peak_rss_kb = std::max(c.peak_rss_kb, rssKb(c.pid));
  last_rss_ = SteadyClock::now();
}

bool Launcher::missionFailed(const Child& c) const {
  // A mission that ended short of the goal: the world wrote its report and every process says 1.
  return exitedWith(c.status, app::kExitFailure) && fs::exists(opt_.report_file);
}

void Launcher::reapEnded() {
  for (auto& c : children_) {
    if (!c.running || !reaped(c)) continue;
    if (exitedWith(c.status, 0) || c.killed_by_us || missionFailed(c)) continue;
    if (c.role != Role::WORLD && WIFSIGNALED(c.status) && !crashed(c.status)) {  // killed from outside
      c.lost = true;
      std::printf("%s (pid %d) lost: %s; the mission goes on\n", c.name.c_str(), c.pid, describe(c.status).c_str());
      std::fflush(stdout);
      continue;
    }
    failed_ = true;
    std::printf("%s (pid %d) %s:\n%s", c.name.c_str(), c.pid, describe(c.status).c_str(), tail(c.log, 8).c_str());
    std::fflush(stdout);
  }
}

void Launcher::stopAll(int sig, std::chrono::milliseconds grace) {
  for (auto& c : children_)
    if (c.running) {
      if (sig != 0 && !wire::stopRequested() &&
          !wall_exceeded_)  // a process that outlives its mission is a defect: say so
        std::fprintf(stderr, "escort-launch: %s (pid %d) has not exited; sending %s (its log: %s)\n", c.name.c_str(),
                     c.pid, sig == SIGTERM ? "SIGTERM" : "SIGKILL", c.log.c_str());
      ::kill(c.pid, sig);
    }
  const auto until = SteadyClock::now() + grace;
  while (SteadyClock::now() < until) {
    bool any = false;
    for (auto& c : children_)
      if (c.running && !reaped(c)) any = true;
    if (!any) return;
    std::this_thread::sleep_for(20ms);
  }
}

void Launcher::cleanShm() {
  // SIGKILL leaves Fast DDS shared-memory segments behind: remove the ones nobody holds.
  const fs::path fastdds = "/usr/bin/fastdds";
  if (fs::exists(fastdds)) {
    const pid_t p = spawn({fastdds.string(), "shm", "clean"}, opt_.logs / "shm-clean.log");
    int s = 0;
    waitpid(p, &s, 0);
  }
  monitor_.reset();  // our own participant goes too, then what nobody holds is stale
  const int removed = removeStaleShm(shm_before_) + removeOrphanPorts(opt_.domain, shm_before_);
  if (!opt_.quiet && removed) std::printf("removed %d stale shared-memory files\n", removed);
}

void Launcher::writeRss() const {
  if (opt_.rss_file.empty()) return;
  nlohmann::ordered_json j;
  for (const auto& c : children_) j[c.name] = c.peak_rss_kb / 1024.0;
  std::ofstream(opt_.rss_file) << j.dump(2) << "\n";
}

int Launcher::result() const {
  if (wall_exceeded_) {
    std::printf("stopped at the wall limit; logs in %s\n", opt_.logs.c_str());
    return app::kExitFailure;
  }
  if (wire::stopRequested()) {
    std::printf("stopped; logs in %s\n", opt_.logs.c_str());
    return app::kExitFailure;
  }
  const Child& world = *find(Role::WORLD);
  const int world_code = WIFEXITED(world.status) ? WEXITSTATUS(world.status) : app::kExitFailure;
  if ((world_code != app::kExitOk && !missionFailed(world)) || !fs::exists(opt_.report_file)) {
    std::printf("escort-world %s; no report. Logs in %s\n", describe(world.status).c_str(), opt_.logs.c_str());
    return world_code == app::kExitOk ? app::kExitFailure : world_code;
  }
  annotateReport();
  std::ostringstream text;
  text << std::ifstream(opt_.report_file).rdbuf();
  const auto summary = app::reportSummary(text.str());
  std::printf("%s\n", app::outcomeLine(summary).c_str());
  const bool deaths = tellLosses();
  std::printf("report: %s\n", opt_.report_file.c_str());
  if (!opt_.picture_file.empty()) std::printf("picture: %s\n", opt_.picture_file.c_str());
  int code = std::max(world_code, app::exitCodeOf(summary.outcome));
  if (opt_.strict && deaths) {
    std::printf("escort-launch --strict: a robot died; exit 1\n");
    code = std::max(code, static_cast<int>(app::kExitFailure));
  }
  return failed_ ? std::max(code, static_cast<int>(app::kExitFailure)) : code;
}

// Only the launcher knows which deaths it caused: the world saw a lease expire.
void Launcher::annotateReport() const {
  std::map<int, long> killed;
  for (const auto& c : children_)
    if (c.killed_by_us) killed[c.role == Role::SCOUT ? c.id : 0] = c.killed_at;
  if (killed.empty()) return;
  std::ostringstream text;
  text << std::ifstream(opt_.report_file).rdbuf();
  try {
    const auto annotated = app::annotateLost(text.str(), killed, "killed_by_launcher");
    std::ofstream(opt_.report_file) << annotated << "\n";
  } catch (const std::exception& e) {
    std::printf("escort-launch: cannot mark the killed robots in %s: %s\n", opt_.report_file.c_str(), e.what());
  }
}

bool Launcher::tellLosses() const {
  std::ostringstream text;
  text << std::ifstream(opt_.report_file).rdbuf();
  std::string line;
  try {
    const auto report = nlohmann::json::parse(text.str());
    for (const auto& e : report.at("robots_lost"))
      line += (line.empty() ? "" : ", ") + wire::robotParticipantName(e.at("id").get<int>()) + " at tick " +
              std::to_string(e.at("tick").get<long>()) + " (" + e.at("cause").get<std::string>() + ")";
  } catch (const std::exception&) {
    line = "(the report has no readable robots_lost)";
  }
  bool died = !line.empty();
  for (const auto& c : children_) died = died || c.killed_by_us || c.lost;
  if (!line.empty()) std::printf("lost: %s\n", line.c_str());
  return died;
}

}  // namespace escort::tools
