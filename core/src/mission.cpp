#include "escort/core/mission.hpp"

#include <chrono>
#include <cmath>

#include "escort/core/map_generator.hpp"
#include "escort/core/map_io.hpp"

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

std::string MissionRunner::report() const {
  return reportJson(world_.metrics(), config_.toJson(), params_.seed, params_.scouts);
}

MissionPicture pictureOf(const MissionRunner& mission) {
  MissionPicture p;
  p.map = &mission.world().map();
  p.known = &mission.convoy().belief().knownMask();
  p.trajectory = mission.convoyTrajectory();
  p.plan = mission.lastPlan().path;
  p.convoy = mission.convoyState().pose;
  p.scouts = mission.scoutStates();
  p.intruders = mission.world().intruders();
  p.params = mission.params();
  return p;
}

Grid<std::uint32_t> renderMission(const MissionPicture& pic) {
  auto rgb = renderMap(*pic.map);
  if (pic.known)
    for (std::size_t i = 0; i < rgb.size(); ++i)
      if (!pic.known->at(i)) {  // unsensed: dim and grey
        const auto c = rgb.at(i);
        const auto g = (((c >> 16) & 0xFF) + ((c >> 8) & 0xFF) + (c & 0xFF)) / 3;
        const auto d = static_cast<std::uint32_t>(g * 0.55);
        rgb.at(i) = (d << 16) | (d << 8) | d;
      }
  auto put = [&](double x, double y, std::uint32_t colour) {
    const Cell c = cellAt(x, y);
    if (rgb.inside(c)) rgb[c] = colour;
  };
  auto circle = [&](double x, double y, double r, std::uint32_t colour) {
    for (int a = 0; a < 360; a += 2) put(x + r * std::cos(a * M_PI / 180), y + r * std::sin(a * M_PI / 180), colour);
  };
  auto disc = [&](double x, double y, int r, std::uint32_t colour) {
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (dx * dx + dy * dy <= r * r) put(x + dx, y + dy, colour);
  };
  for (const auto& c : pic.plan) put(c.x + 0.5, c.y + 0.5, 0xE0202Au);
  const auto& traj = pic.trajectory;
  for (std::size_t i = 1; i < traj.size(); ++i)
    for (int s = 0; s <= 4; ++s)
      put(traj[i - 1].x + (traj[i].x - traj[i - 1].x) * s / 4.0, traj[i - 1].y + (traj[i].y - traj[i - 1].y) * s / 4.0,
          0x1E5AE6u);
  const auto& p = pic.params;
  const auto& cv = pic.convoy;
  circle(cv.x, cv.y, p.r_convoy, 0x1E5AE6u);
  disc(cv.x, cv.y, 3, 0x1E5AE6u);
  for (const auto& s : pic.scouts) {
    circle(s.pose.x, s.pose.y, p.r_scout, 0x2EAF4Au);
    disc(s.pose.x, s.pose.y, 2, 0x2EAF4Au);
  }
  for (const auto& intr : pic.intruders) {
    circle(intr.x, intr.y, p.r_I, 0xD42A2Au);
    disc(intr.x, intr.y, 2, 0xD42A2Au);
  }
  return rgb;
}

}  // namespace escort
