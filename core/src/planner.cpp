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
struct QItem {
  Cost f;
  Cost g;
  std::uint32_t cell;
  bool operator>(const QItem& o) const { return f > o.f || (f == o.f && g < o.g); }
};
}  // namespace

PlanResult aStar(const CostGrid& grid, Cell start, Cell goal) {
  PlanResult r;
  if (!grid.inside(start) || grid.blocked(grid.index(start))) return r.status = PlanStatus::START_BLOCKED, r;
  if (!grid.inside(goal) || grid.blocked(grid.index(goal))) return r.status = PlanStatus::GOAL_BLOCKED, r;
  const std::size_t n = grid.size();
  std::vector<Cost> g(n, kInfiniteCost);
  std::vector<std::uint32_t> parent(n, UINT32_MAX);
  std::vector<std::uint8_t> closed(n, 0);
  std::priority_queue<QItem, std::vector<QItem>, std::greater<>> open;
  const auto s = static_cast<std::uint32_t>(grid.index(start)), t = static_cast<std::uint32_t>(grid.index(goal));
  g[s] = 0;
  open.push({grid.heuristic(start, goal), 0, s});
  while (!open.empty()) {
    const auto [f, gu, u] = open.top();
    open.pop();
    if (closed[u] || gu != g[u]) continue;
    closed[u] = 1;
    ++r.expanded;
    if (u == t) break;
    const Cell cu = grid.cellOf(u);
    for (int k = 0; k < 8; ++k) {
      const Cost c = grid.edge(cu, k);
      if (c >= kInfiniteCost) continue;
      const Cell cv{cu.x + kNeighbourDx[k], cu.y + kNeighbourDy[k]};
      const auto v = static_cast<std::uint32_t>(grid.index(cv));
      if (closed[v] || gu + c >= g[v]) continue;
      g[v] = gu + c;
      parent[v] = u;
      open.push({g[v] + grid.heuristic(cv, goal), g[v], v});
    }
  }
  if (g[t] >= kInfiniteCost) return r;
  r.status = PlanStatus::OK;
  r.cost = g[t];
  for (std::uint32_t v = t; v != UINT32_MAX; v = parent[v]) r.path.push_back(grid.cellOf(v));
  std::reverse(r.path.begin(), r.path.end());
  return r;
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
