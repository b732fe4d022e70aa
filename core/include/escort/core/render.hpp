#pragma once
/// @file render.hpp
/// @brief Pictures as RGB grids (0xRRGGBB a cell): the terrain like the paper's Fig. 1, a mission's
/// state over it (Fig. 4) and the four panels of Fig. 12. Writing them to files is escort::app's
/// (map_png.hpp, video.hpp).
#include <cstdint>
#include <vector>

#include "escort/core/grid.hpp"
#include "escort/core/mission.hpp"
#include "escort/core/terrain.hpp"

namespace escort {

/// @brief Colours of the pictures (0xRRGGBB).
inline constexpr std::uint32_t kConvoyColour = 0x1E5AE6u;    ///< the convoy, its sensor circle and its path so far
inline constexpr std::uint32_t kPlanColour = 0xE0202Au;      ///< the convoy's current plan
inline constexpr std::uint32_t kScoutColour = 0x2EAF4Au;     ///< scouts and their sensor circles
inline constexpr std::uint32_t kIntruderColour = 0xD42A2Au;  ///< intruders and their detection circles
inline constexpr std::uint32_t kUnsensedColour = 0x4F6A8Fu;  ///< ground the team has not sensed (panel b)
inline constexpr std::uint32_t kStartColour = 0x1FA83Cu;
inline constexpr std::uint32_t kGoalColour = 0xD42A2Au;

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
  const BeliefMap* belief = nullptr;  ///< the convoy's memory (panels b-d; nullptr: no panels)
  long tick = 0;                      ///< the tick shown
};

/// @brief A picture of a mission (paper Fig. 4, Fig. 12a-b): the terrain, dimmed where the team has
/// not sensed it, the convoy's path so far in blue, its current plan in red, scouts in green with
/// their sensor circles, intruders in red with theirs; the robots are drawn over every circle.
Grid<std::uint32_t> renderMission(const MissionPicture& picture);
/// @brief The picture of @p mission now.
MissionPicture pictureOf(const MissionRunner& mission);

/// @brief Where renderPanels() puts things (pixels): a title row, the four map-sized panels side by
/// side with gaps, a legend below. Cell (x, y) of panel k is pixel origin(k) + (x, y).
struct PanelLayout {
  int map_width = 0, map_height = 0;  ///< cells
  static constexpr int kGap = 8, kTitle = 22, kLegend = 44;
  int width() const { return 4 * map_width + 3 * kGap; }
  int height() const { return kTitle + map_height + kLegend; }
  /// @brief The top-left pixel of panel @p k (0..3 for a..d).
  Cell origin(int k) const { return {k * (map_width + kGap), kTitle}; }
};

/// @brief The four panels of the paper's Fig. 12, side by side, with titles and a legend:
/// (a) the true map, the intruders, the robots, the path so far and the plan; (b) the team's known
/// map (unsensed ground flat kUnsensedColour); (c) the 8-bit distance transform of the intruders in view
/// (black at an intruder, white from 255 cells on); (d) the danger the planner reads from the
/// convoy's memory, as the same grey (255 - 255 D), tinted blue on unsensed cells. Paths on every
/// panel, robots on (a) and (b), intruders in view on (c) and (d). Needs @p picture.belief.
Grid<std::uint32_t> renderPanels(const MissionPicture& picture);

}  // namespace escort
