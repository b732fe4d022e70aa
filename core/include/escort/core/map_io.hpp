#pragma once
/// @file map_io.hpp
/// @brief PNG load and save of the terrain layer, and a colour rendering like the paper's Fig. 1.
#include <string>

#include "escort/core/terrain.hpp"

namespace escort {

/// @brief Smallest accepted map edge, cells.
inline constexpr int kMinMapSize = 16;

/// @brief Loads an 8-bit single-channel PNG (paper encoding); start and goal by findEndpoints().
/// @throws MapError naming the file and the problem: missing, unreadable, not 8-bit
/// single-channel, smaller than kMinMapSize, or with no traversable cell on a short edge.
TerrainMap loadMapPng(const std::string& path);

/// @brief Saves the terrain layer as an 8-bit grayscale PNG. @throws MapError on failure.
void saveMapPng(const TerrainMap& map, const std::string& path);

/// @brief RGB picture of the terrain (0xRRGGBB a cell): hill-shaded desert
/// off-street, grey streets, dark obstacles, start green and goal red.
Grid<std::uint32_t> renderMap(const TerrainMap& map);

/// @brief Saves an RGB picture (0xRRGGBB a cell) as PNG, scaled by an integer factor.
/// @throws MapError on failure.
void savePicturePng(const Grid<std::uint32_t>& rgb, const std::string& path, int scale = 1);

}  // namespace escort
