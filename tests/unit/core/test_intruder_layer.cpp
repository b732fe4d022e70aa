#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "escort/core/intruder_layer.hpp"

using namespace escort;

TEST(IntruderLayer, distanceTransformIsExactEuclidean) {
  std::mt19937 rng(4);
  std::vector<Cell> pts;
  for (int i = 0; i < 7; ++i) pts.push_back({static_cast<int>(rng() % 90), static_cast<int>(rng() % 60)});
  const auto d = intruderDistance(90, 60, pts);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 90; ++x) {
      double best = 1e9;
      for (const auto& p : pts) best = std::min(best, std::hypot(x - p.x, y - p.y));
      ASSERT_NEAR(d(x, y), best, 1e-3) << x << "," << y;
    }
}

TEST(IntruderLayer, noIntruderMeansInfinitelyFar) {
  const auto d = intruderDistance(10, 10, {{-5, 3}});
  EXPECT_TRUE(std::isinf(d(4, 4)));
}

TEST(IntruderLayer, eightBitLayerIsZeroAtIntrudersAndSaturates) {
  const auto l = intruderLayer(400, 10, {{0, 0}});
  EXPECT_EQ(l(0, 0), 0);
  EXPECT_EQ(l(10, 0), 10);
  EXPECT_EQ(l(399, 9), 255);
}
