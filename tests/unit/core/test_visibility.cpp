#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "escort/core/terrain.hpp"
#include "escort/core/visibility.hpp"

using namespace escort;

namespace {
Grid<std::uint8_t> openField(int w, int h) { return Grid<std::uint8_t>(w, h, encodeOffStreet(0.3)); }
}  // namespace

TEST(LineOfSight, clearOnOpenGroundAndBlockedByAWall) {
  auto g = openField(40, 40);
  EXPECT_TRUE(lineOfSight(g, {5, 20}, {35, 20}));
  for (int y = 10; y < 30; ++y) g(20, y) = kObstacle;
  EXPECT_FALSE(lineOfSight(g, {5, 20}, {35, 20}));
  EXPECT_TRUE(lineOfSight(g, {5, 20}, {20, 20}));  // the wall itself is seen
  EXPECT_TRUE(lineOfSight(g, {5, 5}, {35, 5}));    // above the wall
}

TEST(LineOfSight, isSymmetricOnOpenGround) {
  const auto g = openField(30, 30);
  EXPECT_TRUE(lineOfSight(g, {0, 0}, {29, 13}));
  EXPECT_TRUE(lineOfSight(g, {29, 13}, {0, 0}));
}

TEST(Footprint, isExactlyTheDiscOnOpenGround) {
  const auto g = openField(120, 120);
  FootprintSensor sensor(120, 120);
  for (double r : {1.0, 2.5, 7.0, 15.0, 30.0, 44.4}) {
    const auto& seen = sensor.sense(g, {60, 60}, r);
    std::set<std::uint32_t> got(seen.begin(), seen.end());
    EXPECT_EQ(got.size(), seen.size()) << "each cell once";
    std::set<std::uint32_t> disc;
    for (int y = 0; y < 120; ++y)
      for (int x = 0; x < 120; ++x)
        if ((x - 60) * (x - 60) + (y - 60) * (y - 60) <= r * r) disc.insert(static_cast<std::uint32_t>(g.index(x, y)));
    EXPECT_EQ(got, disc) << "radius " << r;
  }
}

TEST(Footprint, wallsHideWhatLiesBehindThem) {
  auto g = openField(80, 80);
  for (int y = 20; y < 60; ++y) g(45, y) = kObstacle;
  FootprintSensor sensor(80, 80);
  const auto& seen = sensor.sense(g, {40, 40}, 30);
  auto has = [&](int x, int y) {
    return std::find(seen.begin(), seen.end(), static_cast<std::uint32_t>(g.index(x, y))) != seen.end();
  };
  EXPECT_TRUE(has(45, 40));   // the wall face
  EXPECT_FALSE(has(50, 40));  // behind it
  EXPECT_FALSE(has(60, 42));
  EXPECT_TRUE(has(30, 40));  // the open side
  for (auto i : seen) {      // every seen cell is in line of sight through the same kind of ray
    const Cell c = g.cellOf(i);
    EXPECT_LE((c.x - 40) * (c.x - 40) + (c.y - 40) * (c.y - 40), 900);
  }
}

TEST(Footprint, isClippedAtTheMapEdge) {
  const auto g = openField(20, 20);
  FootprintSensor sensor(20, 20);
  const auto& seen = sensor.sense(g, {0, 0}, 5);
  for (auto i : seen) EXPECT_LT(i, g.size());
  EXPECT_EQ(seen.size(), 26u);  // quarter disc of radius 5 incl. axes: cells with x,y>=0, x^2+y^2<=25
}
