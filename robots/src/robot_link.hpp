#pragma once
/// @file robot_link.hpp
/// @brief What every robot process shares: its participant, the terrain it assembles from the
/// world's tiles, the clock it steps on, its report writer (pose, patch and sightings of every tick),
/// its pose writer (hello, liveliness: the latest pose every 250 ms), and the watch on the world (a
/// dead world, or one that stops ticking, makes the robot stop with a clear message). Every sample
/// it takes is validated first (issue 14): a rejected one is counted and logged once per writer.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "escort/app/config_file.hpp"
#include "escort/core/config.hpp"
#include "escort/core/error.hpp"
#include "escort/core/mission_params.hpp"
#include "escort/core/terrain.hpp"
#include "escort/msg/escort.h"
#include "escort/wire/convert.hpp"
#include "escort/wire/dds.hpp"
#include "escort/wire/timing.hpp"
#include "escort/wire/validate.hpp"

namespace escort::robots {

using SteadyTicks = std::chrono::steady_clock::rep;

/// @brief The world went away (its clock writer unmatched for a few seconds, or never came, or no
/// clock came for mission.clock_timeout seconds).
class WorldLost : public Error {
 public:
  using Error::Error;
};

/// @brief Before its hello, the robot's handshake with a peer it needs (the world, or a scout's
/// convoy) has stalled (wire::timing::kHandshakeStall, security on): the robot's main() makes the
/// robot again with a new participant, whose handshakes start afresh.
class Rejoin : public Error {
 public:
  using Error::Error;
};

/// @brief Runs the robot @p make_and_run makes and runs (a fresh one each time) until it ends other
/// than by Rejoin, at most wire::timing::kMaxJoins times; returns its exit code.
/// @throws Rejoin after the last attempt.
int runJoining(const char* me, const std::function<int()>& make_and_run);

/// @brief Writes @p sample on @p writer. @throws Error naming the topic when the write fails (the
/// sample is lost).
void publish(eprosima::fastdds::dds::DataWriter* writer, void* sample);

/// @brief One robot's link to the mission (see the file's brief).
class RobotLink {
 public:
  /// @brief Joins @p domain as robot @p robot_id; waits at most @p wait_s for the world, and at
  /// most @p clock_timeout_s between two clocks once the first came. With @p reports, the robot
  /// writes escort/report (the scouts).
  RobotLink(int domain, int robot_id, double wait_s, bool reports, double clock_timeout_s);
  ~RobotLink();

  wire::Participant& participant() { return *participant_; }
  int id() const { return id_; }

  /// @brief What a robot joins: the mission's configuration (the world's), its parameters, the map.
  struct Mission {
    Config config;
    MissionParams params;
    TerrainMap map;
  };
  /// @brief Joins the world's mission: assembles the terrain from escort/terrain (tiles validated
  /// before they are used; the participant of the first valid tile is the world, whose samples alone
  /// count from then on), adopts the world's configuration from escort/mission (app::adoptMission:
  /// @p own for the process-local keys, a conflict with an explicit key of @p origins throws
  /// ConfigError), and sets limits(). @throws WorldLost when either has not come after wait_s.
  Mission join(const Config& own, const app::ConfigOrigins& origins);
  /// @brief What samples are validated against (after join()).
  const wire::Limits& limits() const { return limits_; }
  /// @brief True when @p writer belongs to the world this robot joined (after join()).
  bool fromWorld(const eprosima::fastrtps::rtps::GUID_t& writer) const {
    return world_ && *world_ == writer.guidPrefix;
  }
  /// @brief Counts a sample of @p topic from @p writer rejected for @p reason, and logs the first
  /// one of each writer and reason (any thread).
  void reject(const char* topic, wire::Reason reason, const eprosima::fastrtps::rtps::GUID_t& writer);
  /// @brief After the last clock: the outcome ("goal_reached", "convoy_lost", ...) in the world's
  /// final escort/status (transient local, written before that clock), if it comes from the world
  /// the robot joined within @p max_s; none when the world was stopped (no final status).
  std::optional<std::string> outcome(double max_s);
  /// @brief Prints the rejection counts, if any (at exit).
  void printRejections();
  /// @brief From now on, every clock sample is handed to @p handler as it arrives, in Fast DDS's
  /// receive thread (the samples already there first, in this thread): acting there saves a thread
  /// hand-off per tick. The handler runs under lock() and must not block; what it throws is rethrown
  /// by waitEvent(); it returns true to wake the waiting thread (the mission finished). Call without
  /// lock(). @throws Error when the clock listener cannot be attached.
  void onClock(std::function<bool(const msg::Clock&)> handler);
  /// @brief No handler runs after this returns (waits for a running one). Call without lock().
  void stopClock();
  /// @brief With lock() held: hands @p error, caught in a Fast DDS thread, to waitEvent(), which
  /// rethrows it; the clock handler is not called again. The first error wins.
  void fail(std::exception_ptr error);
  /// @brief The lock the clock handler runs under: hold it to touch what the handler touches.
  std::unique_lock<std::mutex> lock() { return std::unique_lock<std::mutex>(mutex_); }
  /// @brief With lock() held: waits at most @p seconds, or until a handler asked to wake this thread
  /// or threw, or notify(); rethrows what the handler threw.
  void waitEvent(std::unique_lock<std::mutex>& held, double seconds);
  /// @brief Wakes the thread in waitEvent() (from any thread, without the lock).
  void notify() { event_.notify_all(); }
  /// @brief Waits (at most @p max_s, asserting liveliness) until @p count readers match @p writer,
  /// or @p count writers match @p reader. A robot says hello once the peers of what it writes or
  /// reads every tick are matched (the convoy for a scout's reports; the world for the convoy's team
  /// poses, the scouts for its reports): those topics are volatile, and the world starts a robot's
  /// first tick on its hello. Returns the count matched.
  int waitMatched(eprosima::fastdds::dds::DataWriter* writer, int count, double max_s);
  int waitMatched(eprosima::fastdds::dds::DataReader* reader, int count, double max_s);
  /// @brief With security on: waits (asserting liveliness) while the participant named @p peer is
  /// discovered but not yet authenticated. @throws Rejoin once that has lasted kHandshakeStall.
  void settleHandshake(const std::string& peer);
  /// @throws Rejoin when the handshake with @p peer has stalled (see settleHandshake()).
  void checkHandshake(const std::string& peer) const;
  eprosima::fastdds::dds::DataWriter* reportWriter() { return report_w_; }
  /// @brief Announces the robot (pose with HELLO_TICK); keepAlive() repeats it until the next report.
  void hello(const RobotState& s);
  /// @brief The robot's report of @p tick on escort/report: its pose @p s, the cells it newly sensed
  /// and the intruders it saw (both may be empty). keepAlive() repeats the pose on escort/pose.
  void report(const RobotState& s, std::uint64_t tick, const MapPatch& patch,
              const std::vector<IntruderSighting>& sightings);
  /// @brief The pose keepAlive() repeats on escort/pose (for a robot that writes no reports).
  void setPose(const RobotState& s, std::uint64_t tick);
  /// @brief Rewrites the latest pose (hello or tick pose) on escort/pose if the last write is 250 ms
  /// old: the MANUAL_BY_TOPIC liveliness and the DEADLINE of the pose topic, and the robot's pose for
  /// monitors and for a world that starts late. @throws Error when the write or the assertion fails.
  void keepAlive();
  /// @brief Writes this robot's rejection counts on escort/rejections when they changed since the
  /// last write, at most every kKeepAlive (the writer is created on the first rejection). Main
  /// thread only, never under lock(): creating a writer waits for Fast DDS threads that may be
  /// waiting for that lock in a listener.
  void publishRejections();
  /// @brief @throws WorldLost when the world has gone, or sent no valid clock for clock_timeout_s
  /// once a first clock (valid or not) came. Never call it under lock(): it reads the clock reader's
  /// status, whose lock Fast DDS holds while the clock handler runs. @throws Error when that status
  /// cannot be read.
  void checkWorld();

  /// @brief The pose of @p id in a clock (its pose at tick k-1), if any.
  static std::optional<RobotState> poseIn(const msg::Clock& c, int id);
  static bool inRoster(const msg::Clock& c, int id);

 private:
  TerrainMap waitTerrain();
  /// @brief The world's configuration (escort/mission, validated, from the world only).
  Config waitMission();
  /// @brief escort/mission samples after join(): an outsider's are rejected and counted, the
  /// world's are the mission's already.
  void drainMission();
  void drainClock();
  void checkClockTimeout(std::chrono::steady_clock::time_point now) const;
  void deliverClock(msg::Clock& c, const eprosima::fastdds::dds::SampleInfo& info);
  /// @brief Under the lock: OK when @p c may be acted on (valid, from the world the robot joined,
  /// within the tick window); binds the world on the first one.
  wire::Reason checkClock(const msg::Clock& c, const eprosima::fastrtps::rtps::GUID_t& writer);

  class ClockListener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit ClockListener(RobotLink& link) : link_(link) {}
    void on_data_available(eprosima::fastdds::dds::DataReader*) override { link_.drainClock(); }

   private:
    RobotLink& link_;
  };

  int id_;
  std::string me_;  // the program's name in messages
  std::unique_ptr<wire::ReannounceWhileStalled> reannounce_;  // made once participant_ has its endpoints
  double wait_s_, clock_timeout_s_;
  std::uint64_t mission_digest_ = 0;  // of the world's configuration adopted
  wire::Limits limits_;
  wire::Rejections rejections_;
  std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> world_;  // the participant of the first valid clock
  // No clock in the past (the robot skips those anyway); the future bounded by the mission's last tick
  // only: a robot that stalled (SIGSTOP) misses clocks, so even in lockstep a gap is legitimate.
  wire::TickWindow clock_window_{0, wire::Limits{}.max_tick};
  // steady_clock ticks of the last valid clock (or of the first clock, if rejected); 0: no clock yet
  std::atomic<SteadyTicks> last_clock_{0};
  std::function<bool(const msg::Clock&)> clock_handler_;
  bool clock_attached_ = false;  // the clock listener is set on the clock reader
  std::exception_ptr handler_error_;
  std::mutex mutex_;
  std::condition_variable event_;
  ClockListener clock_listener_{*this};
  std::unique_ptr<wire::Participant> participant_;  // after the listener: deleted before it
  eprosima::fastdds::dds::DataReader *terrain_r_ = nullptr, *clock_r_ = nullptr, *mission_r_ = nullptr;
  eprosima::fastdds::dds::DataWriter *pose_w_ = nullptr, *report_w_ = nullptr;
  eprosima::fastdds::dds::DataWriter* rejections_w_ = nullptr;
  long rejections_sent_ = 0;  // rejections_.total() when last written
  std::chrono::steady_clock::time_point rejections_at_;
  msg::RobotPose last_pose_;  // the latest hello or tick pose, rewritten by keepAlive()
  bool have_pose_ = false;
  std::uint64_t report_seq_ = 0;
  std::chrono::steady_clock::time_point last_assert_, unmatched_since_, started_;
  wire::timing::PauseGauge pause_;  // checkWorld()'s turns: the world's silence excludes this robot's own stops
  bool world_seen_ = false;
  bool unmatched_ = false;
};

/// @brief True when the last clock @p c has the convoy within goal_tolerance of the goal: the world
/// judged goal_reached on that very pose.
bool atGoal(const msg::Clock& c, const TerrainMap& map, const MissionParams& params);
/// @brief The exit code of robot @p me after a last clock that has the convoy short of the goal:
/// kExitFailure (with a message) when the world's final status says the mission ended so, kExitOk
/// when the outcome is unknown (a stopped world writes no final status). Reads escort/status only
/// then: a mission that reached the goal costs no reader.
int endOfMission(RobotLink& link, const char* me);

}  // namespace escort::robots
