// escort/terrain as a joining robot takes it (RobotLink::waitTerrain): decode, validate each tile,
// assemble the map, then what the robots build on a complete map: the limits, the scouts' start
// poses and the convoy's brain (its first plan).
#include "escort/core/convoy.hpp"
#include "escort/core/error.hpp"
#include "escort/core/scout.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/convert.hpp"
#include "fuzz_common.hpp"

using namespace escort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  wire::TerrainAssembler assembler;
  for (auto bytes : fuzz::records(data, size)) {
    msg::TerrainTile t;
    if (!fuzz::decode<msg::TerrainTilePubSubType>(bytes, t)) continue;
    if (!fuzz::ok(wire::validate(t))) continue;  // before the assembler: no wrap, no huge map
    assembler.add(t);
    if (assembler.complete()) break;
  }
  if (!assembler.complete()) return 0;
  TerrainMap map;
  try {
    map = assembler.map();
  } catch (const Error&) {  // the digest does not match: the robot stops with this message
    return 0;
  }
  if (!map.cells.inside(map.start) || !map.cells.inside(map.goal)) fuzz::finding("start or goal outside the map");
  const auto params = fuzz::params();
  const auto limits = wire::limitsFor(params, map.width(), map.height());
  for (int id = 1; id <= 4; ++id) {
    const auto p = initialScoutPose(map, id, 4);
    msg::RobotPose m = wire::toMsg(RobotState{id, p, Behaviour::NONE}, msg::HELLO_TICK);
    if (!fuzz::ok(wire::validate(m, limits))) fuzz::finding("a scout's start pose fails the validator");
  }
  ConvoyBrain convoy(map, params);
  ConvoyInputs in;
  in.terrain = &map.cells;
  const std::vector<IntruderState> none;
  in.intruders = &none;
  convoy.step(in);
  return 0;
}
