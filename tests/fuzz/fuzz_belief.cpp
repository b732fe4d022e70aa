// escort/belief (world) and escort/belief_record (a restarted convoy): decode, validate against the
// mission's map, then what BeliefShare::restore does with a valid tile: its known cells into a
// patch, every cell index inside the map and every value the tile's own.
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/mission.hpp"
#include "fuzz_common.hpp"

using namespace escort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  MapPatch patch;
  for (auto bytes : fuzz::records(data, size)) {
    msg::BeliefTile t;
    if (!fuzz::decode<msg::BeliefTilePubSubType>(bytes, t)) continue;
    if (!fuzz::ok(wire::validate(t, fuzz::limits()))) continue;
    wire::addKnownCells(t, patch);
  }
  if (patch.cells.size() != patch.values.size()) fuzz::finding("a patch of cells and values that disagree");
  const auto cells = static_cast<std::uint64_t>(fuzz::kWidth) * fuzz::kHeight;
  for (auto c : patch.cells)
    if (c >= cells) fuzz::finding("a restored cell outside the map");
  return 0;
}
