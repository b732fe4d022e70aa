#pragma once
/// @file planner.hpp
/// @brief Planning outcomes and the from-scratch grid searches: A* (Hart, Nilsson & Raphael 1968)
/// and Dijkstra (1959). gridAStar() is escort's one A*, on any 8-connected grid: on a CostGrid it is
/// the baseline of the planner benchmark (aStar()), on a scout's memory its obstacle avoidance
/// (paper IV.B.5). Dijkstra is the oracle D* Lite is tested against.
#include <algorithm>
#include <concepts>
#include <cstdint>
#include <vector>

#include "escort/core/cost_grid.hpp"

namespace escort {

/// @brief Outcome of a planning call: a value, not an exception (STYLE.md 5).
enum class PlanStatus { OK, START_BLOCKED, GOAL_BLOCKED, NO_PATH };

/// @brief Name of a status, e.g. "NO_PATH".
const char* toString(PlanStatus s);

/// @brief A path from start to goal (both included) and its cost.
struct PlanResult {
  PlanStatus status = PlanStatus::NO_PATH;
  Cost cost = kInfiniteCost;  ///< sum of the edge costs along path
  std::vector<Cell> path;     ///< start first; empty unless status is OK
  std::size_t expanded = 0;   ///< vertices expanded by the search (work measure)
};

/// @brief What gridAStar() searches: an 8-connected grid of cells, each with a vertex index in
/// [0, size()), the cost of a step to neighbour k (kNeighbourDx/Dy; kInfinity when it may not be
/// taken, or leaves the grid) and a heuristic of the cost to the goal. With a consistent heuristic
/// (never more than a step's cost plus the heuristic where the step lands) the path found is
/// optimal and no vertex is expanded twice.
template <typename S>
concept AStarGrid = requires(const S& s, Cell c, int k, std::uint32_t v) {
  typename S::CostType;
  { S::kInfinity } -> std::convertible_to<typename S::CostType>;
  { s.size() } -> std::convertible_to<std::size_t>;
  { s.index(c) } -> std::convertible_to<std::uint32_t>;
  { s.cellOf(v) } -> std::same_as<Cell>;
  { s.edge(c, k) } -> std::convertible_to<typename S::CostType>;
  { s.heuristic(c, c) } -> std::convertible_to<typename S::CostType>;
};

/// @brief Which of two open vertices of equal f = g + h A* expands first.
enum class AStarTies {
  DEEPER_FIRST,      ///< the larger g: the one nearer the goal
  LOWER_INDEX_FIRST  ///< the smaller vertex index
};

/// @brief A*'s state, kept between searches so that a search reuses the memory of the last.
template <typename C>
struct AStarBuffers {
  /// @brief An open-list entry: f = g + h and g of vertex v when it was pushed.
  struct Entry {
    C f;
    C g;
    std::uint32_t v;
  };
  std::vector<C> g;                   ///< cost from the start of each vertex, kInfinity when not reached
  std::vector<std::uint32_t> parent;  ///< the vertex each was reached from, kNoParent for the start
  std::vector<Entry> open;            ///< the open list, a binary heap
  static constexpr std::uint32_t kNoParent = UINT32_MAX;
};

/// @brief What a gridAStar() search found.
struct AStarOutcome {
  bool reached = false;       ///< the goal was expanded
  std::uint32_t nearest = 0;  ///< the goal when reached, else the expanded vertex of least heuristic (the first)
  std::size_t expanded = 0;   ///< vertices expanded (work measure)
};

/// @brief A* (Hart, Nilsson & Raphael 1968) from @p start to @p goal on @p grid, without a closed
/// list: an open entry is stale when its g is no longer the vertex's, and a vertex whose g improves
/// after its expansion (a heuristic rounded in float) is expanded again. Fills @p buf's g and parent.
template <AStarTies kTies, AStarGrid S>
AStarOutcome gridAStar(const S& grid, Cell start, Cell goal, AStarBuffers<typename S::CostType>& buf) {
  using C = typename S::CostType;
  using Entry = typename AStarBuffers<C>::Entry;
  // The heap's "greater": the top is the least f, ties broken by kTies.
  auto later = [](const Entry& a, const Entry& b) {
    if constexpr (kTies == AStarTies::DEEPER_FIRST)
      return a.f > b.f || (a.f == b.f && a.g < b.g);
    else
      return a.f > b.f || (a.f == b.f && a.v > b.v);
  };
  buf.g.assign(grid.size(), S::kInfinity);
  buf.parent.assign(grid.size(), AStarBuffers<C>::kNoParent);
  buf.open.clear();
  auto push = [&](Entry e) {
    buf.open.push_back(e);
    std::push_heap(buf.open.begin(), buf.open.end(), later);
  };
  const std::uint32_t s = grid.index(start), t = grid.index(goal);
  AStarOutcome out{false, s, 0};
  C nearest_h = grid.heuristic(start, goal);
  buf.g[s] = 0;
  push({nearest_h, 0, s});
  while (!buf.open.empty()) {
    std::pop_heap(buf.open.begin(), buf.open.end(), later);
    const Entry e = buf.open.back();
    buf.open.pop_back();
    if (e.g != buf.g[e.v]) continue;
    ++out.expanded;
    const Cell cu = grid.cellOf(e.v);
    if (const C h = grid.heuristic(cu, goal); h < nearest_h) nearest_h = h, out.nearest = e.v;
    if (e.v == t) {
      out.reached = true;
      break;
    }
    for (int k = 0; k < 8; ++k) {
      const C c = grid.edge(cu, k);
      if (c >= S::kInfinity) continue;
      const Cell cv{cu.x + kNeighbourDx[k], cu.y + kNeighbourDy[k]};
      const std::uint32_t v = grid.index(cv);
      const C g = e.g + c;
      if (g >= buf.g[v]) continue;
      buf.g[v] = g;
      buf.parent[v] = e.v;
      push({g + grid.heuristic(cv, goal), g, v});
    }
  }
  if (out.reached) out.nearest = t;
  return out;
}

/// @brief The cells from the start of the last gridAStar() search to @p end, start first, into
/// @p path.
template <AStarGrid S>
void tracePath(const S& grid, const AStarBuffers<typename S::CostType>& buf, std::uint32_t end,
               std::vector<Cell>& path) {
  path.clear();
  for (std::uint32_t v = end; v != AStarBuffers<typename S::CostType>::kNoParent; v = buf.parent[v])
    path.push_back(grid.cellOf(v));
  std::reverse(path.begin(), path.end());
}

/// @brief A* from scratch on a CostGrid, start to goal, with the grid's octile heuristic.
PlanResult aStar(const CostGrid& grid, Cell start, Cell goal);

/// @brief The convoy's global planner as ConvoyBrain drives it: D* Lite (dstar_lite.hpp) or
/// AStarReplanner. Call moveStart(), cellsChanged(), weightsChanged() as things change, then plan().
class IncrementalPlanner {
 public:
  virtual ~IncrementalPlanner() = default;
  /// @brief The convoy is now at @p start.
  virtual void moveStart(Cell start) = 0;
  /// @brief These cells' CellCost changed since the last plan().
  virtual void cellsChanged(const std::vector<CellChange>& changes) = 0;
  /// @brief The weights changed.
  virtual void weightsChanged() = 0;
  /// @brief An optimal path from the current start: its first @p max_steps steps, the whole cost.
  virtual PlanResult plan(std::size_t max_steps = SIZE_MAX) = 0;
  /// @brief The path of the last plan() (its first @p max_steps steps), without planning.
  virtual PlanResult currentPlan(std::size_t max_steps = SIZE_MAX) const = 0;
  /// @brief Bytes held per cell (for the memory target).
  virtual double bytesPerCell() const = 0;
};

/// @brief A* from scratch (aStar()) whenever anything changed since the last plan(): cheaper than
/// D* Lite's repairs when most cells change every tick (planner.danger_model paper).
class AStarReplanner final : public IncrementalPlanner {
 public:
  /// @brief Plans on @p grid (kept by reference; it must outlive the planner) towards @p goal.
  AStarReplanner(const CostGrid& grid, Cell start, Cell goal) : grid_(grid), start_(start), goal_(goal) {}
  void moveStart(Cell start) override {
    if (!(start == start_)) start_ = start, stale_ = true;
  }
  void cellsChanged(const std::vector<CellChange>& changes) override { stale_ = stale_ || !changes.empty(); }
  void weightsChanged() override { stale_ = true; }
  PlanResult plan(std::size_t max_steps = SIZE_MAX) override;
  PlanResult currentPlan(std::size_t max_steps = SIZE_MAX) const override;
  double bytesPerCell() const override;
  Cell start() const { return start_; }
  Cell goal() const { return goal_; }

 private:
  const CostGrid& grid_;
  Cell start_, goal_;
  bool stale_ = true;
  PlanResult last_;  // the whole path of the last search
  AStarBuffers<Cost> buf_;
};

/// @brief Dijkstra from @p goal over reversed edges: the exact cost-to-goal of every cell
/// (kInfiniteCost where the goal cannot be reached).
std::vector<Cost> dijkstraToGoal(const CostGrid& grid, Cell goal);

/// @brief Sum of the edge costs of @p path (kInfiniteCost if a step is not between neighbours or
/// is blocked).
Cost pathCost(const CostGrid& grid, const std::vector<Cell>& path);

}  // namespace escort
