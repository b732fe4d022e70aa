// escort/plan as the world takes it for its picture: decode, validate, the waypoints as cells.
#include "escort/msg/escortPubSubTypes.h"
#include "fuzz_common.hpp"

using namespace escort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  msg::Plan plan;
  if (!fuzz::decode<msg::PlanPubSubType>({data, size}, plan)) return 0;
  if (!fuzz::ok(wire::validate(plan, fuzz::limits()))) return 0;
  const auto& map = fuzz::fixtureMap();
  for (const auto& w : plan.path())
    if (!map.cells.inside(w.x(), w.y())) fuzz::finding("an accepted waypoint is outside the map");
  return 0;
}
