#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "escort/core/belief_map.hpp"
#include "escort/core/intruder_layer.hpp"
#include "escort/core/terrain.hpp"

using namespace escort;

namespace {
BeliefParams params(UnknownPolicy u = UnknownPolicy::OPTIMISTIC) {
  BeliefParams p;
  p.unknown = u;
  p.danger_radius = 10;
  p.inflation = 2;
  p.intruder_memory = 5;
  return p;
}
}  // namespace

TEST(BeliefMap, patchOutOfBoundsIsRejectedNotWritten) {
  BeliefMap b(10, 10, params());
  EXPECT_FALSE(b.applyPatch({5, 100}, {130, 130}));
  EXPECT_FALSE(b.known(5));
  EXPECT_FALSE(b.applyPatch({5}, {130, 131}));
  EXPECT_TRUE(b.applyPatch({5}, {130}));
  EXPECT_TRUE(b.known(5));
  EXPECT_EQ(b.terrain(5), 130);
  EXPECT_EQ(b.knownCount(), 1u);
}

TEST(BeliefMap, unknownIsOptimisticOrPessimistic) {
  BeliefMap opt(10, 10, params(UnknownPolicy::OPTIMISTIC));
  BeliefMap pes(10, 10, params(UnknownPolicy::PESSIMISTIC));
  const auto o = opt.costs().get(33), p = pes.costs().get(33);
  EXPECT_FALSE(o.off_street);
  EXPECT_EQ(o.danger, 0);
  EXPECT_TRUE(p.off_street);
  EXPECT_EQ(p.danger, 255);
  EXPECT_FALSE(o.blocked);
  EXPECT_FALSE(p.blocked);  // unknown is never impassable: the convoy must be able to explore
  EXPECT_LT(opt.costs().edge({2, 3}, 0), pes.costs().edge({2, 3}, 0));
  // Once known, both agree.
  opt.applyPatch({34}, {encodeOffStreet(0.5)});
  pes.applyPatch({34}, {encodeOffStreet(0.5)});
  EXPECT_EQ(opt.costs().get(34), pes.costs().get(34));
}

TEST(BeliefMap, obstaclesAreInflatedByTheConvoySize) {
  BeliefMap b(20, 20, params());
  const auto i = static_cast<std::uint32_t>(10 * 20 + 10);
  b.applyPatch({i}, {kObstacle});
  auto blocked = [&](int x, int y) { return b.costs().blocked(static_cast<std::size_t>(y * 20 + x)); };
  EXPECT_TRUE(blocked(10, 10));
  EXPECT_TRUE(blocked(12, 10));
  EXPECT_TRUE(blocked(11, 11));
  EXPECT_FALSE(blocked(13, 10));
  EXPECT_FALSE(blocked(12, 12));  // sqrt 8 > 2
  const auto changes = b.takeChanges();
  EXPECT_EQ(changes.size(), 13u);  // the disc of radius 2
  EXPECT_TRUE(b.takeChanges().empty());
  b.applyPatch({i}, {encodeStreet(0)});  // corrected report: the inflation is undone exactly
  EXPECT_FALSE(blocked(10, 10));
  EXPECT_FALSE(blocked(12, 10));
}

TEST(BeliefMap, dangerFollowsKnownIntrudersWithinTheRadius) {
  BeliefMap b(60, 30, params());
  b.applySightings(1, {{7, 20.5, 15.5}});
  b.update(1);
  auto danger = [&](int x, int y) { return b.danger(static_cast<std::size_t>(y * 60 + x)); };
  EXPECT_NEAR(danger(20, 15), 1.0, 1e-9);
  EXPECT_NEAR(danger(25, 15), 0.5, 0.01);
  EXPECT_EQ(danger(31, 15), 0.0);
  const auto first = b.takeChanges();
  for (const auto& ch : first) {  // only cells within the radius changed
    const int x = static_cast<int>(ch.cell % 60), y = static_cast<int>(ch.cell / 60);
    EXPECT_LE((x - 20) * (x - 20) + (y - 15) * (y - 15), 100);
  }
  // The intruder moves 3 cells: only cells near the old or new position change.
  b.applySightings(2, {{7, 23.5, 15.5}});
  b.update(2);
  const auto moved = b.takeChanges();
  EXPECT_FALSE(moved.empty());
  for (const auto& ch : moved) {
    const int x = static_cast<int>(ch.cell % 60), y = static_cast<int>(ch.cell / 60);
    EXPECT_TRUE((x - 20) * (x - 20) + (y - 15) * (y - 15) <= 100 || (x - 23) * (x - 23) + (y - 15) * (y - 15) <= 100);
  }
  EXPECT_NEAR(danger(23, 15), 1.0, 1e-9);
  // Forgotten after intruder_memory ticks without a sighting.
  b.update(8);
  EXPECT_EQ(danger(23, 15), 0.0);
  EXPECT_TRUE(b.knownIntruders().empty());
}

TEST(BeliefMap, dangerOfTwoIntrudersIsTheNearestOne) {
  BeliefMap b(60, 30, params());
  b.applySightings(1, {{1, 10.5, 10.5}, {2, 16.5, 10.5}});
  b.update(1);
  EXPECT_NEAR(b.danger(10 * 60 + 13), 0.7, 0.01);  // 3 cells from each
  b.applySightings(2, {{2, 50.5, 10.5}});
  b.update(2);
  EXPECT_NEAR(b.danger(10 * 60 + 13), 0.7, 0.01);  // still 3 cells from intruder 1
  EXPECT_NEAR(b.danger(10 * 60 + 16), 0.4, 0.01);  // 6 cells from intruder 1 now
}

namespace {
// Random walkers, sighted and forgotten over many ticks: the danger layer kept up to date by
// windows must match one computed from scratch with OpenCV over the whole map.
void expectRegionDangerMatchesFullTransform(int walker_count) {
  BeliefParams p = params();
  p.danger_radius = 12;
  p.danger_hysteresis = 1;
  p.intruder_memory = 4;
  BeliefMap b(90, 70, p);
  std::mt19937 rng(11);
  std::vector<std::pair<double, double>> walkers;
  for (int i = 0; i < walker_count; ++i) walkers.push_back({rng() % 90 + 0.5, rng() % 70 + 0.5});
  for (long t = 0; t < 120; ++t) {
    std::vector<IntruderSighting> seen;
    for (std::size_t i = 0; i < walkers.size(); ++i) {
      auto& [x, y] = walkers[i];
      x = std::clamp(x + static_cast<int>(rng() % 3) - 1, 0.5, 89.5);
      y = std::clamp(y + static_cast<int>(rng() % 3) - 1, 0.5, 69.5);
      if (rng() % 3) seen.push_back({static_cast<int>(i), x, y});
    }
    b.applySightings(t, seen);
    b.update(t);
  }
  std::vector<Cell> known;
  for (const auto& [id, k] : b.knownIntruders()) known.push_back(k.cell);
  const auto full = intruderDistance(90, 70, known);
  int worst = 0;
  for (int y = 0; y < 70; ++y)
    for (int x = 0; x < 90; ++x) {
      const int expect = static_cast<int>(std::lround(std::max(0.0, 1.0 - full(x, y) / 12.0) * 255.0));
      worst = std::max(worst, std::abs(expect - static_cast<int>(std::lround(b.danger(y * 90 + x) * 255))));
    }
  EXPECT_LE(worst, 1) << "quantised danger differs by more than one level";
}
}  // namespace

TEST(BeliefMap, regionUpdatedDangerEqualsAFullDistanceTransform) { expectRegionDangerMatchesFullTransform(20); }

// 40 walkers in a small map: windows hold more than 12 intruders, so OpenCV does the transform.
TEST(BeliefMap, regionUpdatedDangerEqualsAFullDistanceTransformWithCrowds) {
  expectRegionDangerMatchesFullTransform(40);
}
