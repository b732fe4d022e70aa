#pragma once
/// @file map_png.hpp
/// @brief PNG files: the terrain layer (paper encoding, 8-bit grayscale) and RGB pictures.
#include <cstdint>
#include <string>

#include "escort/core/grid.hpp"
#include "escort/core/terrain.hpp"

namespace escort::app {

/// @brief Loads an 8-bit single-channel PNG (paper encoding); start and goal by findEndpoints().
/// @throws MapError naming the file and the problem: missing, unreadable, not 8-bit
/// single-channel, smaller than kMinMapSize, or with no traversable cell on a short edge.
TerrainMap loadMapPng(const std::string& path);

/// @brief Saves the terrain layer as an 8-bit grayscale PNG. @throws MapError on failure.
void saveMapPng(const TerrainMap& map, const std::string& path);

/// @brief Saves an RGB picture (0xRRGGBB a cell, core/render.hpp) as PNG, scaled by an integer
/// factor. @throws MapError on failure.
void savePicturePng(const Grid<std::uint32_t>& rgb, const std::string& path, int scale = 1);

}  // namespace escort::app
