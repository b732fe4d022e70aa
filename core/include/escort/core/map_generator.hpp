#pragma once
/// @file map_generator.hpp
/// @brief Seeded terrain like the paper's Fig. 1-2 (section V): a random street network,
/// rectangular buildings, small tree clusters, Perlin-noise heights, start and goal on the
/// opposite short edges, and a guaranteed traversable route between them: the main street, or
/// without it (map.main_street false) the cross streets, which span the map, and the gaps the
/// buildings keep between them; when trees close every way the map is made without its trees.
#include <cstdint>

#include "escort/core/config.hpp"
#include "escort/core/terrain.hpp"

namespace escort {

/// @brief Parameters of the generator; sizes in cells.
struct MapGeneratorParams {
  int width = 250;                 ///< cells, 16..8000
  int height = 1000;               ///< cells, 16..8000
  std::uint64_t seed = 1;          ///< same seed, same bytes
  double street_spacing = 140;     ///< mean distance between parallel streets, cells
  double building_density = 0.12;  ///< target share of the map covered by buildings
  double tree_density = 0.0015;    ///< tree clusters per cell
  int clearance = 2;               ///< the route is guaranteed for a robot of this radius, cells
  double noise_scale = 90;         ///< Perlin feature size, cells
  bool main_street = true;         ///< a street from start to goal (the paper's maps seem to have one)
  bool operator==(const MapGeneratorParams&) const = default;
};

/// @brief Generates a map. Deterministic: equal params give equal bytes on every platform.
/// @throws ConfigError when a size is out of range.
TerrainMap generateMap(const MapGeneratorParams& params);

/// @brief Generator parameters from the map.* keys, mission.seed and convoy.size of @p config.
MapGeneratorParams mapGeneratorParams(const Config& config);

/// @brief Fractal Perlin noise in [0, 1] at (x, y), 4 octaves, for a given permutation seed.
double perlin(double x, double y, std::uint64_t seed);

}  // namespace escort
