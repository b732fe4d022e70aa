#pragma once
/// @file belief_map.hpp
/// @brief The convoy's memory (paper IV.C, Fig. 12 b-d): the terrain the team has sensed, the
/// intruders it has sighted, and the CostGrid the planner reads, kept up to date by region.
///
/// - Terrain layer + known mask, filled from map patches (the convoy's own sensing and the scouts').
///   Unknown cells are optimistic (flat intruder-free street, the paper's choice) or pessimistic
///   (off-street at full danger) by planner.unknown.
/// - Known intruders with the tick each was last seen; forgotten planner.intruder_memory ticks later.
/// - Danger layer, by planner.danger_model (cost_grid.hpp has both formulas):
///   - bounded (default): D = max(0, 1 - dt / R) from the exact Euclidean distance transform (OpenCV)
///     of the known intruder positions, R = planner.danger_radius. A moving intruder changes only the
///     discs of radius R around where it was and where it is, so only those windows are recomputed;
///     it is redrawn once it has moved planner.danger_hysteresis cells. It spreads into unsensed
///     ground too.
///   - paper (section III.A.2, Fig. 12 c-d): the 8-bit distance transform of the intruders in view
///     only (sighted at the latest reports' tick or later: no memory), D = (255 - dt8) / 255,
///     on sensed cells only; unsensed cells are as planner.unknown says. Every cell within 255
///     cells of an intruder may change when one moves.
/// - Obstacles inflated by convoy.size (Euclidean), with a per-cell count of obstacles in range so
///   that any change of a cell can be undone exactly.
///
/// Every cell whose CellCost changed is collected once; takeChanges() hands them to D* Lite.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "escort/core/cost_grid.hpp"
#include "escort/core/grid.hpp"

namespace escort {

/// @brief How unknown cells are costed (planner.unknown).
enum class UnknownPolicy { OPTIMISTIC, PESSIMISTIC };

/// @brief Which intruder danger the planner uses (planner.danger_model; cost_grid.hpp).
enum class DangerModel { BOUNDED, PAPER };

/// @brief A sighted intruder (cells).
struct IntruderSighting {
  int id = 0;
  double x = 0;
  double y = 0;
};

/// @brief The parameters of a belief map.
struct BeliefParams {
  UnknownPolicy unknown = UnknownPolicy::OPTIMISTIC;
  double danger_radius = 30;                        ///< R, cells
  int inflation = 2;                                ///< convoy.size, cells
  long intruder_memory = 60;                        ///< ticks
  int danger_hysteresis = 2;                        ///< cells an intruder moves before the danger layer follows it
  DangerModel danger_model = DangerModel::BOUNDED;  ///< bounded: the fields above; paper: none of them
  CostWeights weights;
};

/// @brief The convoy's fused belief of the world.
class BeliefMap {
 public:
  BeliefMap(int width, int height, const BeliefParams& params);

  int width() const { return terrain_.width(); }
  int height() const { return terrain_.height(); }

  /// @brief Writes sensed cells (row-major indices and their terrain values). Returns false and
  /// writes nothing when an index is out of the map or the two lists differ in length.
  bool applyPatch(const std::vector<std::uint32_t>& cells, const std::vector<std::uint8_t>& values);
  /// @brief Records sightings made at @p tick (latest position of each intruder id).
  void applySightings(long tick, const std::vector<IntruderSighting>& sightings);
  /// @brief Forgets intruders not seen since tick - intruder_memory, then brings the danger layer
  /// up to date. Call once a tick, after the patches and sightings.
  void update(long tick);

  /// @brief The planner's costs.
  const CostGrid& costs() const { return costs_; }
  /// @brief Changes the weights (mid-mission changes are allowed).
  void setWeights(const CostWeights& w) { costs_.setWeights(w); }
  /// @brief The cells whose CellCost changed since the last call, each once, with what a step into
  /// each depended on before the first of those changes.
  std::vector<CellChange> takeChanges();

  bool known(std::size_t i) const { return known_.at(i); }
  std::uint8_t terrain(std::size_t i) const { return terrain_.at(i); }
  const Grid<std::uint8_t>& terrainLayer() const { return terrain_; }
  const Grid<std::uint8_t>& knownMask() const { return known_; }
  /// @brief Danger of a cell in [0, 1] (the 1/255-quantised value of the layer; the planner reads
  /// it on sensed cells, and on unsensed ones too under the bounded model with optimistic unknowns).
  double danger(std::size_t i) const { return danger_.at(i) / 255.0; }
  /// @brief The danger layer, 255 * D a cell, before the paper model's mask of sensed cells.
  const Grid<std::uint8_t>& dangerLayer() const { return danger_; }
  /// @brief The cells of the intruders in view at @p tick: sighted at tick - 1 (the scouts' reports
  /// of the tick before, the lockstep latency) or later. What the paper model draws.
  std::vector<Cell> intrudersInView(long tick) const;
  bool inflated(std::size_t i) const { return obstacles_near_.at(i) > 0; }
  /// @brief Known intruders: id -> (cell, tick last seen).
  struct Known {
    Cell cell;
    long last_seen;
  };
  const std::map<int, Known>& knownIntruders() const { return intruders_; }
  std::size_t knownCount() const { return known_count_; }
  /// @brief Bytes per cell of the belief's own layers (terrain, known, obstacle count, danger, dirty).
  static constexpr std::size_t kBytesPerCell = 1 + 1 + 2 + 1 + 1;

 private:
  void refreshCell(std::size_t i);
  void refreshDanger(std::size_t i);  // refreshCell() when only danger_ changed
  // Applies @p set (a CostGrid setter returning whether the cell changed) and records the first
  // change of the cell since takeChanges(), with the cell as it was.
  template <typename Set>
  void recordChange(std::size_t i, Set&& set) {
    if (dirty_.at(i)) {  // already a change of this tick: its first "before" stands
      set();
      return;
    }
    const CellChange before = costs_.changeOf(i);
    if (set()) {
      dirty_.at(i) = 1;
      changes_.push_back(before);
    }
  }
  void addObstacle(Cell c, int delta);
  void recomputeDanger(int x0, int y0, int x1, int y1);
  void updatePaper(long tick);  // update() under the paper model
  void recomputePaperDanger(const std::vector<Cell>& before);

  BeliefParams params_;
  Grid<std::uint8_t> terrain_, known_;
  Grid<std::uint16_t> obstacles_near_;
  Grid<std::uint8_t> danger_;
  Grid<std::uint8_t> dirty_;
  std::vector<CellChange> changes_;
  std::map<int, Known> intruders_;
  std::map<int, Cell> drawn_;                // intruder cells the danger layer currently shows
  std::vector<Cell> disc_;                   // offsets within the inflation radius
  std::vector<std::uint8_t> danger_levels_;  // danger level of each squared distance below R^2
  std::vector<Cell> paper_drawn_;            // the paper model's sources, sorted (x, y)
  CostGrid costs_;
  std::size_t known_count_ = 0;
};

/// @brief Parses planner.unknown. @throws ConfigError on another value.
UnknownPolicy unknownPolicyFrom(const std::string& s);
/// @brief Parses planner.danger_model. @throws ConfigError on another value.
DangerModel dangerModelFrom(const std::string& s);

}  // namespace escort
