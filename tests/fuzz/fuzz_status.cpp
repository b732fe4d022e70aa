// escort/status as the robots and the launcher take it: decode, validate, and the outcome a robot
// reads from the final report (RobotLink::outcome's search, which must stay inside the text).
#include "escort/msg/escortPubSubTypes.h"
#include "fuzz_common.hpp"

using namespace escort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  msg::Status st;
  if (!fuzz::decode<msg::StatusPubSubType>({data, size}, st)) return 0;
  if (!fuzz::ok(wire::validate(st, fuzz::limits()))) return 0;
  if (st.phase() != msg::FINISHED) return 0;
  const std::string& json = st.report_json();
  const auto key = json.find("\"outcome\"");
  const auto open = key == std::string::npos ? key : json.find('"', json.find(':', key));
  const auto close = open == std::string::npos ? open : json.find('"', open + 1);
  if (close != std::string::npos && json.substr(open + 1, close - open - 1).size() > json.size())
    fuzz::finding("an outcome longer than the report");
  return 0;
}
