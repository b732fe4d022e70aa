#pragma once
/// @file intruder_layer.hpp
/// @brief The paper's second map layer (section III.A.2): the Euclidean distance transform of
/// intruder positions, exact (OpenCV cv::distanceTransform, DIST_L2 with DIST_MASK_PRECISE).
#include <cstdint>
#include <vector>

#include "escort/core/grid.hpp"

namespace escort {

/// @brief Distance (cells) from every cell to the nearest of @p intruders; cells outside the map
/// are ignored. With no intruder inside the map every distance is +infinity.
Grid<float> intruderDistance(int width, int height, const std::vector<Cell>& intruders);

/// @brief The 8-bit layer of the paper: min(255, round(distance)); 0 at an intruder, lighter
/// farther away (Fig. 3).
Grid<std::uint8_t> intruderLayer(int width, int height, const std::vector<Cell>& intruders);

/// @brief Squared distances (cells^2) below this round to less than 255 cells: only they have a
/// paper danger above 0 (sqrt(64771) = 254.501...).
inline constexpr int kPaperDangerReach2 = 64771;
/// @brief Largest |dx| or |dy| (cells) at which an intruder still has a paper danger above 0.
inline constexpr int kPaperDangerReach = 254;

/// @brief The paper model's danger byte (cost_grid.hpp): 255 - intruderLayer(), the darkness of
/// the 8-bit distance transform: 255 at an intruder, 0 from 254.5 cells away on and everywhere
/// when there is none.
Grid<std::uint8_t> paperDangerLayer(int width, int height, const std::vector<Cell>& intruders);
/// @brief paperDangerLayer() of the window [x0, x1] x [y0, y1] (inside the width x height map)
/// alone, exact whatever lies outside it: a grid of (x1 - x0 + 1) x (y1 - y0 + 1).
Grid<std::uint8_t> paperDangerWindow(int width, int height, const std::vector<Cell>& intruders, int x0, int y0, int x1,
                                     int y1);

}  // namespace escort
