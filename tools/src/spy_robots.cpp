#include "spy_robots.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastrtps/rtps/participant/ParticipantDiscoveryInfo.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "convert.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/participant_extras.hpp"
#include "escort/wire/take.hpp"
#include "escort/wire/watch.hpp"
#include "spy_term.hpp"

namespace escort::tools::spy {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

std::pair<std::string, std::string> classifyRobot(const RobotHealth& h, double stale_s) {
  const bool stopped = h.process_state == 'T' || h.process_state == 't';
  if (h.participant_removed) return {"DEAD", "clean exit"};
  if (h.participant_dropped || h.liveliness_lost) {
    if (stopped) return {"STALE", "process stopped"};  // same host: the pid is there, SIGSTOPped
    if (h.participant_dropped || h.process_gone) return {"DEAD", "lease expired"};
    if (h.deadline_missed) return {"DEAD", "deadline missed"};
    return {"STALE", "liveliness lost"};  // the participant lives, the robot writes no pose
  }
  if (h.deadline_missed) return {"DEAD", "deadline missed"};
  if (stopped) return {"STALE", "process stopped"};
  if (h.silent_s > stale_s) return {"STALE", "silent"};
  return {"ALIVE", ""};
}

namespace {

std::string prefixOf(const rtps::GUID_t& g) {
  std::ostringstream s;
  s << g.guidPrefix;
  return s.str();
}

// The /proc state letter of @p pid ('R', 'S', 'T', 'Z', ...), 0 when there is no such process.
char processState(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  if (!pid || !std::getline(in, stat)) return 0;
  const auto close = stat.rfind(')');
  return close != std::string::npos && close + 2 < stat.size() ? stat[close + 2] : 0;
}

std::string hostName() {
  char h[256] = {};
  return ::gethostname(h, sizeof h - 1) == 0 ? h : "";
}

struct Robot {
  int id = 0;
  std::string role, behaviour = "-";
  double x = 0, y = 0;
  std::uint64_t tick = 0;  // the last tick it acted on (report, team), 0 before any
  bool acted = false;
  Clock::time_point seen{};
  std::string prefix;  // its participant's GUID prefix
  std::string host;
  long pid = -1;
  bool have_seq = false, have_pose_seq = false;
  std::uint64_t seq = 0, pose_seq = 0, lost = 0;  // Report.seq, the pose writer's RTPS sequence number
  RobotHealth health;
};

// Listener callbacks record; the main loop takes the samples (no take inside a callback).
class RobotsMonitor : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override;
  void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& s) override;
  void on_requested_deadline_missed(fdds::DataReader*, const fdds::RequestedDeadlineMissedStatus& s) override;

  void onPose(const msg::RobotPose& p, const fdds::SampleInfo& info);
  void onReport(const msg::Report& r, const fdds::SampleInfo& info);
  void onTeam(const msg::TeamPoses& t);
  void onClock(const msg::Clock& c);
  void onStatus(const msg::Status& s);
  Json snapshot(double stale_s, std::uint64_t lost_total);

 private:
  Robot& robot(int id);
  bool plausible(const msg::RobotPose& p);
  static constexpr int kMaxRobotId = 1024;
  std::uint64_t rejected_ = 0;
  void bindWriter(Robot& r, const rtps::GUID_t& writer);
  struct Peer {
    std::string name, host;
    long pid = -1;
    bool removed = false, dropped = false;
  };
  std::mutex mutex_;
  std::map<int, Robot> robots_;
  std::map<std::string, Peer> peers_;                // by GUID prefix
  std::map<rtps::InstanceHandle_t, int> instances_;  // pose instance -> robot id
  std::uint64_t world_tick_ = 0;
  std::string phase_ = "unknown";
  const std::string host_ = hostName();
};

// Samples are untrusted: a robot id or pose no escort robot sends is dropped and counted, so that
// an outsider can neither grow the table without bound nor put NaNs in it.
bool RobotsMonitor::plausible(const msg::RobotPose& p) {
  const bool ok = p.robot_id() >= 0 && p.robot_id() <= kMaxRobotId && std::isfinite(p.x()) && std::isfinite(p.y());
  if (!ok) ++rejected_;
  return ok;
}

Robot& RobotsMonitor::robot(int id) {
  auto& r = robots_[id];
  r.id = id;
  return r;
}

void RobotsMonitor::bindWriter(Robot& r, const rtps::GUID_t& writer) {
  const auto prefix = prefixOf(writer);
  if (r.prefix != prefix) {  // a new process for this robot (a restart): its health starts anew
    r.prefix = prefix;
    r.health = {};
    r.have_seq = r.have_pose_seq = false;
  }
  if (auto it = peers_.find(prefix); it != peers_.end()) {
    r.host = it->second.host;
    r.pid = it->second.pid;
  }
  r.seen = Clock::now();
}

void RobotsMonitor::on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) {
  using S = rtps::ParticipantDiscoveryInfo;
  std::lock_guard lock(mutex_);
  const auto prefix = prefixOf(info.info.m_guid);
  auto& p = peers_[prefix];
  p.name = info.info.m_participantName.to_string();
  for (const auto& prop : info.info.m_properties) {
    if (prop.first() == escort::wire::kPropertyHost) p.host = prop.second();
    if (prop.first() == escort::wire::kPropertyProcess) p.pid = std::strtol(prop.second().c_str(), nullptr, 10);
  }
  p.removed = info.status == S::REMOVED_PARTICIPANT;
  p.dropped = info.status == S::DROPPED_PARTICIPANT;
  for (auto& [id, r] : robots_)
    if (r.prefix == prefix) {
      if (info.status == S::DISCOVERED_PARTICIPANT) r.health = {};  // back (SIGCONT) or first seen
      r.health.participant_removed |= p.removed;
      r.health.participant_dropped |= p.dropped;
    }
}

void RobotsMonitor::on_liveliness_changed(fdds::DataReader* reader, const fdds::LivelinessChangedStatus& s) {
  // The participant hears the other readers' statuses too: only the pose writers' liveliness counts.
  if (reader->get_topicdescription()->get_name() != escort::wire::topic::kPose) return;
  std::lock_guard lock(mutex_);
  const auto prefix = prefixOf(rtps::iHandle2GUID(s.last_publication_handle));
  for (auto& [id, r] : robots_)
    if (r.prefix == prefix) {
      if (s.not_alive_count_change > 0) r.health.liveliness_lost = true;
      if (s.alive_count_change > 0) r.health.liveliness_lost = false;
    }
}

void RobotsMonitor::on_requested_deadline_missed(fdds::DataReader* reader,
                                                 const fdds::RequestedDeadlineMissedStatus& s) {
  if (reader->get_topicdescription()->get_name() != escort::wire::topic::kPose) return;
  std::lock_guard lock(mutex_);
  if (auto it = instances_.find(s.last_instance_handle); it != instances_.end())
    robot(it->second).health.deadline_missed = true;
}

void RobotsMonitor::onPose(const msg::RobotPose& p, const fdds::SampleInfo& info) {
  std::lock_guard lock(mutex_);
  if (!plausible(p)) return;
  auto& r = robot(p.robot_id());
  instances_[info.instance_handle] = p.robot_id();
  bindWriter(r, info.sample_identity.writer_guid());
  r.health.deadline_missed = false;
  const auto sn = static_cast<std::uint64_t>(info.sample_identity.sequence_number().to64long());
  if (r.have_pose_seq && sn > r.pose_seq + 1) r.lost += sn - r.pose_seq - 1;  // poses the spy never got
  r.pose_seq = sn;
  r.have_pose_seq = true;
  r.role = p.role() == msg::CONVOY ? "convoy" : "scout";
  r.behaviour = toJson(p)["behaviour"];
  r.x = p.x();
  r.y = p.y();
  if (p.tick() != msg::HELLO_TICK && (!r.acted || p.tick() > r.tick)) r.tick = p.tick(), r.acted = true;
}

void RobotsMonitor::onReport(const msg::Report& m, const fdds::SampleInfo& info) {
  std::lock_guard lock(mutex_);
  if (!plausible(m.pose()) || m.pose().robot_id() != m.robot_id()) return;
  auto& r = robot(m.robot_id());
  bindWriter(r, info.sample_identity.writer_guid());
  if (r.have_seq && m.seq() > r.seq + 1) r.lost += m.seq() - r.seq - 1;  // a gap: samples the spy never got
  r.seq = m.seq();
  r.have_seq = true;
  r.role = "scout";
  r.behaviour = toJson(m.pose())["behaviour"];
  r.x = m.pose().x();
  r.y = m.pose().y();
  if (!r.acted || m.tick() > r.tick) r.tick = m.tick(), r.acted = true;
}

void RobotsMonitor::onTeam(const msg::TeamPoses& t) {
  std::lock_guard lock(mutex_);
  if (t.poses().empty()) return;
  const auto& c = t.poses()[0];  // the convoy's own pose of the tick
  if (!plausible(c)) return;
  auto& r = robot(c.robot_id());
  r.seen = Clock::now();
  r.role = "convoy";
  r.behaviour = toJson(c)["behaviour"];
  r.x = c.x();
  r.y = c.y();
  if (!r.acted || t.tick() > r.tick) r.tick = t.tick(), r.acted = true;
}

// Clock k carries the pose at tick k-1 of every robot that acted then: the world's own account.
void RobotsMonitor::onClock(const msg::Clock& c) {
  std::lock_guard lock(mutex_);
  world_tick_ = std::max<std::uint64_t>(world_tick_, c.tick());
  const auto now = Clock::now();
  for (const auto& p : c.poses()) {
    if (p.tick() == msg::HELLO_TICK || !plausible(p)) continue;  // a hello: that robot has not acted yet
    auto& r = robot(p.robot_id());
    r.seen = now;
    r.role = p.role() == msg::CONVOY ? "convoy" : "scout";
    r.behaviour = toJson(p)["behaviour"];
    r.x = p.x();
    r.y = p.y();
    if (!r.acted || p.tick() > r.tick) r.tick = p.tick(), r.acted = true;
  }
}

void RobotsMonitor::onStatus(const msg::Status& s) {
  std::lock_guard lock(mutex_);
  world_tick_ = std::max<std::uint64_t>(world_tick_, s.tick());
  phase_ = s.phase() == msg::WAITING ? "waiting" : s.phase() == msg::RUNNING ? "running" : "finished";
}

Json RobotsMonitor::snapshot(double stale_s, std::uint64_t lost_total) {
  std::lock_guard lock(mutex_);
  Json j{{"world_tick", world_tick_},
         {"phase", phase_},
         {"samples_lost_total", lost_total},
         {"rejected_samples", rejected_}};
  j["robots"] = Json::array();
  const auto now = Clock::now();
  for (auto& [id, r] : robots_) {
    r.health.silent_s = std::chrono::duration<double>(now - r.seen).count();
    const char st = r.host == host_ && r.pid > 0 ? processState(r.pid) : 0;
    r.health.process_state = st;
    r.health.process_gone = r.host == host_ && r.pid > 0 && (st == 0 || st == 'Z' || st == 'X');
    const auto [state, cause] = classifyRobot(r.health, stale_s);
    // Lag: ticks the world is ahead beyond the one in flight (the robot acts on tick k after clock k).
    const long long lag = r.acted && world_tick_ > r.tick + 1 ? static_cast<long long>(world_tick_ - r.tick - 1) : 0;
    j["robots"].push_back({{"id", id},
                           {"role", r.role},
                           {"state", state},
                           {"cause", cause},
                           {"behaviour", r.behaviour},
                           {"x", r.x},
                           {"y", r.y},
                           {"tick", r.tick},
                           {"last_seen_s", r.health.silent_s},
                           {"lag_ticks", lag},
                           {"samples_lost", r.lost},
                           {"host", r.host},
                           {"pid", r.pid}});
  }
  return j;
}

struct RobotsOptions {
  double interval = 0.5, seconds = 0, stale = 1.0;
  bool json = false, reports = false;
};

std::string table(const Json& j) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "world tick %llu (%s)   report samples lost (SampleLostStatus, --reports): %llu\n",
                j["world_tick"].get<unsigned long long>(), j["phase"].get<std::string>().c_str(),
                j["samples_lost_total"].get<unsigned long long>());
  out += line;
  std::snprintf(line, sizeof line, "%-5s %-7s %-6s %-16s %-12s %8s %8s %7s %5s %5s %s\n", "ID", "ROLE", "STATE",
                "CAUSE", "BEHAVIOUR", "X", "Y", "SEEN", "LAG", "LOST", "PID@HOST");
  out += line;
  for (const auto& r : j["robots"]) {
    std::snprintf(line, sizeof line, "%-5d %-7s %-6s %-16s %-12s %8.1f %8.1f %6.1fs %5lld %5llu %ld@%s\n",
                  r["id"].get<int>(), r["role"].get<std::string>().c_str(), r["state"].get<std::string>().c_str(),
                  r["cause"].get<std::string>().c_str(), r["behaviour"].get<std::string>().c_str(),
                  r["x"].get<double>(), r["y"].get<double>(), r["last_seen_s"].get<double>(),
                  r["lag_ticks"].get<long long>(), r["samples_lost"].get<unsigned long long>(), r["pid"].get<long>(),
                  r["host"].get<std::string>().c_str());
    out += line;
  }
  return out;
}

int runRobots(const RobotsOptions& o, const Globals& g) {
  RobotsMonitor m;
  auto p = joinDomain(g, &m);
  namespace t = escort::wire::topic;
  auto* pose = p->reader(p->topic<msg::RobotPosePubSubType>(t::kPose), &m,
                         fdds::StatusMask::liveliness_changed() << fdds::StatusMask::requested_deadline_missed());
  auto* status = p->reader(p->topic<msg::StatusPubSubType>(t::kStatus));
  auto* clock = p->reader(p->topic<msg::ClockPubSubType>(t::kClock));
  // Reports and team poses come a robot a tick (8 000 a second in a lockstep mission): only on demand.
  fdds::DataReader* report = o.reports ? p->reader(p->topic<msg::ReportPubSubType>(t::kReport)) : nullptr;
  fdds::DataReader* team = o.reports ? p->reader(p->topic<msg::TeamPosesPubSubType>(t::kTeam)) : nullptr;
  const auto ignore = [](const fdds::SampleInfo&) {};
  const auto start = Clock::now();
  auto next = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.interval));
  while (!escort::wire::stopRequested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    escort::wire::takeEach<msg::RobotPose>(
        pose, [&](const auto& s, const auto& i) { m.onPose(s, i); }, ignore);
    escort::wire::takeEach<msg::Clock>(
        clock, [&](const auto& s, const auto&) { m.onClock(s); }, ignore);
    if (report) {
      escort::wire::takeEach<msg::Report>(
          report, [&](const auto& s, const auto& i) { m.onReport(s, i); }, ignore);
      escort::wire::takeEach<msg::TeamPoses>(
          team, [&](const auto& s, const auto&) { m.onTeam(s); }, ignore);
    }
    escort::wire::takeEach<msg::Status>(
        status, [&](const auto& s, const auto&) { m.onStatus(s); }, ignore);
    if (Clock::now() < next) continue;
    next += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.interval));
    fdds::SampleLostStatus lost;
    if (report)
      escort::wire::okOrWarn(report->get_sample_lost_status(lost), "reading the sample-lost status of escort/report");
    const Json j = m.snapshot(o.stale, static_cast<std::uint64_t>(lost.total_count));
    if (o.json)
      std::cout << j.dump() << "\n" << std::flush;
    else
      redrawInPlace(table(j));
    if (o.seconds > 0 && std::chrono::duration<double>(Clock::now() - start).count() >= o.seconds) break;
  }
  return 0;
}

}  // namespace

Run setupRobots(CLI::App& cmd) {
  auto o = std::make_shared<RobotsOptions>();
  cmd.add_option("--interval", o->interval, "seconds between refreshes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd.add_option("--seconds", o->seconds, "stop after this many seconds (0: at Ctrl-C)")->capture_default_str();
  cmd.add_option("--stale", o->stale, "seconds of silence after which a robot is STALE")->capture_default_str();
  cmd.add_flag("--json", o->json, "one JSON object per refresh instead of the table");
  cmd.add_flag("--reports", o->reports,
               "also read every report and team sample (Report.seq gaps, SampleLostStatus); costs the mission more");
  return [o](const Globals& g) { return runRobots(*o, g); };
}

}  // namespace escort::tools::spy
