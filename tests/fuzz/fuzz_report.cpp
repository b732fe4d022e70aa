// escort/report as the convoy takes it (TeamListener::takeReports, ConvoyApp::onReports): decode,
// validate, the tick window and the reporter's identity, the inbox, then the reports fused into
// the convoy's belief and its plan repaired (ConvoyBrain::step).
#include <algorithm>

#include "escort/core/convoy.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "fuzz_common.hpp"
#include "report_inbox.hpp"

using namespace escort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& l = fuzz::limits();
  wire::TickWindow window(64, 64, l.max_tick);  // TeamListener's, before the first clock
  wire::IdentityTable ids;
  robots::ReportInbox inbox;
  std::uint64_t last = 0;
  for (auto bytes : fuzz::records(data, size)) {
    msg::Report m;
    if (!fuzz::decode<msg::ReportPubSubType>(bytes, m)) continue;
    if (!fuzz::ok(wire::validate(m, l))) continue;
    if (!fuzz::ok(window.check(m.tick())) || !fuzz::ok(ids.claim(m.robot_id(), fuzz::writer(0)))) continue;
    last = std::max(last, m.tick());
    inbox.add(std::move(m));
  }
  if (inbox.size() == 0) return 0;
  window.advance(last);
  inbox.purge(last > 64 ? last - 64 : 0, last + 64);
  ConvoyBrain convoy(fuzz::fixtureMap(), fuzz::params());
  ConvoyInputs in;
  in.tick = static_cast<long>(last) + 1;
  in.terrain = &fuzz::fixtureMap().cells;
  const std::vector<IntruderState> none;
  in.intruders = &none;
  in.reports = inbox.take({}, last, true);
  convoy.step(in);
  if (inbox.size() != 0) fuzz::finding("the inbox kept reports after taking everything");
  return 0;
}
