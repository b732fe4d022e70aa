#pragma once
/// @file spy_robots.hpp
/// @brief `escort-spy robots`: one row per robot (role, id, behaviour, position, ALIVE / STALE /
/// DEAD with the cause, last-seen age, lag in ticks behind the world, samples lost).
#include <chrono>
#include <string>

#include "spy_command.hpp"

namespace escort::tools::spy {

/// @brief What the monitor knows of one robot's health.
struct RobotHealth {
  bool participant_removed = false;  ///< REMOVED_PARTICIPANT: the process deleted it (clean exit)
  bool participant_dropped = false;  ///< DROPPED_PARTICIPANT: its lease expired
  bool liveliness_lost = false;      ///< its pose writer's MANUAL_BY_TOPIC lease expired
  bool deadline_missed = false;      ///< no pose within the DEADLINE period
  double silent_s = 0;               ///< seconds since its last sample
  char process_state = 0;            ///< /proc state of its pid on this host ('T' stopped), 0 if unknown
  bool process_gone = false;         ///< its pid on this host no longer exists (or is a zombie)
};

/// @brief The state ("ALIVE", "STALE", "DEAD") and its cause ("" when alive), for a robot last seen
/// @p h.silent_s ago; STALE after @p stale_s of silence without a death.
std::pair<std::string, std::string> classifyRobot(const RobotHealth& h, double stale_s);

/// @brief `robots [--interval S] [--seconds S] [--stale S] [--json]`.
Run setupRobots(CLI::App& cmd);

}  // namespace escort::tools::spy
