#include "escort/core/mission.hpp"

#include <chrono>
#include <cmath>

#include "escort/core/map_generator.hpp"

namespace escort {
namespace {
using SteadyClock = std::chrono::steady_clock;
double secs(SteadyClock::time_point a, SteadyClock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
TerrainMap mapFor(const Config& c, std::optional<TerrainMap>& map) {
  return map ? std::move(*map) : generateMap(mapGeneratorParams(c));
}
}  // namespace

MissionRunner::MissionRunner(const Config& config, std::optional<TerrainMap> map)
    : config_(config),
      params_(missionParams(config)),
      world_(mapFor(config, map), params_),
      convoy_(world_.map(), params_) {
  const auto controllers_dir = fuzzyRuleDir();
  for (int id = 1; id <= params_.scouts; ++id) {
    const Pose p0 = initialScoutPose(world_.map(), id, params_.scouts);
    scouts_.emplace(id, ScoutBrain(id, p0, params_, world_.map().width(), world_.map().height(),
                                   ScoutControllers::load(controllers_dir)));
    scout_state_[id] = {id, p0, Behaviour::NONE};
  }
  convoy_state_ = {kConvoyId, convoy_.pose(), Behaviour::NONE};
  trajectory_.push_back(convoy_.pose());
}

std::vector<RobotState> MissionRunner::scoutStates() const {
  std::vector<RobotState> out;
  for (const auto& [id, s] : scout_state_) out.push_back(s);
  return out;
}

void MissionRunner::killScout(int id) {
  scouts_.erase(id);
  scout_state_.erase(id);
}

bool MissionRunner::step() {
  if (finished()) return false;
  const long k = tick_;
  const auto& terrain = world_.map().cells;
  const auto t0 = SteadyClock::now();
  // 2. Scouts, with the poses of tick k-1.
  const auto scouts_prev = scoutStates();
  std::vector<ScoutReport> reports;
  for (auto& [id, brain] : scouts_) {
    ScoutInputs in{k, &terrain, &world_.intruders(), convoy_state_, scouts_prev};
    auto out = brain.step(in);
    scout_state_[id] = out.state;
    reports.push_back({id, k, std::move(out.patch), std::move(out.sightings)});
  }
  const auto t1 = SteadyClock::now();
  // 3. The convoy, with the scouts' reports of tick k-1.
  ConvoyInputs cin{k, &terrain, &world_.intruders(), std::move(reports_prev_), pending_weights_};
  pending_weights_.reset();
  const auto cout = convoy_.step(cin);
  convoy_state_ = cout.state;
  last_plan_ = cout.plan;
  changed_cells_ = cout.changed_cells;
  trajectory_.push_back(convoy_state_.pose);
  reports_prev_ = std::move(reports);
  const auto t2 = SteadyClock::now();
  // 4. The world scores tick k, then the intruders move to tick k+1.
  const auto scouts_now = scoutStates();
  world_.score(k, convoy_state_, scouts_now);
  if (world_.judge(k, convoy_state_) == Outcome::RUNNING) world_.stepIntruders(convoy_state_, scouts_now);
  const auto t3 = SteadyClock::now();
  const auto& ct = convoy_.timing();
  breakdown_.scouts_s += secs(t0, t1);
  breakdown_.sensing_s += ct.sensing_us * 1e-6;
  breakdown_.fusion_s += ct.fusion_us * 1e-6;
  breakdown_.danger_s += ct.danger_us * 1e-6;
  breakdown_.planning_s += ct.planning_us * 1e-6;
  breakdown_.world_s += secs(t2, t3);
  ++tick_;
  return !finished();
}

const MissionMetrics& MissionRunner::run(const std::function<void(const TickInfo&)>& progress) {
  while (step()) {
    if (progress) {
      const auto& m = world_.metrics();
      progress({tick_ - 1, world_.distanceToGoal(convoy_state_.pose), m.convoy_contacts, m.scout_contacts,
                last_plan_.status, static_cast<int>(scouts_.size())});
    }
  }
  return world_.metrics();
}

}  // namespace escort
