#pragma once
/// @file planner.hpp
/// @brief Planning outcomes and the from-scratch grid searches: A* (Hart, Nilsson & Raphael 1968)
/// and Dijkstra (1959), on a CostGrid. Dijkstra is the oracle D* Lite is tested against; A* is the
/// baseline of the planner benchmark.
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

/// @brief A* from scratch, start to goal, with the grid's octile heuristic.
PlanResult aStar(const CostGrid& grid, Cell start, Cell goal);

/// @brief Dijkstra from @p goal over reversed edges: the exact cost-to-goal of every cell
/// (kInfiniteCost where the goal cannot be reached).
std::vector<Cost> dijkstraToGoal(const CostGrid& grid, Cell goal);

/// @brief Sum of the edge costs of @p path (kInfiniteCost if a step is not between neighbours or
/// is blocked).
Cost pathCost(const CostGrid& grid, const std::vector<Cell>& path);

}  // namespace escort
