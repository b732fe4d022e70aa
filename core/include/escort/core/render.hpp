#pragma once
/// @file render.hpp
/// @brief Pictures as RGB grids (0xRRGGBB a cell): the terrain like the paper's Fig. 1 and a
/// mission's state over it. Writing them to files is escort::app's (map_png.hpp).
#include <cstdint>
#include <vector>

#include "escort/core/grid.hpp"
#include "escort/core/mission.hpp"
#include "escort/core/terrain.hpp"

namespace escort {

/// @brief RGB picture of the terrain: hill-shaded desert off-street, grey streets, dark
/// obstacles, start green and goal red.
Grid<std::uint32_t> renderMap(const TerrainMap& map);

/// @brief What a picture of a mission shows; filled from a MissionRunner or from DDS samples.
struct MissionPicture {
  const TerrainMap* map = nullptr;
  const Grid<std::uint8_t>* known = nullptr;  ///< sensed cells (nullptr: all)
  std::vector<Pose> trajectory;               ///< the convoy's positions so far
  std::vector<Cell> plan;                     ///< its current plan
  Pose convoy;
  std::vector<RobotState> scouts;
  std::vector<IntruderState> intruders;
  MissionParams params;
};

/// @brief A picture of a mission (paper Fig. 12a-b): the terrain, dimmed where the team has not
/// sensed it, the convoy's path so far in blue, its current plan in red, scouts in green with
/// their sensor circles, intruders in red with theirs.
Grid<std::uint32_t> renderMission(const MissionPicture& picture);
/// @brief The picture of @p mission now.
MissionPicture pictureOf(const MissionRunner& mission);

}  // namespace escort
