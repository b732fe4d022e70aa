#pragma once
/// @file mission.hpp
/// @brief The mission's configuration and the convoy's belief on the wire (issue 14): the world's
/// Config as escort/mission (every schema key, its value as text that Config::set loads back to the
/// same value), and the convoy's BeliefMap as escort/belief tiles (TILE_SIZE squares, like terrain).
#include <cstdint>
#include <string>
#include <vector>

#include "escort/core/belief_map.hpp"
#include "escort/core/config.hpp"
#include "escort/core/mission_params.hpp"
#include "escort/msg/escort.h"

namespace escort::wire {

/// @brief @p v as text that Config::set parses back to exactly @p v (doubles: shortest round trip).
std::string configValueText(const Config::Value& v);
/// @brief FNV-1a of "key=value\n" over @p m's entries, in order.
std::uint64_t missionDigest(const msg::MissionConfig& m);
/// @brief Every schema key of @p config with its value, in schema order, and the digest.
msg::MissionConfig toMissionMsg(const Config& config);

/// @brief Tiles of a @p map_width x @p map_height map (row-major, TILE_SIZE squares).
std::uint32_t beliefTileCount(int map_width, int map_height);
/// @brief Tile @p tile_id of @p belief (its known mask and the terrain values it knows), at @p tick.
msg::BeliefTile toBeliefTile(const BeliefMap& belief, std::uint32_t tile_id, std::uint64_t tick);
/// @brief Appends the known cells of a validated tile @p t to @p patch (cell index y * width + x).
void addKnownCells(const msg::BeliefTile& t, MapPatch& patch);

/// @brief Which belief tiles changed since the last takeChanged(): compares the known mask with a
/// shadow copy (cheap: a byte a cell, every half second), so the brain needs no hook.
class BeliefDiff {
 public:
  /// @brief The ids of the tiles whose known mask differs from the last call's (all tiles with a
  /// known cell the first time).
  std::vector<std::uint32_t> takeChanged(const BeliefMap& belief);

 private:
  std::vector<std::uint8_t> shadow_;
};

}  // namespace escort::wire
