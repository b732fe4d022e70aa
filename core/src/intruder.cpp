#include "escort/core/intruder.hpp"

#include <algorithm>
#include <cmath>

#include "escort/core/visibility.hpp"

namespace escort {

std::vector<int> robotsSeenBy(const Grid<std::uint8_t>& terrain, const IntruderState& self,
                              const std::vector<RobotState>& robots, double r_I) {
  std::vector<std::pair<double, int>> seen;
  const Cell from = cellAt(self.x, self.y);
  for (const auto& r : robots) {
    const double d = std::hypot(r.pose.x - self.x, r.pose.y - self.y);
    if (d > r_I) continue;
    const Cell to = cellAt(r.pose.x, r.pose.y);
    if (!terrain.inside(to) || !lineOfSight(terrain, from, to)) continue;
    seen.emplace_back(d, r.id);
  }
  std::sort(seen.begin(), seen.end());
  std::vector<int> ids;
  for (const auto& s : seen) ids.push_back(s.second);
  return ids;
}

IntruderBrain::IntruderBrain(IntruderState state, std::uint64_t seed, const MissionParams& p)
    : state_(state),
      rng_(seededStream(seed, 1000 + static_cast<std::uint64_t>(state.id))),
      r_I_(p.r_I),
      v_I_(p.v_I),
      wander_turn_(p.wander_turn) {}

bool IntruderBrain::moveAlong(const Grid<std::uint8_t>& terrain, double heading, double speed) {
  // Try the wanted heading, then turn away from an obstacle by growing angles either side.
  static constexpr double kTurns[] = {0, 0.5, -0.5, 1.0, -1.0, 1.6, -1.6, 2.4, -2.4, M_PI};
  for (double t : kTurns) {
    const double h = heading + t;
    const double nx = state_.x + speed * std::cos(h), ny = state_.y + speed * std::sin(h);
    const Cell c = cellAt(nx, ny);
    if (!terrain.inside(c) || isObstacle(terrain[c])) continue;
    if (!lineOfSight(terrain, cellAt(state_.x, state_.y), c)) continue;  // no corner cutting
    state_.x = nx;
    state_.y = ny;
    state_.heading = wrapAngle(h);
    return true;
  }
  state_.heading = wrapAngle(heading + M_PI);
  return false;
}

const IntruderState& IntruderBrain::step(const Grid<std::uint8_t>& terrain, const std::vector<RobotState>& robots) {
  const auto seen = robotsSeenBy(terrain, state_, robots, r_I_);
  if (state_.pursuing && std::find(seen.begin(), seen.end(), state_.target) == seen.end()) {
    state_.pursuing = false;  // lost track: back to wandering
    state_.target = -1;
  }
  if (!state_.pursuing && !seen.empty()) {  // the first robot detected (the nearest when several at once)
    state_.pursuing = true;
    state_.target = seen.front();
  }
  if (state_.pursuing) {
    const auto it =
        std::find_if(robots.begin(), robots.end(), [&](const RobotState& r) { return r.id == state_.target; });
    const double dx = it->pose.x - state_.x, dy = it->pose.y - state_.y;
    const double d = std::hypot(dx, dy);
    moveAlong(terrain, std::atan2(dy, dx), std::min(v_I_, d));
  } else {
    moveAlong(terrain, state_.heading + rng_.uniform(-wander_turn_, wander_turn_), v_I_);
  }
  return state_;
}

std::vector<IntruderState> placeIntruders(const TerrainMap& map, const MissionParams& p) {
  SplitMix rng = seededStream(p.seed, 999);
  std::vector<IntruderState> out;
  const double keep = p.dSafety() + p.r_I;
  for (int id = 0; id < p.intruders; ++id) {
    for (int attempt = 0; attempt < 100000; ++attempt) {
      const double x = rng.uniform(0, map.width()), y = rng.uniform(0, map.height());
      const Cell c = cellAt(x, y);
      if (!map.cells.inside(c) || isObstacle(map.cells[c])) continue;
      if (attempt < 99000 && std::hypot(x - map.start.x, y - map.start.y) < keep) continue;
      out.push_back({id, x, y, rng.uniform(-M_PI, M_PI), false, -1});
      break;
    }
  }
  return out;
}

}  // namespace escort
