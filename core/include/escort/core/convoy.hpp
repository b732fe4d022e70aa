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

  /// @brief Fuses, replans and moves one tick. Calls prepare(@p in) first unless it was called for
  /// this tick; then fuses what @p in brings besides (its own sightings of the intruders, and
  /// reports or weights that came after prepare()), replans if that changed the belief, and moves.
  ConvoyOutputs step(const ConvoyInputs& in);

  /// @brief The part of tick @p in.tick that needs no intruder state: the convoy's own terrain
  /// sensing, the scouts' reports (@p in.reports) and new weights, the danger layer, the repaired
  /// plan. A distributed convoy calls it as soon as it holds the scouts' reports of tick k-1, while
  /// the world is still stepping to tick k, and step() only adds its own intruder sightings: the
  /// heaviest part of its tick no longer waits for the clock. @p in.intruders is not read.
  /// step() does the same when it was not called: both orders give the same result.
  void prepare(const ConvoyInputs& in);
  /// @brief The tick prepare() was last called for and step() has not finished yet, if any.
  std::optional<long> preparedTick() const { return prepared_; }

  /// @brief The whole plan of the last step (walked on demand: publishing and pictures need it,
  /// moving does not).
  PlanResult fullPlan() const { return planner_->currentPlan(); }

  const Pose& pose() const { return pose_; }
  /// @brief Puts the convoy at @p pose: a restarted convoy process resumes where the world saw it.
  void resumeAt(const Pose& pose) { pose_ = pose; }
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
  // True when moving from the pose (in @p from) straight to the centre of its diagonal neighbour
  // @p to would cross a blocked cell.
  bool cutsBlockedCorner(Cell from, Cell to) const;
  std::vector<Cell> escapeRoute(Cell from) const;
  /// @brief Fuses the reports and weights of @p in.
  void fuse(const ConvoyInputs& in);
  /// @brief belief_.update(tick) and the plan repaired from its changes.
  void replan(long tick);

  MissionParams p_;
  Pose pose_;
  Cell goal_;
  BeliefMap belief_;
  FootprintSensor sensor_;
  std::unique_ptr<IncrementalPlanner> planner_;  ///< D* Lite, or A* from scratch under the paper's danger model
  Timing timing_;
  std::optional<long> prepared_;   ///< the tick prepare() ran for, until step() finishes it
  PlanResult plan_;                ///< the plan of the last replan()
  std::size_t changed_cells_ = 0;  ///< cells whose cost changed since the last step()
  bool arrived_ = false;
};

}  // namespace escort
