#pragma once
/// @file mission_params.hpp
/// @brief Every parameter of the mission as a typed struct, read once from a Config, and the
/// common agent types. Units: cells, ticks, cells/tick, radians.
#include <cstdint>
#include <string>
#include <vector>

#include "escort/core/belief_map.hpp"
#include "escort/core/config.hpp"
#include "escort/core/cost_grid.hpp"

namespace escort {

/// @brief Robot ids: 0 is the convoy, 1..N the scouts.
inline constexpr int kConvoyId = 0;

/// @brief The paper's parameters (section V) and escort's own.
struct MissionParams {
  std::uint64_t seed = 1;
  long max_ticks = 4000;
  int scouts = 8;
  double goal_tolerance = 1.5;
  // Convoy (III.D)
  double v_convoy = 1, r_convoy = 15;
  int convoy_size = 2;
  // Scouts (III.C, IV.B)
  double v_scout = 3, r_scout = 30, r_scout_detect = 90, omega_max = 0.6;
  double mc_enter = 1.6, mc_leave = 1.25, ao_lookahead = 4;
  // Intruders (III.B, IV.A)
  int intruders = 15;
  double r_I = 15, v_I = 0.5, wander_turn = 0.3;
  // Planner (IV.C)
  BeliefParams belief;

  /// @brief d_safety = r_convoy + r_scout: the formation radius (paper IV.B).
  double dSafety() const { return r_convoy + r_scout; }
};

/// @brief Reads every key of @p config.
MissionParams missionParams(const Config& config);

/// @brief A planar pose (cells, radians) with speed and turn rate.
struct Pose {
  double x = 0, y = 0;  ///< cells
  double heading = 0;   ///< radians, 0 = +x, counter-clockwise (towards +y)
  double v = 0;         ///< cells/tick
  double omega = 0;     ///< radians/tick
  friend bool operator==(const Pose&, const Pose&) = default;
};

/// @brief What each robot is doing (paper IV.B.1 for scouts).
enum class Behaviour : std::uint8_t { NONE, CIRCULAR_FORMATION, MOVE_TO_CONVOY, AVOID_OBSTACLE, FOLLOW_PLAN, STOPPED };
/// @brief "CF", "MC", "AO", "follow_plan", "stopped", "none".
const char* toString(Behaviour b);

/// @brief A robot's published state at a tick.
struct RobotState {
  int id = 0;
  Pose pose;
  Behaviour behaviour = Behaviour::NONE;
};

/// @brief An intruder's true state (world's ground truth).
struct IntruderState {
  int id = 0;
  double x = 0, y = 0, heading = 0;
  bool pursuing = false;
  int target = -1;  ///< robot id pursued, -1 when wandering
  friend bool operator==(const IntruderState&, const IntruderState&) = default;
};

/// @brief Cells newly sensed by a robot in one tick (row-major indices and terrain values).
struct MapPatch {
  std::vector<std::uint32_t> cells;
  std::vector<std::uint8_t> values;
};

/// @brief The cell a continuous position lies in.
inline Cell cellAt(double x, double y) { return {static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y))}; }
/// @brief Angle wrapped to (-pi, pi].
double wrapAngle(double a);

}  // namespace escort
