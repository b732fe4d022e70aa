// escort/rejections as the world takes it (RobotRejections::drain): decode, validate, then the
// counts into the report's "rejected" object (JSON): every accepted count a JSON number it keeps.
#include <nlohmann/json.hpp>

#include "escort/msg/escortPubSubTypes.h"
#include "fuzz_common.hpp"

using namespace escort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  msg::RobotRejections m;
  if (!fuzz::decode<msg::RobotRejectionsPubSubType>({data, size}, m)) return 0;
  if (!fuzz::ok(wire::validate(m, fuzz::limits()))) return 0;
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& e : m.rejected()) j[e.topic().to_string() + "@robot"][e.reason().to_string()] = static_cast<long>(e.count());
  const auto back = nlohmann::ordered_json::parse(j.dump());
  for (const auto& e : m.rejected())
    if (back[e.topic().to_string() + "@robot"][e.reason().to_string()].get<long>() != static_cast<long>(e.count()))
      fuzz::finding("an accepted count that the report cannot keep");
  return 0;
}
