#pragma once
/// @file spy_map_render.hpp
/// @brief The picture `escort-spy map` draws: a top-down view of the convoy's knowledge in Unicode
/// half blocks (two map pixels a character, 256 colours) or, without colour, ASCII.
#include <cstdint>
#include <string>
#include <vector>

namespace escort::tools::spy {

/// @brief What the map shows, in cells.
struct MapView {
  int width = 0, height = 0;          ///< map size, cells (0 before any terrain tile)
  std::vector<std::uint8_t> terrain;  ///< true terrain, row-major (paper encoding: 0 obstacle)
  std::vector<std::uint8_t> known;    ///< 1 where some scout reported the cell
  struct Robot {
    int id;
    bool convoy;
    double x, y;
  };
  std::vector<Robot> robots;
  std::vector<std::pair<double, double>> intruders;  ///< known (sighted) intruders
  std::vector<std::pair<int, int>> plan;             ///< the convoy's planned path
  std::pair<int, int> goal{-1, -1};
};

/// @brief Where the window looks: its centre and the cells per map pixel (>= 1).
struct MapCamera {
  double cx = 0, cy = 0;
  int scale = 1;
};

/// @brief The camera that shows the whole map in @p cols x @p rows characters.
MapCamera fitCamera(const MapView& v, int cols, int rows);

/// @brief The @p rows lines of @p cols characters (plus escape codes when @p colour) that draw
/// @p v through @p cam. The convoy is 'C', a scout its id, an intruder 'X', the plan '.', the goal 'G'.
std::vector<std::string> renderMap(const MapView& v, const MapCamera& cam, int cols, int rows, bool colour);

}  // namespace escort::tools::spy
