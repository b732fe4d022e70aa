// escort/wire/validate.hpp: every rule of issue 14's "Every sample validated where it enters", each
// test failing if its rule were missing; and, with two in-process participants, what Fast DDS 2.9
// does with a payload that Fast CDR cannot decode.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <limits>

#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/convert.hpp"
#include "escort/wire/dds.hpp"
#include "escort/wire/mission.hpp"
#include "escort/wire/validate.hpp"
#include "raw_payload.hpp"

namespace {

using namespace escort;
using wire::Reason;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A 250 x 1000 mission with the default parameters (the paper's map size).
MissionParams params() { return missionParams(Config()); }
wire::Limits limits() { return wire::limitsFor(params(), 250, 1000); }

msg::RobotPose pose(int id, double x, double y, std::uint64_t tick) {
  return wire::toMsg(RobotState{id, {x, y, 0.5, id == 0 ? 1.0 : 2.0, 0.1}, Behaviour::CIRCULAR_FORMATION}, tick);
}

msg::Clock clock(std::uint64_t tick) {
  msg::Clock c;
  c.tick(tick);
  for (int id : {0, 1, 2}) {
    c.roster().push_back(id);
    c.poses().push_back(pose(id, 100 + id, 20, tick - 1));
  }
  c.reporters({1, 2});
  c.intruders().push_back(wire::toMsg(IntruderState{3, 50, 500, 1.0, false, -1}));
  c.lockstep(true);
  return c;
}

msg::Report report(int id, std::uint64_t tick) {
  MapPatch patch;
  for (std::uint32_t x = 95; x < 105; ++x) patch.cells.push_back(20 * 250 + x), patch.values.push_back(200);
  return wire::toMsg(RobotState{id, {100, 20, 0, 2, 0}, Behaviour::CIRCULAR_FORMATION}, tick, 7, patch,
                     {{4, 110.5, 60.5}});
}

std::vector<msg::TerrainTile> tiles() {
  TerrainMap map;
  map.cells = Grid<std::uint8_t>(250, 1000, 200);
  map.start = {125, 1};
  map.goal = {125, 998};
  return wire::toTiles(map);
}

// ---- what the processes write passes ------------------------------------------------------------

TEST(Validate, acceptsWhatTheProcessesWrite) {
  const auto l = limits();
  EXPECT_EQ(wire::validate(pose(0, 125, 1, 0), l), Reason::OK);
  EXPECT_EQ(wire::validate(pose(3, 125, 1, msg::HELLO_TICK), l), Reason::OK);
  EXPECT_EQ(wire::validate(clock(0), l), Reason::OK);  // tick 0: the roster's hello poses
  EXPECT_EQ(wire::validate(clock(57), l), Reason::OK);
  EXPECT_EQ(wire::validate(report(2, 57), l), Reason::OK);
  for (const auto& t : tiles()) EXPECT_EQ(wire::validate(t, &l), Reason::OK) << t.tile_id();
  msg::TeamPoses team;
  team.tick(57);
  team.poses({pose(0, 125, 60, 57), pose(1, 130, 60, 57), pose(3, 120, 60, 57)});
  EXPECT_EQ(wire::validate(team, l), Reason::OK);
  PlanResult plan;
  plan.status = PlanStatus::OK;
  plan.cost = 990;
  for (int y = 1; y < 999; ++y) plan.path.push_back({125, y});
  EXPECT_EQ(wire::validate(wire::toMsg(57, plan), l), Reason::OK);
  plan.status = PlanStatus::NO_PATH;
  EXPECT_EQ(wire::validate(wire::toMsg(57, plan), l), Reason::OK);
  EXPECT_EQ(wire::validate(wire::toMsg(1, params().belief.weights)), Reason::OK);
  msg::Status st;
  st.tick(57);
  st.convoy_x(125);
  st.convoy_y(60);
  st.distance_to_goal(938);
  EXPECT_EQ(wire::validate(st, l), Reason::OK);
}

TEST(Validate, reasonsHaveTheirCounterNames) {
  EXPECT_STREQ(wire::toString(Reason::OK), "ok");
  EXPECT_STREQ(wire::toString(Reason::WRONG_WRITER), "wrong_writer");
  EXPECT_STREQ(wire::toString(Reason::UNDECODABLE), "undecodable");
  EXPECT_STREQ(wire::toString(Reason::BAD_MAP_SIZE), "bad_map_size");
}

// ---- finite numbers, positions in the map, physical limits --------------------------------------

TEST(Validate, rejectsNaNAndInfinity) {
  const auto l = limits();
  auto p = pose(1, 100, 20, 5);
  p.x(kNaN);
  EXPECT_EQ(wire::validate(p, l), Reason::NON_FINITE);
  p = pose(1, 100, 20, 5);
  p.heading(kInf);
  EXPECT_EQ(wire::validate(p, l), Reason::NON_FINITE);
  p = pose(1, 100, 20, 5);
  p.omega(-kInf);
  EXPECT_EQ(wire::validate(p, l), Reason::NON_FINITE);
  auto c = clock(9);  // the NaN convoy pose that made every scout exit
  c.poses()[0].y(kNaN);
  EXPECT_EQ(wire::validate(c, l), Reason::NON_FINITE);
  c = clock(9);
  c.intruders()[0].x(kNaN);
  EXPECT_EQ(wire::validate(c, l), Reason::NON_FINITE);
  msg::TeamPoses team;
  team.tick(9);
  team.poses({pose(0, kNaN, 20, 9)});
  EXPECT_EQ(wire::validate(team, l), Reason::NON_FINITE);
  auto r = report(1, 9);
  r.sightings()[0].y(kNaN);
  EXPECT_EQ(wire::validate(r, l), Reason::NON_FINITE);
}

TEST(Validate, rejectsPositionsOutsideTheMap) {
  const auto l = limits();
  EXPECT_EQ(wire::validate(pose(1, 251, 20, 5), l), Reason::OK);  // within the margin
  EXPECT_EQ(wire::validate(pose(1, 253, 20, 5), l), Reason::OUT_OF_MAP);
  EXPECT_EQ(wire::validate(pose(1, 100, -3, 5), l), Reason::OUT_OF_MAP);
  EXPECT_EQ(wire::validate(pose(1, 1e9, 20, 5), l), Reason::OUT_OF_MAP);
  auto c = clock(9);
  c.intruders()[0].y(5000);
  EXPECT_EQ(wire::validate(c, l), Reason::OUT_OF_MAP);
}

TEST(Validate, rejectsSpeedsBeyondThePhysicalLimits) {
  const auto l = limits();  // v_convoy 1, v_scout 3 cells/tick
  auto p = pose(0, 100, 20, 5);
  p.v(5);
  EXPECT_EQ(wire::validate(p, l), Reason::TOO_FAST);
  p = pose(1, 100, 20, 5);
  p.v(3.2);
  EXPECT_EQ(wire::validate(p, l), Reason::OK);
  p.v(40);
  EXPECT_EQ(wire::validate(p, l), Reason::TOO_FAST);
  p = pose(1, 100, 20, 5);
  p.omega(6);
  EXPECT_EQ(wire::validate(p, l), Reason::TOO_FAST);
}

TEST(SpeedGate, rejectsAPoseFartherThanVTimesDtFromTheLastAccepted) {
  wire::SpeedGate gate(limits());
  EXPECT_EQ(gate.check(pose(0, 125, 10, 100)), Reason::OK);
  EXPECT_EQ(gate.check(pose(0, 125, 11, 101)), Reason::OK);
  // The convoy "at the goal" one tick later: the forged TeamPoses that faked goal_reached.
  EXPECT_EQ(gate.check(pose(0, 125, 998, 102)), Reason::TOO_FAST);
  EXPECT_EQ(gate.check(pose(0, 125, 15, 105)), Reason::OK);           // 4 ticks: 4 cells allowed
  EXPECT_EQ(gate.check(pose(0, 125, 14, 104)), Reason::TICK_WINDOW);  // older than the last
  EXPECT_EQ(gate.check(pose(1, 100, 20, 105)), Reason::OK);           // another robot: its own reference
  EXPECT_EQ(gate.check(pose(1, 105, 20, 106)), Reason::TOO_FAST);     // a scout: 3 cells a tick
  EXPECT_EQ(gate.check(pose(1, 102.9, 20, 106)), Reason::OK);
}

TEST(SpeedGate, helloIsOneTickFromTheLastPoseAndForgetStartsAfresh) {
  wire::SpeedGate gate(limits());
  EXPECT_EQ(gate.check(pose(2, 100, 20, 10)), Reason::OK);
  EXPECT_EQ(gate.check(pose(2, 200, 500, msg::HELLO_TICK)), Reason::TOO_FAST);
  EXPECT_EQ(gate.check(pose(2, 101, 20, msg::HELLO_TICK)), Reason::OK);
  EXPECT_EQ(gate.check(pose(2, 102, 20, 400)), Reason::OK);  // the first tick after the hello
  gate.forget(2);
  EXPECT_EQ(gate.check(pose(2, 200, 500, msg::HELLO_TICK)), Reason::OK);  // a restarted scout
}

// ---- ticks --------------------------------------------------------------------------------------

TEST(Validate, rejectsFarFutureTicks) {
  const auto l = limits();                                                           // mission.max_ticks 4000
  EXPECT_EQ(wire::validate(clock(std::uint64_t{1} << 62), l), Reason::TICK_WINDOW);  // hung lockstep
  EXPECT_EQ(wire::validate(clock(4001), l), Reason::OK);  // the final clock of a timed-out mission
  EXPECT_EQ(wire::validate(report(1, 1'000'000), l), Reason::TICK_WINDOW);
  EXPECT_EQ(wire::validate(pose(1, 100, 20, 99999), l), Reason::TICK_WINDOW);
  auto c = clock(9);
  c.poses()[1].tick(9);  // poses of tick k-1 in the clock of tick k
  EXPECT_EQ(wire::validate(c, l), Reason::TICK_WINDOW);
}

TEST(TickWindow, rejectsFarFutureAndPastTicks) {
  wire::TickWindow w(1, 4, 4002);
  EXPECT_EQ(w.check(3000), Reason::OK);  // no clock seen yet: anything up to max_tick
  EXPECT_EQ(w.check(std::uint64_t{1} << 62), Reason::TICK_WINDOW);
  w.advance(100);
  EXPECT_EQ(w.check(100), Reason::OK);
  EXPECT_EQ(w.check(99), Reason::OK);
  EXPECT_EQ(w.check(104), Reason::OK);
  EXPECT_EQ(w.check(105), Reason::TICK_WINDOW);  // future reports that grew the convoy's inbox
  EXPECT_EQ(w.check(98), Reason::TICK_WINDOW);   // the past
  EXPECT_EQ(w.check(msg::HELLO_TICK), Reason::TICK_WINDOW);
  w.advance(50);  // never moves back
  EXPECT_EQ(w.now(), std::optional<std::uint64_t>(100));
  wire::TickWindow at0(2, 2);
  at0.advance(0);
  EXPECT_EQ(at0.check(0), Reason::OK);
  EXPECT_EQ(at0.check(3), Reason::TICK_WINDOW);
}

// ---- sequence lengths, ids, enums ---------------------------------------------------------------

TEST(Validate, rejectsSequencesBeyondTheIdlBoundAndTheMap) {
  const auto l = limits();
  msg::Plan plan;  // the 100 000 waypoints that passed a 4096 bound
  plan.status(msg::OK);
  plan.cost(5);
  plan.path_length(100000);
  plan.path().resize(100000);
  EXPECT_EQ(wire::validate(plan, l), Reason::BAD_LENGTH);
  plan.path().resize(4096);
  EXPECT_EQ(wire::validate(plan, l), Reason::OK);
  plan.path_length(10);  // more waypoints than the path has
  EXPECT_EQ(wire::validate(plan, l), Reason::BAD_LENGTH);
  plan.path_length(1u << 31);
  EXPECT_EQ(wire::validate(plan, l), Reason::BAD_LENGTH);
  plan.path_length(4096);
  plan.path()[7].x(-1);
  EXPECT_EQ(wire::validate(plan, l), Reason::OUT_OF_MAP);

  auto r = report(1, 9);
  r.value().push_back(0);  // one value more than cells
  EXPECT_EQ(wire::validate(r, l), Reason::BAD_LENGTH);
  auto c = clock(9);
  c.poses().pop_back();
  EXPECT_EQ(wire::validate(c, l), Reason::BAD_LENGTH);
  c = clock(9);
  for (int i = 0; i < 1001; ++i) c.intruders().push_back(c.intruders()[0]);
  EXPECT_EQ(wire::validate(c, l), Reason::BAD_LENGTH);
}

TEST(Validate, rejectsRobotIdsOutOfRangeOrDuplicated) {
  const auto l = limits();
  EXPECT_EQ(wire::validate(pose(9999, 100, 20, 5), l), Reason::BAD_ID);
  EXPECT_EQ(wire::validate(pose(-1, 100, 20, 5), l), Reason::BAD_ID);
  EXPECT_EQ(wire::validate(pose(64, 100, 20, 5), l), Reason::OK);
  EXPECT_EQ(wire::validate(report(9999, 9), l), Reason::BAD_ID);
  EXPECT_EQ(wire::validate(report(0, 9), l), Reason::BAD_ID);  // the convoy writes no reports
  auto r = report(1, 9);
  r.pose().robot_id(2);  // a report carrying another robot's pose
  EXPECT_EQ(wire::validate(r, l), Reason::BAD_ID);
  auto c = clock(9);
  c.roster()[2] = 1;
  EXPECT_EQ(wire::validate(c, l), Reason::BAD_ID);
  c = clock(9);
  c.reporters().push_back(9999);
  EXPECT_EQ(wire::validate(c, l), Reason::BAD_ID);
  msg::TeamPoses team;  // the convoy first
  team.tick(9);
  team.poses({pose(1, 100, 20, 9), pose(0, 100, 20, 9)});
  EXPECT_EQ(wire::validate(team, l), Reason::BAD_ID);
  team.poses({pose(0, 100, 20, 9), pose(2, 100, 20, 9), pose(2, 100, 20, 9)});
  EXPECT_EQ(wire::validate(team, l), Reason::BAD_ID);
  team.poses({pose(0, 100, 20, 9), pose(0, 100, 20, 9)});  // a second convoy
  EXPECT_EQ(wire::validate(team, l), Reason::BAD_ID);
  team.poses({pose(0, 100, 20, 9), pose(1, 100, 20, 9), pose(3, 100, 20, 9)});
  EXPECT_EQ(wire::validate(team, l), Reason::OK);
  auto p = pose(0, 100, 20, 5);
  p.role(msg::SCOUT);  // id 0 is the convoy
  EXPECT_EQ(wire::validate(p, l), Reason::BAD_ID);
}

TEST(Validate, rejectsEnumValuesOutsideTheirIdlRange) {
  const auto l = limits();
  auto p = pose(1, 100, 20, 5);
  p.role(static_cast<msg::Role>(7));
  EXPECT_EQ(wire::validate(p, l), Reason::BAD_ENUM);
  p = pose(1, 100, 20, 5);
  p.behaviour(static_cast<msg::Behaviour>(6));
  EXPECT_EQ(wire::validate(p, l), Reason::BAD_ENUM);
  auto c = clock(9);
  c.intruders()[0].mode(static_cast<msg::IntruderMode>(0x7FFFFFFF));
  EXPECT_EQ(wire::validate(c, l), Reason::BAD_ENUM);
  msg::Plan plan;
  plan.status(static_cast<msg::PlanStatus>(4));
  EXPECT_EQ(wire::validate(plan, l), Reason::BAD_ENUM);
  msg::Status st;
  st.phase(static_cast<msg::MissionPhase>(3));
  EXPECT_EQ(wire::validate(st, l), Reason::BAD_ENUM);
}

TEST(Validate, rejectsReportCellsBeyondTheScoutsReach) {
  const auto l = limits();  // r_scout 30: a forged wall far from the reporting scout
  auto r = report(1, 9);
  r.cell_index().push_back(500 * 250 + 100);
  r.value().push_back(0);
  EXPECT_EQ(wire::validate(r, l), Reason::OUT_OF_RANGE);
  r = report(1, 9);
  r.cell_index().push_back(250 * 1000);  // past the last cell
  r.value().push_back(0);
  EXPECT_EQ(wire::validate(r, l), Reason::OUT_OF_MAP);
  r = report(1, 9);
  r.sightings()[0].y(900);
  EXPECT_EQ(wire::validate(r, l), Reason::OUT_OF_RANGE);
}

// ---- terrain tiles and map sizes ----------------------------------------------------------------

TEST(Validate, rejectsATileOriginThatWrapsInUnsignedArithmetic) {
  auto t = tiles()[0];
  t.x0(0xFFFFFF80u);
  t.y0(0xFFFFFF80u);
  // The old bounds check, in 32 bits, let it through: 0xFFFFFF80 + 128 wraps to 0.
  ASSERT_LE(static_cast<std::uint32_t>(t.x0() + t.width()), t.map_width());
  EXPECT_EQ(wire::validate(t), Reason::BAD_RECT);
  t = tiles()[0];
  t.x0(64);  // inside the map, but not on the tile grid
  EXPECT_EQ(wire::validate(t), Reason::BAD_RECT);
  t = tiles()[0];
  t.tile_id(5);  // another tile's number
  EXPECT_EQ(wire::validate(t), Reason::BAD_RECT);
  t = tiles()[0];
  t.tile_count(1u << 30);
  EXPECT_EQ(wire::validate(t), Reason::BAD_RECT);
  t = tiles()[0];
  t.cells().pop_back();
  EXPECT_EQ(wire::validate(t), Reason::BAD_LENGTH);
  t = tiles()[0];
  t.goal_y(1000);
  EXPECT_EQ(wire::validate(t), Reason::OUT_OF_MAP);
}

TEST(Validate, rejectsMapSizesOutsideTheSchemaLimits) {
  auto t = tiles()[0];
  t.map_width(1u << 31);  // the 2^31-wide map that killed joiners with bad_alloc
  EXPECT_EQ(wire::validate(t), Reason::BAD_MAP_SIZE);
  t = tiles()[0];
  t.map_height(8001);
  EXPECT_EQ(wire::validate(t), Reason::BAD_MAP_SIZE);
  t = tiles()[0];
  t.map_width(15);
  t.width(15);
  EXPECT_EQ(wire::validate(t), Reason::BAD_MAP_SIZE);
  const auto l = wire::limitsFor(params(), 256, 1000);  // a tile of another map than the one assembled
  EXPECT_EQ(wire::validate(tiles()[0], &l), Reason::BAD_MAP_SIZE);
}

// ---- weights and revisions ----------------------------------------------------------------------

TEST(Validate, rejectsWeightsOutsideTheSchemaRange) {
  auto good = wire::toMsg(3, params().belief.weights);
  auto m = good;
  m.w_distance(kNaN);
  EXPECT_EQ(wire::validate(m), Reason::NON_FINITE);
  m = good;
  m.w_gradient(-1);
  EXPECT_EQ(wire::validate(m), Reason::BAD_WEIGHT);
  m = good;
  m.w_distance_transform(1e308);
  EXPECT_EQ(wire::validate(m), Reason::BAD_WEIGHT);
  m = good;
  m.w_traversability(1000);
  EXPECT_EQ(wire::validate(m), Reason::OK);
  m.w_traversability(1000.5);
  EXPECT_EQ(wire::validate(m), Reason::BAD_WEIGHT);
}

// ---- escort/mission: the world's configuration -------------------------------------------------

TEST(MissionConfig, roundTripsEveryKeyExactly) {
  Config c;
  c.set("weights.distance_transform", "4");
  c.set("map.tree_density", "0.0015");
  c.set("scout.omega_max", "0.1234567890123");
  c.set("planner.unknown", "pessimistic");
  c.set("mission.seed", "4294967295");
  Config back;
  ASSERT_EQ(wire::validate(wire::toMissionMsg(c), &back), Reason::OK);
  for (const auto& k : configSchema()) EXPECT_EQ(back.value(k.key), c.value(k.key)) << k.key;
}

TEST(MissionConfig, rejectsUnknownMissingAndDuplicatedKeys) {
  const auto good = wire::toMissionMsg(Config());
  auto m = good;
  m.entries()[3].key("mission.nonsense");
  m.digest(wire::missionDigest(m));
  EXPECT_EQ(wire::validate(m), Reason::BAD_KEY);
  m = good;
  m.entries().pop_back();
  m.digest(wire::missionDigest(m));
  EXPECT_EQ(wire::validate(m), Reason::BAD_KEY);
  m = good;
  m.entries()[1] = m.entries()[0];
  m.digest(wire::missionDigest(m));
  EXPECT_EQ(wire::validate(m), Reason::BAD_KEY);
  m = good;
  m.entries().resize(300, m.entries()[0]);  // beyond the IDL bound of 256
  EXPECT_EQ(wire::validate(m), Reason::BAD_LENGTH);
}

TEST(MissionConfig, rejectsValuesTheSchemaDoesNotAllow) {
  const auto good = wire::toMissionMsg(Config());
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"weights.distance", "nan"},
                                                        {"weights.distance", "-1"},
                                                        {"weights.gradient", "1e308"},
                                                        {"mission.scouts", "65"},
                                                        {"mission.seed", "18446744073709551615"},
                                                        {"planner.unknown", "maybe"},
                                                        {"map.width", "0x10"}}) {
    auto m = good;
    for (auto& e : m.entries())
      if (e.key().to_string() == key) e.value(value);
    m.digest(wire::missionDigest(m));
    EXPECT_EQ(wire::validate(m), Reason::BAD_VALUE) << key << "=" << value;
  }
}

TEST(MissionConfig, rejectsADigestThatIsNotTheEntries) {
  auto m = wire::toMissionMsg(Config());
  m.digest(m.digest() ^ 1);
  EXPECT_EQ(wire::validate(m), Reason::BAD_VALUE);
  Config untouched;
  untouched.set("mission.seed", "5");
  EXPECT_EQ(wire::validate(m, &untouched), Reason::BAD_VALUE);
  EXPECT_EQ(untouched.getInt("mission.seed"), 5);  // a rejected sample leaves the output alone
}

// ---- escort/belief: the convoy's belief tiles ---------------------------------------------------

TEST(BeliefTile, roundTripsTheKnownCellsOfATile) {
  BeliefMap belief(250, 1000, params().belief);
  belief.applyPatch({5u * 250 + 7, 200u * 250 + 130}, {42, 0});
  wire::BeliefDiff diff;
  const auto changed = diff.takeChanged(belief);
  ASSERT_EQ(changed, (std::vector<std::uint32_t>{0, 3}));  // (7, 5) in tile 0, (130, 200) in tile 3
  EXPECT_TRUE(diff.takeChanged(belief).empty());
  MapPatch patch;
  for (auto id : changed) {
    const auto t = wire::toBeliefTile(belief, id, 12);
    ASSERT_EQ(wire::validate(t, limits()), Reason::OK);
    wire::addKnownCells(t, patch);
  }
  EXPECT_EQ(patch.cells, (std::vector<std::uint32_t>{5u * 250 + 7, 200u * 250 + 130}));
  EXPECT_EQ(patch.values, (std::vector<std::uint8_t>{42, 0}));
}

TEST(BeliefTile, rejectsRectanglesThatWrapOrLeaveTheMap) {
  BeliefMap belief(250, 1000, params().belief);
  const auto good = wire::toBeliefTile(belief, 1, 0);  // x0 128, width 122 (the map's edge)
  ASSERT_EQ(wire::validate(good, limits()), Reason::OK);
  auto t = good;
  t.x0(0xFFFFFF80u);  // + 128 wraps to 0 in 32 bits
  EXPECT_EQ(wire::validate(t, limits()), Reason::BAD_RECT);
  t = good;
  t.width(msg::TILE_SIZE);  // past the map's right edge
  EXPECT_EQ(wire::validate(t, limits()), Reason::BAD_RECT);
  t = good;
  t.tile_id(0);  // not the tile at its origin
  EXPECT_EQ(wire::validate(t, limits()), Reason::BAD_RECT);
  t = good;
  t.map_width(1u << 31);
  EXPECT_EQ(wire::validate(t, limits()), Reason::BAD_MAP_SIZE);
  t = good;
  t.known().pop_back();
  EXPECT_EQ(wire::validate(t, limits()), Reason::BAD_LENGTH);
  t = good;
  t.known()[0] = 2;
  EXPECT_EQ(wire::validate(t, limits()), Reason::BAD_VALUE);
  t = good;
  t.tiles_known(17);  // the map has 2 x 8 tiles
  EXPECT_EQ(wire::validate(t, limits()), Reason::BAD_VALUE);
  t = good;
  t.tick(std::uint64_t{1} << 62);
  EXPECT_EQ(wire::validate(t, limits()), Reason::TICK_WINDOW);
}

TEST(RevisionGate, aHugeRevisionCannotLockTheOperatorOut) {
  wire::RevisionGate gate;
  EXPECT_EQ(gate.accept(std::numeric_limits<std::uint64_t>::max()), Reason::BAD_REVISION);
  EXPECT_EQ(gate.accept(1), Reason::OK);            // the operator's next revision still counts
  EXPECT_EQ(gate.accept(1), Reason::BAD_REVISION);  // not new
  EXPECT_EQ(gate.accept(0), Reason::BAD_REVISION);  // old
  EXPECT_EQ(gate.accept(1 + wire::RevisionGate::kWindow), Reason::OK);
  EXPECT_EQ(gate.accept(2 + 2 * wire::RevisionGate::kWindow), Reason::BAD_REVISION);
  EXPECT_EQ(gate.last(), 1 + wire::RevisionGate::kWindow);
}

// ---- identity -----------------------------------------------------------------------------------

eprosima::fastrtps::rtps::GUID_t writerOf(std::uint8_t participant, std::uint8_t entity) {
  eprosima::fastrtps::rtps::GUID_t g;
  g.guidPrefix.value[0] = 1;
  g.guidPrefix.value[11] = participant;
  g.entityId.value[3] = entity;
  return g;
}

TEST(IdentityTable, aSecondParticipantCannotStealALiveId) {
  wire::IdentityTable ids;
  const auto scout2 = writerOf(2, 1), scout2_reports = writerOf(2, 2), rogue = writerOf(9, 1);
  EXPECT_EQ(ids.claim(2, scout2), Reason::OK);
  EXPECT_EQ(ids.claim(2, scout2_reports), Reason::OK);  // the same participant's other writer
  EXPECT_EQ(ids.check(2, scout2_reports), Reason::OK);
  EXPECT_EQ(ids.claim(2, rogue), Reason::WRONG_WRITER);
  EXPECT_EQ(ids.check(2, rogue), Reason::WRONG_WRITER);
  EXPECT_EQ(ids.check(3, scout2), Reason::WRONG_WRITER);  // unbound
  EXPECT_EQ(ids.claim(-4, rogue), Reason::BAD_ID);
  ASSERT_TRUE(ids.holder(2));
  EXPECT_EQ(*ids.holder(2), scout2.guidPrefix);
}

TEST(IdentityTable, theIdIsFreeOnceTheFirstOnesLivelinessIsLost) {
  wire::IdentityTable ids;
  const auto scout2 = writerOf(2, 1), restarted = writerOf(7, 1);
  ASSERT_EQ(ids.claim(2, scout2), Reason::OK);
  ASSERT_EQ(ids.claim(5, scout2), Reason::OK);
  EXPECT_EQ(ids.claim(2, restarted), Reason::WRONG_WRITER);
  EXPECT_EQ(ids.release(writerOf(2, 3)), (std::vector<int>{2, 5}));  // any writer of the participant
  EXPECT_FALSE(ids.holder(2));
  EXPECT_EQ(ids.claim(2, restarted), Reason::OK);
  ids.release(2);
  EXPECT_EQ(ids.claim(2, scout2), Reason::OK);
}

// ---- rejection counters -------------------------------------------------------------------------

TEST(Rejections, countPerTopicAndReasonAndLogOncePerWriter) {
  wire::Rejections rej;
  const auto a = writerOf(3, 1), b = writerOf(4, 1);
  EXPECT_TRUE(rej.note("escort/clock", Reason::NON_FINITE, a));
  EXPECT_FALSE(rej.note("escort/clock", Reason::NON_FINITE, a));  // the same writer: logged already
  EXPECT_FALSE(rej.note("escort/clock", Reason::NON_FINITE, a));
  EXPECT_TRUE(rej.note("escort/clock", Reason::NON_FINITE, b));   // another offender
  EXPECT_TRUE(rej.note("escort/clock", Reason::TICK_WINDOW, a));  // another offence
  EXPECT_TRUE(rej.note("escort/team", Reason::NON_FINITE, a));
  EXPECT_FALSE(rej.note("escort/team", Reason::OK, a));
  const auto s = rej.snapshot();
  EXPECT_EQ(s.at("escort/clock").at("non_finite"), 4);
  EXPECT_EQ(s.at("escort/clock").at("tick_window"), 1);
  EXPECT_EQ(s.at("escort/team").at("non_finite"), 1);
  EXPECT_EQ(s.at("escort/team").count("ok"), 0u);
  EXPECT_EQ(rej.total(), 6);
}

// ---- undecodable payloads -----------------------------------------------------------------------

// The 26-byte clock of the issue (empty sequences) whose `lockstep` byte is 0x7F.
chaos::RawPayload badBoolClock(std::uint64_t tick) {
  auto raw = chaos::cdrPayload([&](eprosima::fastcdr::Cdr& c) {
    c << tick << std::uint32_t{0} << std::uint32_t{0} << std::uint32_t{0} << std::uint32_t{0};
    c << std::uint8_t{0x7F} << std::uint8_t{0};
  });
  EXPECT_EQ(raw.bytes.size(), 4u + 26u);
  return raw;
}

eprosima::fastrtps::rtps::SerializedPayload_t payloadOf(const chaos::RawPayload& raw) {
  eprosima::fastrtps::rtps::SerializedPayload_t p(static_cast<std::uint32_t>(raw.bytes.size()));
  chaos::RawPayloadType type("escort::msg::Clock", false);
  EXPECT_TRUE(type.serialize(const_cast<chaos::RawPayload*>(&raw), &p));
  return p;
}

TEST(Guarded, theGeneratedTypeLetsBadParamExceptionOut) {
  auto p = payloadOf(badBoolClock(5));
  msg::ClockPubSubType plain;
  msg::Clock c;
  EXPECT_THROW(plain.deserialize(&p, &c), eprosima::fastcdr::exception::Exception);
}

TEST(Guarded, flagsUndecodablePayloadsInsteadOfThrowing) {
  wire::Guarded<msg::ClockPubSubType> guarded;
  msg::Clock c = clock(9);
  auto p = payloadOf(badBoolClock(5));
  wire::detail::undecodableFlag() = false;
  EXPECT_TRUE(guarded.deserialize(&p, &c));
  EXPECT_TRUE(wire::detail::undecodableFlag());
  EXPECT_EQ(c.tick(), 0u);  // cleared, not half decoded
  EXPECT_TRUE(c.roster().empty());
  auto raw = badBoolClock(5);
  raw.bytes.resize(10);  // truncated: the generated type returns false
  auto q = payloadOf(raw);
  wire::detail::undecodableFlag() = false;
  EXPECT_TRUE(guarded.deserialize(&q, &c));
  EXPECT_TRUE(wire::detail::undecodableFlag());
  auto good = clock(9);
  msg::ClockPubSubType plain;
  eprosima::fastrtps::rtps::SerializedPayload_t r(plain.getSerializedSizeProvider(&good)());
  ASSERT_TRUE(plain.serialize(&good, &r));
  wire::detail::undecodableFlag() = false;
  EXPECT_TRUE(guarded.deserialize(&r, &c));
  EXPECT_FALSE(wire::detail::undecodableFlag());
  EXPECT_EQ(c, good);
}

// Two participants in this process, a raw writer and a reader of escort::msg::Clock: takeNext over
// what Fast DDS 2.9 really does with the payload. The domain is this process's own.
namespace fdds = eprosima::fastdds::dds;

class TakeNext : public ::testing::Test {
 protected:
  void SetUp() override {
    auto* f = fdds::DomainParticipantFactory::get_instance();
    const int domain = 200 + static_cast<int>(getpid() % 30);
    for (auto** p : {&writer_p_, &reader_p_}) {
      *p = f->create_participant(domain, fdds::PARTICIPANT_QOS_DEFAULT);
      ASSERT_NE(*p, nullptr);
    }
    topic_name_ = std::string("validate/") + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fdds::TypeSupport raw(new chaos::RawPayloadType("escort::msg::Clock", false));
    ASSERT_EQ(raw.register_type(writer_p_), ReturnCode_t::RETCODE_OK);
    auto* topic = writer_p_->create_topic(topic_name_, "escort::msg::Clock", fdds::TOPIC_QOS_DEFAULT);
    fdds::DataWriterQos wq = fdds::DATAWRITER_QOS_DEFAULT;
    wq.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    wq.history().depth = 16;
    writer_ = writer_p_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)->create_datawriter(topic, wq);
    ASSERT_NE(writer_, nullptr);
  }
  void TearDown() override {
    for (auto* p : {writer_p_, reader_p_})
      if (p) {
        p->delete_contained_entities();
        fdds::DomainParticipantFactory::get_instance()->delete_participant(p);
      }
  }
  template <class ReaderType>
  fdds::DataReader* reader() {
    fdds::TypeSupport type(new ReaderType());
    EXPECT_EQ(type.register_type(reader_p_), ReturnCode_t::RETCODE_OK);
    auto* topic = reader_p_->create_topic(topic_name_, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::DataReaderQos rq = fdds::DATAREADER_QOS_DEFAULT;
    rq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    rq.history().depth = 16;
    auto* r = reader_p_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)->create_datareader(topic, rq);
    EXPECT_EQ(wire::waitMatched(writer_, 1, 10.0), 1);
    return r;
  }
  // Writes the bad clock, then a good one of tick 6; returns once the reader holds both.
  void writeBadThenGood(fdds::DataReader* r) {
    auto bad = badBoolClock(5);
    ASSERT_TRUE(writer_->write(&bad));
    auto good = clock(6);
    msg::ClockPubSubType plain;
    chaos::RawPayload raw;
    eprosima::fastrtps::rtps::SerializedPayload_t p(plain.getSerializedSizeProvider(&good)());
    ASSERT_TRUE(plain.serialize(&good, &p));
    raw.bytes.assign(reinterpret_cast<char*>(p.data), reinterpret_cast<char*>(p.data) + p.length);
    ASSERT_TRUE(writer_->write(&raw));
    for (int i = 0; i < 500 && r->get_unread_count() < 2; ++i) usleep(10'000);
    ASSERT_EQ(r->get_unread_count(), 2u);
  }

  fdds::DomainParticipant *writer_p_ = nullptr, *reader_p_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
  std::string topic_name_;
};

TEST_F(TakeNext, dropsAnUndecodableSampleOnceAndNamesItsWriter) {
  auto* r = reader<wire::Guarded<msg::ClockPubSubType>>();
  writeBadThenGood(r);
  msg::Clock c;
  fdds::SampleInfo info;
  EXPECT_EQ(wire::takeNext(r, c, info), wire::TakeStatus::UNDECODABLE);
  EXPECT_EQ(info.sample_identity.writer_guid(), writer_->guid());
  ASSERT_EQ(wire::takeNext(r, c, info), wire::TakeStatus::OK);
  EXPECT_EQ(c.tick(), 6u);
  EXPECT_EQ(wire::takeNext(r, c, info), wire::TakeStatus::NONE);
}

// Why Guarded exists: with the generated type the exception escapes take_next_sample() and Fast
// DDS 2.9 keeps the sample at the head of the history, so that every later take meets it again.
TEST_F(TakeNext, anUnguardedTypeLeavesTheBadSampleAtTheHead) {
  auto* r = reader<msg::ClockPubSubType>();
  writeBadThenGood(r);
  msg::Clock c;
  fdds::SampleInfo info;
  EXPECT_EQ(wire::takeNext(r, c, info), wire::TakeStatus::UNDECODABLE);
  EXPECT_EQ(info.sample_identity.writer_guid(), writer_->guid());
  EXPECT_EQ(wire::takeNext(r, c, info), wire::TakeStatus::UNDECODABLE);
  EXPECT_EQ(r->get_unread_count(), 2u);
}

}  // namespace

TEST(Validate, boundsTheConvoysPatchCountsAndKeepsThemMonotone) {
  const auto l = limits();
  msg::TeamPoses team;
  team.tick(9);
  team.poses({pose(0, 100, 20, 9)});
  team.patches_sent(20);
  team.patches_received(20);
  EXPECT_EQ(wire::validate(team, l), Reason::OK);
  team.patches_received(21);  // more received than sent
  EXPECT_EQ(wire::validate(team, l), Reason::BAD_VALUE);
  team.patches_sent(1'000'000'000);  // more than the scouts can have written by tick 9
  team.patches_received(0);
  EXPECT_EQ(wire::validate(team, l), Reason::BAD_VALUE);
  wire::CounterGate gate;
  EXPECT_EQ(gate.check(20, 18), Reason::OK);
  gate.accept(20, 18);
  EXPECT_EQ(gate.check(20, 18), Reason::OK);
  EXPECT_EQ(gate.check(19, 18), Reason::BAD_VALUE);
  EXPECT_EQ(gate.check(25, 17), Reason::BAD_VALUE);
  EXPECT_EQ(gate.check(25, 25), Reason::OK);
  auto r = report(1, 9);  // a writer's seq never passes its tick (one report a tick)
  r.seq(10);
  EXPECT_EQ(wire::validate(r, l), Reason::BAD_VALUE);
  r.seq(9);
  EXPECT_EQ(wire::validate(r, l), Reason::OK);
}

TEST(Validate, robotRejectionsNameAnEscortTopicAndAReasonOnceWithASaneCount) {
  msg::RobotRejections m;
  m.robot_id(3);
  msg::Rejection r;
  r.topic("escort/clock");
  r.reason("wrong_writer");
  r.count(2);
  m.rejected().push_back(r);
  ASSERT_EQ(wire::validate(m, limits()), Reason::OK);
  auto bad = m;
  bad.robot_id(-1);
  EXPECT_EQ(wire::validate(bad, limits()), Reason::BAD_ID);
  bad = m;
  bad.rejected().push_back(r);  // the same pair twice
  EXPECT_EQ(wire::validate(bad, limits()), Reason::BAD_KEY);
  bad = m;
  bad.rejected()[0].topic("other/clock");
  EXPECT_EQ(wire::validate(bad, limits()), Reason::BAD_KEY);
  bad = m;
  bad.rejected()[0].reason("ok");  // OK is never a rejection
  EXPECT_EQ(wire::validate(bad, limits()), Reason::BAD_KEY);
  bad = m;
  bad.rejected()[0].count(0);
  EXPECT_EQ(wire::validate(bad, limits()), Reason::BAD_VALUE);
  bad.rejected()[0].count(~0ull);  // not a number a JSON report keeps
  EXPECT_EQ(wire::validate(bad, limits()), Reason::BAD_VALUE);
}
