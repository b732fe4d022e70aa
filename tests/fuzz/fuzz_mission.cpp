// escort/mission as a robot adopts it (RobotLink::join): decode, validate (every schema key once,
// every value loadable, the whole a valid mission, the digest right), then the configuration it
// carries must be a mission: missionParams() of it does not throw, and it says again what it said.
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/mission.hpp"
#include "fuzz_common.hpp"

using namespace escort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  msg::MissionConfig m;
  if (!fuzz::decode<msg::MissionConfigPubSubType>({data, size}, m)) return 0;
  Config adopted;
  if (!fuzz::ok(wire::validate(m, &adopted))) return 0;
  try {
    (void)missionParams(adopted);
  } catch (const std::exception& e) {
    fuzz::finding(std::string("an accepted mission is not one: ") + e.what());
  }
  const auto again = wire::toMissionMsg(adopted);  // what this robot would publish of it
  Config readopted;
  if (wire::validate(again, &readopted) != wire::Reason::OK ||
      wire::toMissionMsg(readopted).digest() != again.digest())
    fuzz::finding("an accepted mission does not say again what it said");
  return 0;
}
