#pragma once
/// @file mission.hpp
/// @brief MissionRunner: a whole mission in one process, in the lockstep order of DESIGN.md, with
/// the same step functions the DDS processes call. Per tick k:
///  1. the world holds the intruders' true states at tick k and the roster of live robots;
///  2. every scout in the roster steps with the poses of tick k-1 (its sensing, behaviour and
///     control) and reports its pose, map patch and sightings for tick k;
///  3. the convoy fuses the scouts' reports of tick k-1, repairs its plan and moves;
///  4. the world scores tick k with the poses of tick k, then steps the intruders to tick k+1.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "escort/core/config.hpp"
#include "escort/core/convoy.hpp"
#include "escort/core/scout.hpp"
#include "escort/core/world.hpp"

namespace escort {

/// @brief What progress() sees after each tick.
struct TickInfo {
  long tick = 0;
  double distance_to_goal = 0;  ///< cells
  long convoy_contacts = 0;
  long scout_contacts = 0;
  PlanStatus plan = PlanStatus::OK;
  int scouts_alive = 0;
};

/// @brief Time spent per part of a tick, summed over the mission (seconds).
struct TickBreakdown {
  double scouts_s = 0;    ///< scout sensing, behaviours and control
  double sensing_s = 0;   ///< the convoy's own sensing
  double fusion_s = 0;    ///< applying patches and sightings
  double danger_s = 0;    ///< intruder forgetting and the distance transform
  double planning_s = 0;  ///< D* Lite repair and path extraction
  double world_s = 0;     ///< scoring and the intruders' step
};

/// @brief A mission in one process.
class MissionRunner {
 public:
  /// @brief Builds the mission of @p config on @p map, or on a generated map when empty.
  explicit MissionRunner(const Config& config, std::optional<TerrainMap> map = std::nullopt);

  /// @brief Runs one tick; false once the mission has ended.
  bool step();
  /// @brief Runs to the end, calling @p progress after every tick.
  const MissionMetrics& run(const std::function<void(const TickInfo&)>& progress = {});

  /// @brief Removes scout @p id from the roster from the next tick on (a failure).
  void killScout(int id);
  /// @brief Sets new planner weights, handed to the convoy at the next tick.
  void setWeights(const CostWeights& w) { pending_weights_ = w; }

  long tick() const { return tick_; }
  bool finished() const { return world_.metrics().outcome != Outcome::RUNNING; }
  const Config& config() const { return config_; }
  const MissionParams& params() const { return params_; }
  const World& world() const { return world_; }
  const ConvoyBrain& convoy() const { return convoy_; }
  const RobotState& convoyState() const { return convoy_state_; }
  /// @brief The live scouts' states at the last tick.
  std::vector<RobotState> scoutStates() const;
  const std::vector<Pose>& convoyTrajectory() const { return trajectory_; }
  /// @brief The convoy's whole plan of the last tick.
  PlanResult lastPlan() const { return convoy_.fullPlan(); }
  const TickBreakdown& breakdown() const { return breakdown_; }
  /// @brief Cells whose planning cost changed in the last tick (what D* Lite repaired).
  std::size_t changedCells() const { return changed_cells_; }
  const std::map<int, ScoutBrain>& scouts() const { return scouts_; }

 private:
  Config config_;
  MissionParams params_;
  World world_;
  ConvoyBrain convoy_;
  std::map<int, ScoutBrain> scouts_;       // the live ones
  std::map<int, RobotState> scout_state_;  // at the last tick
  RobotState convoy_state_;
  std::vector<ScoutReport> reports_prev_;
  std::optional<CostWeights> pending_weights_;
  std::vector<Pose> trajectory_;
  PlanResult last_plan_;
  TickBreakdown breakdown_;
  std::size_t changed_cells_ = 0;
  long tick_ = 0;
};

}  // namespace escort
