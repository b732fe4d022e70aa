#pragma once
/// @file convoy_app.hpp
/// @brief escort-convoy: the convoy as a DDS process (the Fast DDS examples' XxxApp shape). It fuses
/// its own and the scouts' reports, repairs its D* Lite plan and follows it (core's ConvoyBrain),
/// and relays the team's poses of every tick to the world.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "belief_share.hpp"
#include "escort/core/convoy.hpp"
#include "escort/core/mission_params.hpp"
#include "escort/core/terrain.hpp"
#include "escort/msg/escort.h"
#include "report_inbox.hpp"
#include "robot_link.hpp"
#include "team_listener.hpp"

namespace escort::robots {

/// @brief Options of escort-convoy beyond the mission's parameters.
struct ConvoyOptions {
  int domain = 0;
  double wait_s = 30;           ///< seconds to wait for the world
  double report_wait_s = 5;     ///< seconds to wait for a scout's reports of a tick
  double clock_timeout_s = 10;  ///< mission.clock_timeout: seconds without a clock before giving up
};

/// @brief The convoy's process. Tick k follows DESIGN.md's lockstep: the convoy acts on tick k once
/// it holds the clock of k and the reports of k-1 of every scout the clock names, then relays to the
/// world (escort/team) its pose of tick k with those of the roster's scouts, once their reports of
/// tick k came (or their liveliness was lost). Both happen in the thread that brought the last
/// sample needed (the clock's, a report's or a death's), so that no thread hand-off sits on the
/// tick's critical path; the main thread only gives up on samples that never come (report_wait_s).
class ConvoyApp {
 public:
  /// @brief Joins the domain and creates the convoy's readers and writers. @throws Error when DDS
  /// fails.
  /// The mission is the world's: @p own is the convoy's own configuration, @p origins its explicit
  /// keys (RobotLink::join).
  ConvoyApp(const Config& own, app::ConfigOrigins origins, ConvoyOptions options);
  /// @brief Stops the handlers, then leaves the domain.
  ~ConvoyApp();
  ConvoyApp(const ConvoyApp&) = delete;
  ConvoyApp& operator=(const ConvoyApp&) = delete;

  /// @brief Runs the convoy until the mission finishes, a stop signal or stop(). Returns the exit
  /// code (kExitFailure when the world was lost or stopped ticking, or when the last clock put the
  /// convoy short of the goal). @throws Error when DDS fails.
  int run();
  /// @brief Asks run() to return (from any thread, not from a signal handler).
  void stop();

 private:
  /// @brief The team poses of a tick, waiting to be relayed.
  struct TeamTick {
    std::uint64_t tick;
    std::vector<int> scouts;  // the roster's scouts of that tick
    bool lockstep;
    std::chrono::steady_clock::time_point since;
  };

  void start();
  /// @brief Restart: the belief from the world's record of it (BeliefShare::restore), fused at the
  /// first tick acted on.
  void restoreBelief();
  /// @brief At the first tick acted on, @p in gets the restored belief and, in a running mission
  /// (a restarted convoy), the brain the pose the world has of the convoy in @p clock.
  void resumeTeamState(const msg::Clock& clock, ConvoyInputs& in);
  void openDeliveries();
  void mainLoop();
  /// @brief The clock handler (RobotLink::onClock); true once the mission finished.
  bool onClock(const msg::Clock& clock);
  void onReports(std::vector<msg::Report>& got);
  /// @brief Acts on the pending clock if its reports are here (all of them unless @p give_up).
  void act(bool give_up);
  /// @brief True when the reports of tick k-1 the lockstep clock @p clock names are all here.
  bool reportsReady(const msg::Clock& clock) const;
  /// @brief The roster's scouts of @p clock, to relay; updates last_roster_ and dead_.
  TeamTick rosterOf(const msg::Clock& clock);
  /// @brief Relays the team poses of relay_ once they are here (whatever came with @p give_up).
  void tryRelay(bool give_up);
  /// @brief Lockstep, the team poses of @p k relayed: fuses the reports of @p scouts at @p k and
  /// repairs the plan for tick k+1 while the world steps (ConvoyBrain::prepare).
  void prepare(std::uint64_t k, const std::vector<int>& scouts);
  /// @brief The operator's weights (escort/params) of the newest revision, if it is new; echoed.
  std::optional<CostWeights> takeWeights(std::uint64_t k);
  /// @brief escort/plan after the step of tick @p k, when due and anyone listens.
  void publishPlan(std::uint64_t k, PlanStatus status);
  bool stopping() const;

  Config own_;                  // the convoy's own configuration; the world's replaces it in start()
  app::ConfigOrigins origins_;  // the keys it was given explicitly
  MissionParams params_;
  ConvoyOptions opt_;
  std::atomic<bool> stop_{false};
  // Teardown runs up from the bottom once ~ConvoyApp has stopped the handlers: the convoy's state,
  // then the link (its participant), then the listener that participant calls.
  TeamListener team_;
  RobotLink link_;
  BeliefShare belief_{link_};
  std::optional<MapPatch> restored_;  // the record's known cells, until the first tick fuses them
  bool resumed_ = false;              // the first tick was acted on
  eprosima::fastdds::dds::DataReader *report_r_ = nullptr, *params_r_ = nullptr;
  eprosima::fastdds::dds::DataWriter *team_w_ = nullptr, *params_w_ = nullptr, *plan_w_ = nullptr;
  TerrainMap map_;
  std::unique_ptr<ConvoyBrain> brain_;
  RobotState state_{};
  ReportInbox inbox_;
  std::map<int, msg::RobotPose> latest_;  // each scout's newest reported pose
  std::set<int> dead_;                    // scouts whose liveliness was lost
  std::set<int> last_roster_;             // the scouts of the last clock acted on
  std::set<int> prepared_with_;           // the scouts whose reports prepare() fused
  std::optional<msg::Clock> pending_;     // the clock the convoy has not acted on yet
  std::chrono::steady_clock::time_point pending_since_;
  std::optional<TeamTick> relay_;  // the team poses not relayed yet
  std::optional<msg::TeamPoses> relayed_;  // the last relay written: a repeated clock of its tick gets it again
  std::uint64_t last_tick_ = msg::HELLO_TICK;
  wire::RevisionGate revisions_;  // escort/params: the last revision taken
  std::chrono::steady_clock::time_point last_plan_time_{};
  PlanStatus last_plan_status_ = PlanStatus::NO_PATH;
  bool finished_ = false;
  bool at_goal_ = false;  // the last clock has the convoy at the goal: the world's goal_reached
};

}  // namespace escort::robots
