#include "robot_link.hpp"

#include <algorithm>
#include <cstdio>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <thread>

#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/timing.hpp"
#include "escort/wire/watch.hpp"

namespace escort::robots {

namespace fdds = eprosima::fastdds::dds;
using SteadyClock = std::chrono::steady_clock;

RobotLink::RobotLink(int domain, int robot_id, double wait_s, bool reports) : id_(robot_id), wait_s_(wait_s) {
  participant_ = std::make_unique<wire::Participant>(domain, wire::robotParticipantName(robot_id));
  auto& p = *participant_;
  terrain_r_ = p.reader(p.topic<msg::TerrainTilePubSubType>(wire::topic::kTerrain));
  clock_r_ = p.reader(p.topic<msg::ClockPubSubType>(wire::topic::kClock));
  pose_w_ = p.writer(p.topic<msg::RobotPosePubSubType>(wire::topic::kPose));
  if (reports) report_w_ = p.writer(p.topic<msg::ReportPubSubType>(wire::topic::kReport));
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
    std::fprintf(stderr, "%s: DDS: detaching the listener of escort/clock failed\n",
                 wire::robotParticipantName(id_).c_str());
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
  try {
    takeEach<msg::Clock>(clock_r_, [this](const msg::Clock& c, const fdds::SampleInfo&) { deliverClock(c); });
  } catch (...) {  // a failed take: the clock is lost (nothing may escape into Fast DDS)
    std::lock_guard<std::mutex> held(mutex_);
    fail(std::current_exception());
  }
}

void RobotLink::deliverClock(const msg::Clock& c) {
  bool wake = false;
  {
    std::lock_guard<std::mutex> held(mutex_);
    if (!clock_handler_ || handler_error_) return;
    try {
      wake = clock_handler_(c);
    } catch (...) {
      handler_error_ = std::current_exception();
      wake = true;
    }
  }
  if (wake) event_.notify_all();
}

void RobotLink::waitEvent(std::unique_lock<std::mutex>& held, double seconds) {
  event_.wait_for(held, std::chrono::duration<double>(seconds));
  if (handler_error_) std::rethrow_exception(handler_error_);
}

void RobotLink::keepAlive() {
  const auto now = SteadyClock::now();
  if (now - last_assert_ > wire::timing::kKeepAlive) {
    if (have_pose_)
      publish(pose_w_, &last_pose_);
    else
      wire::check(pose_w_->assert_liveliness(), "asserting the liveliness of escort/pose");
    last_assert_ = now;
  }
}

void RobotLink::checkWorld() {
  fdds::SubscriptionMatchedStatus st;
  wire::check(clock_r_->get_subscription_matched_status(st), "reading the matched status of escort/clock");
  const auto now = SteadyClock::now();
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
  if (now - unmatched_since_ > std::chrono::seconds(3))
    throw WorldLost("the world has gone (its clock writer disappeared); stopping");
}

TerrainMap RobotLink::waitTerrain() {
  wire::TerrainAssembler assembler;
  while (!wire::stopRequested()) {
    keepAlive();
    if (terrain_r_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000)))
      takeEach<msg::TerrainTile>(terrain_r_,
                                 [&](const msg::TerrainTile& t, const fdds::SampleInfo&) { assembler.add(t); });
    if (assembler.complete()) return assembler.map();
    if (SteadyClock::now() - started_ > std::chrono::duration<double>(wait_s_))
      throw WorldLost("no terrain from escort-world on domain " + std::to_string(participant_->domain()) + " after " +
                      std::to_string(static_cast<int>(wait_s_)) + " s (" + std::to_string(assembler.tiles()) + " of " +
                      std::to_string(assembler.tileCount()) + " tiles)");
  }
  throw WorldLost("stopped before the terrain arrived");
}

void RobotLink::waitMatched(fdds::DataWriter* writer, int count, double max_s) {
  wire::waitMatched(writer, count, max_s, [this] { keepAlive(); });
}

void RobotLink::waitMatched(fdds::DataReader* reader, int count, double max_s) {
  wire::waitMatched(reader, count, max_s, [this] { keepAlive(); });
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

}  // namespace escort::robots
