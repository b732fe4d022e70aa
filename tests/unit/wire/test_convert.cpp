// escort/wire/convert.hpp: every core struct that crosses the wire comes back equal, through the
// IDL type and through its CDR encoding (what a peer deserialises); terrain tiles reassemble, in any
// order, to the same map.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "escort/core/error.hpp"
#include "escort/core/map_generator.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/convert.hpp"

namespace msg = escort::msg;
using escort::wire::fromMsg;
using escort::wire::toMsg;
using escort::wire::toTiles;

namespace {

// @p m serialised to CDR and read back, as a reader on another process gets it.
template <typename PubSubType, typename T>
T throughWire(const T& m) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(const_cast<T*>(&m))());
  EXPECT_TRUE(type.serialize(const_cast<T*>(&m), &payload));
  T out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

escort::RobotState robot(int id, double x, double y, escort::Behaviour b) { return {id, {x, y, -2.5, 0.75, 0.125}, b}; }

void expectSameState(const escort::RobotState& a, const escort::RobotState& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.pose, b.pose);
  EXPECT_EQ(a.behaviour, b.behaviour);
}

escort::TerrainMap generated(int width, int height, std::uint64_t seed) {
  escort::MapGeneratorParams p;
  p.width = width;
  p.height = height;
  p.seed = seed;
  return escort::generateMap(p);
}

}  // namespace

TEST(Convert, posesRoundTrip) {
  for (auto b : {escort::Behaviour::NONE, escort::Behaviour::CIRCULAR_FORMATION, escort::Behaviour::MOVE_TO_CONVOY,
                 escort::Behaviour::AVOID_OBSTACLE, escort::Behaviour::FOLLOW_PLAN, escort::Behaviour::STOPPED}) {
    const auto s = robot(3, 12.5, 840.0625, b);
    const auto m = throughWire<msg::RobotPosePubSubType>(toMsg(s, 77));
    EXPECT_EQ(m.tick(), 77u);
    EXPECT_EQ(m.role(), msg::SCOUT);
    expectSameState(fromMsg(m), s);
  }
  const auto convoy = throughWire<msg::RobotPosePubSubType>(toMsg(robot(escort::kConvoyId, 1, 2, {}), 0));
  EXPECT_EQ(convoy.role(), msg::CONVOY);
  EXPECT_EQ(convoy.tick(), 0u);
}

TEST(Convert, teamPosesRoundTrip) {
  const std::vector<escort::RobotState> team = {robot(0, 125, 3, escort::Behaviour::FOLLOW_PLAN),
                                                robot(1, 100, 20, escort::Behaviour::CIRCULAR_FORMATION),
                                                robot(2, 150, 22.5, escort::Behaviour::AVOID_OBSTACLE)};
  msg::TeamPoses m;
  m.tick(41);
  for (const auto& s : team) m.poses().push_back(toMsg(s, 41));
  const auto back = throughWire<msg::TeamPosesPubSubType>(m);
  EXPECT_EQ(back.tick(), 41u);
  ASSERT_EQ(back.poses().size(), team.size());
  for (std::size_t i = 0; i < team.size(); ++i) {
    EXPECT_EQ(back.poses()[i].tick(), 41u);
    expectSameState(fromMsg(back.poses()[i]), team[i]);
  }
}

TEST(Convert, intrudersRoundTrip) {
  const std::vector<escort::IntruderState> all = {
      {0, 10.5, 20.25, 0.5, false, -1}, {1, 200, 900, -3.0, true, 0}, {14, 0, 999.75, 3.14159, true, 7}};
  msg::Intruders m;
  m.tick(9);
  for (const auto& s : all) m.intruders().push_back(toMsg(s));
  const auto back = throughWire<msg::IntrudersPubSubType>(m);
  EXPECT_EQ(back.tick(), 9u);
  EXPECT_EQ(fromMsg(back.intruders()), all);
  EXPECT_EQ(back.intruders()[0].mode(), msg::WANDER);
  EXPECT_EQ(back.intruders()[1].mode(), msg::PURSUE);
  EXPECT_EQ(fromMsg(back.intruders()[2]), all[2]);
}

TEST(Convert, reportsRoundTripWithPatchAndSightings) {
  const auto s = robot(5, 60.25, 333.5, escort::Behaviour::MOVE_TO_CONVOY);
  escort::MapPatch patch;
  for (std::uint32_t i = 0; i < 500; ++i) {
    patch.cells.push_back(i * 251 + 7);
    patch.values.push_back(static_cast<std::uint8_t>(i * 37));
  }
  const std::vector<escort::IntruderSighting> seen = {{2, 70.5, 340.25}, {11, 20, 300}};
  const auto m = throughWire<msg::ReportPubSubType>(toMsg(s, 120, 119, patch, seen));
  EXPECT_EQ(m.robot_id(), 5);
  EXPECT_EQ(m.tick(), 120u);
  EXPECT_EQ(m.seq(), 119u);
  EXPECT_EQ(m.pose().tick(), 120u);
  expectSameState(fromMsg(m.pose()), s);
  EXPECT_EQ(m.cell_index(), patch.cells);
  EXPECT_EQ(m.value(), patch.values);
  const auto back = escort::wire::sightingsOf(m);
  ASSERT_EQ(back.size(), seen.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(back[i].id, seen[i].id);
    EXPECT_EQ(back[i].x, seen[i].x);
    EXPECT_EQ(back[i].y, seen[i].y);
  }
  // An empty report (nothing new sensed, nobody seen) stays empty.
  const auto empty = throughWire<msg::ReportPubSubType>(toMsg(s, 1, 0, {}, {}));
  EXPECT_TRUE(empty.cell_index().empty());
  EXPECT_TRUE(escort::wire::sightingsOf(empty).empty());
}

TEST(Convert, plansCarryStatusCostAndTheFirstWaypoints) {
  escort::PlanResult ok;
  ok.status = escort::PlanStatus::OK;
  ok.cost = 123456;
  for (int i = 0; i < 5000; ++i) ok.path.push_back({i % 250, i / 5});
  const auto m = throughWire<msg::PlanPubSubType>(toMsg(33, ok));
  EXPECT_EQ(m.tick(), 33u);
  EXPECT_EQ(m.status(), msg::OK);
  EXPECT_EQ(m.cost(), 123456.0);
  EXPECT_EQ(m.path_length(), 5000u);
  ASSERT_EQ(m.path().size(), 4096u);  // the IDL's bound
  for (std::size_t i = 0; i < m.path().size(); ++i) {
    EXPECT_EQ(m.path()[i].x(), ok.path[i].x);
    EXPECT_EQ(m.path()[i].y(), ok.path[i].y);
  }
  for (auto st : {escort::PlanStatus::START_BLOCKED, escort::PlanStatus::GOAL_BLOCKED, escort::PlanStatus::NO_PATH}) {
    escort::PlanResult failed;
    failed.status = st;
    const auto f = throughWire<msg::PlanPubSubType>(toMsg(34, failed));
    EXPECT_EQ(static_cast<int>(f.status()), static_cast<int>(st));
    EXPECT_EQ(f.cost(), -1.0);
    EXPECT_EQ(f.path_length(), 0u);
    EXPECT_TRUE(f.path().empty());
  }
}

TEST(Convert, paramsRoundTrip) {
  const escort::CostWeights w{1.5, 0.25, 2, 5};
  const auto m = throughWire<msg::ParamsPubSubType>(toMsg(7, w));
  EXPECT_EQ(m.revision(), 7u);
  EXPECT_EQ(fromMsg(m), w);
  EXPECT_EQ(fromMsg(toMsg(0, escort::CostWeights{})), escort::CostWeights{});
}

// 250 x 1000 is 2 x 8 tiles with a partial last column (250 = 128 + 122) and row (1000 = 7 * 128 + 104).
TEST(Convert, terrainTilesReassembleInAnyOrder) {
  const auto map = generated(250, 1000, 3);
  auto tiles = toTiles(map);
  ASSERT_EQ(tiles.size(), 16u);
  for (auto& t : tiles) t = throughWire<msg::TerrainTilePubSubType>(t);
  std::shuffle(tiles.begin(), tiles.end(), std::mt19937(11));
  escort::wire::TerrainAssembler a;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    EXPECT_FALSE(a.complete());
    EXPECT_THROW(a.map(), escort::Error);
    a.add(tiles[i]);
    EXPECT_EQ(a.tiles(), i + 1);
  }
  ASSERT_TRUE(a.complete());
  EXPECT_EQ(a.tileCount(), 16u);
  const auto back = a.map();
  EXPECT_EQ(escort::digest(back.cells), escort::digest(map.cells));
  EXPECT_EQ(back.cells, map.cells);
  EXPECT_EQ(back.start, map.start);
  EXPECT_EQ(back.goal, map.goal);
}

TEST(Convert, terrainAssemblerRestartsOnAnotherMapAndIgnoresDuplicates) {
  const auto first = generated(130, 140, 1), second = generated(130, 140, 2);
  ASSERT_NE(escort::digest(first.cells), escort::digest(second.cells));
  escort::wire::TerrainAssembler a;
  const auto old_tiles = toTiles(first);
  a.add(old_tiles[0]);
  a.add(old_tiles[0]);  // a repair of the same tile counts once
  EXPECT_EQ(a.tiles(), 1u);
  for (const auto& t : toTiles(second)) a.add(t);  // the world restarted with another map
  ASSERT_TRUE(a.complete());
  EXPECT_EQ(a.map().cells, second.cells);
  EXPECT_EQ(a.map().start, second.start);
  EXPECT_EQ(a.map().goal, second.goal);
}

TEST(Convert, terrainAssemblerIgnoresMalformedTilesAndRejectsAForgedDigest) {
  const auto map = generated(128, 128, 4);  // one tile
  auto tiles = toTiles(map);
  ASSERT_EQ(tiles.size(), 1u);
  escort::wire::TerrainAssembler a;
  auto short_tile = tiles[0];
  short_tile.cells().pop_back();
  a.add(short_tile);
  EXPECT_EQ(a.tiles(), 0u);
  auto forged = tiles[0];
  forged.cells()[0] ^= 1;  // cells that do not match the digest the tile claims
  a.add(forged);
  ASSERT_TRUE(a.complete());
  EXPECT_THROW(a.map(), escort::Error);
}
