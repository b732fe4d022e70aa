// World's score and judgement (world.hpp) on tiny hand-built maps, with robot poses given tick by
// tick: every expected number below is worked out by hand from the rules in world.hpp.
#include <gtest/gtest.h>

#include <cmath>

#include "escort/core/hash.hpp"
#include "escort/core/world.hpp"

using namespace escort;

namespace {

const std::uint8_t kStreet = encodeStreet(0.0), kOffStreet = encodeOffStreet(0.0);

RobotState robot(int id, double x, double y, Behaviour b = Behaviour::NONE) { return {id, {x, y, 0, 0, 0}, b}; }
RobotState convoyAt(double x, double y, Behaviour b = Behaviour::FOLLOW_PLAN) { return robot(kConvoyId, x, y, b); }

MissionParams noIntruders() {
  MissionParams p;
  p.intruders = 0;
  return p;
}

// A 41 x 41 street map with a wall of obstacles at x = 37, rows 30..40, and the convoy's start at
// cell (0, 0). Intruders are placed at least d_safety + r_I = 19 + 30 + 8 = 57 cells from (0, 0):
// in this map only x, y in [sqrt(57^2 - 41^2), 41) = [39.6, 41) are that far, the corner cells
// (39, 40), (40, 39) and (40, 40), east of the wall.
TerrainMap cornerMap() {
  TerrainMap map{Grid<std::uint8_t>(41, 41, kStreet), {0, 0}, {40, 0}};
  for (int y = 30; y <= 40; ++y) map.cells(37, y) = kObstacle;
  return map;
}

MissionParams cornerParams(int intruders) {
  MissionParams p;
  p.intruders = intruders;
  p.r_convoy = 19;
  p.r_scout = 30;
  p.r_I = 8;
  return p;
}

void expectInCorner(const IntruderState& s) {
  EXPECT_GE(s.x, 39.59);
  EXPECT_GE(s.y, 39.59);
  EXPECT_LT(s.x, 41.0);
  EXPECT_LT(s.y, 41.0);
}

// Where a robot is seen from anywhere in the corner (at most hypot(2.5, 2.5) = 3.5 < r_I away, in
// the open), and where it is not: out of range (at least 39.6 - 30.5 = 9.1 > r_I away, in the
// open) or behind the wall (at most hypot(5.5, 0.9) = 5.6 < r_I away).
constexpr double kSeenX = 38.5, kSeenY = 38.5;
constexpr double kFarX = 40.5, kFarY = 30.5;
constexpr double kHiddenX = 35.5, kHiddenY = 40.5;

}  // namespace

TEST(World, exposureIsTicksSeenWithinRangeAndLineOfSight) {
  World world(cornerMap(), cornerParams(1));
  ASSERT_EQ(world.intruders().size(), 1u);
  const IntruderState intr = world.intruders()[0];
  expectInCorner(intr);
  // Scouts 1 (in the open), 2 (out of range), 3 (behind the wall), 4 and 5 just within and just
  // beyond r_I straight south of the intruder; the convoy far away.
  const std::vector<RobotState> scouts{robot(1, kSeenX, kSeenY), robot(2, kFarX, kFarY), robot(3, kHiddenX, kHiddenY),
                                       robot(4, intr.x, intr.y - 7.999), robot(5, intr.x, intr.y - 8.001)};
  for (long t = 0; t < 3; ++t) world.score(t, convoyAt(5.5, 5.5), scouts);
  const auto& m = world.metrics();
  EXPECT_EQ(m.ticks, 3);
  EXPECT_EQ(m.scout_exposure_per_scout.at(1), 3);
  EXPECT_EQ(m.scout_exposure_per_scout.at(2), 0);
  EXPECT_EQ(m.scout_exposure_per_scout.at(3), 0);
  EXPECT_EQ(m.scout_exposure_per_scout.at(4), 3);
  EXPECT_EQ(m.scout_exposure_per_scout.at(5), 0);
  EXPECT_EQ(m.scout_exposure, 6);  // scouts 1 and 4, 3 ticks each
  EXPECT_EQ(m.scout_contacts, 2);  // one episode each
  EXPECT_EQ(m.scout_contacts_per_scout.at(1), 1);
  EXPECT_EQ(m.scout_contacts_per_scout.at(2), 0);  // listed, with 0, as every scout scored
  EXPECT_EQ(m.convoy_exposure, 0);
  EXPECT_EQ(m.convoy_contacts, 0);
}

TEST(World, aContactIsOneEpisodeOfConsecutiveSightings) {
  World world(cornerMap(), cornerParams(1));
  expectInCorner(world.intruders()[0]);
  // Scout 1 seen at ticks 0, 1, out of range at 2, seen at 3, 4, behind the wall at 5, seen at 6.
  const double xs[] = {kSeenX, kSeenX, kFarX, kSeenX, kSeenX, kHiddenX, kSeenX};
  const double ys[] = {kSeenY, kSeenY, kFarY, kSeenY, kSeenY, kHiddenY, kSeenY};
  const long contacts[] = {1, 1, 1, 2, 2, 2, 3};
  const long exposure[] = {1, 2, 2, 3, 4, 4, 5};
  for (long t = 0; t < 7; ++t) {
    world.score(t, convoyAt(5.5, 5.5), {robot(1, xs[t], ys[t])});
    EXPECT_EQ(world.metrics().scout_contacts, contacts[t]) << "tick " << t;
    EXPECT_EQ(world.metrics().scout_exposure, exposure[t]) << "tick " << t;
  }
}

TEST(World, exposureCountsATickOnceHoweverManyIntrudersSee) {
  World world(cornerMap(), cornerParams(2));
  ASSERT_EQ(world.intruders().size(), 2u);
  for (const auto& s : world.intruders()) expectInCorner(s);
  for (long t = 0; t < 4; ++t) world.score(t, convoyAt(5.5, 5.5), {robot(1, kSeenX, kSeenY)});
  EXPECT_EQ(world.metrics().scout_exposure, 4);  // 4 ticks seen, by 2 intruders
  EXPECT_EQ(world.metrics().scout_contacts, 2);  // one (intruder, robot) episode per intruder
}

TEST(World, theConvoysSightingsAreItsOwn) {
  World world(cornerMap(), cornerParams(1));
  expectInCorner(world.intruders()[0]);
  world.score(0, convoyAt(kSeenX, kSeenY), {robot(1, kFarX, kFarY)});
  world.score(1, convoyAt(kSeenX, kSeenY), {robot(1, kFarX, kFarY)});
  world.score(2, convoyAt(kHiddenX, kHiddenY), {robot(1, kSeenX, kSeenY)});
  const auto& m = world.metrics();
  EXPECT_EQ(m.convoy_exposure, 2);
  EXPECT_EQ(m.convoy_contacts, 1);
  EXPECT_EQ(m.scout_exposure, 1);
  EXPECT_EQ(m.scout_contacts, 1);
}

TEST(World, aStreetDeviationIsAStepFromStreetToNonStreet) {
  // One row: street at x = 0..3, off-street at 4..5, street at 6, off-street at 7, an obstacle at
  // 8, street at 9.
  TerrainMap map{Grid<std::uint8_t>(10, 1, kStreet), {0, 0}, {9, 0}};
  for (int x : {4, 5, 7}) map.cells(x, 0) = kOffStreet;
  map.cells(8, 0) = kObstacle;
  World world(map, noIntruders());
  // The convoy visits x = 0.5, 1.5, ..., 9.5: street -> off-street at 3 -> 4 and 6 -> 7; none of
  // off-street -> off-street (4 -> 5), off-street -> street (5 -> 6), off-street -> obstacle
  // (7 -> 8) and obstacle -> street (8 -> 9) counts.
  for (long t = 0; t < 10; ++t) world.score(t, convoyAt(t + 0.5, 0.5), {});
  EXPECT_EQ(world.metrics().street_deviations, 2);
  EXPECT_DOUBLE_EQ(world.metrics().convoy_path_length, 9.0);
  // Back from street 9 onto the obstacle 8: street to non-street, a third deviation.
  world.score(10, convoyAt(8.5, 0.5), {});
  EXPECT_EQ(world.metrics().street_deviations, 3);
  EXPECT_DOUBLE_EQ(world.metrics().convoy_path_length, 10.0);
}

TEST(World, pathLengthIsTheSumOfStraightSteps) {
  World world({Grid<std::uint8_t>(20, 20, kStreet), {0, 0}, {19, 19}}, noIntruders());
  world.score(0, convoyAt(1, 1), {});
  EXPECT_DOUBLE_EQ(world.metrics().convoy_path_length, 0.0);  // the first tick has no step
  world.score(1, convoyAt(4, 5), {});                         // 3-4-5
  world.score(2, convoyAt(4, 5), {});                         // standing
  world.score(3, convoyAt(10, 13), {});                       // 6-8-10
  EXPECT_DOUBLE_EQ(world.metrics().convoy_path_length, 15.0);
  EXPECT_EQ(world.metrics().ticks, 4);
}

TEST(World, theTrajectoryDigestResolvesMicrocells) {
  auto digestOf = [](double x) {
    World world({Grid<std::uint8_t>(20, 20, kStreet), {0, 0}, {19, 19}}, noIntruders());
    world.score(0, convoyAt(x, 2.0), {});
    return world.metrics().trajectory_digest;
  };
  EXPECT_EQ(MissionMetrics{}.trajectory_digest, kFnv1aBasis);
  EXPECT_EQ(digestOf(3.0), digestOf(3.0 + 2e-7));  // llround(x * 1e6) is the same
  EXPECT_NE(digestOf(3.0), digestOf(3.0 + 2e-6));
  // The digest of (3, 2): the 8 bytes of 3000000 then of 2000000, least significant first.
  EXPECT_EQ(digestOf(3.0), fnv1aMixBytes(fnv1aMixBytes(kFnv1aBasis, 3000000), 2000000));
}

TEST(World, theConvoyIsLostAfterStandingStoppedForKConvoyLostTicks) {
  MissionParams p = noIntruders();
  p.max_ticks = 1000;
  World world({Grid<std::uint8_t>(20, 20, kStreet), {0, 0}, {19, 19}}, p);
  const RobotState stopped = convoyAt(2.5, 2.5, Behaviour::STOPPED);
  long t = 0;
  for (; t < kConvoyLostTicks - 1; ++t) ASSERT_EQ(world.judge(t, stopped), Outcome::RUNNING);
  // One tick following a plan starts the count again.
  ASSERT_EQ(world.judge(t++, convoyAt(2.5, 2.5)), Outcome::RUNNING);
  for (long k = 0; k < kConvoyLostTicks - 1; ++k, ++t) ASSERT_EQ(world.judge(t, stopped), Outcome::RUNNING);
  EXPECT_EQ(t, 2 * kConvoyLostTicks - 1);
  EXPECT_EQ(world.judge(t, stopped), Outcome::CONVOY_LOST);  // the 100th tick in a row
  EXPECT_EQ(world.metrics().outcome, Outcome::CONVOY_LOST);
  EXPECT_EQ(world.metrics().ticks, 2 * kConvoyLostTicks);
}

TEST(World, theMissionTimesOutAtMaxTicks) {
  MissionParams p = noIntruders();
  p.max_ticks = 10;
  World world({Grid<std::uint8_t>(20, 20, kStreet), {0, 0}, {19, 19}}, p);
  for (long t = 0; t < 9; ++t) ASSERT_EQ(world.judge(t, convoyAt(2.5, 2.5)), Outcome::RUNNING);
  EXPECT_EQ(world.judge(9, convoyAt(2.5, 2.5)), Outcome::TIMEOUT);  // tick 9 is the 10th
  EXPECT_EQ(world.metrics().ticks, 10);
}

TEST(World, theGoalIsReachedWithinGoalToleranceOfTheGoalCellsCentre) {
  MissionParams p = noIntruders();
  p.max_ticks = 10;
  const TerrainMap map{Grid<std::uint8_t>(20, 20, kStreet), {0, 0}, {7, 1}};  // the goal's centre: (7.5, 1.5)
  World world(map, p);
  EXPECT_DOUBLE_EQ(world.distanceToGoal({5.99, 1.5}), 1.51);
  EXPECT_EQ(world.judge(0, convoyAt(5.99, 1.5)), Outcome::RUNNING);      // 1.51 > 1.5
  EXPECT_EQ(world.judge(1, convoyAt(7.5, 3.0)), Outcome::GOAL_REACHED);  // 1.5 <= 1.5
  EXPECT_EQ(world.metrics().ticks, 2);

  // Arrival wins over a timeout at the last tick, and over a stop.
  World last(map, p);
  EXPECT_EQ(last.judge(9, convoyAt(7.5, 1.5, Behaviour::STOPPED)), Outcome::GOAL_REACHED);
  EXPECT_EQ(last.metrics().ticks, 10);
}

TEST(World, formationQualityMeasuresTheRing) {
  const MissionParams p = noIntruders();  // d_safety = 15 + 30 = 45
  World world({Grid<std::uint8_t>(200, 200, kStreet), {0, 0}, {199, 199}}, p);
  // Tick 0: four scouts on the ring at 0, 90, 180 and 270 degrees: no error, largest gap 90 deg.
  const double cx = 100, cy = 100, ds = p.dSafety();
  world.score(0, convoyAt(cx, cy),
              {robot(1, cx + ds, cy), robot(2, cx, cy + ds), robot(3, cx - ds, cy), robot(4, cx, cy - ds)});
  const auto& f = world.metrics().formation;
  EXPECT_NEAR(f.radial_error_mean, 0, 1e-12);
  EXPECT_NEAR(f.spacing_error_mean, 0, 1e-12);
  EXPECT_NEAR(f.largest_uncovered_arc_max, M_PI / 2, 1e-12);
  // Tick 1: scout 1 4 cells too far out, scout 2 moved to 180 degrees beside scout 3: gaps of 90,
  // 180, 0 and 90 degrees from 270 round, spacing errors 0, 1, 1 and 0 of the ideal 90.
  world.score(1, convoyAt(cx, cy),
              {robot(1, cx + ds + 4, cy), robot(2, cx - ds, cy), robot(3, cx - ds, cy), robot(4, cx, cy - ds)});
  EXPECT_NEAR(f.radial_error_mean, 4.0 / 8, 1e-12);  // 4 cells over 8 scout-ticks
  EXPECT_NEAR(f.radial_error_max, 4.0, 1e-12);
  EXPECT_NEAR(f.spacing_error_mean, 2.0 / 8, 1e-12);
  EXPECT_NEAR(f.largest_uncovered_arc_max, M_PI, 1e-12);
  EXPECT_NEAR(f.largest_uncovered_arc_mean, (M_PI / 2 + M_PI) / 2, 1e-12);
  EXPECT_EQ(f.ticks, 2);
  // A tick without scouts is not a formation tick.
  world.score(2, convoyAt(cx, cy), {});
  EXPECT_EQ(f.ticks, 2);
}
