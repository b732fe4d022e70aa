// escort/pose as the world and the convoy take it: decode, validate, bind the id to its writer,
// then the speed gate against the last accepted pose of that robot.
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/convert.hpp"
#include "fuzz_common.hpp"

using namespace escort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  wire::IdentityTable ids;
  wire::SpeedGate gate(fuzz::limits());
  for (auto bytes : fuzz::records(data, size)) {
    msg::RobotPose m;
    if (!fuzz::decode<msg::RobotPosePubSubType>(bytes, m)) continue;
    if (!fuzz::ok(wire::validate(m, fuzz::limits()))) continue;
    if (!fuzz::ok(ids.claim(m.robot_id(), fuzz::writer(0)))) continue;
    if (!fuzz::ok(gate.check(m))) continue;
    const auto s = wire::fromMsg(m);
    if (!std::isfinite(s.pose.x) || !std::isfinite(s.pose.y)) fuzz::finding("a non-finite pose was accepted");
    if (wire::toMsg(s, m.tick()) != m) fuzz::finding("an accepted pose does not convert back to itself");
  }
  return 0;
}
