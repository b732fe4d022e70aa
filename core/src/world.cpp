#include "escort/core/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace escort {

const char* toString(Outcome o) {
  switch (o) {
    case Outcome::GOAL_REACHED:
      return "goal_reached";
    case Outcome::TIMEOUT:
      return "timeout";
    case Outcome::CONVOY_LOST:
      return "convoy_lost";
    case Outcome::STALLED:
      return "stalled";
    case Outcome::RUNNING:
      break;
  }
  return "running";
}

World::World(TerrainMap map, const MissionParams& params) : map_(std::move(map)), p_(params) {
  intruders_ = placeIntruders(map_, p_);
  for (const auto& s : intruders_) brains_.emplace_back(s, p_.seed, p_);
}

double World::distanceToGoal(const Pose& c) const {
  return std::hypot(map_.goal.x + 0.5 - c.x, map_.goal.y + 0.5 - c.y);
}

void World::score(long tick, const RobotState& convoy, const std::vector<RobotState>& scouts) {
  metrics_.ticks = tick + 1;
  scoreConvoyPath(convoy.pose);
  scoreSightings(convoy, scouts);
  scoreFormation(convoy.pose, scouts);
  metrics_.final_states.assign(1, convoy);
  metrics_.final_states.insert(metrics_.final_states.end(), scouts.begin(), scouts.end());
}

void World::scoreConvoyPath(const Pose& convoy) {
  auto& m = metrics_;
  const Cell cc = cellAt(convoy.x, convoy.y);
  if (have_last_pose_) {
    m.convoy_path_length += std::hypot(convoy.x - last_convoy_.x, convoy.y - last_convoy_.y);
    const Cell lc = cellAt(last_convoy_.x, last_convoy_.y);
    if (map_.cells.inside(lc) && map_.cells.inside(cc) && isStreet(map_.cells[lc]) && !isStreet(map_.cells[cc]))
      ++m.street_deviations;
  }
  last_convoy_ = convoy;
  have_last_pose_ = true;
  m.trajectory_digest = fnv1aMixBytes(m.trajectory_digest, std::llround(convoy.x * 1e6));
  m.trajectory_digest = fnv1aMixBytes(m.trajectory_digest, std::llround(convoy.y * 1e6));
}

void World::scoreSightings(const RobotState& convoy, const std::vector<RobotState>& scouts) {
  auto& m = metrics_;
  std::vector<RobotState> robots{convoy};
  robots.insert(robots.end(), scouts.begin(), scouts.end());
  std::set<std::pair<int, int>> seen_now;
  std::set<int> exposed;
  for (const auto& intr : intruders_)
    for (int id : robotsSeenBy(map_.cells, intr, robots, p_.r_I)) {
      seen_now.insert({intr.id, id});
      exposed.insert(id);
      if (!seen_last_.count({intr.id, id})) {  // a new episode
        if (id == kConvoyId)
          ++m.convoy_contacts;
        else
          ++m.scout_contacts, ++m.scout_contacts_per_scout[id];
      }
    }
  for (int id : exposed) {  // one tick of exposure, however many intruders see the robot
    if (id == kConvoyId)
      ++m.convoy_exposure;
    else
      ++m.scout_exposure, ++m.scout_exposure_per_scout[id];
  }
  seen_last_.swap(seen_now);
  for (const auto& s : scouts) {
    m.scout_exposure_per_scout.try_emplace(s.id, 0);
    m.scout_contacts_per_scout.try_emplace(s.id, 0);
  }
}

void World::scoreFormation(const Pose& convoy, const std::vector<RobotState>& scouts) {
  if (scouts.empty()) return;
  auto& fm = metrics_.formation;
  const double ds = p_.dSafety();
  std::vector<double> angles;
  for (const auto& s : scouts) {
    const double r = std::hypot(s.pose.x - convoy.x, s.pose.y - convoy.y);
    radial_sum_ += std::abs(r - ds);
    ++radial_n_;
    fm.radial_error_max = std::max(fm.radial_error_max, std::abs(r - ds));
    angles.push_back(std::atan2(s.pose.y - convoy.y, s.pose.x - convoy.x));
  }
  std::sort(angles.begin(), angles.end());
  const double ideal = 2 * M_PI / static_cast<double>(angles.size());
  double largest = 0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double gap =
        angles.size() == 1 ? 2 * M_PI : std::fmod(angles[(i + 1) % angles.size()] - angles[i] + 4 * M_PI, 2 * M_PI);
    largest = std::max(largest, gap);
    spacing_sum_ += std::abs(gap - ideal) / ideal;
    ++spacing_n_;
  }
  arc_sum_ += largest;
  ++fm.ticks;
  fm.largest_uncovered_arc_max = std::max(fm.largest_uncovered_arc_max, largest);
  fm.radial_error_mean = radial_sum_ / static_cast<double>(radial_n_);
  fm.spacing_error_mean = spacing_sum_ / static_cast<double>(spacing_n_);
  fm.largest_uncovered_arc_mean = arc_sum_ / static_cast<double>(fm.ticks);
}

void World::stepIntruders(const RobotState& convoy, const std::vector<RobotState>& scouts) {
  std::vector<RobotState> robots{convoy};
  robots.insert(robots.end(), scouts.begin(), scouts.end());
  for (std::size_t i = 0; i < brains_.size(); ++i) intruders_[i] = brains_[i].step(map_.cells, robots);
}

Outcome World::judge(long tick, const RobotState& convoy) {
  const bool arrived = distanceToGoal(convoy.pose) <= p_.goal_tolerance;
  stopped_ticks_ = convoy.behaviour == Behaviour::STOPPED ? stopped_ticks_ + 1 : 0;
  if (arrived)
    finish(Outcome::GOAL_REACHED, tick + 1);
  else if (stopped_ticks_ >= kConvoyLostTicks)
    finish(Outcome::CONVOY_LOST, tick + 1);
  else if (tick + 1 >= p_.max_ticks)
    finish(Outcome::TIMEOUT, tick + 1);
  return metrics_.outcome;
}

void World::finish(Outcome o, long ticks) {
  metrics_.outcome = o;
  metrics_.ticks = ticks;
}

}  // namespace escort
