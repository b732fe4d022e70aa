#include "escort/core/planner.hpp"

#include <algorithm>
#include <queue>

namespace escort {

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::OK:
      return "OK";
    case PlanStatus::START_BLOCKED:
      return "START_BLOCKED";
    case PlanStatus::GOAL_BLOCKED:
      return "GOAL_BLOCKED";
    case PlanStatus::NO_PATH:
      return "NO_PATH";
  }
  return "?";
}

namespace {

// A CostGrid as gridAStar() sees it: the whole grid, the convoy's step costs, the octile heuristic.
struct CostGridSearch {
  using CostType = Cost;
  static constexpr Cost kInfinity = kInfiniteCost;
  const CostGrid& grid;
  std::size_t size() const { return grid.size(); }
  std::uint32_t index(Cell c) const { return static_cast<std::uint32_t>(grid.index(c)); }
  Cell cellOf(std::uint32_t v) const { return grid.cellOf(v); }
  Cost edge(Cell u, int k) const { return grid.edge(u, k); }
  Cost heuristic(Cell c, Cell goal) const { return grid.heuristic(c, goal); }
};

}  // namespace

PlanResult aStar(const CostGrid& grid, Cell start, Cell goal) {
  PlanResult r;
  if (!grid.inside(start) || grid.blocked(grid.index(start))) return r.status = PlanStatus::START_BLOCKED, r;
  if (!grid.inside(goal) || grid.blocked(grid.index(goal))) return r.status = PlanStatus::GOAL_BLOCKED, r;
  const CostGridSearch search{grid};
  AStarBuffers<Cost> buf;
  const AStarOutcome found = gridAStar<AStarTies::DEEPER_FIRST>(search, start, goal, buf);
  r.expanded = found.expanded;
  if (!found.reached) return r;
  r.status = PlanStatus::OK;
  r.cost = buf.g[found.nearest];
  tracePath(search, buf, found.nearest, r.path);
  return r;
}

PlanResult AStarReplanner::plan(std::size_t max_steps) {
  if (stale_) {
    last_ = PlanResult{};
    if (!grid_.inside(start_) || grid_.blocked(grid_.index(start_))) {
      last_.status = PlanStatus::START_BLOCKED;
    } else if (!grid_.inside(goal_) || grid_.blocked(grid_.index(goal_))) {
      last_.status = PlanStatus::GOAL_BLOCKED;
    } else {
      const CostGridSearch search{grid_};
      const AStarOutcome found = gridAStar<AStarTies::DEEPER_FIRST>(search, start_, goal_, buf_);
      last_.expanded = found.expanded;
      if (found.reached) {
        last_.status = PlanStatus::OK;
        last_.cost = buf_.g[found.nearest];
        tracePath(search, buf_, found.nearest, last_.path);
      }
    }
    stale_ = false;
  }
  auto r = currentPlan(max_steps);
  r.expanded = last_.expanded;
  return r;
}

PlanResult AStarReplanner::currentPlan(std::size_t max_steps) const {
  PlanResult r;
  r.status = last_.status;
  r.cost = last_.cost;
  if (last_.path.empty()) return r;
  const std::size_t n = max_steps >= last_.path.size() ? last_.path.size() : max_steps + 1;
  r.path.assign(last_.path.begin(), last_.path.begin() + static_cast<std::ptrdiff_t>(n));
  return r;
}

double AStarReplanner::bytesPerCell() const {
  const double per_cell = sizeof(Cost) + sizeof(std::uint32_t);
  return per_cell + static_cast<double>(buf_.open.capacity() * sizeof(AStarBuffers<Cost>::Entry)) / grid_.size();
}

std::vector<Cost> dijkstraToGoal(const CostGrid& grid, Cell goal) {
  std::vector<Cost> g(grid.size(), kInfiniteCost);
  if (!grid.inside(goal)) return g;
  std::priority_queue<std::pair<Cost, std::uint32_t>, std::vector<std::pair<Cost, std::uint32_t>>, std::greater<>> q;
  const auto t = static_cast<std::uint32_t>(grid.index(goal));
  g[t] = 0;
  q.push({0, t});
  while (!q.empty()) {
    const auto [gv, v] = q.top();
    q.pop();
    if (gv != g[v]) continue;
    const Cell cv = grid.cellOf(v);
    // Relax every predecessor u of v: g(u) = min c(u, v) + g(v).
    for (int k = 0; k < 8; ++k) {
      const Cell cu{cv.x + kNeighbourDx[k], cv.y + kNeighbourDy[k]};
      if (!grid.inside(cu)) continue;
      const auto u = static_cast<std::uint32_t>(grid.index(cu));
      const Cost c = grid.edgeTo(u, v, k >= 4);
      if (c >= kInfiniteCost || gv + c >= g[u]) continue;
      g[u] = gv + c;
      q.push({g[u], u});
    }
  }
  return g;
}

Cost pathCost(const CostGrid& grid, const std::vector<Cell>& path) {
  Cost sum = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int dx = path[i].x - path[i - 1].x, dy = path[i].y - path[i - 1].y;
    if (std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0) || !grid.inside(path[i])) return kInfiniteCost;
    const Cost c = grid.edgeTo(grid.index(path[i - 1]), grid.index(path[i]), dx != 0 && dy != 0);
    if (c >= kInfiniteCost) return kInfiniteCost;
    sum += c;
  }
  return sum;
}

}  // namespace escort
