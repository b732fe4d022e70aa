#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "escort/core/belief_map.hpp"
#include "escort/core/intruder_layer.hpp"
#include "escort/core/mission_params.hpp"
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

namespace {
// The paper model by brute force: on sensed cells 255 - min(255, round(distance to the nearest
// intruder in view)); on unsensed cells 0 (optimistic) or 255 (pessimistic).
void expectPaperDangerIsBruteForce(int walker_count, UnknownPolicy unknown) {
  BeliefParams p = params(unknown);
  p.danger_model = DangerModel::PAPER;
  const int w = 70, h = 300;  // taller than the transform's 255-cell reach
  BeliefMap b(w, h, p);
  std::mt19937 rng(5);
  std::vector<std::pair<double, double>> walkers;
  for (int i = 0; i < walker_count; ++i) walkers.push_back({rng() % w + 0.5, rng() % h + 0.5});
  for (long t = 0; t < 40; ++t) {
    std::vector<std::uint32_t> cells;
    std::vector<std::uint8_t> values;
    for (int k = 0; k < 300; ++k) cells.push_back(rng() % (w * h)), values.push_back(encodeStreet(0.3));
    b.applyPatch(cells, values);
    std::vector<IntruderSighting> seen;
    std::vector<Cell> in_view;
    for (std::size_t i = 0; i < walkers.size(); ++i) {
      auto& [x, y] = walkers[i];
      x = std::clamp(x + static_cast<int>(rng() % 3) - 1, 0.5, w - 0.5);
      y = std::clamp(y + static_cast<int>(rng() % 3) - 1, 0.5, h - 0.5);
      if (rng() % 2) seen.push_back({static_cast<int>(i), x, y}), in_view.push_back(cellAt(x, y));
    }
    b.applySightings(t, seen);
    b.update(t + 1);  // at tick t + 1 the sightings of t are the latest reports': in view, no older one
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const auto i = static_cast<std::size_t>(y * w + x);
        double best = 1e9;
        for (const auto& c : in_view) best = std::min(best, std::hypot(x - c.x, y - c.y));
        const int sensed = 255 - static_cast<int>(std::min(255.0, std::round(best)));
        const int expect = b.known(i) ? sensed : (unknown == UnknownPolicy::PESSIMISTIC ? 255 : 0);
        ASSERT_EQ(b.costs().get(i).danger, expect) << x << "," << y << " tick " << t;
      }
  }
}
}  // namespace

TEST(BeliefMap, paperDangerIsTheTransformOfTheIntrudersInViewOnSensedCells) {
  expectPaperDangerIsBruteForce(4, UnknownPolicy::OPTIMISTIC);
  expectPaperDangerIsBruteForce(4, UnknownPolicy::PESSIMISTIC);
}

TEST(BeliefMap, paperDangerIsTheTransformOfTheIntrudersInViewWithCrowds) {
  expectPaperDangerIsBruteForce(40, UnknownPolicy::OPTIMISTIC);
}

TEST(BeliefMap, paperDangerForgetsAnIntruderOutOfViewAndBoundedRemembersIt) {
  BeliefParams p = params();
  p.intruder_memory = 60;
  BeliefMap bounded(40, 40, p);
  p.danger_model = DangerModel::PAPER;
  BeliefMap paper(40, 40, p);
  std::vector<std::uint32_t> all(40 * 40);
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  const std::vector<std::uint8_t> street(all.size(), encodeStreet(0.5));
  for (auto* b : {&bounded, &paper}) {
    b->applyPatch(all, street);
    b->applySightings(10, {{1, 20.5, 20.5}});
    b->update(10);
  }
  const auto at = static_cast<std::size_t>(20 * 40 + 25);  // 5 cells away
  EXPECT_EQ(paper.costs().get(at).danger, 250);
  EXPECT_GT(bounded.costs().get(at).danger, 0);
  for (auto* b : {&bounded, &paper}) b->update(11);  // the sighting of 10 is still the latest
  EXPECT_EQ(paper.costs().get(at).danger, 250);
  for (auto* b : {&bounded, &paper}) b->update(12);  // not seen at 11: out of view
  EXPECT_EQ(paper.costs().get(at).danger, 0);
  EXPECT_GT(bounded.costs().get(at).danger, 0);
  EXPECT_TRUE(paper.intrudersInView(12).empty());
  EXPECT_EQ(bounded.intrudersInView(12).size(), 0u);  // remembered, but not in view either
  EXPECT_EQ(bounded.knownIntruders().size(), 1u);
}
