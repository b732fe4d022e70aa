#include "world_app.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "escort/app/cli.hpp"
#include "escort/app/map_png.hpp"
#include "escort/app/outcome.hpp"
#include "escort/app/report.hpp"
#include "escort/core/error.hpp"
#include "escort/core/mission.hpp"
#include "escort/core/render.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/convert.hpp"
#include "escort/wire/mission.hpp"
#include "escort/wire/take.hpp"
#include "escort/wire/timing.hpp"

namespace escort::world {

namespace fdds = eprosima::fastdds::dds;
using SteadyClock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// wire::timing::kConvoyGrace in whole seconds, for the log.
constexpr long long kConvoyGraceS =
    std::chrono::duration_cast<std::chrono::seconds>(wire::timing::kConvoyGrace).count();

void PoseInbox::expect(std::uint64_t tick) {
  std::lock_guard lock(mutex_);
  tick_ = tick;
  team_window_.advance(tick);
  for (const auto& s : inbox_)
    if (s.source == Source::TEAM && s.team_tick == tick) woken_ = true;
}

std::vector<PoseInbox::Sample> PoseInbox::take() {
  std::lock_guard lock(mutex_);
  return std::exchange(inbox_, {});
}

void PoseInbox::wait(double seconds) {
  std::unique_lock lock(mutex_);
  cv_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return woken_; });
  woken_ = false;
}

void PoseInbox::wake() {
  {
    std::lock_guard lock(mutex_);
    woken_ = true;
  }
  cv_.notify_one();
}

namespace {
// Topic names as strings once: a rejection's counter key costs no allocation per sample.
const std::string kTeamTopic = wire::topic::kTeam, kPoseTopic = wire::topic::kPose, kReportTopic = wire::topic::kReport,
                  kPlanTopic = wire::topic::kPlan;

std::string guidText(const eprosima::fastrtps::rtps::GUID_t& g) {
  std::ostringstream out;
  out << g;
  return out.str();
}
}  // namespace

void PoseInbox::setLimits(const wire::Limits& limits) {
  limits_ = limits;
  convoy_gate_.emplace(limits);
}

bool PoseInbox::takeConvoyRejoin() {
  std::lock_guard lock(mutex_);
  return std::exchange(convoy_rejoined_, false);
}

bool PoseInbox::fromConvoy(const eprosima::fastrtps::rtps::GUID_t& writer) {
  std::lock_guard lock(mutex_);
  return convoy_ && *convoy_ == writer.guidPrefix;
}

void PoseInbox::reject(const std::string& topic, wire::Reason reason, const eprosima::fastrtps::rtps::GUID_t& writer) {
  if (rejections_.note(topic, reason, writer))
    std::fprintf(stderr, "escort-world: rejected %s sample from %s: %s\n", topic.c_str(), guidText(writer).c_str(),
                 wire::toString(reason));
}

wire::Reason PoseInbox::checkTeam(const msg::TeamPoses& m, const eprosima::fastrtps::rtps::GUID_t& writer) {
  if (auto r = wire::validate(m, limits_); r != wire::Reason::OK) return r;
  if (!convoy_ || *convoy_ != writer.guidPrefix) return wire::Reason::WRONG_WRITER;
  if (auto r = team_window_.check(m.tick()); r != wire::Reason::OK) return r;
  if (patches_from_ == writer.guidPrefix)  // the counts of one convoy never go back
    if (auto r = patch_gate_.check(m.patches_sent(), m.patches_received()); r != wire::Reason::OK) return r;
  return convoy_gate_->check(m.poses().front());  // a convoy at the goal in one jump is forged
}

void PoseInbox::takePatches(const msg::TeamPoses& m, const eprosima::fastrtps::rtps::GuidPrefix_t& convoy) {
  if (patches_from_ != convoy) {
    patches_base_.sent += patches_last_.sent;
    patches_base_.received += patches_last_.received;
    patches_last_ = {};
    patch_gate_ = {};
    patches_from_ = convoy;
  }
  patch_gate_.accept(m.patches_sent(), m.patches_received());
  patches_last_ = {m.patches_sent(), m.patches_received()};
}

app::PatchCounts PoseInbox::patches() {
  std::lock_guard lock(mutex_);
  return {patches_base_.sent + patches_last_.sent, patches_base_.received + patches_last_.received};
}

std::string PoseInbox::takeCause(int id) {
  std::lock_guard lock(mutex_);
  const auto it = causes_.find(id);
  if (it == causes_.end()) return {};
  auto cause = std::move(it->second);
  causes_.erase(it);
  return cause;
}

void PoseInbox::takeTeam(fdds::DataReader* reader) {
  bool wake_up = false;
  wire::takeEach<msg::TeamPoses>(
      reader,
      [&](msg::TeamPoses& m, const fdds::SampleInfo& info) {
        std::unique_lock lock(mutex_);
        if (auto r = checkTeam(m, info.sample_identity.writer_guid()); r != wire::Reason::OK) {
          lock.unlock();
          reject(kTeamTopic, r, info.sample_identity.writer_guid());
          return;
        }
        takePatches(m, info.sample_identity.writer_guid().guidPrefix);
        for (auto& pose : m.poses()) {
          Sample s;
          s.source = Source::TEAM;
          s.pose = std::move(pose);
          s.team_tick = m.tick();
          inbox_.push_back(std::move(s));
        }
        if (m.tick() == tick_) wake_up = woken_ = true;
      },
      [&](const fdds::SampleInfo& info) {
        reject(kTeamTopic, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
      });
  if (wake_up) cv_.notify_one();
}

void PoseInbox::takeReports(fdds::DataReader* reader) {
  wire::takeEach<msg::Report>(
      reader,
      [&](msg::Report& m, const fdds::SampleInfo& info) {
        const auto& writer = info.sample_identity.writer_guid();
        auto r = wire::validate(m, limits_);
        if (r == wire::Reason::OK) r = ids_.check(m.robot_id(), writer);
        if (r != wire::Reason::OK) return reject(kReportTopic, r, writer);
        Sample s;
        s.source = Source::REPORT;
        s.cells = std::move(m.cell_index());
        std::lock_guard lock(mutex_);
        inbox_.push_back(std::move(s));
      },
      [&](const fdds::SampleInfo& info) {
        reject(kReportTopic, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
      });
}

void PoseInbox::takePoses(fdds::DataReader* reader) {
  bool wake_up = false;
  wire::takeEach<msg::RobotPose>(
      reader,
      [&](msg::RobotPose& m, const fdds::SampleInfo& info) {
        const auto& writer = info.sample_identity.writer_guid();
        auto r = wire::validate(m, limits_);
        if (r == wire::Reason::OK) r = ids_.claim(m.robot_id(), writer);  // a live robot's id is its own
        if (r != wire::Reason::OK) return reject(kPoseTopic, r, writer);
        Sample s;
        s.pose = m;
        s.publication = info.publication_handle;
        std::lock_guard lock(mutex_);
        pose_writers_[info.publication_handle] = m.robot_id();
        if (m.robot_id() == kConvoyId) {
          if (convoy_ && *convoy_ != writer.guidPrefix) convoy_rejoined_ = wake_up = woken_ = true;
          convoy_ = writer.guidPrefix;
        }
        if (m.tick() == msg::HELLO_TICK) wake_up = woken_ = true;
        inbox_.push_back(std::move(s));
      },
      [&](const fdds::SampleInfo& info) {
        reject(kPoseTopic, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
      });
  if (wake_up) cv_.notify_one();
}

void PoseInbox::on_data_available(fdds::DataReader* reader) {
  if (reader == team_reader_)
    takeTeam(reader);
  else if (reader == report_reader_)
    takeReports(reader);
  else
    takePoses(reader);
}

void PoseInbox::on_liveliness_changed(fdds::DataReader* reader, const fdds::LivelinessChangedStatus& status) {
  if (status.not_alive_count_change > 0) {  // the cause first: the main thread may see the death at once
    std::lock_guard lock(mutex_);
    if (auto it = pose_writers_.find(status.last_publication_handle); it != pose_writers_.end())
      causes_[it->second] = "lease_expired";
  }
  PeerWatch::on_liveliness_changed(reader, status);
  if (status.not_alive_count_change <= 0 && status.alive_count_change >= 0) return;      // not a death
  ids_.release(eprosima::fastrtps::rtps::iHandle2GUID(status.last_publication_handle));  // its ids are free again
  wake();
}

void PoseInbox::on_participant_discovery(fdds::DomainParticipant* participant,
                                         eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using S = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  const bool gone = info.status != S::DISCOVERED_PARTICIPANT;
  if (gone) ids_.release(info.info.m_guid);
  if (const int id = wire::robotIdOfParticipant(info.info.m_participantName.to_string());
      id >= 0 && (info.status == S::REMOVED_PARTICIPANT || info.status == S::DROPPED_PARTICIPANT)) {
    std::lock_guard lock(mutex_);  // a goodbye, or a lease that ran out
    causes_[id] = info.status == S::REMOVED_PARTICIPANT ? "clean_exit" : "lease_expired";
  }
  PeerWatch::on_participant_discovery(participant, std::move(info));
  if (gone) wake();
}

WorldApp::WorldApp(const Config& config, TerrainMap map, WorldOptions options)
    : config_(config),
      params_(missionParams(config)),
      opt_(std::move(options)),
      world_(std::move(map), params_),
      stall_timeout_(config_.getDouble("mission.stall_timeout")),
      known_(world_.map().width(), world_.map().height(), 0) {
  limits_ = wire::limitsFor(params_, world_.map().width(), world_.map().height());
  // Lockstep: the team is 1..mission.scouts (a fake hello would hold every tick); free-running
  // missions take late joiners of any id the schema allows.
  if (!opt_.rate_hz) limits_.max_robot_id = params_.scouts;
  watch_.setLimits(limits_);
  participant_ = std::make_unique<wire::Participant>(opt_.domain, wire::kWorldParticipantName, &watch_);
  auto& p = *participant_;
  clock_w_ = p.writer(p.topic<msg::ClockPubSubType>(wire::topic::kClock));
  terrain_w_ = p.writer(p.topic<msg::TerrainTilePubSubType>(wire::topic::kTerrain));
  mission_w_ = p.writer(p.topic<msg::MissionConfigPubSubType>(wire::topic::kMission));
  intruders_w_ = p.writer(p.topic<msg::IntrudersPubSubType>(wire::topic::kIntruders));
  status_w_ = p.writer(p.topic<msg::StatusPubSubType>(wire::topic::kStatus));
  // The listener tells its readers apart by pointer: it is attached once it knows them.
  if (!opt_.picture_file.empty()) {  // the picture needs the plan and what was sensed
    plan_r_ = p.reader(p.topic<msg::PlanPubSubType>(wire::topic::kPlan));
    report_r_ = p.reader(p.topic<msg::ReportPubSubType>(wire::topic::kReport));
  }
  team_r_ = p.reader(p.topic<msg::TeamPosesPubSubType>(wire::topic::kTeam));
  watch_.setReaders(team_r_, report_r_);
  wire::check(team_r_->set_listener(&watch_, fdds::StatusMask::data_available()), "set_listener on escort/team");
  if (report_r_)
    wire::check(report_r_->set_listener(&watch_, fdds::StatusMask::data_available()), "set_listener on escort/report");
  belief_ = std::make_unique<BeliefRecord>(p);
  robot_rejections_ = std::make_unique<RobotRejections>(p);
  pose_r_ = p.reader(p.topic<msg::RobotPosePubSubType>(wire::topic::kPose), &watch_,
                     fdds::StatusMask::liveliness_changed() << fdds::StatusMask::data_available());
  reannounce_ = std::make_unique<wire::ReannounceWhileStalled>(p, "escort-world");
}

WorldApp::~WorldApp() = default;

void WorldApp::drainPoses(std::uint64_t tick, std::map<int, RobotState>* got, bool* team_came) {
  for (auto& s : watch_.take()) {
    const auto& m = s.pose;
    const int id = m.robot_id();
    switch (s.source) {
      case PoseInbox::Source::REPORT:
        for (auto i : s.cells)
          if (i < known_.size()) known_.at(i) = 1;
        break;
      case PoseInbox::Source::POSE:                    // a hello, or the pose a robot rewrites for its liveliness
        if (id == kConvoyId) convoy_suspect_.reset();  // alive after all
        watch_.bind(s.publication, id);
        if (m.tick() == msg::HELLO_TICK && !current_.count(id)) joining_[id] = wire::fromMsg(m);
        break;
      case PoseInbox::Source::TEAM:
        if (id == kConvoyId) convoy_suspect_.reset();
        if (!got || !(s.team_tick == tick || opt_.rate_hz)) break;  // free-running: the latest
        if (team_came) *team_came = true;
        if (current_.count(id)) (*got)[id] = wire::fromMsg(m);
        break;
    }
  }
}

void WorldApp::drainPlan() {
  if (!plan_r_) return;
  wire::takeEach<msg::Plan>(
      plan_r_,
      [&](const msg::Plan& plan, const fdds::SampleInfo& info) {
        const auto& writer = info.sample_identity.writer_guid();
        auto r = wire::validate(plan, limits_);
        if (r == wire::Reason::OK && !watch_.fromConvoy(writer)) r = wire::Reason::WRONG_WRITER;
        if (r != wire::Reason::OK) return watch_.reject(kPlanTopic, r, writer);
        plan_.clear();
        for (const auto& w : plan.path()) plan_.push_back({w.x(), w.y()});
      },
      [&](const fdds::SampleInfo& info) {
        watch_.reject(kPlanTopic, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
      });
}

void WorldApp::dropDead() {
  for (int id : watch_.takeDead()) {
    auto cause = watch_.takeCause(id);
    if (id == kConvoyId) {  // the mission hangs on the convoy: give it a grace period to show life
      if (!convoy_suspect_) {
        convoy_suspect_ = SteadyClock::now();
        convoy_cause_ = std::move(cause);
        if (!opt_.quiet)
          std::fprintf(stderr, "escort-world: the convoy's liveliness was lost; waiting %lld s for it\n",
                       kConvoyGraceS);
      }
      continue;
    }
    joining_.erase(id);
    if (!current_.erase(id)) {  // dropped already (the relay named it no more, or a writer went): a cause now?
      const auto last = std::find_if(lost_.rbegin(), lost_.rend(), [id](const auto& l) { return l.id == id; });
      if (last != lost_.rend() && last->cause.empty()) last->cause = std::move(cause);
      continue;
    }
    noteLost(id, cause, "lease_expired");  // a writer gone while alive: its participant's event tells why
    if (!opt_.quiet)
      std::fprintf(stderr, "escort-world: %s lost (%s); dropped from the roster\n",
                   wire::robotParticipantName(id).c_str(), cause.empty() ? "its pose writer went" : cause.c_str());
  }
}

void WorldApp::noteLost(int id, std::string cause, const char* unknown) {
  const std::chrono::duration<double> now = std::chrono::system_clock::now().time_since_epoch();
  lost_.push_back({id, static_cast<long>(k_), std::move(cause), now.count(), std::nullopt});
  unknown_cause_.push_back(unknown);
}

void WorldApp::noteRejoins() {
  for (const auto& [id, s] : joining_) {
    const auto last = std::find_if(lost_.rbegin(), lost_.rend(), [id = id](const auto& l) { return l.id == id; });
    if (last != lost_.rend() && !last->rejoined_tick) last->rejoined_tick = static_cast<long>(k_) + 1;
  }
}

void WorldApp::publishClock(std::uint64_t tick, bool finished) {
  msg::Clock c;
  c.tick(tick);
  for (const auto& [id, s] : current_) {
    c.roster().push_back(id);
    c.poses().push_back(wire::toMsg(s, tick - 1));
  }
  c.reporters(std::vector<int32_t>(reporters_.begin(), reporters_.end()));
  for (const auto& s : world_.intruders()) c.intruders().push_back(wire::toMsg(s));
  c.lockstep(!opt_.rate_hz.has_value());
  c.finished(finished);
  const auto t0 = SteadyClock::now();
  if (!clock_w_->write(&c)) throw std::runtime_error("DDS: write on escort/clock failed");
  // Fast DDS 2.9 can block a write for seconds right after a peer was killed or stopped: say so.
  if (const auto took = SteadyClock::now() - t0; took > 50ms)
    std::fprintf(stderr, "escort-world: writing the clock of tick %llu took %.0f ms\n",
                 static_cast<unsigned long long>(tick), std::chrono::duration<double, std::milli>(took).count());
  // escort/intruders is for monitors (the robots sense from the clock): skip the copy, the
  // serialisation and the history work of every tick while nobody listens.
  if (wire::matchedReaders(intruders_w_) > 0 || finished) {
    msg::Intruders in;
    in.tick(tick);
    in.intruders(c.intruders());
    if (!intruders_w_->write(&in)) wire::okOrWarn(ReturnCode_t::RETCODE_ERROR, "write on escort/intruders");
  }
}

void WorldApp::fillRejected(msg::Status& s) const {
  s.rejected(wire::toRejectionMsgs(robot_rejections_->merged(watch_.rejections().snapshot()), kMaxRejectionEntries));
}

void WorldApp::publishStatus(std::uint64_t tick, msg::MissionPhase phase, const std::string& report) {
  msg::Status s;
  s.tick(tick);
  s.phase(phase);
  const auto& m = world_.metrics();
  if (auto it = current_.find(kConvoyId); it != current_.end()) {
    s.convoy_x(it->second.pose.x);
    s.convoy_y(it->second.pose.y);
    s.distance_to_goal(world_.distanceToGoal(it->second.pose));
  }
  s.convoy_contacts(static_cast<std::uint32_t>(m.convoy_contacts));
  s.scout_contacts(static_cast<std::uint32_t>(m.scout_contacts));
  s.report_json(report);
  fillRejected(s);
  if (!status_w_->write(&s)) wire::okOrWarn(ReturnCode_t::RETCODE_ERROR, "write on escort/status");
}

bool WorldApp::waitForTeam() {
  const auto deadline = SteadyClock::now() + std::chrono::duration<double>(opt_.wait_s);
  int last_count = -1;
  while (!wire::stopRequested()) {
    watch_.wait(0.05);
    // No robot's terrain reader, or no robot's pose writer, matched: the server may have lost ours.
    reannounce_->poll([this] { return wire::matchedReaders(terrain_w_) == 0 || wire::matchedWriters(pose_r_) == 0; });
    drainPoses(0, nullptr, nullptr);
    dropDead();
    const int scouts = static_cast<int>(
        std::count_if(joining_.begin(), joining_.end(), [](auto& kv) { return kv.first != kConvoyId; }));
    const bool convoy = joining_.count(kConvoyId) > 0;
    if (!opt_.quiet && scouts + convoy != last_count) {
      std::fprintf(stderr, "escort-world: waiting for the team: convoy %s, %d of %d scouts\n",
                   convoy ? "ready" : "missing", scouts, opt_.scouts);
      last_count = scouts + convoy;
    }
    publishStatus(0, msg::WAITING);
    if (convoy && scouts >= opt_.scouts) break;
    if (SteadyClock::now() > deadline) {
      if (!convoy) {
        std::fprintf(stderr, "escort-world: no convoy after %.0f s: is escort-convoy running on domain %d?\n",
                     opt_.wait_s, opt_.domain);
        return false;
      }
      std::fprintf(stderr, "escort-world: starting with %d of %d scouts after %.0f s\n", scouts, opt_.scouts,
                   opt_.wait_s);
      break;
    }
  }
  return !wire::stopRequested();
}

bool WorldApp::collectPoses(std::uint64_t tick, std::map<int, RobotState>& got) {
  // Free-running: the latest relay of the team's poses within one period.
  const auto period_end = SteadyClock::now() + std::chrono::duration<double>(1.0 / *opt_.rate_hz);
  bool team_came = false;
  while (!wire::stopRequested()) {
    drainPoses(tick, &got, &team_came);
    dropDead();
    convoyRejoined();
    if (convoyGone()) return false;
    if (SteadyClock::now() >= period_end) return true;
    std::this_thread::sleep_for(1ms);
  }
  return false;
}

bool WorldApp::teamOf(std::uint64_t tick, std::map<int, RobotState>& got) {
  // Lockstep: the convoy's relay of the team's poses of this tick (escort/team); a roster robot it
  // does not name did not act (it died, or the convoy gave up on it) and leaves the roster (a live
  // one announces itself again).
  bool team_came = false;
  drainPoses(tick, &got, &team_came);
  dropDead();
  if (!team_came) return false;
  for (auto it = current_.begin(); it != current_.end();) {
    if (got.count(it->first) || it->first == kConvoyId) {
      ++it;
      continue;
    }
    if (!opt_.quiet)
      std::fprintf(stderr, "escort-world: %s did not act at tick %llu; dropped from the roster\n",
                   wire::robotParticipantName(it->first).c_str(), static_cast<unsigned long long>(tick));
    noteLost(it->first, "", "missed_tick");  // the cause comes with the world's own sight of its death, if any
    it = current_.erase(it);
  }
  return true;
}

void WorldApp::startTick() {
  tick_start_ = clock_written_ = SteadyClock::now();
  watch_.expect(k_);  // before the clock: its team poses may come back at once
  publishClock(k_, false);
}

void WorldApp::repeatClock() {
  const auto now = SteadyClock::now();
  if (now - clock_written_ < wire::timing::kClockRepeat) return;
  clock_written_ = now;
  publishClock(k_, false);  // the roster as it is now: robots dropped since are not waited for
}

void WorldApp::finishMission() {
  app::ReportExtras extras;
  robot_rejections_->drain(watch_, limits_);
  extras.rejected = robot_rejections_->merged(watch_.rejections().snapshot());
  dropDead();                                     // the causes seen since the last tick
  for (std::size_t i = 0; i < lost_.size(); ++i)  // missed_tick: no death seen, alive but late
    if (lost_[i].cause.empty()) lost_[i].cause = unknown_cause_[i];
  extras.robots_lost = lost_;
  extras.patches = watch_.patches();
  const auto report = app::reportJson(world_.metrics(), config_, params_.seed, params_.scouts, extras);
  if (!opt_.report_file.empty()) {
    std::ofstream out(opt_.report_file);
    if (!out) throw UsageError("cannot write report " + opt_.report_file);
    out << report << "\n";
  }
  if (!opt_.picture_file.empty()) {
    drainPoses(0, nullptr, nullptr);  // the last reports' cells
    drainPlan();
    MissionPicture pic;
    pic.map = &world_.map();
    pic.known = &known_;
    pic.trajectory = trajectory_;
    pic.plan = plan_;
    if (auto it = current_.find(kConvoyId); it != current_.end()) pic.convoy = it->second.pose;
    for (const auto& [id, s] : current_)
      if (id != kConvoyId) pic.scouts.push_back(s);
    pic.intruders = world_.intruders();
    pic.params = params_;
    app::savePicturePng(renderMission(pic), opt_.picture_file, 1);
  }
  if (!opt_.stats_file.empty() && !rtt_us_.empty()) writeStats();
  publishStatus(static_cast<std::uint64_t>(world_.metrics().ticks), msg::FINISHED, report);
}

void WorldApp::writeStats() const {
  auto v = rtt_us_;
  std::sort(v.begin(), v.end());
  // The mean and the ticks over 1 ms too: those few weigh a large share of the mission's time.
  double sum = 0, slow_sum = 0;
  std::size_t slow = 0;
  for (double x : v) {
    sum += x;
    if (x > 1000) ++slow, slow_sum += x;
  }
  std::ofstream(opt_.stats_file) << "{\"ticks\": " << v.size() << ", \"mission_s\": " << mission_s_
                                 << ", \"tick_rtt_p50_us\": " << v[v.size() / 2]
                                 << ", \"tick_rtt_p99_us\": " << v[std::min(v.size() - 1, v.size() * 99 / 100)]
                                 << ", \"tick_rtt_mean_us\": " << sum / static_cast<double>(v.size())
                                 << ", \"ticks_over_1ms\": " << slow << ", \"ticks_over_1ms_s\": " << slow_sum * 1e-6
                                 << "}\n";
}

bool WorldApp::finishTick(std::uint64_t k, const std::map<int, RobotState>& got) {
  rtt_us_.push_back(std::chrono::duration<double, std::micro>(SteadyClock::now() - tick_start_).count());
  // Robots in the roster without a pose (free-running start) keep their last one.
  for (auto& [id, s] : current_)
    if (auto it = got.find(id); it != got.end()) s = it->second;
  const RobotState convoy = current_.at(kConvoyId);
  // The scouts that acted (in lockstep, teamOf dropped the others): the convoy fuses their reports.
  std::vector<RobotState> scouts;
  reporters_.clear();
  for (const auto& [id, s] : current_)
    if (id != kConvoyId) scouts.push_back(s), reporters_.push_back(id);
  trajectory_.push_back(convoy.pose);
  drainPlan();  // every tick (picture only): a forged plan is seen and counted, not overwritten unseen
  world_.score(static_cast<long>(k), convoy, scouts);
  const auto outcome = world_.judge(static_cast<long>(k), convoy);
  const auto now = SteadyClock::now();
  const bool status_due = opt_.status_every > 0 ? k % static_cast<std::uint64_t>(opt_.status_every) == 0
                                                : k == 0 || now - last_status_ >= 100ms;
  if (outcome != Outcome::RUNNING || status_due) {
    belief_->drain(watch_, limits_);  // the convoy writes changed tiles every half second
    robot_rejections_->drain(watch_, limits_);
    publishStatus(k, outcome == Outcome::RUNNING ? msg::RUNNING : msg::FINISHED);
    last_status_ = now;
  }
  if (!opt_.quiet && k % 100 == 0)
    std::fprintf(stderr,
                 "escort-world: tick %5llu  to goal %7.1f  convoy contacts %3ld  scout contacts %4ld  roster %zu\n",
                 static_cast<unsigned long long>(k), world_.distanceToGoal(convoy.pose),
                 world_.metrics().convoy_contacts, world_.metrics().scout_contacts, current_.size());
  if (outcome != Outcome::RUNNING) return false;
  world_.stepIntruders(convoy, scouts);
  noteRejoins();
  for (auto& [id, s] : joining_) current_[id] = s;  // joiners act from the next tick
  joining_.clear();
  return true;
}

bool WorldApp::convoyRejoined() {
  if (!watch_.takeConvoyRejoin()) return true;
  convoy_suspect_.reset();
  if (!opt_.quiet)
    std::fprintf(stderr,
                 "escort-world: a new escort-convoy process took over at tick %llu (record: %zu belief tiles)\n",
                 static_cast<unsigned long long>(k_), belief_->tiles());
  if (opt_.rate_hz) return true;  // free-running: it acts on the next clock
  if (!finishTick(k_, {})) return false;
  reporters_.clear();
  ++k_;
  startTick();
  return true;
}

bool WorldApp::convoyGone() {
  if (!convoy_suspect_ || SteadyClock::now() - *convoy_suspect_ <= wire::timing::kConvoyGrace) return false;
  std::fprintf(stderr, "escort-world: the convoy is gone\n");
  noteLost(kConvoyId, convoy_cause_, "lease_expired");
  return true;
}

bool WorldApp::stalled() {
  if (convoy_suspect_ || SteadyClock::now() - tick_start_ <= stall_timeout_) return false;  // a dead convoy: its grace
  std::fprintf(stderr, "escort-world: no team poses of tick %llu for %.1f s: the mission stalled\n",
               static_cast<unsigned long long>(k_), stall_timeout_.count());
  return true;
}

void WorldApp::runFreeRunning() {
  for (; !wire::stopRequested(); ++k_) {
    tick_start_ = SteadyClock::now();
    watch_.expect(k_);  // the team tick window follows the clock
    publishClock(k_, false);
    std::map<int, RobotState> got;
    if (!collectPoses(k_, got)) {
      if (!wire::stopRequested()) world_.finish(Outcome::CONVOY_LOST, static_cast<long>(k_));  // the convoy died
      return;
    }
    if (!finishTick(k_, got)) return;
  }
}

void WorldApp::runLockstep() {
  // Ticks here, not in the receive thread: one stuck writing into a just-killed peer would hear nothing.
  startTick();
  while (!wire::stopRequested()) {
    watch_.wait(0.02);
    tick_start_ += pause_.stopped(SteadyClock::now());
    std::map<int, RobotState> got;
    if (teamOf(k_, got)) {
      if (!finishTick(k_, got)) return;
      ++k_;
      startTick();
      continue;
    }
    if (!convoyRejoined()) return;
    repeatClock();
    if (convoyGone()) {
      world_.finish(Outcome::CONVOY_LOST, static_cast<long>(k_));
      return;
    }
    if (stalled()) {
      world_.finish(Outcome::STALLED, static_cast<long>(k_));
      return;
    }
  }
}

void WorldApp::publishLastClock(std::uint64_t tick) {
  publishClock(tick, true);
  wire::okOrWarn(clock_w_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0)),
                 "waiting for the robots to acknowledge the last clock");
}

int WorldApp::run() {
  // The mission's one configuration, before the terrain: a robot that has the map finds it there.
  auto mission = wire::toMissionMsg(config_);
  if (!mission_w_->write(&mission)) throw std::runtime_error("DDS: write on escort/mission failed");
  auto tiles = wire::toTiles(world_.map());
  for (auto& t : tiles)
    if (!terrain_w_->write(&t)) throw std::runtime_error("DDS: write on escort/terrain failed");
  if (!opt_.quiet)
    std::fprintf(stderr, "escort-world: domain %d, map %d x %d published as %zu tiles, %s\n", opt_.domain,
                 world_.map().width(), world_.map().height(), tiles.size(), opt_.rate_hz ? "free-running" : "lockstep");
  if (!waitForTeam()) return wire::stopRequested() ? app::kExitOk : app::kExitFailure;
  current_ = joining_;
  joining_.clear();
  watch_.takeConvoyRejoin();  // a convoy restarted before tick 0 is simply the convoy
  const auto mission_start = SteadyClock::now();
  if (opt_.rate_hz)
    runFreeRunning();
  else
    runLockstep();
  if (wire::stopRequested() && world_.metrics().outcome == Outcome::RUNNING) {
    std::fprintf(stderr, "escort-world: stopped at tick %llu\n", static_cast<unsigned long long>(k_));
    publishLastClock(k_ + 1);  // tell the robots, and let the sample reach them before leaving
    return app::kExitOk;
  }
  mission_s_ = std::chrono::duration<double>(SteadyClock::now() - mission_start).count();
  finishMission();
  publishLastClock(k_ + 1);
  wire::okOrWarn(status_w_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0)),
                 "waiting for the monitors to acknowledge the last status");
  const auto& m = world_.metrics();
  std::printf("%s\n", app::outcomeLine(m).c_str());
  return app::exitCodeOf(m.outcome);
}

}  // namespace escort::world
