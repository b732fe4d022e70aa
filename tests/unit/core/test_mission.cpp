#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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

TEST(Mission, isDeterministic) {
  MissionRunner a(seeded(4)), b(seeded(4));
  a.run();
  b.run();
  EXPECT_EQ(a.report(), b.report());
  MissionRunner c(seeded(5));
  c.run();
  EXPECT_NE(a.world().metrics().trajectory_digest, c.world().metrics().trajectory_digest);
}

TEST(Mission, reportHasEveryField) {
  Config c = seeded(2);
  c.set("mission.scouts=4");
  MissionRunner m(c);
  m.run();
  const auto j = nlohmann::json::parse(m.report());
  for (const char* k : {"outcome", "ticks", "convoy_path_length", "street_deviations", "convoy_exposure",
                        "convoy_contacts", "scout_exposure", "scout_contacts", "scout_exposure_per_scout",
                        "scout_contacts_per_scout", "formation", "config", "seed", "trajectory_digest"})
    EXPECT_TRUE(j.contains(k)) << k;
  for (const char* k : {"radial_error_mean", "radial_error_max", "spacing_error_mean", "largest_uncovered_arc_mean",
                        "largest_uncovered_arc_max"})
    EXPECT_TRUE(j["formation"].contains(k)) << k;
  EXPECT_EQ(j["scout_exposure_per_scout"].size(), 4u);
  EXPECT_EQ(j["outcome"], "goal_reached");
  EXPECT_GT(j["convoy_path_length"].get<double>(), 990.0);  // start and goal are 999 rows apart
  EXPECT_EQ(j["config"]["mission.scouts"], 4);
  long per = 0;
  for (const auto& [id, v] : j["scout_contacts_per_scout"].items()) per += v.get<long>();
  EXPECT_EQ(per, j["scout_contacts"].get<long>());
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
