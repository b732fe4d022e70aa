// escort/team as the world takes it (PoseInbox::checkTeam): decode, validate, the tick window
// and the convoy's speed gate, then the poses as the core's states.
#include <cmath>

#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/convert.hpp"
#include "fuzz_common.hpp"

using namespace escort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& l = fuzz::limits();
  wire::TickWindow window(1000, 1);  // WorldApp's team window
  wire::SpeedGate convoy_gate(l);
  const auto& start = fuzz::fixtureMap().start;  // the convoy's hello, as the world saw it
  convoy_gate.check(
      wire::toMsg(RobotState{kConvoyId, {start.x + 0.5, start.y + 0.5, 0, 0, 0}, Behaviour::NONE}, msg::HELLO_TICK));
  for (auto bytes : fuzz::records(data, size)) {
    msg::TeamPoses m;
    if (!fuzz::decode<msg::TeamPosesPubSubType>(bytes, m)) continue;
    if (!fuzz::ok(wire::validate(m, l)) || !fuzz::ok(window.check(m.tick())) ||
        !fuzz::ok(convoy_gate.check(m.poses().front())))
      continue;
    for (const auto& p : m.poses()) {
      const auto s = wire::fromMsg(p);
      if (!std::isfinite(s.pose.x + s.pose.y + s.pose.heading)) fuzz::finding("a non-finite team pose was accepted");
    }
    window.advance(m.tick() + 1);  // the world steps to the next tick
  }
  return 0;
}
