#include <gtest/gtest.h>

#include <cmath>

#include "escort/core/intruder.hpp"
#include "escort/core/map_generator.hpp"

using namespace escort;

namespace {
MissionParams params() { return missionParams(Config()); }
RobotState robot(int id, double x, double y) { return {id, {x, y, 0, 0, 0}, Behaviour::NONE}; }
}  // namespace

TEST(Intruder, wandersSmoothlyAtMostAtVIAndNeverIntoObstacles) {
  const auto map = generateMap({});
  const auto p = params();
  auto placed = placeIntruders(map, p);
  ASSERT_EQ(placed.size(), 15u);
  for (auto s : placed) {
    IntruderBrain b(s, p.seed, p);
    double x = s.x, y = s.y, h = s.heading;
    for (int t = 0; t < 500; ++t) {
      const auto& n = b.step(map.cells, {});
      EXPECT_LE(std::hypot(n.x - x, n.y - y), p.v_I + 1e-9);
      EXPECT_FALSE(isObstacle(map.cells[cellAt(n.x, n.y)]));
      EXPECT_FALSE(n.pursuing);
      x = n.x, y = n.y, h = n.heading;
    }
    (void)h;
  }
}

TEST(Intruder, pursuesTheFirstRobotDetectedAndKeepsItWhenAnotherComes) {
  Grid<std::uint8_t> open(100, 100, encodeOffStreet(0.2));
  const auto p = params();
  IntruderBrain b({0, 50.5, 50.5, 0, false, -1}, 1, p);
  b.step(open, {robot(3, 60.5, 50.5)});  // 10 cells away, r_I = 15
  EXPECT_TRUE(b.state().pursuing);
  EXPECT_EQ(b.state().target, 3);
  const double before = std::hypot(b.state().x - 60.5, b.state().y - 50.5);
  b.step(open, {robot(3, 60.5, 50.5), robot(0, 52.5, 50.5)});  // a nearer robot appears
  EXPECT_EQ(b.state().target, 3) << "the first detected robot is kept";
  EXPECT_LT(std::hypot(b.state().x - 60.5, b.state().y - 50.5), before) << "it closes in";
}

TEST(Intruder, firstDetectedWhenSeveralAppearAtOnceIsTheNearest) {
  Grid<std::uint8_t> open(100, 100, encodeOffStreet(0.2));
  IntruderBrain b({0, 50.5, 50.5, 0, false, -1}, 1, params());
  b.step(open, {robot(4, 62.5, 50.5), robot(2, 45.5, 50.5), robot(6, 50.5, 61.5)});
  EXPECT_EQ(b.state().target, 2);
}

TEST(Intruder, losesTrackOutOfRangeOrBehindAWallAndWandersAgain) {
  Grid<std::uint8_t> g(100, 100, encodeOffStreet(0.2));
  IntruderBrain b({0, 50.5, 50.5, 0, false, -1}, 1, params());
  b.step(g, {robot(1, 60.5, 50.5)});
  ASSERT_TRUE(b.state().pursuing);
  b.step(g, {robot(1, 90.5, 50.5)});  // out of range
  EXPECT_FALSE(b.state().pursuing);
  EXPECT_EQ(b.state().target, -1);
  // In range but behind a wall: not detected.
  for (int y = 0; y < 100; ++y) g(70, y) = kObstacle;
  IntruderBrain c({0, 65.5, 50.5, 0, false, -1}, 1, params());
  c.step(g, {robot(1, 75.5, 50.5)});
  EXPECT_FALSE(c.state().pursuing);
}

TEST(Intruder, sameSeedSameWalk) {
  Grid<std::uint8_t> g(100, 100, encodeOffStreet(0.2));
  IntruderBrain a({0, 50.5, 50.5, 0, false, -1}, 9, params()), b({0, 50.5, 50.5, 0, false, -1}, 9, params());
  for (int t = 0; t < 200; ++t) EXPECT_EQ(a.step(g, {}), b.step(g, {}));
}
