// escort/intruders (the monitors' view): decode, validate, convert to the core's states.
#include <cmath>

#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/convert.hpp"
#include "fuzz_common.hpp"

using namespace escort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  msg::Intruders m;
  if (!fuzz::decode<msg::IntrudersPubSubType>({data, size}, m)) return 0;
  if (!fuzz::ok(wire::validate(m, fuzz::limits()))) return 0;
  for (const auto& s : wire::fromMsg(m.intruders()))
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || s.id < 0) fuzz::finding("an invalid intruder was accepted");
  return 0;
}
