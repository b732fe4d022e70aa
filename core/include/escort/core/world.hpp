#pragma once
/// @file world.hpp
/// @brief The world authority: the true terrain, the intruders, and the score of the mission
/// (paper V: path length, street deviations, intruder exposure and contacts; plus formation
/// quality). Exposure is the number of ticks a robot is seen by at least one intruder; a contact
/// is one sighting episode: an (intruder, robot) pair seen at a tick and not at the tick before.
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "escort/core/hash.hpp"
#include "escort/core/intruder.hpp"
#include "escort/core/mission_params.hpp"
#include "escort/core/terrain.hpp"

namespace escort {

/// @brief How long the convoy may stand without a plan before it is declared lost, ticks.
inline constexpr long kConvoyLostTicks = 100;

/// @brief How a mission ended. STALLED: a lockstep world got no team sample for mission.stall_timeout.
enum class Outcome { RUNNING, GOAL_REACHED, TIMEOUT, CONVOY_LOST, STALLED };
/// @brief "running", "goal_reached", "timeout", "convoy_lost", "stalled".
const char* toString(Outcome o);

/// @brief Formation quality over the ticks scored.
struct FormationStats {
  double radial_error_mean = 0;           ///< mean |distance to convoy - d_safety| over scouts and ticks, cells
  double radial_error_max = 0;            ///< cells
  double spacing_error_mean = 0;          ///< mean |gap - 2 pi / N| / (2 pi / N) over gaps and ticks
  double largest_uncovered_arc_mean = 0;  ///< mean over ticks of the largest angular gap, radians
  double largest_uncovered_arc_max = 0;   ///< radians
  long ticks = 0;                         ///< ticks with at least one scout
};

/// @brief Everything the report says.
struct MissionMetrics {
  Outcome outcome = Outcome::RUNNING;
  long ticks = 0;                 ///< ticks run (to the goal when reached)
  double convoy_path_length = 0;  ///< cells
  long street_deviations = 0;     ///< street -> off-street transitions of the convoy
  long convoy_exposure = 0;       ///< ticks
  long convoy_contacts = 0;
  long scout_exposure = 0;  ///< ticks, summed over scouts
  long scout_contacts = 0;
  std::map<int, long> scout_exposure_per_scout;
  std::map<int, long> scout_contacts_per_scout;
  FormationStats formation;
  std::uint64_t trajectory_digest = kFnv1aBasis;  ///< FNV-1a of the convoy's positions (1e-6)
  std::vector<RobotState> final_states;           ///< the robots at the last tick scored, convoy first
};

/// @brief The world: terrain, intruders, clock, score.
class World {
 public:
  World(TerrainMap map, const MissionParams& params);

  const TerrainMap& map() const { return map_; }
  const std::vector<IntruderState>& intruders() const { return intruders_; }

  /// @brief Scores tick @p tick with the robots' poses at that tick (convoy first, then scouts).
  void score(long tick, const RobotState& convoy, const std::vector<RobotState>& scouts);
  /// @brief Steps every intruder once, pursuing the robots at their current poses.
  void stepIntruders(const RobotState& convoy, const std::vector<RobotState>& scouts);
  /// @brief Decides, after score(), whether the mission ends at tick @p tick: goal_reached when
  /// the convoy is within goal_tolerance of the goal, convoy_lost after kConvoyLostTicks ticks
  /// standing STOPPED short of it, timeout at max_ticks. Returns the outcome (RUNNING to go on).
  Outcome judge(long tick, const RobotState& convoy);
  /// @brief Ends the mission with @p o at @p ticks.
  void finish(Outcome o, long ticks);

  const MissionMetrics& metrics() const { return metrics_; }
  double distanceToGoal(const Pose& convoy) const;

 private:
  // The parts of score(), paper V's measures and the formation's.
  void scoreConvoyPath(const Pose& convoy);  // path length, street deviations, trajectory digest
  void scoreSightings(const RobotState& convoy, const std::vector<RobotState>& scouts);  // exposure, contacts
  void scoreFormation(const Pose& convoy, const std::vector<RobotState>& scouts);

  TerrainMap map_;
  MissionParams p_;
  std::vector<IntruderBrain> brains_;
  std::vector<IntruderState> intruders_;
  MissionMetrics metrics_;
  std::set<std::pair<int, int>> seen_last_;  // (intruder, robot) pairs seen at the previous tick
  bool have_last_pose_ = false;
  long stopped_ticks_ = 0;
  Pose last_convoy_;
  double radial_sum_ = 0, spacing_sum_ = 0, arc_sum_ = 0;
  long radial_n_ = 0, spacing_n_ = 0;
};

}  // namespace escort
