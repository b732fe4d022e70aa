#pragma once
/// @file intruder.hpp
/// @brief Intruders (paper III.B, IV.A): wander; pursue the first robot detected within r_I with
/// line of sight; go back to wandering when it is lost; never faster than v_I; never inside an
/// obstacle. All intruders are identical and act alone, without coordination.
#include <vector>

#include "escort/core/mission_params.hpp"
#include "escort/core/rng.hpp"
#include "escort/core/terrain.hpp"

namespace escort {

/// @brief Which robots an intruder at @p self sees: within r_I (Euclidean, cells) and in line of
/// sight on the true terrain. Sorted by distance, then id.
std::vector<int> robotsSeenBy(const Grid<std::uint8_t>& terrain, const IntruderState& self,
                              const std::vector<RobotState>& robots, double r_I);

/// @brief One intruder's behaviour, stepped once per tick by the world.
class IntruderBrain {
 public:
  /// @brief Intruder @p state.id with its own random stream of @p seed.
  IntruderBrain(IntruderState state, std::uint64_t seed, const MissionParams& params);

  /// @brief Senses @p robots (their poses at this tick), then moves one tick.
  const IntruderState& step(const Grid<std::uint8_t>& terrain, const std::vector<RobotState>& robots);
  const IntruderState& state() const { return state_; }

 private:
  bool moveAlong(const Grid<std::uint8_t>& terrain, double heading, double speed);

  IntruderState state_;
  SplitMix rng_;
  double r_I_, v_I_, wander_turn_;
};

/// @brief Places @p params.intruders intruders on random free cells of @p map, at least
/// d_safety + r_I from the convoy's start; deterministic for a seed.
std::vector<IntruderState> placeIntruders(const TerrainMap& map, const MissionParams& params);

}  // namespace escort
