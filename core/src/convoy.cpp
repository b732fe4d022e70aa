#include "escort/core/convoy.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace escort {
namespace {
using SteadyClock = std::chrono::steady_clock;
double us(SteadyClock::time_point a, SteadyClock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}
}  // namespace

ConvoyBrain::ConvoyBrain(const TerrainMap& map, const MissionParams& params)
    : p_(params),
      pose_{map.start.x + 0.5, map.start.y + 0.5, 0, 0, 0},
      goal_(map.goal),
      belief_(map.width(), map.height(), params.belief),
      sensor_(map.width(), map.height()),
      planner_(params.belief.danger_model == DangerModel::PAPER
                   ? std::unique_ptr<IncrementalPlanner>(
                         std::make_unique<AStarReplanner>(belief_.costs(), map.start, map.goal))
                   : std::make_unique<DStarLite>(belief_.costs(), map.start, map.goal)) {
  pose_.heading = std::atan2(map.goal.y - map.start.y, map.goal.x - map.start.x);
}

std::vector<Cell> ConvoyBrain::escapeRoute(Cell from) const {
  // Breadth-first over cells that are not known obstacles, to the nearest cell the planner does
  // not consider blocked.
  const auto& costs = belief_.costs();
  const int w = costs.width(), h = costs.height();
  std::vector<int> parent(costs.size(), -2);
  std::vector<int> queue{static_cast<int>(costs.index(from))};
  parent[queue[0]] = -1;
  for (std::size_t head = 0; head < queue.size() && head < 20000; ++head) {
    const int u = queue[head];
    const Cell cu{u % w, u / w};
    if (!costs.blocked(static_cast<std::size_t>(u))) {
      std::vector<Cell> route;
      for (int v = u; v != -1; v = parent[v]) route.push_back({v % w, v / w});
      std::reverse(route.begin(), route.end());
      return route;
    }
    for (int k = 0; k < 8; ++k) {
      const int nx = cu.x + kNeighbourDx[k], ny = cu.y + kNeighbourDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const int v = ny * w + nx;
      if (parent[v] != -2) continue;
      if (belief_.known(static_cast<std::size_t>(v)) && isObstacle(belief_.terrain(static_cast<std::size_t>(v))))
        continue;
      parent[v] = u;
      queue.push_back(v);
    }
  }
  return {};
}

bool ConvoyBrain::cutsBlockedCorner(Cell from, Cell to) const {
  const int dx = to.x - from.x, dy = to.y - from.y;
  if (dx == 0 || dy == 0) return false;  // a straight step from inside a cell stays in its row or column
  // Where the line to the target centre leaves the cell's column (tx) and its row (ty): whichever
  // comes first is the corner cell it passes through; both at once is the corner point itself.
  const double qx = to.x + 0.5, qy = to.y + 0.5;
  const double tx = (from.x + (dx > 0 ? 1 : 0) - pose_.x) / (qx - pose_.x);
  const double ty = (from.y + (dy > 0 ? 1 : 0) - pose_.y) / (qy - pose_.y);
  const auto& costs = belief_.costs();
  constexpr double kSame = 1e-9;
  return (tx < ty - kSame && costs.blocked(costs.index(Cell{to.x, from.y}))) ||
         (ty < tx - kSame && costs.blocked(costs.index(Cell{from.x, to.y})));
}

void ConvoyBrain::prepare(const ConvoyInputs& in) {
  const auto t0 = SteadyClock::now();
  const auto& terrain = *in.terrain;
  // Own terrain sensing within r_convoy, in line of sight (the intruders: step()).
  {
    const auto& seen = sensor_.sense(terrain, cellAt(pose_.x, pose_.y), p_.r_convoy);
    std::vector<std::uint32_t> cells;
    std::vector<std::uint8_t> values;
    for (auto i : seen)
      if (!belief_.known(i)) cells.push_back(i), values.push_back(terrain.at(i));
    belief_.applyPatch(cells, values);
  }
  timing_ = {us(t0, SteadyClock::now()), 0, 0, 0};
  changed_cells_ = 0;
  fuse(in);
  replan(in.tick);
  prepared_ = in.tick;
}

void ConvoyBrain::fuse(const ConvoyInputs& in) {
  const auto t0 = SteadyClock::now();
  // The scouts' reports of the previous tick.
  for (const auto& r : in.reports) {
    belief_.applyPatch(r.patch.cells, r.patch.values);
    belief_.applySightings(r.tick, r.sightings);
  }
  if (in.weights && !(*in.weights == belief_.costs().weights())) {
    belief_.setWeights(*in.weights);
    planner_->weightsChanged();
  }
  timing_.fusion_us += us(t0, SteadyClock::now());
}

void ConvoyBrain::replan(long tick) {
  const auto t0 = SteadyClock::now();
  belief_.update(tick);
  const auto changes = belief_.takeChanges();
  changed_cells_ += changes.size();
  const auto t1 = SteadyClock::now();
  planner_->moveStart(cellAt(pose_.x, pose_.y));
  planner_->cellsChanged(changes);
  // Moving v_convoy cells along the polyline of cell centres takes at most ceil(v_convoy) steps.
  plan_ = planner_->plan(static_cast<std::size_t>(std::ceil(p_.v_convoy)) + 1);
  const auto t2 = SteadyClock::now();
  timing_.danger_us += us(t0, t1);
  timing_.planning_us += us(t1, t2);
}

ConvoyOutputs ConvoyBrain::step(const ConvoyInputs& in) {
  ConvoyOutputs out;
  if (prepared_ != in.tick) {
    prepare(in);
  } else if (!in.reports.empty() || in.weights) {  // came after prepare()
    fuse(in);
    replan(in.tick);
  }
  const auto t0 = SteadyClock::now();
  const auto& terrain = *in.terrain;
  const Cell here = cellAt(pose_.x, pose_.y);
  // Own intruder sensing within r_convoy, in line of sight: the newest sightings (tick k) of the
  // intruders it sees, whatever the scouts reported of them at k-1. The danger layer and the plan
  // are repaired again only when it saw one.
  std::vector<IntruderSighting> own;
  for (const auto& intr : *in.intruders) {
    if (std::hypot(intr.x - pose_.x, intr.y - pose_.y) > p_.r_convoy) continue;
    const Cell c = cellAt(intr.x, intr.y);
    if (terrain.inside(c) && lineOfSight(terrain, here, c)) own.push_back({intr.id, intr.x, intr.y});
  }
  timing_.sensing_us += us(t0, SteadyClock::now());
  if (!own.empty()) {
    belief_.applySightings(in.tick, own);
    replan(in.tick);
  }
  prepared_.reset();
  out.plan = plan_;
  out.changed_cells = changed_cells_;
  changed_cells_ = 0;

  // Follow the plan: advance v_convoy cells along the polyline of cell centres.
  const double gx = goal_.x + 0.5, gy = goal_.y + 0.5;
  arrived_ = arrived_ || std::hypot(gx - pose_.x, gy - pose_.y) <= p_.goal_tolerance;
  Behaviour behaviour = Behaviour::STOPPED;
  double moved = 0;
  // An obstacle seen late can leave the convoy inside its own inflation margin (START_BLOCKED):
  // then it backs out to the nearest cell clear of the margin, and plans again from there.
  std::vector<Cell> route;
  if (!arrived_ && out.plan.status == PlanStatus::OK)
    route = out.plan.path;
  else if (!arrived_ && out.plan.status == PlanStatus::START_BLOCKED)
    route = escapeRoute(here);
  if (route.size() > 1) {
    behaviour = Behaviour::FOLLOW_PLAN;
    double budget = p_.v_convoy;
    const double x0 = pose_.x, y0 = pose_.y;
    // A diagonal step past a blocked corner cell, taken from off the centre of the cell the convoy is
    // in, cuts through that corner cell: the next tick would start blocked, back out, and come again
    // for ever. Through this cell's centre first: centre to centre only touches the corner.
    if (cutsBlockedCorner(route[0], route[1])) route.insert(route.begin(), route[0]);
    for (std::size_t k = 1; k < route.size() && budget > 1e-12; ++k) {
      const double wx = route[k].x + 0.5, wy = route[k].y + 0.5;
      const double dx = wx - pose_.x, dy = wy - pose_.y, d = std::hypot(dx, dy);
      if (d <= budget) {
        pose_.x = wx, pose_.y = wy, budget -= d;
      } else {
        pose_.x += dx / d * budget, pose_.y += dy / d * budget, budget = 0;
      }
    }
    moved = std::hypot(pose_.x - x0, pose_.y - y0);
    if (moved > 1e-9) pose_.heading = std::atan2(pose_.y - y0, pose_.x - x0);
    arrived_ = std::hypot(gx - pose_.x, gy - pose_.y) <= p_.goal_tolerance;
  }
  pose_.v = moved;
  pose_.omega = 0;
  out.arrived = arrived_;
  out.state = {kConvoyId, pose_, behaviour};
  return out;
}

}  // namespace escort
