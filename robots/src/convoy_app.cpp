#include "convoy_app.hpp"

#include <cstdio>

#include "escort/app/cli.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/convert.hpp"
#include "escort/wire/take.hpp"
#include "escort/wire/validate.hpp"

namespace escort::robots {

namespace fdds = eprosima::fastdds::dds;
using SteadyClock = std::chrono::steady_clock;

ConvoyApp::ConvoyApp(const Config& own, app::ConfigOrigins origins, ConvoyOptions options)
    : own_(own),
      origins_(std::move(origins)),
      opt_(options),
      link_(opt_.domain, kConvoyId, opt_.wait_s, false, opt_.clock_timeout_s) {
  auto& p = link_.participant();
  // The report reader comes first, so that the scouts' report writers have matched it when the
  // world starts the mission (reports are volatile). Until open() it leaves samples in the reader.
  report_r_ =
      p.reader(p.topic<msg::ReportPubSubType>(wire::topic::kReport), &team_, fdds::StatusMask::data_available());
  p.reader(p.topic<msg::RobotPosePubSubType>(wire::topic::kPose), &team_,
           fdds::StatusMask::data_available() << fdds::StatusMask::liveliness_changed());
  team_w_ = p.writer(p.topic<msg::TeamPosesPubSubType>(wire::topic::kTeam));
  auto* params_topic = p.topic<msg::ParamsPubSubType>(wire::topic::kParams);
  params_r_ = p.reader(params_topic);
  // The convoy echoes the weights in force (transient local), so that escort-ctl get/set see
  // them for as long as the convoy lives, whoever set them.
  params_w_ = p.writer(params_topic);
  plan_w_ = p.writer(p.topic<msg::PlanPubSubType>(wire::topic::kPlan));
}

ConvoyApp::~ConvoyApp() {
  link_.stopClock();
  team_.close();
}

int ConvoyApp::run() {
  try {
    start();
    openDeliveries();
    mainLoop();
    link_.printRejections();
    return finished_ && !at_goal_ ? endOfMission(link_, "escort-convoy") : app::kExitOk;
  } catch (const WorldLost& e) {
    std::fprintf(stderr, "escort-convoy: %s\n", e.what());
    link_.printRejections();
    return app::kExitFailure;
  }
}

void ConvoyApp::stop() {
  stop_ = true;
  link_.notify();
}

bool ConvoyApp::stopping() const { return stop_ || wire::stopRequested(); }

void ConvoyApp::start() {
  auto mission = link_.join(own_, origins_);
  params_ = mission.params;
  map_ = std::move(mission.map);
  auto echo = wire::toMsg(0, params_.belief.weights);  // the mission's weights, once they are known
  publish(params_w_, &echo);
  brain_ = std::make_unique<ConvoyBrain>(map_, params_);
  state_ = {kConvoyId, brain_->pose(), Behaviour::NONE};
  // Hello once the world hears the convoy's team poses and the expected scouts' report writers
  // have matched the convoy's reader (bounded: scouts may come later, and then wait for it).
  link_.waitMatched(team_w_, 1, 3.0);
  const int matched = link_.waitMatched(report_r_, params_.scouts, 3.0);
  restoreBelief();
  link_.hello(state_);
  std::fprintf(stderr, "escort-convoy: terrain %d x %d received, announced (%d of %d scouts' report writers matched)\n",
               map_.width(), map_.height(), matched, params_.scouts);
}

void ConvoyApp::restoreBelief() {
  auto patch = belief_.restore(3.0);
  if (patch.cells.empty()) return;  // a new mission
  std::fprintf(stderr, "escort-convoy: rebuilt %zu known cells from the team (the world's record of the belief)\n",
               patch.cells.size());
  restored_ = std::move(patch);
}

void ConvoyApp::resumeTeamState(const msg::Clock& clock, ConvoyInputs& in) {
  if (resumed_) return;
  resumed_ = true;
  if (restored_) in.reports.push_back({kConvoyId, in.tick - 1, std::move(*restored_), {}});
  restored_.reset();
  const auto pose = RobotLink::poseIn(clock, kConvoyId);
  if (clock.tick() == 0 || !pose) return;  // tick 0: the hello pose is the brain's
  brain_->resumeAt(pose->pose);
  std::fprintf(stderr, "escort-convoy: resuming the mission at tick %llu from the world's pose (%.1f, %.1f)\n",
               static_cast<unsigned long long>(clock.tick()), pose->pose.x, pose->pose.y);
}

void ConvoyApp::openDeliveries() {
  team_.open(
      link_, report_r_, [this](std::vector<msg::Report>& got) { onReports(got); }, [this] { tryRelay(false); });
  team_.on_data_available(report_r_);  // what came before open()
  link_.onClock([this](const msg::Clock& clock) { return onClock(clock); });
}

void ConvoyApp::mainLoop() {
  const auto patience = std::chrono::duration<double>(opt_.report_wait_s);
  while (!stopping()) {
    {
      auto held = link_.lock();
      link_.waitEvent(held, 0.1);
      if (finished_) break;
      link_.keepAlive();
      if (resumed_) belief_.share(brain_->belief(), last_tick_);  // the record a restart rebuilds from
      team_.handleDeaths();
      if (pending_ && SteadyClock::now() - pending_since_ > patience) act(true);
      if (relay_ && SteadyClock::now() - relay_->since > patience) tryRelay(true);
    }
    link_.checkWorld();
  }
}

bool ConvoyApp::onClock(const msg::Clock& clock) {
  if (finished_) return true;
  if (clock.finished()) {
    std::fprintf(stderr, "escort-convoy: mission finished\n");
    at_goal_ = atGoal(clock, map_, params_);
    auto plan = wire::toMsg(last_tick_, brain_->fullPlan());  // the final plan, for the monitors
    publish(plan_w_, &plan);
    return finished_ = true;
  }
  if (last_tick_ != msg::HELLO_TICK && clock.tick() <= last_tick_) {
    // The world repeats a clock whose team poses it has not had: the relay may have been lost.
    if (clock.tick() == last_tick_ && relayed_ && relayed_->tick() == last_tick_) publish(team_w_, &*relayed_);
    return false;
  }
  // A repeat of the clock still waiting for its reports: the wait (and its report_wait) goes on.
  if (pending_ && clock.tick() == pending_->tick()) return false;
  if (last_tick_ == msg::HELLO_TICK && clock.tick() > 0) team_.patches().countFromFirst();  // joined late
  // Reports outside the tick window of this clock are rejected and dropped: the inbox stays bounded.
  team_.advance(clock.tick());
  const auto k = clock.tick();
  inbox_.purge(k > TeamListener::kReportsBehind ? k - TeamListener::kReportsBehind : 0,
               k + TeamListener::kReportsAhead);
  if (!RobotLink::inRoster(clock, kConvoyId)) {
    link_.hello(state_);
    return false;
  }
  if (pending_)  // free-running: a newer clock replaces one still waiting
    std::fprintf(stderr, "escort-convoy: tick %llu skipped\n", static_cast<unsigned long long>(pending_->tick()));
  if (relay_) tryRelay(true);  // free-running: the world moved on
  pending_ = clock;
  pending_since_ = SteadyClock::now();
  act(false);
  return false;
}

void ConvoyApp::onReports(std::vector<msg::Report>& got) {
  for (auto& m : got) {
    const int id = m.robot_id();
    dead_.erase(id);  // alive after all (or restarted)
    latest_[id] = m.pose();
    inbox_.add(std::move(m));
  }
  if (pending_) act(false);
  tryRelay(false);
}

bool ConvoyApp::reportsReady(const msg::Clock& clock) const {
  const std::uint64_t k = clock.tick();
  for (int id : clock.reporters())
    if (!inbox_.complete(id, k - 1) && !(brain_->preparedTick() == static_cast<long>(k) && prepared_with_.count(id)))
      return false;
  return true;
}

void ConvoyApp::act(bool give_up) {
  const auto& clock = *pending_;
  const std::uint64_t k = clock.tick();
  // The reports of tick k-1 from every reporter (lockstep), or whatever came (free-running).
  if (clock.lockstep() && k > 0 && !give_up && !reportsReady(clock)) return;  // a report's arrival calls again
  if (give_up)
    std::fprintf(stderr, "escort-convoy: tick %llu: reports of tick %llu missing from some scouts; going on\n",
                 static_cast<unsigned long long>(k), static_cast<unsigned long long>(k - 1));
  last_tick_ = k;
  ConvoyInputs in;
  in.tick = static_cast<long>(k);
  in.terrain = &map_.cells;
  const auto intruders = wire::fromMsg(clock.intruders());
  in.intruders = &intruders;
  // What prepare() did not fuse (all of it, unless the convoy prepared this tick).
  const std::vector<int> reporters(clock.reporters().begin(), clock.reporters().end());
  in.reports = k == 0 ? std::vector<ScoutReport>{} : inbox_.take(reporters, k - 1, !clock.lockstep());
  in.weights = takeWeights(k);
  resumeTeamState(clock, in);
  auto next = rosterOf(clock);
  pending_.reset();  // `clock` is gone from here on
  const auto out = brain_->step(in);
  state_ = out.state;
  link_.setPose(state_, k);
  publishPlan(k, out.plan.status);
  relay_ = std::move(next);
  tryRelay(false);
}

ConvoyApp::TeamTick ConvoyApp::rosterOf(const msg::Clock& clock) {
  TeamTick next{clock.tick(), {}, clock.lockstep(), SteadyClock::now()};
  std::set<int> roster;
  for (auto id : clock.roster())
    if (id != kConvoyId) {
      next.scouts.push_back(id);
      roster.insert(id);
      // The world took it (back) in on a hello: a death seen before is a former incarnation's.
      if (!last_roster_.count(id)) dead_.erase(id);
    }
  last_roster_ = std::move(roster);
  return next;
}

// Only monitors and the picture read it, and walking the path is costly: 10 a second or on a new status.
void ConvoyApp::publishPlan(std::uint64_t k, PlanStatus status) {
  const auto now = SteadyClock::now();
  if ((status != last_plan_status_ || now - last_plan_time_ >= std::chrono::milliseconds(100) || k == 0) &&
      wire::matchedReaders(plan_w_) > 0) {
    auto plan = wire::toMsg(k, brain_->fullPlan());
    publish(plan_w_, &plan);
    last_plan_status_ = status;
    last_plan_time_ = now;
  }
}

void ConvoyApp::tryRelay(bool give_up) {
  if (!relay_) return;
  for (int id : team_.takeDead()) dead_.insert(id);
  msg::TeamPoses m;
  m.tick(relay_->tick);
  m.patches_sent(team_.patches().sent());
  m.patches_received(team_.patches().received());
  m.poses().push_back(wire::toMsg(state_, relay_->tick));
  for (int id : relay_->scouts) {
    const auto it = latest_.find(id);
    if (it != latest_.end() && (it->second.tick() == relay_->tick || !relay_->lockstep))
      m.poses().push_back(it->second);
    else if (relay_->lockstep && !give_up && !dead_.count(id))
      return;  // its report's arrival (or its death) calls again
  }
  if (give_up)
    std::fprintf(stderr,
                 "escort-convoy: tick %llu: reports missing from some scouts; relaying what came (%d report "
                 "writers matched)\n",
                 static_cast<unsigned long long>(relay_->tick), wire::matchedWriters(report_r_));
  const auto done = std::move(*relay_);
  relay_.reset();
  publish(team_w_, &m);
  if (done.lockstep) relayed_ = std::move(m);
  if (done.lockstep && !finished_) {
    std::vector<int> relayed;
    for (std::size_t i = 1; i < relayed_->poses().size(); ++i) relayed.push_back(relayed_->poses()[i].robot_id());
    prepare(done.tick, relayed);
  }
}

// Lockstep: once the team poses of tick k are relayed, the convoy holds every report of tick k the
// world will name in the clock of k+1 (the world drops a roster scout the relay does not name), so
// it fuses them now, while the world steps: the clock of k+1 then only adds the intruders the convoy
// itself sees. The scouts whose reports it fused count as complete for tick k+1.
void ConvoyApp::prepare(std::uint64_t k, const std::vector<int>& scouts) {
  ConvoyInputs in;
  in.tick = static_cast<long>(k + 1);
  in.terrain = &map_.cells;
  in.reports = inbox_.take(scouts, k, false);
  in.weights = takeWeights(k + 1);
  prepared_with_.clear();
  for (const auto& r : in.reports) prepared_with_.insert(r.scout_id);
  brain_->prepare(in);
}

std::optional<CostWeights> ConvoyApp::takeWeights(std::uint64_t k) {
  std::optional<CostWeights> weights;
  const auto use = [&](msg::Params& pm, const fdds::SampleInfo& info) {
    if (pm.revision() <= revisions_.last()) return;  // its own echo, or an older revision
    const auto& writer = info.sample_identity.writer_guid();
    auto r = wire::validate(pm);
    if (r == wire::Reason::OK) r = revisions_.accept(pm.revision());  // a huge revision cannot lock anyone out
    if (r != wire::Reason::OK) return link_.reject(wire::topic::kParams, r, writer);
    weights = wire::fromMsg(pm);
    publish(params_w_, &pm);
    std::fprintf(stderr, "escort-convoy: new weights (revision %llu) at tick %llu\n",
                 static_cast<unsigned long long>(pm.revision()), static_cast<unsigned long long>(k));
  };
  wire::takeEach<msg::Params>(params_r_, use, [&](const fdds::SampleInfo& info) {
    link_.reject(wire::topic::kParams, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
  });
  return weights;
}

}  // namespace escort::robots
