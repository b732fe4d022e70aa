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

}  // namespace escort
