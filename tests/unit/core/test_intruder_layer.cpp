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

namespace {
// The paper model's danger by brute force: 255 - min(255, round(the nearest intruder's distance)).
int bruteForcePaperDanger(int x, int y, const std::vector<Cell>& pts) {
  double best = 1e9;
  for (const auto& p : pts) best = std::min(best, std::hypot(x - p.x, y - p.y));
  return 255 - static_cast<int>(std::min(255.0, std::round(best)));
}
void expectPaperLayerIsBruteForce(int w, int h, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Cell> pts;
  for (int i = 0; i < n; ++i) pts.push_back({static_cast<int>(rng() % w), static_cast<int>(rng() % h)});
  const auto l = paperDangerLayer(w, h, pts);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) ASSERT_EQ(l(x, y), bruteForcePaperDanger(x, y, pts)) << x << "," << y << " n " << n;
  // A window alone is the same, whatever lies outside it.
  const int x0 = w / 3, y0 = h / 4, x1 = w - 2, y1 = h / 2;
  const auto win = paperDangerWindow(w, h, pts, x0, y0, x1, y1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) ASSERT_EQ(win(x - x0, y - y0), l(x, y)) << x << "," << y << " n " << n;
}
}  // namespace

TEST(IntruderLayer, paperDangerIsTheDarknessOfTheEightBitTransform) {
  expectPaperLayerIsBruteForce(40, 30, 3, 1);   // a few: the direct minimum
  expectPaperLayerIsBruteForce(40, 30, 30, 2);  // many: OpenCV's transform
  expectPaperLayerIsBruteForce(600, 12, 2, 3);  // saturates at 255 cells
  expectPaperLayerIsBruteForce(600, 12, 20, 4);
  EXPECT_EQ(paperDangerLayer(8, 8, {}), Grid<std::uint8_t>(8, 8, 0));  // no intruder: no danger
  const auto l = paperDangerLayer(400, 1, {{0, 0}});
  EXPECT_EQ(l(0, 0), 255);
  EXPECT_EQ(l(10, 0), 245);
  EXPECT_EQ(l(254, 0), 1);
  EXPECT_EQ(l(255, 0), 0);
}
