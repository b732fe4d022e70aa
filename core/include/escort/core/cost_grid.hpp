#pragma once
/// @file cost_grid.hpp
/// @brief The convoy planner's cost of a step (paper section IV.C), in fixed point.
///
/// For a move from cell u to its 8-neighbour v, with step length L (1 straight, sqrt 2 diagonal):
///
///     c(u, v) = infinity                                                    if v is blocked
///     c(u, v) = max(1, llround(1000 * L * a(v)) + llround(1000 * w_g * |H(v) - H(u)|))   otherwise
///     a(v)    = w_d + w_t * T(v) + w_dt * D(v)
///
/// - w_d, w_g, w_dt, w_t: weights.distance, .gradient, .distance_transform, .traversability;
/// - T(v) traversability: 0 street, 1 off-street;
/// - D(v) intruder danger in [0, 1], quantised to 1/255 steps, by planner.danger_model:
///   - bounded (default): max(0, 1 - dt(v) / R), dt the Euclidean distance transform of the known
///     intruders (remembered planner.intruder_memory ticks) and R planner.danger_radius, on every
///     cell, sensed or not (optimistic unknown ground);
///   - paper (section III.A.2, Fig. 12 c-d): (255 - dt8(v)) / 255 on sensed cells, dt8 = min(255,
///     round(dt)) the 8-bit distance transform of the intruders in view (sighted at the latest
///     reports' tick, no memory): the darker the transform, the dearer the cell, 2x the distance
///     term at an intruder with w_dt = 1, nothing from 254.5 cells away on; 0 on unsensed cells
///     (optimistic), 1 (pessimistic);
/// - H height in levels 0..127 (the paper's 7 bits of height); the gradient term |H(v) - H(u)| is the
///   slope times the step length, and is 0 when u or v is unknown (unknown ground is flat);
/// - blocked: a known obstacle, or within convoy.size cells (Euclidean) of one (inflation).
///
/// Costs are integers (cost units, 1000 per cell of distance at w_d = 1), so that D* Lite and
/// Dijkstra agree exactly: no floating-point ties. The two terms are rounded apart so that the cell
/// term can be cached per cell (straight and diagonal) and the gradient term read from a table. The heuristic is the
/// octile distance with the smallest straight and diagonal step costs, llround(1000 w_d) and llround(1414.2 w_d), which
/// is consistent because every step costs at least that.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "escort/core/grid.hpp"

namespace escort {

/// @brief Planner weights (paper IV.C); changeable mid-mission.
struct CostWeights {
  double distance = 1;            ///< w_d
  double gradient = 0;            ///< w_g
  double distance_transform = 1;  ///< w_dt
  double traversability = 0;      ///< w_t
  friend bool operator==(const CostWeights&, const CostWeights&) = default;
};

/// @brief Path cost in cost units (1000 per cell of distance at w_d = 1).
using Cost = std::int64_t;
/// @brief The cost of an impassable step, and of "no path".
inline constexpr Cost kInfiniteCost = std::numeric_limits<Cost>::max() / 4;

/// @brief What the planner knows of one cell: 3 bytes.
struct CellCost {
  bool blocked = false;     ///< obstacle or inflated obstacle
  bool off_street = false;  ///< T(v) = 1
  bool known = false;       ///< height is known (else unknown ground is flat)
  std::uint8_t danger = 0;  ///< D(v) * 255
  std::uint8_t height = 0;  ///< H(v), 0..127
  friend bool operator==(const CellCost&, const CellCost&) = default;
};

/// @brief A cell whose CellCost changed, with what a step into it depended on before (blocked,
/// off-street, danger): D* Lite then knows the old cost of each edge into the cell (Koenig &
/// Likhachev's c_old) and repairs only what it must. Without the gradient term that is all a step's
/// cost depends on; with it, D* Lite repairs around the cell in full.
struct CellChange {
  std::uint32_t cell = 0;
  bool was_blocked = false;
  bool was_off_street = false;
  std::uint8_t was_danger = 0;
};

/// @brief The grid of CellCost and the weights: the only input of D* Lite, A* and Dijkstra.
class CostGrid {
 public:
  CostGrid() = default;
  CostGrid(int width, int height, CostWeights weights = {});

  int width() const { return flags_.width(); }
  int height() const { return flags_.height(); }
  std::size_t size() const { return flags_.size(); }
  const Grid<std::uint8_t>& flags() const { return flags_; }

  /// @brief Sets a cell; returns true when anything changed.
  bool set(std::size_t i, const CellCost& c);
  CellCost get(std::size_t i) const;
  /// @brief Sets only D(v) of a cell; returns true when it changed.
  bool setDanger(std::size_t i, std::uint8_t danger) {
    if (danger_.at(i) == danger) return false;
    danger_.at(i) = danger;
    cacheCell(i);
    return true;
  }
  bool blocked(std::size_t i) const { return flags_.at(i) & kBlocked; }

  const CostWeights& weights() const { return weights_; }
  /// @brief Changes the weights: every edge cost may change.
  void setWeights(const CostWeights& w);

  /// @brief c(u, v) for v = u's neighbour number k (kNeighbourDx/Dy), kInfiniteCost if v is blocked
  /// or outside the map.
  Cost edge(Cell u, int k) const {
    const int vx = u.x + kNeighbourDx[k], vy = u.y + kNeighbourDy[k];
    if (!flags_.inside(vx, vy)) return kInfiniteCost;
    return edgeTo(flags_.index(u), flags_.index(vx, vy), k >= 4);
  }
  /// @brief c(u, v) for neighbouring indices u, v; @p diagonal says whether L = sqrt 2.
  Cost edgeTo(std::size_t u, std::size_t v, bool diagonal) const {
    const std::uint8_t fv = flags_.at(v);
    if (fv & kBlocked) return kInfiniteCost;
    Cost c = diagonal ? cell_diag_[v] : cell_straight_[v];
    if (has_gradient_ && (fv & kKnown) && (flags_.at(u) & kKnown))
      c += gradient_table_[std::abs(static_cast<int>(height_.at(v)) - static_cast<int>(height_.at(u)))];
    return c < 1 ? 1 : c;
  }
  /// @brief c(u, v) as it was before the change @p v of the cell entered. Exact when the gradient
  /// term is off (hasGradient() false): then a step's cost depends on the cell it enters only.
  Cost edgeBefore(const CellChange& v, bool diagonal) const {
    if (v.was_blocked) return kInfiniteCost;
    const Cost c = term_table_[diagonal][v.was_off_street][v.was_danger];
    return c < 1 ? 1 : c;
  }
  /// @brief A CellChange of cell @p i as it is now (call it before changing the cell).
  CellChange changeOf(std::size_t i) const {
    const std::uint8_t f = flags_.at(i);
    return {static_cast<std::uint32_t>(i), static_cast<bool>(f & kBlocked), static_cast<bool>(f & kOffStreet),
            danger_.at(i)};
  }
  /// @brief True when w_g != 0: a step's cost then also depends on the cell it leaves.
  bool hasGradient() const { return has_gradient_; }
  /// @brief Consistent octile heuristic between two cells (see the file comment).
  Cost heuristic(Cell a, Cell b) const {
    const Cost dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
    const Cost lo = std::min(dx, dy), hi = std::max(dx, dy);
    return h_diag_ * lo + h_straight_ * (hi - lo);
  }
  Cell cellOf(std::size_t i) const { return flags_.cellOf(i); }
  std::size_t index(Cell c) const { return flags_.index(c); }
  bool inside(Cell c) const { return flags_.inside(c); }

  /// @brief Bytes held per cell.
  static constexpr std::size_t kBytesPerCell = 3 + 2 * sizeof(std::int32_t);

 private:
  void cacheCell(std::size_t i);
  Cost cellTerm(bool off_street, std::uint8_t danger, bool diagonal) const;  // llround(1000 L a(v))
  static constexpr std::uint8_t kBlocked = 1, kOffStreet = 2, kKnown = 4;
  Grid<std::uint8_t> flags_, danger_, height_;
  std::vector<std::int32_t> cell_straight_, cell_diag_;  // llround(1000 L a(v))
  std::array<Cost, 128> gradient_table_{};               // llround(1000 w_g dH)
  // cellTerm() of every (diagonal, off_street, danger): a CellCost has only 2 x 256 cell terms.
  std::array<std::array<std::array<std::int32_t, 256>, 2>, 2> term_table_{};
  bool has_gradient_ = false;
  CostWeights weights_;
  Cost h_straight_ = 1000, h_diag_ = 1414;
};

}  // namespace escort
