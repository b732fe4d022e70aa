#include <gtest/gtest.h>

#include "escort/core/terrain.hpp"

using namespace escort;

TEST(Terrain, encodesThePapersThreeClasses) {
  EXPECT_EQ(traversabilityOf(0), Traversability::OBSTACLE);
  for (int v = 1; v <= 127; ++v) EXPECT_EQ(traversabilityOf(static_cast<std::uint8_t>(v)), Traversability::OFF_STREET);
  for (int v = 128; v <= 255; ++v) EXPECT_EQ(traversabilityOf(static_cast<std::uint8_t>(v)), Traversability::STREET);
}

TEST(Terrain, heightsShareOneScaleAcrossStreetAndOffStreet) {
  for (double h : {0.0, 0.25, 0.5, 1.0}) {
    EXPECT_NEAR(heightOf(encodeStreet(h)), h, 0.5 / 127);
    EXPECT_NEAR(heightOf(encodeOffStreet(h)), h, 0.5 / 126);
    EXPECT_TRUE(isStreet(encodeStreet(h)));
    EXPECT_FALSE(isStreet(encodeOffStreet(h)));
    EXPECT_FALSE(isObstacle(encodeOffStreet(h)));
  }
  EXPECT_EQ(encodeStreet(0), 128);
  EXPECT_EQ(encodeStreet(1), 255);
  EXPECT_EQ(encodeOffStreet(0), 1);
  EXPECT_EQ(encodeOffStreet(1), 127);
  EXPECT_EQ(encodeOffStreet(7.0), 127);  // clamped
}

TEST(Terrain, gradientFollowsNeighbouringHeights) {
  Grid<std::uint8_t> g(5, 5, encodeOffStreet(0.5));
  EXPECT_DOUBLE_EQ(gradientAt(g, {2, 2}), 0.0);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) g(x, y) = encodeOffStreet(0.1 * x);
  EXPECT_NEAR(gradientAt(g, {2, 2}), 0.1, 0.01);
  g(3, 2) = kObstacle;  // an obstacle neighbour counts as flat
  EXPECT_NEAR(gradientAt(g, {2, 2}), 0.05, 0.01);
}

TEST(Terrain, hasRouteRespectsClearance) {
  Grid<std::uint8_t> g(20, 20, encodeStreet(0));
  for (int y = 0; y < 20; ++y)
    if (y != 10) g(10, y) = kObstacle;  // a wall with a one-cell gap
  EXPECT_TRUE(hasRoute(g, {2, 2}, {17, 2}, 0));
  EXPECT_FALSE(hasRoute(g, {2, 2}, {17, 2}, 1));
  g(10, 9) = g(10, 11) = g(10, 8) = g(10, 12) = encodeStreet(0);  // widen the gap to 5 cells
  EXPECT_TRUE(hasRoute(g, {2, 2}, {17, 2}, 2));
}

TEST(Terrain, findEndpointsPrefersStreetsNearTheMiddleOfTheShortEdges) {
  Grid<std::uint8_t> g(20, 50, encodeOffStreet(0.2));
  g(3, 0) = encodeStreet(0.1);
  const auto e = findEndpoints(g);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->first, (Cell{3, 0}));
  EXPECT_EQ(e->second.y, 49);
  for (int x = 0; x < 20; ++x) g(x, 49) = kObstacle;
  EXPECT_FALSE(findEndpoints(g));
}

TEST(Terrain, digestChangesWithAnyByte) {
  Grid<std::uint8_t> a(8, 8, 3), b = a;
  EXPECT_EQ(digest(a), digest(b));
  b(7, 7) = 4;
  EXPECT_NE(digest(a), digest(b));
}

TEST(Terrain, digestIsTheOneEveryBuildHasSent) {
  // The map digest goes on the wire: FNV-1a from escort's basis over the width and the height (as
  // whole words), then the cells. A change of basis, order or width would break old peers.
  Grid<std::uint8_t> g(3, 2);
  const std::uint8_t values[] = {0, 1, 128, 255, 7, 200};
  for (std::size_t i = 0; i < g.size(); ++i) g.at(i) = values[i];
  EXPECT_EQ(digest(g), 0x128c637997ff1febULL);
}
