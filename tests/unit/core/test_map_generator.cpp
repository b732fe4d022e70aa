#include <gtest/gtest.h>

#include "escort/core/error.hpp"
#include "escort/core/map_generator.hpp"

using namespace escort;

TEST(MapGenerator, sameSeedGivesSameBytes) {
  MapGeneratorParams p;
  p.seed = 42;
  const auto a = generateMap(p), b = generateMap(p);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.start, b.start);
  p.seed = 43;
  EXPECT_NE(digest(generateMap(p).cells), digest(a.cells));
}

TEST(MapGenerator, defaultIsThePapers250By1000) {
  const auto m = generateMap({});
  EXPECT_EQ(m.width(), 250);
  EXPECT_EQ(m.height(), 1000);
  EXPECT_EQ(m.start.y, 0);
  EXPECT_EQ(m.goal.y, 999);
  const auto s = terrainStats(m.cells);
  EXPECT_GT(s.street, 0.05);
  EXPECT_GT(s.obstacle, 0.03);
  EXPECT_GT(s.off_street, 0.3);
  EXPECT_TRUE(isStreet(m.at(m.start)));
  EXPECT_TRUE(isStreet(m.at(m.goal)));
}

TEST(MapGenerator, everySeedHasARouteForTheConvoy) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    MapGeneratorParams p;
    p.seed = seed;
    const auto m = generateMap(p);
    EXPECT_TRUE(hasRoute(m.cells, m.start, m.goal, p.clearance)) << "seed " << seed;
  }
}

TEST(MapGenerator, wideMapsPutStartAndGoalOnTheLeftAndRightEdges) {
  MapGeneratorParams p;
  p.width = 600;
  p.height = 120;
  p.seed = 5;
  const auto m = generateMap(p);
  EXPECT_EQ(m.start.x, 0);
  EXPECT_EQ(m.goal.x, 599);
  EXPECT_TRUE(hasRoute(m.cells, m.start, m.goal, p.clearance));
}

TEST(MapGenerator, largeMapsWork) {
  MapGeneratorParams p;
  p.width = 4000;
  p.height = 4000;
  p.seed = 9;
  const auto m = generateMap(p);
  EXPECT_EQ(m.cells.size(), 16'000'000u);
  EXPECT_TRUE(hasRoute(m.cells, m.start, m.goal, p.clearance));
}

TEST(MapGenerator, rejectsSizesOutOfRange) {
  MapGeneratorParams p;
  p.width = 8;
  EXPECT_THROW(generateMap(p), ConfigError);
  p.width = 100;
  p.height = 9000;
  EXPECT_THROW(generateMap(p), ConfigError);
}

TEST(MapGenerator, perlinIsSmoothAndBounded) {
  for (int i = 0; i < 1000; ++i) {
    const double v = perlin(i * 0.037, i * 0.011, 3);
    ASSERT_GE(v, 0.0);
    ASSERT_LE(v, 1.0);
    EXPECT_LT(std::abs(perlin(i * 0.037 + 0.001, i * 0.011, 3) - v), 0.02);
  }
}

TEST(MapGenerator, withoutTheMainStreetTheMapDiffersAndStillHasARoute) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    MapGeneratorParams p;
    p.seed = seed;
    const auto with = generateMap(p);
    p.main_street = false;
    const auto m = generateMap(p);
    EXPECT_NE(digest(m.cells), digest(with.cells)) << "seed " << seed;
    EXPECT_FALSE(isObstacle(m.at(m.start)));
    EXPECT_FALSE(isObstacle(m.at(m.goal)));
    EXPECT_FALSE(isStreet(m.at(m.start))) << "seed " << seed << ": no street reaches the start edge";
    EXPECT_EQ(m.start.y, 0);
    EXPECT_EQ(m.goal.y, 999);
    EXPECT_TRUE(hasRoute(m.cells, m.start, m.goal, p.clearance)) << "seed " << seed;
  }
  MapGeneratorParams p;
  p.main_street = false;
  EXPECT_EQ(generateMap(p).cells, generateMap(p).cells);  // still deterministic
}

TEST(MapGenerator, withoutTheMainStreetDenseTreesStillLeaveARoute) {
  // Trees may close every way between buildings; the generator then drops them.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    MapGeneratorParams p;
    p.seed = seed;
    p.main_street = false;
    p.tree_density = 0.05;
    const auto m = generateMap(p);
    EXPECT_TRUE(hasRoute(m.cells, m.start, m.goal, p.clearance)) << "seed " << seed;
  }
}

TEST(MapGenerator, mainStreetComesFromTheConfig) {
  Config c;
  EXPECT_TRUE(mapGeneratorParams(c).main_street);
  c.set("map.main_street=false");
  EXPECT_FALSE(mapGeneratorParams(c).main_street);
}
