#include "robot_link.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <sstream>
#include <thread>

#include "escort/app/cli.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/take.hpp"
#include "escort/wire/timing.hpp"
#include "escort/wire/watch.hpp"

namespace escort::robots {

namespace fdds = eprosima::fastdds::dds;
using SteadyClock = std::chrono::steady_clock;

RobotLink::RobotLink(int domain, int robot_id, double wait_s, bool reports, double clock_timeout_s)
    : id_(robot_id), me_(wire::robotParticipantName(robot_id)), wait_s_(wait_s), clock_timeout_s_(clock_timeout_s) {
  participant_ = std::make_unique<wire::Participant>(domain, wire::robotParticipantName(robot_id));
  auto& p = *participant_;
  terrain_r_ = p.reader(p.topic<msg::TerrainTilePubSubType>(wire::topic::kTerrain));
  mission_r_ = p.reader(p.topic<msg::MissionConfigPubSubType>(wire::topic::kMission));
  clock_r_ = p.reader(p.topic<msg::ClockPubSubType>(wire::topic::kClock));
  pose_w_ = p.writer(p.topic<msg::RobotPosePubSubType>(wire::topic::kPose));
  if (reports) report_w_ = p.writer(p.topic<msg::ReportPubSubType>(wire::topic::kReport));
  reannounce_ = std::make_unique<wire::ReannounceWhileStalled>(p, me_);
  started_ = last_assert_ = SteadyClock::now();
}

void publish(fdds::DataWriter* writer, void* sample) {
  if (!writer->write(sample)) throw Error("DDS: write on " + writer->get_topic()->get_name() + " failed");
}

RobotLink::~RobotLink() { stopClock(); }

void RobotLink::stopClock() {
  {
    std::lock_guard<std::mutex> held(mutex_);
    clock_handler_ = nullptr;
  }
  // The handler is gone already, so a listener left attached loses nothing: say so, once.
  if (clock_attached_ && clock_r_->set_listener(nullptr) != ReturnCode_t::RETCODE_OK)
    std::fprintf(stderr, "%s: DDS: detaching the listener of escort/clock failed\n", me_.c_str());
  clock_attached_ = false;
}

void RobotLink::onClock(std::function<bool(const msg::Clock&)> handler) {
  clock_handler_ = std::move(handler);
  wire::check(clock_r_->set_listener(&clock_listener_, fdds::StatusMask::data_available()),
              "attaching the listener of escort/clock");
  clock_attached_ = true;
  drainClock();
}

void RobotLink::fail(std::exception_ptr error) {
  if (!handler_error_) handler_error_ = std::move(error);
  event_.notify_all();
}

void RobotLink::drainClock() {
  wire::takeEach<msg::Clock>(
      clock_r_, [this](msg::Clock& c, const fdds::SampleInfo& info) { deliverClock(c, info); },
      [this](const fdds::SampleInfo& info) {
        reject(wire::topic::kClock, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
      });
}

wire::Reason RobotLink::checkClock(const msg::Clock& c, const eprosima::fastrtps::rtps::GUID_t& writer) {
  auto r = wire::validate(c, limits_);
  if (r != wire::Reason::OK) return r;
  if (world_ && *world_ != writer.guidPrefix) return wire::Reason::WRONG_WRITER;
  if (r = clock_window_.check(c.tick()); r != wire::Reason::OK) return r;
  if (!world_) world_ = writer.guidPrefix;  // the world this robot joined: no other clock from now on
  clock_window_.advance(c.tick());
  last_clock_ = SteadyClock::now().time_since_epoch().count();
  return wire::Reason::OK;
}

void RobotLink::deliverClock(msg::Clock& c, const fdds::SampleInfo& info) {
  bool wake = false;
  {
    std::lock_guard<std::mutex> held(mutex_);
    if (!clock_handler_ || handler_error_) return;
    const auto& writer = info.sample_identity.writer_guid();
    if (auto r = checkClock(c, writer); r != wire::Reason::OK) {
      // The world ticks (or something does): from now on clock_timeout_s without a valid clock ends the robot.
      if (last_clock_ == 0) last_clock_ = SteadyClock::now().time_since_epoch().count();
      return reject(wire::topic::kClock, r, writer);
    }
    try {
      wake = clock_handler_(c);
    } catch (...) {
      handler_error_ = std::current_exception();
      wake = true;
    }
  }
  if (wake) event_.notify_all();
}

void RobotLink::reject(const char* topic, wire::Reason reason, const eprosima::fastrtps::rtps::GUID_t& writer) {
  if (!rejections_.note(topic, reason, writer)) return;
  std::ostringstream guid;
  guid << writer;
  std::fprintf(stderr, "%s: rejected %s sample from %s: %s\n", me_.c_str(), topic, guid.str().c_str(),
               wire::toString(reason));
}

std::optional<std::string> RobotLink::outcome(double max_s) {
  auto& p = *participant_;
  auto* reader =
      p.reader(p.topic<msg::StatusPubSubType>(wire::topic::kStatus));  // only now: nobody pays for it per tick
  std::optional<std::string> found;
  const auto use = [&](const msg::Status& st, const fdds::SampleInfo& info) {
    const auto& writer = info.sample_identity.writer_guid();
    if (auto r = wire::validate(st, limits_); r != wire::Reason::OK) return reject(wire::topic::kStatus, r, writer);
    if (!world_ || *world_ != writer.guidPrefix)
      return reject(wire::topic::kStatus, wire::Reason::WRONG_WRITER, writer);
    if (st.phase() != msg::FINISHED) return;
    const std::string& json = st.report_json();
    const auto key = json.find("\"outcome\"");
    const auto open = key == std::string::npos ? key : json.find('"', json.find(':', key));
    const auto close = open == std::string::npos ? open : json.find('"', open + 1);
    if (close != std::string::npos) found = json.substr(open + 1, close - open - 1);
  };
  const auto bad = [&](const fdds::SampleInfo& info) {
    reject(wire::topic::kStatus, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
  };
  const auto until =
      SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(max_s));
  while (!found && SteadyClock::now() < until && !wire::stopRequested()) {
    if (reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000)))
      wire::takeEach<msg::Status>(reader, use, bad);
  }
  return found;
}

void RobotLink::printRejections() {
  if (rejections_.total() == 0) return;
  publishRejections();  // the last counts, for the world's report
  std::string counts;
  for (const auto& [topic, reasons] : rejections_.snapshot())
    for (const auto& [reason, n] : reasons)
      counts += (counts.empty() ? "" : ", ") + topic + " " + reason + " " + std::to_string(n);
  std::fprintf(stderr, "%s: rejected samples: %s\n", me_.c_str(), counts.c_str());
}

void RobotLink::waitEvent(std::unique_lock<std::mutex>& held, double seconds) {
  event_.wait_for(held, std::chrono::duration<double>(seconds));
  if (handler_error_) std::rethrow_exception(handler_error_);
}

void RobotLink::keepAlive() {
  // No world's terrain, or nobody hears this robot's pose: the server may have lost our endpoints.
  reannounce_->poll([this] { return wire::matchedWriters(terrain_r_) == 0 || wire::matchedReaders(pose_w_) == 0; });
  const auto now = SteadyClock::now();
  if (now - last_assert_ > wire::timing::kKeepAlive) {
    if (have_pose_)
      publish(pose_w_, &last_pose_);
    else
      wire::check(pose_w_->assert_liveliness(), "asserting the liveliness of escort/pose");
    last_assert_ = now;
  }
}

void RobotLink::publishRejections() {
  const long total = rejections_.total();
  if (total == rejections_sent_) return;
  const auto now = SteadyClock::now();
  if (rejections_w_ && now - rejections_at_ < wire::timing::kKeepAlive) return;  // a flood: 4 a second
  rejections_at_ = now;
  auto& p = *participant_;
  if (!rejections_w_)  // only a robot that refused something pays for the endpoint
    rejections_w_ = p.writer(p.topic<msg::RobotRejectionsPubSubType>(wire::topic::kRejections));
  msg::RobotRejections m;
  m.robot_id(id_);
  m.rejected(wire::toRejectionMsgs(rejections_.snapshot()));
  if (rejections_w_->write(&m))
    rejections_sent_ = total;
  else
    wire::okOrWarn(ReturnCode_t::RETCODE_ERROR, "write on escort/rejections");
}

void RobotLink::drainMission() {
  wire::takeEach<msg::MissionConfig>(
      mission_r_,
      [&](const msg::MissionConfig& m, const fdds::SampleInfo& info) {
        const auto& writer = info.sample_identity.writer_guid();
        auto r = fromWorld(writer) ? wire::validate(m) : wire::Reason::WRONG_WRITER;
        if (r == wire::Reason::OK && m.digest() != mission_digest_)
          r = wire::Reason::BAD_VALUE;  // no change mid-mission
        if (r != wire::Reason::OK) reject(wire::topic::kMission, r, writer);
      },
      [&](const fdds::SampleInfo& info) {
        reject(wire::topic::kMission, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
      });
}

void RobotLink::checkWorld() {
  if (mission_digest_ != 0) drainMission();
  publishRejections();
  fdds::SubscriptionMatchedStatus st;
  wire::check(clock_r_->get_subscription_matched_status(st), "reading the matched status of escort/clock");
  const auto now = SteadyClock::now();
  if (const auto stopped = pause_.stopped(now); stopped.count() > 0) {
    SteadyTicks last = last_clock_.load();
    if (last != 0) last_clock_.compare_exchange_strong(last, last + stopped.count());  // a clock since then wins
    unmatched_since_ += stopped;
    started_ += stopped;
  }
  checkClockTimeout(now);
  if (st.current_count > 0) {
    world_seen_ = true;
    unmatched_ = false;
    return;
  }
  if (!world_seen_) {
    if (now - started_ > std::chrono::duration<double>(wait_s_))
      throw WorldLost("no escort-world on domain " + std::to_string(participant_->domain()) + " after " +
                      std::to_string(static_cast<int>(wait_s_)) + " s");
    return;
  }
  if (!unmatched_) unmatched_ = true, unmatched_since_ = now;
  if (now - unmatched_since_ > wire::timing::kWorldGone)
    throw WorldLost("the world has gone (its clock writer disappeared); stopping");
}

void RobotLink::checkClockTimeout(SteadyClock::time_point now) const {
  const SteadyTicks last = last_clock_;
  if (last == 0 ||
      now - SteadyClock::time_point(SteadyClock::duration(last)) <= std::chrono::duration<double>(clock_timeout_s_))
    return;
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%g", clock_timeout_s_);
  throw WorldLost(std::string("no clock from the world for ") + seconds +
                  " s (mission.clock_timeout): the world stopped ticking; stopping");
}

TerrainMap RobotLink::waitTerrain() {
  wire::TerrainAssembler assembler;
  const auto use = [&](const msg::TerrainTile& t, const fdds::SampleInfo& info) {
    const auto& writer = info.sample_identity.writer_guid();
    if (auto r = wire::validate(t); r != wire::Reason::OK)  // before the assembler: no wrap, no huge map
      return reject(wire::topic::kTerrain, r, writer);
    if (world_ && *world_ != writer.guidPrefix)
      return reject(wire::topic::kTerrain, wire::Reason::WRONG_WRITER, writer);
    world_ = writer.guidPrefix;  // the world: its mission configuration and clocks only, from now on
    assembler.add(t);
  };
  const auto bad = [&](const fdds::SampleInfo& info) {
    reject(wire::topic::kTerrain, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
  };
  while (!wire::stopRequested()) {
    keepAlive();
    checkHandshake(wire::kWorldParticipantName);
    if (terrain_r_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000)))
      wire::takeEach<msg::TerrainTile>(terrain_r_, use, bad);
    if (assembler.complete()) return assembler.map();
    if (SteadyClock::now() - started_ > std::chrono::duration<double>(wait_s_))
      throw WorldLost("no terrain from escort-world on domain " + std::to_string(participant_->domain()) + " after " +
                      std::to_string(static_cast<int>(wait_s_)) + " s (" + std::to_string(assembler.tiles()) + " of " +
                      std::to_string(assembler.tileCount()) + " tiles)");
  }
  throw WorldLost("stopped before the terrain arrived");
}

Config RobotLink::waitMission() {
  std::optional<Config> got;
  const auto use = [&](const msg::MissionConfig& m, const fdds::SampleInfo& info) {
    const auto& writer = info.sample_identity.writer_guid();
    if (!world_ || *world_ != writer.guidPrefix)  // an outsider's mission is none of this robot's
      return reject(wire::topic::kMission, wire::Reason::WRONG_WRITER, writer);
    Config c;
    if (auto r = wire::validate(m, &c); r != wire::Reason::OK) return reject(wire::topic::kMission, r, writer);
    got = std::move(c);
    mission_digest_ = m.digest();
  };
  const auto bad = [&](const fdds::SampleInfo& info) {
    reject(wire::topic::kMission, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
  };
  while (!got && !wire::stopRequested()) {
    keepAlive();
    checkHandshake(wire::kWorldParticipantName);
    wire::takeEach<msg::MissionConfig>(mission_r_, use, bad);
    if (got) break;
    if (SteadyClock::now() - started_ > std::chrono::duration<double>(wait_s_))
      throw WorldLost("no mission configuration (escort/mission) from escort-world on domain " +
                      std::to_string(participant_->domain()) + " after " + std::to_string(static_cast<int>(wait_s_)) +
                      " s: is the world older than this robot?");
    mission_r_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
  }
  if (!got) throw WorldLost("stopped before the mission configuration arrived");
  return *got;
}

RobotLink::Mission RobotLink::join(const Config& own, const app::ConfigOrigins& origins) {
  auto map = waitTerrain();
  const auto world = waitMission();
  auto config = app::adoptMission(own, origins, world);  // a conflict: ConfigError, exit 2
  auto params = missionParams(config);
  limits_ = wire::limitsFor(params, map.width(), map.height());
  clock_window_ = wire::TickWindow(0, limits_.max_tick, limits_.max_tick);
  std::fprintf(stderr, "%s: the world's mission configuration adopted (%zu keys, %zu of them given here)\n",
               me_.c_str(), configSchema().size(), origins.size());
  return {std::move(config), std::move(params), std::move(map)};
}

int RobotLink::waitMatched(fdds::DataWriter* writer, int count, double max_s) {
  return wire::waitMatched(writer, count, max_s, [this] { keepAlive(); });
}

int RobotLink::waitMatched(fdds::DataReader* reader, int count, double max_s) {
  return wire::waitMatched(reader, count, max_s, [this] { keepAlive(); });
}

void RobotLink::checkHandshake(const std::string& peer) const {
  if (participant_->handshakeStalled(peer, wire::timing::kHandshakeStall))
    throw Rejoin("security: the handshake with " + peer + " has not completed in " +
                 std::to_string(wire::timing::kHandshakeStall.count() / 1000) + " s");
}

void RobotLink::settleHandshake(const std::string& peer) {
  while (participant_->handshakeStalled(peer, std::chrono::milliseconds(0)) && !wire::stopRequested()) {
    checkHandshake(peer);
    keepAlive();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

int runJoining(const char* me, const std::function<int()>& make_and_run) {
  for (int attempt = 1;; ++attempt) {
    try {
      return make_and_run();
    } catch (const Rejoin& e) {
      if (attempt >= wire::timing::kMaxJoins) throw;
      std::fprintf(stderr, "%s: %s; joining again with a new participant (attempt %d of %d)\n", me, e.what(),
                   attempt + 1, wire::timing::kMaxJoins);
    }
  }
}

void RobotLink::hello(const RobotState& s) {
  last_pose_ = wire::toMsg(s, msg::HELLO_TICK);
  have_pose_ = true;
  publish(pose_w_, &last_pose_);
  last_assert_ = SteadyClock::now();
}

void RobotLink::report(const RobotState& s, std::uint64_t tick, const MapPatch& patch,
                       const std::vector<IntruderSighting>& sightings) {
  if (!report_w_) throw Error("RobotLink: this robot writes no reports");
  auto m = wire::toMsg(s, tick, report_seq_++, patch, sightings);
  publish(report_w_, &m);
  last_pose_ = m.pose();
}

void RobotLink::setPose(const RobotState& s, std::uint64_t tick) {
  last_pose_ = wire::toMsg(s, tick);
  have_pose_ = true;
}

std::optional<RobotState> RobotLink::poseIn(const msg::Clock& c, int id) {
  for (const auto& p : c.poses())
    if (p.robot_id() == id) return wire::fromMsg(p);
  return std::nullopt;
}

bool RobotLink::inRoster(const msg::Clock& c, int id) {
  return std::find(c.roster().begin(), c.roster().end(), id) != c.roster().end();
}

bool atGoal(const msg::Clock& c, const TerrainMap& map, const MissionParams& params) {
  const auto convoy = RobotLink::poseIn(c, kConvoyId);
  return convoy &&
         std::hypot(map.goal.x + 0.5 - convoy->pose.x, map.goal.y + 0.5 - convoy->pose.y) <= params.goal_tolerance;
}

int endOfMission(RobotLink& link, const char* me) {
  const auto outcome = link.outcome(2.0);
  if (!outcome || *outcome == "goal_reached") return app::kExitOk;
  std::fprintf(stderr, "%s: the mission ended short of the goal (outcome %s)\n", me, outcome->c_str());
  return app::kExitFailure;
}

}  // namespace escort::robots
