// escort/clock as a robot takes it: decode, validate, the tick window
// (RobotLink::checkClock), then what a scout and the convoy do with an accepted clock of their
// roster (ScoutApp::onClock, ConvoyApp::act): their brains step on its poses and intruders.
#include <algorithm>
#include <memory>
#include <optional>

#include "escort/core/convoy.hpp"
#include "escort/core/scout.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/convert.hpp"
#include "fuzz_common.hpp"

using namespace escort;

namespace {

constexpr int kScoutId = 1;
constexpr int kMaxSteps = 6;  // a few ticks an input: brains are costly, and the fuzzer wants speed

bool inRoster(const msg::Clock& c, int id) {
  return std::find(c.roster().begin(), c.roster().end(), id) != c.roster().end();
}

std::optional<RobotState> poseIn(const msg::Clock& c, int id) {
  for (const auto& p : c.poses())
    if (p.robot_id() == id) return wire::fromMsg(p);
  return std::nullopt;
}

struct Team {
  std::uint64_t last_scout = msg::HELLO_TICK, last_convoy = msg::HELLO_TICK;
  ScoutBrain scout{kScoutId, initialScoutPose(fuzz::fixtureMap(), kScoutId, fuzz::params().scouts), fuzz::params(),
                   fuzz::kWidth, fuzz::kHeight};
  ConvoyBrain convoy{fuzz::fixtureMap(), fuzz::params()};

  void onClock(const msg::Clock& c) {
    if (c.finished()) return;
    const auto intruders = wire::fromMsg(c.intruders());
    if (fresh(c, kScoutId, last_scout)) stepScout(c, intruders);
    if (fresh(c, kConvoyId, last_convoy)) stepConvoy(c, intruders);
  }

  // A clock the robot acts on: it is in the roster, and the tick is newer than its last one.
  static bool fresh(const msg::Clock& c, int id, std::uint64_t& last) {
    if (!inRoster(c, id) || (last != msg::HELLO_TICK && c.tick() <= last)) return false;
    last = c.tick();
    return true;
  }

  void stepScout(const msg::Clock& c, const std::vector<IntruderState>& intruders) {
    ScoutInputs in;
    in.tick = static_cast<long>(c.tick());
    in.terrain = &fuzz::fixtureMap().cells;
    in.intruders = &intruders;
    in.convoy = poseIn(c, kConvoyId).value_or(RobotState{kConvoyId, {}, Behaviour::NONE});
    for (const auto& pose : c.poses())
      if (pose.robot_id() != kConvoyId) in.scouts.push_back(wire::fromMsg(pose));
    const auto out = scout.step(in);
    if (validate(wire::toMsg(out.state, c.tick()), fuzz::limits()) != wire::Reason::OK)
      fuzz::finding("a scout's own pose fails the validator");
  }

  void stepConvoy(const msg::Clock& c, const std::vector<IntruderState>& intruders) {
    ConvoyInputs in;
    in.tick = static_cast<long>(c.tick());
    in.terrain = &fuzz::fixtureMap().cells;
    in.intruders = &intruders;
    const auto out = convoy.step(in);
    if (validate(wire::toMsg(out.state, c.tick()), fuzz::limits()) != wire::Reason::OK)
      fuzz::finding("the convoy's own pose fails the validator");
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& l = fuzz::limits();
  wire::TickWindow window(0, l.max_tick, l.max_tick);  // as RobotLink::waitTerrain sets it
  std::unique_ptr<Team> team;
  int steps = 0;
  for (auto bytes : fuzz::records(data, size)) {
    msg::Clock c;
    if (!fuzz::decode<msg::ClockPubSubType>(bytes, c)) continue;
    if (!fuzz::ok(wire::validate(c, l))) continue;
    if (!fuzz::ok(window.check(c.tick()))) continue;
    window.advance(c.tick());
    if (steps++ == kMaxSteps) break;
    if (!team) team = std::make_unique<Team>();
    team->onClock(c);
  }
  return 0;
}
