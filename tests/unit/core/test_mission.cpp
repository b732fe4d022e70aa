#include <gtest/gtest.h>

#include "escort/core/mission.hpp"

using namespace escort;

namespace {
Config seeded(int seed) {
  Config c;
  c.set("mission.seed", std::to_string(seed));
  return c;
}
}  // namespace

TEST(Mission, fiftySeededMissionsReachTheGoalWithoutAScoutInAnObstacle) {
  int reached = 0;
  for (int seed = 1; seed <= 50; ++seed) {
    MissionRunner m(seeded(seed));
    bool inside = false;
    while (m.step()) {
      for (const auto& s : m.scoutStates())
        inside = inside || isObstacle(m.world().map().cells[cellAt(s.pose.x, s.pose.y)]);
      inside = inside || isObstacle(m.world().map().cells[cellAt(m.convoyState().pose.x, m.convoyState().pose.y)]);
    }
    EXPECT_FALSE(inside) << "seed " << seed << ": a robot stood in an obstacle";
    if (m.world().metrics().outcome == Outcome::GOAL_REACHED)
      ++reached;
    else
      std::printf("seed %d ended %s\n", seed, toString(m.world().metrics().outcome));
  }
  EXPECT_GE(reached, 48);
}

TEST(Mission, timeoutIsAnOutcome) {
  Config c = seeded(1);
  c.set("mission.max_ticks=50");
  MissionRunner m(c);
  EXPECT_EQ(m.run().outcome, Outcome::TIMEOUT);
  EXPECT_EQ(m.world().metrics().ticks, 50);
}

TEST(Mission, killedScoutsLeaveTheRosterAndTheRestGoOn) {
  MissionRunner m(seeded(3));
  for (int t = 0; t < 200; ++t) m.step();
  m.killScout(2);
  m.killScout(5);
  EXPECT_EQ(m.scoutStates().size(), 6u);
  m.run();
  EXPECT_EQ(m.world().metrics().outcome, Outcome::GOAL_REACHED);
}

TEST(Mission, weightsChangeMidMission) {
  MissionRunner m(seeded(6));
  for (int t = 0; t < 100; ++t) m.step();
  m.setWeights({1, 0, 0, 5});  // the operator now wants the streets
  m.step();
  EXPECT_DOUBLE_EQ(m.convoy().belief().costs().weights().traversability, 5);
  EXPECT_EQ(m.lastPlan().status, PlanStatus::OK);
}

TEST(Mission, paperDangerModelMissionsReachTheGoalWithOptimalPlans) {
  for (int seed = 1; seed <= 2; ++seed) {
    Config c = seeded(seed);
    c.set("map.height=400");  // still more than the transform's reach of 255 cells
    c.set("planner.danger_model=paper");
    MissionRunner m(c);
    EXPECT_EQ(m.params().belief.danger_model, DangerModel::PAPER);
    int compared = 0;
    while (m.step()) {
      // Under this model the convoy plans with A* from scratch: its plans must cost what Dijkstra's do.
      if (m.tick() % 37 != 0 || m.lastPlan().status != PlanStatus::OK) continue;
      const auto plan = m.lastPlan();
      const auto& costs = m.convoy().belief().costs();
      const auto exact = dijkstraToGoal(costs, m.convoy().goal());
      EXPECT_EQ(exact[costs.index(plan.path.front())], plan.cost) << "seed " << seed << " tick " << m.tick();
      const auto whole = m.convoy().fullPlan();
      EXPECT_EQ(pathCost(costs, whole.path), plan.cost) << "seed " << seed << " tick " << m.tick();
      ++compared;
    }
    EXPECT_GT(compared, 5);
    EXPECT_EQ(m.world().metrics().outcome, Outcome::GOAL_REACHED) << "seed " << seed;
    c.set("planner.danger_model=bounded");
    MissionRunner bounded(c);
    bounded.run();
    EXPECT_NE(bounded.world().metrics().trajectory_digest, m.world().metrics().trajectory_digest) << "seed " << seed;
  }
}
