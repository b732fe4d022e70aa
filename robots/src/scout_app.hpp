#pragma once
/// @file scout_app.hpp
/// @brief escort-scout: one scout as a DDS process (the Fast DDS examples' XxxApp shape). It senses,
/// keeps the formation around the convoy (core's ScoutBrain) and reports map patches and intruder
/// sightings, one report a tick, in the thread that received the tick's clock.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "escort/core/mission_params.hpp"
#include "escort/core/scout.hpp"
#include "escort/core/terrain.hpp"
#include "escort/msg/escort.h"
#include "robot_link.hpp"

namespace escort::robots {

/// @brief Options of escort-scout beyond the mission's parameters.
struct ScoutOptions {
  int id = 1;  ///< scout id, 1..64
  int domain = 0;
  double wait_s = 30;           ///< seconds to wait for the world
  double clock_timeout_s = 10;  ///< mission.clock_timeout: seconds without a clock before giving up
};

/// @brief One scout's process.
class ScoutApp {
 public:
  /// @brief Joins the domain as scout options.id, to fly the world's mission: @p own is the scout's
  /// own configuration, @p origins its explicit keys (RobotLink::join). @throws Error when DDS fails.
  ScoutApp(const Config& own, app::ConfigOrigins origins, ScoutOptions options);
  /// @brief Stops the clock handler, then leaves the domain.
  ~ScoutApp();
  ScoutApp(const ScoutApp&) = delete;
  ScoutApp& operator=(const ScoutApp&) = delete;

  /// @brief Runs the scout until the mission finishes, a stop signal or stop(). Returns the exit
  /// code (kExitFailure when the world was lost). @throws Error when DDS fails.
  int run();
  /// @brief Asks run() to return (from any thread, not from a signal handler).
  void stop();

 private:
  void start();
  void mainLoop();
  /// @brief The clock handler (RobotLink::onClock): one tick. True once the mission finished.
  bool onClock(const msg::Clock& clock);
  /// @brief Not in the roster of @p clock: announces the scout again (placed by the convoy when it
  /// joins a running mission).
  void announce(const msg::Clock& clock);
  bool stopping() const;

  Config own_;                  // the scout's own configuration; the world's replaces it in start()
  app::ConfigOrigins origins_;  // the keys it was given explicitly
  MissionParams params_;
  ScoutOptions opt_;
  std::string me_;  // the program's name in messages: escort-scout-<id>
  std::atomic<bool> stop_{false};
  // Teardown runs up from the bottom once ~ScoutApp has stopped the clock handler: the scout's
  // state, then the link (its participant).
  RobotLink link_;
  TerrainMap map_;
  int team_size_ = 0;  // the scouts the formation is laid out for
  std::unique_ptr<ScoutBrain> brain_;
  RobotState state_{};
  bool joined_ = false, placed_ = false, finished_ = false;
  bool at_goal_ = false;  // the last clock has the convoy at the goal: the world's goal_reached
  std::uint64_t last_tick_ = msg::HELLO_TICK;
};

}  // namespace escort::robots
