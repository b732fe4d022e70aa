#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>
#include <type_traits>

#include "escort/core/dstar_lite.hpp"
#include "escort/core/planner.hpp"

using namespace escort;

namespace {

CellCost randomCell(std::uint32_t r) {
  CellCost c;
  c.blocked = (r % 100) < 22;
  c.off_street = (r >> 8) & 1;
  c.known = (r >> 9) & 1;
  c.danger = static_cast<std::uint8_t>((r >> 10) % 4 == 0 ? (r >> 12) & 0xFF : 0);
  c.height = static_cast<std::uint8_t>((r >> 20) % 128);
  return c;
}

// Checks one plan against Dijkstra from scratch on the same costs.
template <typename Planner>
void checkAgainstDijkstra(const CostGrid& grid, Planner& planner) {
  const auto r = planner.plan();
  const auto oracle = dijkstraToGoal(grid, planner.goal());
  const auto si = grid.index(planner.start());
  if (grid.blocked(si)) {
    RC_ASSERT(r.status == PlanStatus::START_BLOCKED);
    return;
  }
  if (grid.blocked(grid.index(planner.goal()))) {
    RC_ASSERT(r.status == PlanStatus::GOAL_BLOCKED);
    return;
  }
  if (oracle[si] >= kInfiniteCost) {
    RC_ASSERT(r.status == PlanStatus::NO_PATH);
    return;
  }
  RC_ASSERT(r.status == PlanStatus::OK);
  RC_ASSERT(r.cost == oracle[si]);
  RC_ASSERT(!r.path.empty());
  RC_ASSERT(r.path.front() == planner.start());
  RC_ASSERT(r.path.back() == planner.goal());
  RC_ASSERT(pathCost(grid, r.path) == r.cost);  // connected, unblocked, and costs what it says
  for (std::size_t i = 1; i < r.path.size(); ++i) RC_ASSERT(!grid.blocked(grid.index(r.path[i])));
  // What the convoy asks for: the first steps only, and the whole path's cost.
  const auto prefix = planner.currentPlan(3);
  RC_ASSERT(prefix.status == PlanStatus::OK);
  RC_ASSERT(prefix.cost == r.cost);
  RC_ASSERT(prefix.path.size() == std::min<std::size_t>(4, r.path.size()));
  RC_ASSERT(std::equal(prefix.path.begin(), prefix.path.end(), r.path.begin()));
}

// A random grid, then random bursts of cell changes, moves and weight changes, each plan checked
// against Dijkstra.
template <typename Planner>
void planAfterEveryChange() {
  const int w = *rc::gen::inRange(4, 36);
  const int h = *rc::gen::inRange(4, 36);
  CostWeights weights{*rc::gen::inRange(0, 4) * 0.5, *rc::gen::inRange(0, 3) * 0.25, *rc::gen::inRange(0, 5) * 1.0,
                      *rc::gen::inRange(0, 3) * 1.0};
  CostGrid grid(w, h, weights);
  const auto cells = *rc::gen::container<std::vector<std::uint32_t>>(static_cast<std::size_t>(w * h),
                                                                     rc::gen::arbitrary<std::uint32_t>());
  for (std::size_t i = 0; i < grid.size(); ++i) grid.set(i, randomCell(cells[i]));
  const Cell start{*rc::gen::inRange(0, w), *rc::gen::inRange(0, h)};
  const Cell goal{*rc::gen::inRange(0, w), *rc::gen::inRange(0, h)};
  Planner planner(grid, start, goal);
  checkAgainstDijkstra(grid, planner);

  const int steps = *rc::gen::inRange(1, 12);
  for (int step = 0; step < steps; ++step) {
    const int op = *rc::gen::inRange(0, 10);
    if (op < 6) {  // a burst of cell changes, clustered like a sensor disc
      const Cell c{*rc::gen::inRange(0, w), *rc::gen::inRange(0, h)};
      const int r = *rc::gen::inRange(0, 4);
      const bool with_before = *rc::gen::arbitrary<bool>();  // both overloads: Fig. 4's edge update too
      std::vector<std::uint32_t> changed;
      std::vector<CellChange> changes;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          if (!grid.inside({c.x + dx, c.y + dy})) continue;
          const auto i = static_cast<std::uint32_t>(grid.index({c.x + dx, c.y + dy}));
          const CellChange before = grid.changeOf(i);
          if (grid.set(i, randomCell(*rc::gen::arbitrary<std::uint32_t>()))) {
            changed.push_back(i);
            changes.push_back(before);
          }
        }
      if constexpr (std::is_same_v<Planner, DStarLite>) {
        if (with_before)
          planner.cellsChanged(changes);
        else
          planner.cellsChanged(changed);
      } else {
        planner.cellsChanged(changes);
      }
    } else if (op < 9) {  // the robot moves along its plan, or jumps
      const auto r = planner.plan();
      if (r.status == PlanStatus::OK && r.path.size() > 1 && op < 8) {
        planner.moveStart(r.path[std::min<std::size_t>(r.path.size() - 1, *rc::gen::inRange(1, 4))]);
      } else {
        planner.moveStart({*rc::gen::inRange(0, w), *rc::gen::inRange(0, h)});
      }
    } else {  // the operator changes the weights mid-mission
      grid.setWeights({*rc::gen::inRange(0, 4) * 0.5, *rc::gen::inRange(0, 3) * 0.25, *rc::gen::inRange(0, 5) * 1.0,
                       *rc::gen::inRange(0, 3) * 1.0});
      planner.weightsChanged();
    }
    checkAgainstDijkstra(grid, planner);
  }
}

}  // namespace

RC_GTEST_PROP(DStarLite, equalsDijkstraAfterEveryRepair, ()) { planAfterEveryChange<DStarLite>(); }

// The paper danger model's planner: A* again whenever anything changed.
RC_GTEST_PROP(AStarReplanner, equalsDijkstraAfterEveryChange, ()) { planAfterEveryChange<AStarReplanner>(); }

RC_GTEST_PROP(AStar, equalsDijkstra, ()) {
  const int w = *rc::gen::inRange(2, 40), h = *rc::gen::inRange(2, 40);
  CostGrid grid(w, h, {1, 0.5, 2, 1});
  for (std::size_t i = 0; i < grid.size(); ++i) grid.set(i, randomCell(*rc::gen::arbitrary<std::uint32_t>()));
  const Cell s{*rc::gen::inRange(0, w), *rc::gen::inRange(0, h)}, g{*rc::gen::inRange(0, w), *rc::gen::inRange(0, h)};
  const auto r = aStar(grid, s, g);
  const auto oracle = dijkstraToGoal(grid, g);
  if (grid.blocked(grid.index(s)) || grid.blocked(grid.index(g))) RC_SUCCEED("blocked endpoint");
  RC_ASSERT(r.cost == oracle[grid.index(s)]);
  if (r.status == PlanStatus::OK) RC_ASSERT(pathCost(grid, r.path) == r.cost);
}

TEST(DStarLite, repairsPathWhenCellBecomesObstacle) {
  CostGrid grid(20, 5, {1, 0, 0, 0});
  DStarLite p(grid, {0, 2}, {19, 2});
  auto r = p.plan();
  ASSERT_EQ(r.status, PlanStatus::OK);
  EXPECT_EQ(r.cost, 19000);
  std::vector<std::uint32_t> wall;
  for (int y = 0; y < 4; ++y) {
    grid.set(grid.index({10, y}), CellCost{true});
    wall.push_back(static_cast<std::uint32_t>(grid.index({10, y})));
  }
  p.cellsChanged(wall);
  r = p.plan();
  ASSERT_EQ(r.status, PlanStatus::OK);
  EXPECT_EQ(r.cost, dijkstraToGoal(grid, {19, 2})[grid.index({0, 2})]);
  for (const auto& c : r.path) EXPECT_FALSE(c.x == 10 && c.y < 4);
  grid.set(grid.index({10, 4}), CellCost{true});
  p.cellsChanged(std::vector<std::uint32_t>{static_cast<std::uint32_t>(grid.index({10, 4}))});
  EXPECT_EQ(p.plan().status, PlanStatus::NO_PATH);
}

TEST(DStarLite, reportsBlockedStartAndGoal) {
  CostGrid grid(10, 10);
  grid.set(grid.index({0, 0}), CellCost{true});
  EXPECT_EQ(DStarLite(grid, {0, 0}, {9, 9}).plan().status, PlanStatus::START_BLOCKED);
  EXPECT_EQ(DStarLite(grid, {9, 9}, {0, 0}).plan().status, PlanStatus::GOAL_BLOCKED);
}

TEST(DStarLite, repairIsCheaperThanReplanning) {
  CostGrid grid(200, 200);
  DStarLite p(grid, {5, 5}, {190, 190});
  const auto first = p.plan();
  ASSERT_EQ(first.status, PlanStatus::OK);
  std::vector<std::uint32_t> changed;
  for (int y = 100; y < 104; ++y)
    for (int x = 30; x < 34; ++x) {
      grid.set(grid.index({x, y}), CellCost{false, true, true, 200, 3});
      changed.push_back(static_cast<std::uint32_t>(grid.index({x, y})));
    }
  p.moveStart(first.path[3]);
  p.cellsChanged(changed);
  const auto second = p.plan();
  EXPECT_EQ(second.cost, dijkstraToGoal(grid, {190, 190})[grid.index(first.path[3])]);
  EXPECT_LT(second.expanded * 10, first.expanded);
}

TEST(CostGrid, followsTheDocumentedFormula) {
  CostGrid grid(3, 1, {2, 0.5, 3, 4});
  grid.set(0, CellCost{false, false, true, 0, 10});
  grid.set(1, CellCost{false, true, true, 51, 30});  // off-street, danger 0.2, 20 levels higher
  // c = llround(1000 * 1 * (2 + 4 * 1 + 3 * 0.2)) + llround(1000 * 0.5 * 20) = 6600 + 10000
  EXPECT_EQ(grid.edge({0, 0}, 0), 16600);
  grid.set(2, CellCost{true});
  EXPECT_EQ(grid.edge({1, 0}, 0), kInfiniteCost);
  grid.set(1, CellCost{false, false, false, 0, 30});  // unknown: flat, no gradient term
  EXPECT_EQ(grid.edge({0, 0}, 0), 2000);
  EXPECT_EQ(grid.heuristic({0, 0}, {3, 1}), 2828 + 4000);
}
