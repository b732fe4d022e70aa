#pragma once
/// @file convert.hpp
/// @brief The one boundary between the pure core's structs and the IDL types (STYLE.md 3), shared
/// by world/, robots/ and tools/.
#include <cstdint>
#include <optional>
#include <vector>

#include "escort/core/convoy.hpp"
#include "escort/core/cost_grid.hpp"
#include "escort/core/mission_params.hpp"
#include "escort/core/planner.hpp"
#include "escort/core/terrain.hpp"
#include "escort/msg/escort.h"

namespace escort::wire {

msg::RobotPose toMsg(const RobotState& s, std::uint64_t tick);
RobotState fromMsg(const msg::RobotPose& m);

msg::IntruderState toMsg(const IntruderState& s);
IntruderState fromMsg(const msg::IntruderState& m);
std::vector<IntruderState> fromMsg(const std::vector<msg::IntruderState>& m);

/// @brief A robot's report of tick @p tick: its pose @p s, what it newly sensed and the intruders it saw.
msg::Report toMsg(const RobotState& s, std::uint64_t tick, std::uint64_t seq, const MapPatch& p,
                  const std::vector<IntruderSighting>& sightings);
std::vector<IntruderSighting> sightingsOf(const msg::Report& m);

msg::Plan toMsg(std::uint64_t tick, const PlanResult& p);
msg::Params toMsg(std::uint64_t revision, const CostWeights& w);
CostWeights fromMsg(const msg::Params& m);

/// @brief The map as tiles of at most TILE_SIZE x TILE_SIZE cells (16 KB), row-major tile ids.
std::vector<msg::TerrainTile> toTiles(const TerrainMap& map);

/// @brief Puts a map back together from its tiles, in any order, checking the digest.
class TerrainAssembler {
 public:
  /// @brief Adds a tile; tiles of another map (other size or digest) restart the assembly.
  void add(const msg::TerrainTile& t);
  bool complete() const { return count_ > 0 && have_ == count_; }
  /// @brief The assembled map, once complete and its digest matches. @throws Error otherwise.
  TerrainMap map() const;
  std::size_t tiles() const { return have_; }
  std::size_t tileCount() const { return count_; }

 private:
  TerrainMap map_;
  std::vector<std::uint8_t> got_;
  std::size_t have_ = 0, count_ = 0;
  std::uint64_t digest_ = 0;
};

}  // namespace escort::wire
