#include "scout_app.hpp"

#include <algorithm>
#include <cstdio>

#include "escort/app/cli.hpp"
#include "escort/wire/convert.hpp"
#include "escort/wire/watch.hpp"

namespace escort::robots {

ScoutApp::ScoutApp(const Config& own, app::ConfigOrigins origins, ScoutOptions options)
    : own_(own),
      origins_(std::move(origins)),
      opt_(options),
      me_("escort-scout-" + std::to_string(opt_.id)),
      link_(opt_.domain, opt_.id, opt_.wait_s, true, opt_.clock_timeout_s) {}

ScoutApp::~ScoutApp() { link_.stopClock(); }

int ScoutApp::run() {
  try {
    start();
    link_.onClock([this](const msg::Clock& clock) { return onClock(clock); });
    mainLoop();
    link_.printRejections();
    return finished_ && !at_goal_ ? endOfMission(link_, me_.c_str()) : app::kExitOk;
  } catch (const WorldLost& e) {
    std::fprintf(stderr, "%s: %s\n", me_.c_str(), e.what());
    link_.printRejections();
    return app::kExitFailure;
  }
}

void ScoutApp::stop() {
  stop_ = true;
  link_.notify();
}

bool ScoutApp::stopping() const { return stop_ || wire::stopRequested(); }

void ScoutApp::start() {
  const int id = opt_.id;
  auto mission = link_.join(own_, origins_);
  params_ = mission.params;
  map_ = std::move(mission.map);
  team_size_ = std::max(params_.scouts, id);
  brain_ =
      std::make_unique<ScoutBrain>(id, initialScoutPose(map_, id, team_size_), params_, map_.width(), map_.height());
  state_ = {id, brain_->pose(), Behaviour::NONE};
  link_.settleHandshake(wire::robotParticipantName(kConvoyId));  // security: no match before it
  link_.waitMatched(link_.reportWriter(), 1, 3.0);              // the convoy
  link_.hello(state_);
  std::fprintf(stderr, "%s: terrain %d x %d received, announced\n", me_.c_str(), map_.width(), map_.height());
}

// This thread keeps the pose written (liveliness, repeated hellos) and watches the world.
void ScoutApp::mainLoop() {
  while (!stopping()) {
    bool idle = false;
    {
      auto held = link_.lock();
      link_.waitEvent(held, 0.1);
      if (finished_) break;
      link_.keepAlive();  // under the lock: it rewrites the pose the handler last set
      idle = !joined_;
    }
    link_.checkWorld();
    // A convoy that came (back) late may be stuck in its handshake with this scout: no report would reach it.
    if (idle) link_.checkHandshake(wire::robotParticipantName(kConvoyId));
  }
}

bool ScoutApp::onClock(const msg::Clock& clock) {
  if (finished_) return true;
  if (clock.finished()) {
    std::fprintf(stderr, "%s: mission finished\n", me_.c_str());
    at_goal_ = atGoal(clock, map_, params_);
    return finished_ = true;
  }
  if (last_tick_ != msg::HELLO_TICK && clock.tick() <= last_tick_) return false;
  if (!RobotLink::inRoster(clock, opt_.id)) {
    announce(clock);
    return false;
  }
  if (!joined_)
    std::fprintf(stderr, "%s: in the roster from tick %llu\n", me_.c_str(),
                 static_cast<unsigned long long>(clock.tick()));
  joined_ = placed_ = true;
  last_tick_ = clock.tick();
  ScoutInputs in;
  in.tick = static_cast<long>(clock.tick());
  in.terrain = &map_.cells;
  const auto intruders = wire::fromMsg(clock.intruders());
  in.intruders = &intruders;
  in.convoy = RobotLink::poseIn(clock, kConvoyId).value_or(RobotState{kConvoyId, {}, Behaviour::NONE});
  for (const auto& pose : clock.poses())
    if (pose.robot_id() != kConvoyId) in.scouts.push_back(wire::fromMsg(pose));
  const auto out = brain_->step(in);
  state_ = out.state;
  link_.report(state_, clock.tick(), out.patch, out.sightings);
  return false;
}

void ScoutApp::announce(const msg::Clock& clock) {
  const int id = opt_.id;
  if (joined_)
    std::fprintf(stderr, "%s: dropped from the roster at tick %llu; announcing again\n", me_.c_str(),
                 static_cast<unsigned long long>(clock.tick()));
  joined_ = false;
  if (!placed_ && clock.tick() > 0) {  // joining a running mission: start next to the convoy
    if (auto convoy = RobotLink::poseIn(clock, kConvoyId)) {
      brain_ = std::make_unique<ScoutBrain>(id, initialScoutPose(map_, convoy->pose.x, convoy->pose.y, id, team_size_),
                                            params_, map_.width(), map_.height());
      state_ = {id, brain_->pose(), Behaviour::NONE};
    }
  }
  placed_ = true;
  link_.hello(state_);  // keepAlive() repeats it until the world takes the scout in
}

}  // namespace escort::robots
