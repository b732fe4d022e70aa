#pragma once
/// @file terrain.hpp
/// @brief The paper's terrain layer (section III.A.1): one byte a cell.
///
/// Encoding, exactly as the paper: 0 = obstacle; 1..127 = off-street terrain, its height;
/// 128..255 = street terrain, its height. Heights of both kinds share one scale, the
/// normalised height h in [0, 1]: off-street v = 1 + round(126 h), street v = 128 + round(127 h).
#include <cstdint>
#include <optional>
#include <string>

#include "escort/core/grid.hpp"

namespace escort {

/// @brief Traversability class of a cell (paper section IV.C, "Traversibility Terrain").
enum class Traversability : std::uint8_t { STREET, OFF_STREET, OBSTACLE };

/// @brief Smallest accepted map edge, cells.
inline constexpr int kMinMapSize = 16;

/// @brief The terrain value reserved for obstacles.
inline constexpr std::uint8_t kObstacle = 0;
/// @brief The first street value; values below it (and above 0) are off-street.
inline constexpr std::uint8_t kStreetBase = 128;

/// @brief Traversability class of an encoded terrain value.
constexpr Traversability traversabilityOf(std::uint8_t v) {
  return v == kObstacle ? Traversability::OBSTACLE
                        : (v >= kStreetBase ? Traversability::STREET : Traversability::OFF_STREET);
}
/// @brief True for a street value (128..255).
constexpr bool isStreet(std::uint8_t v) { return v >= kStreetBase; }
/// @brief True for an obstacle value (0).
constexpr bool isObstacle(std::uint8_t v) { return v == kObstacle; }

/// @brief Normalised height in [0, 1] of an encoded value (0 for an obstacle).
constexpr double heightOf(std::uint8_t v) {
  return v == kObstacle ? 0.0 : (v >= kStreetBase ? (v - 128) / 127.0 : (v - 1) / 126.0);
}
/// @brief Encoded street value of normalised height @p h (clamped to [0, 1]).
std::uint8_t encodeStreet(double h);
/// @brief Encoded off-street value of normalised height @p h (clamped to [0, 1]).
std::uint8_t encodeOffStreet(double h);

/// @brief A terrain map: the encoded layer plus the mission's start and goal cells.
struct TerrainMap {
  Grid<std::uint8_t> cells;  ///< paper encoding, row-major
  Cell start;                ///< convoy start, on one short edge
  Cell goal;                 ///< convoy goal, on the opposite short edge

  int width() const { return cells.width(); }
  int height() const { return cells.height(); }
  std::uint8_t at(Cell c) const { return cells[c]; }
};

/// @brief Shares of each class over the whole map, in [0, 1].
struct TerrainStats {
  double obstacle = 0;
  double street = 0;
  double off_street = 0;
};
/// @brief Counts the share of each traversability class.
TerrainStats terrainStats(const Grid<std::uint8_t>& cells);

/// @brief Terrain gradient at @p c: magnitude of the central difference of normalised height
/// over the 4 neighbours (height units per cell); obstacle neighbours count as the cell's own height.
double gradientAt(const Grid<std::uint8_t>& cells, Cell c);

/// @brief Picks start and goal for a map: on the two short edges (top and bottom rows when the
/// map is taller than wide, else left and right columns), the street cell nearest the edge's
/// middle, else the nearest traversable cell. Empty when an edge has no traversable cell.
std::optional<std::pair<Cell, Cell>> findEndpoints(const Grid<std::uint8_t>& cells);

/// @brief True when a route of 8-connected non-obstacle cells, keeping at least @p clearance
/// cells (Euclidean) from every obstacle, joins @p from and @p to.
bool hasRoute(const Grid<std::uint8_t>& cells, Cell from, Cell to, int clearance);

/// @brief FNV-1a 64-bit digest of the cells, to compare two maps byte for byte.
std::uint64_t digest(const Grid<std::uint8_t>& cells);

}  // namespace escort
