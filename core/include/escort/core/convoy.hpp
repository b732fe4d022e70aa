#pragma once
/// @file convoy.hpp
/// @brief The convoy's brain (paper III.D, IV.C): it senses within r_convoy, fuses its own and the
/// scouts' reports into its BeliefMap, repairs its D* Lite plan and follows it at v_convoy.
#include <memory>
#include <optional>
#include <vector>

#include "escort/core/belief_map.hpp"
#include "escort/core/dstar_lite.hpp"
#include "escort/core/mission_params.hpp"
#include "escort/core/terrain.hpp"
#include "escort/core/visibility.hpp"

namespace escort {

/// @brief One scout's reports of a tick (its map patch and sightings).
struct ScoutReport {
  int scout_id = 0;
  long tick = 0;
  MapPatch patch;
  std::vector<IntruderSighting> sightings;
};

/// @brief What the convoy receives at tick k.
struct ConvoyInputs {
  long tick = 0;
  const Grid<std::uint8_t>* terrain = nullptr;            ///< true terrain, its sensors' source
  const std::vector<IntruderState>* intruders = nullptr;  ///< true intruder states at tick k
  std::vector<ScoutReport> reports;                       ///< the scouts' reports of tick k-1
  std::optional<CostWeights> weights;                     ///< new planner weights, if changed
};

/// @brief What the convoy publishes for tick k.
struct ConvoyOutputs {
  RobotState state;
  PlanResult plan;  ///< the repaired plan's first steps and whole cost, from the cell before the move
  std::size_t changed_cells = 0;
  bool arrived = false;
};

/// @brief The convoy.
class ConvoyBrain {
 public:
  ConvoyBrain(const TerrainMap& map_shape, const MissionParams& params);

  /// @brief Fuses, replans and moves one tick.
  ConvoyOutputs step(const ConvoyInputs& in);

  /// @brief The whole plan of the last step (walked on demand: publishing and pictures need it,
  /// moving does not).
  PlanResult fullPlan() const { return planner_->currentPlan(); }

  const Pose& pose() const { return pose_; }
  const BeliefMap& belief() const { return belief_; }
  Cell goal() const { return goal_; }

  /// @brief Time spent in each part of the last step (microseconds), for the benchmarks.
  struct Timing {
    double sensing_us = 0, fusion_us = 0, danger_us = 0, planning_us = 0;
  };
  const Timing& timing() const { return timing_; }
  /// @brief Bytes per cell held for planning: belief layers, cost grid, D* Lite (heap included).
  double plannerBytesPerCell() const {
    return BeliefMap::kBytesPerCell + CostGrid::kBytesPerCell + planner_->bytesPerCell();
  }

 private:
  std::vector<Cell> escapeRoute(Cell from) const;

  MissionParams p_;
  Pose pose_;
  Cell goal_;
  BeliefMap belief_;
  FootprintSensor sensor_;
  std::unique_ptr<DStarLite> planner_;
  Timing timing_;
  bool arrived_ = false;
};

}  // namespace escort
