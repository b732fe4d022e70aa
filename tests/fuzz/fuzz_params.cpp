// escort/params as the convoy takes it: decode, validate, the revision gate, then the weights
// into a convoy's planner (ConvoyApp::takeWeights, ConvoyBrain::step): a full replan on them.
#include <memory>
#include <optional>

#include "escort/core/convoy.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/convert.hpp"
#include "fuzz_common.hpp"

using namespace escort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  wire::RevisionGate revisions;
  std::optional<CostWeights> weights;
  for (auto bytes : fuzz::records(data, size)) {
    msg::Params m;
    if (!fuzz::decode<msg::ParamsPubSubType>(bytes, m)) continue;
    if (!fuzz::ok(wire::validate(m)) || !fuzz::ok(revisions.accept(m.revision()))) continue;
    weights = wire::fromMsg(m);
  }
  if (!weights) return 0;
  ConvoyBrain convoy(fuzz::fixtureMap(), fuzz::params());
  ConvoyInputs in;
  in.terrain = &fuzz::fixtureMap().cells;
  const std::vector<IntruderState> none;
  in.intruders = &none;
  convoy.step(in);
  in.tick = 1;
  in.weights = weights;
  const auto out = convoy.step(in);
  if (out.plan.status == PlanStatus::OK && (out.plan.cost < 0 || out.plan.cost >= kInfiniteCost))
    fuzz::finding("accepted weights gave a plan of negative or infinite cost");
  return 0;
}
