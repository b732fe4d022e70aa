#pragma once
/// @file world_app.hpp
/// @brief escort-world: the world authority as a DDS process (the Fast DDS examples' XxxApp shape).
/// It owns the true terrain (published as transient-local tiles), the intruders and the clock, and
/// scores the mission with the same core World the in-process MissionRunner uses.
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "belief_record.hpp"
#include "robot_rejections.hpp"
#include "escort/app/report.hpp"
#include "escort/core/config.hpp"
#include "escort/core/world.hpp"
#include "escort/msg/escort.h"
#include "escort/wire/dds.hpp"
#include "escort/wire/timing.hpp"
#include "escort/wire/validate.hpp"
#include "escort/wire/watch.hpp"

namespace escort::world {

/// @brief Options of escort-world beyond the mission's Config.
struct WorldOptions {
  int domain = 0;
  int scouts = 8;                 ///< robots expected before tick 0: the convoy and this many scouts
  double wait_s = 30;             ///< how long to wait for them
  std::optional<double> rate_hz;  ///< free-running mode; lockstep when empty
  std::string report_file;
  std::string picture_file;
  std::string stats_file;  ///< tick round-trip statistics (JSON), for the benchmarks
  /// Publish escort/status every this many ticks (and on every phase change); 0: ten times a
  /// second, since each sample costs a write and wakes every monitor; 1 is for tick-exact monitors
  /// (the launcher's --kill ID@TICK).
  int status_every = 0;
  bool quiet = false;
};

/// @brief The world's listener on escort/team (the convoy's relay of the team's poses of every tick),
/// escort/pose (hellos, liveliness) and, for the picture, escort/report (what the scouts sensed):
/// takes the samples in Fast DDS's receive thread and wakes the main thread once per tick, when the
/// team poses of the expected tick came (or a hello, or a death), not once per sample: a wake-up
/// costs system calls and context switches. Also the world's PeerWatch.
///
/// Every sample is validated where it enters (issue 14): team poses only from the convoy that said
/// hello (its participant), a robot id bound to the participant that claimed it first while it
/// lives, the convoy no faster than v_convoy; rejections are counted and logged once per writer.
class PoseInbox : public wire::PeerWatch {
 public:
  enum class Source { POSE, TEAM, REPORT };
  struct Sample {
    Source source = Source::POSE;
    msg::RobotPose pose;                                     ///< POSE, TEAM: a robot's pose
    std::uint64_t team_tick = 0;                             ///< TEAM: the tick relayed
    eprosima::fastrtps::rtps::InstanceHandle_t publication;  ///< POSE: the pose writer
    std::vector<std::uint32_t> cells;                        ///< REPORT: the newly sensed cells
  };
  /// @brief The readers of escort/team and escort/report (optional) whose samples this listener receives.
  void setReaders(eprosima::fastdds::dds::DataReader* team, eprosima::fastdds::dds::DataReader* report) {
    team_reader_ = team;
    report_reader_ = report;
  }
  /// @brief Wake the waiting thread once the team poses of @p tick came.
  void expect(std::uint64_t tick);
  /// @brief The samples received since the last call, in arrival order.
  std::vector<Sample> take();
  /// @brief Waits at most @p seconds for a wake-up.
  void wait(double seconds);
  /// @brief Wakes the waiting thread.
  void wake();
  /// @brief What samples are validated against; call before any reader exists.
  void setLimits(const wire::Limits& limits);
  /// @brief True when @p writer belongs to the convoy's participant (the one whose hello was taken).
  bool fromConvoy(const eprosima::fastrtps::rtps::GUID_t& writer);
  /// @brief True once after a pose of the convoy came from another participant than the convoy's so
  /// far: a restarted convoy process (the dead one's id was released first).
  bool takeConvoyRejoin();
  /// @brief Counts a rejected sample of @p topic; logs it the first time for this writer and reason.
  void reject(const std::string& topic, wire::Reason reason, const eprosima::fastrtps::rtps::GUID_t& writer);
  const wire::Rejections& rejections() const { return rejections_; }
  /// @brief The participant holding @p robot_id (the one that announced it first, while alive).
  std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> holder(int robot_id) const { return ids_.holder(robot_id); }
  /// @brief Why robot @p id was last found dead ("lease_expired": its pose writer's liveliness or
  /// its participant's lease; "clean_exit": its participant said goodbye), and forgets it.
  std::string takeCause(int id);
  /// @brief The scouts' reports the convoy counted (escort/team), summed over its incarnations.
  app::PatchCounts patches();

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader* reader,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& status) override;
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

 private:
  void takeTeam(eprosima::fastdds::dds::DataReader* reader);
  void takeReports(eprosima::fastdds::dds::DataReader* reader);
  void takePoses(eprosima::fastdds::dds::DataReader* reader);
  /// @brief Under mutex_: why team poses @p m from @p writer are not the convoy's, or OK.
  wire::Reason checkTeam(const msg::TeamPoses& m, const eprosima::fastrtps::rtps::GUID_t& writer);
  /// @brief Under mutex_: the accepted team poses @p m of the convoy @p convoy bring its counts.
  void takePatches(const msg::TeamPoses& m, const eprosima::fastrtps::rtps::GuidPrefix_t& convoy);

  wire::Limits limits_;
  wire::IdentityTable ids_;
  wire::Rejections rejections_;
  std::mutex mutex_;
  std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> convoy_;  // the convoy's participant
  bool convoy_rejoined_ = false;
  std::optional<wire::SpeedGate> convoy_gate_;
  wire::TickWindow team_window_{1000, 1};
  std::condition_variable cv_;
  std::vector<Sample> inbox_;
  std::uint64_t tick_ = msg::HELLO_TICK;
  bool woken_ = false;
  eprosima::fastdds::dds::DataReader *team_reader_ = nullptr, *report_reader_ = nullptr;
  // Under mutex_: which robot each pose writer is, and why each robot was last found dead.
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, int> pose_writers_;
  std::map<int, std::string> causes_;
  // Under mutex_: the convoy's patch counts; a new convoy (a restart) counts from 0 on top of the last.
  wire::CounterGate patch_gate_;
  app::PatchCounts patches_base_, patches_last_;
  std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> patches_from_;
};

/// @brief Entries of Status.rejected (its IDL bound).
inline constexpr std::size_t kMaxRejectionEntries = 32;

class WorldApp {
 public:
  WorldApp(const Config& config, TerrainMap map, WorldOptions options);
  ~WorldApp();
  /// @brief Runs the mission to its end (or a stop signal). Returns the process exit code:
  /// kExitOk when the convoy reached the goal or the world was stopped, kExitFailure otherwise.
  int run();

 private:
  /// @brief Free-running ticks until the mission ends or a stop is requested.
  void runFreeRunning();
  /// @brief Lockstep ticks until the mission ends or a stop is requested.
  void runLockstep();
  /// @brief True (and logged) once the convoy's liveliness has been lost for longer than
  /// wire::timing::kConvoyGrace.
  bool convoyGone();
  /// @brief True (and logged) when the team poses of the current tick have not come for
  /// mission.stall_timeout seconds while the convoy seems alive.
  bool stalled();
  bool waitForTeam();
  bool collectPoses(std::uint64_t tick, std::map<int, RobotState>& got);
  /// @brief Lockstep: takes what came; true when the team poses of @p tick were among it (then
  /// @p got holds them and the roster lost the robots they do not name).
  bool teamOf(std::uint64_t tick, std::map<int, RobotState>& got);
  /// @brief The second half of tick @p tick, the team's poses in @p got: scores, judges, steps the
  /// intruders. Returns false when the mission ended at this tick.
  bool finishTick(std::uint64_t tick, const std::map<int, RobotState>& got);
  /// @brief Lockstep: starts tick k_ (expects its team poses, publishes its clock).
  void startTick();
  /// @brief Lockstep: writes tick k_'s clock again once its team poses have been awaited for
  /// wire::timing::kClockRepeat since its last write (a clock or a relay lost in a pause).
  void repeatClock();
  /// @brief A restarted convoy said hello: true when it is going on with the mission. Lockstep: the
  /// dead convoy's tick k_ is finished with the poses of k_-1 (nobody holds its reports any more),
  /// and tick k_+1 names no reporters, so the new convoy waits for no report it cannot get.
  bool convoyRejoined();
  void drainPoses(std::uint64_t tick, std::map<int, RobotState>* got, bool* team_came);
  void drainPlan();
  void publishClock(std::uint64_t tick, bool finished);
  void publishStatus(std::uint64_t tick, msg::MissionPhase phase, const std::string& report = "");
  /// @brief The rejection counters into @p s (at most the IDL bound of entries).
  void fillRejected(msg::Status& s) const;
  void dropDead();
  /// @brief Robot @p id left the roster at tick k_ for @p cause; empty: not known yet, and
  /// @p unknown if it stays so.
  void noteLost(int id, std::string cause, const char* unknown);
  /// @brief The joiners of the next tick that were lost before: their rejoin tick.
  void noteRejoins();
  void finishMission();
  void writeStats() const;
  /// @brief Publishes the last clock (finished) and waits, a bounded time, until the robots have it.
  void publishLastClock(std::uint64_t tick);

  std::uint64_t k_ = 0;  // the current tick
  std::chrono::steady_clock::time_point tick_start_;
  std::chrono::steady_clock::time_point clock_written_;  // the last write of tick k_'s clock
  wire::timing::PauseGauge pause_;  // runLockstep()'s turns: a stall excludes the world's own stops
  std::chrono::steady_clock::time_point last_status_;  // the last RUNNING status
  Config config_;
  MissionParams params_;
  WorldOptions opt_;
  World world_;
  wire::Limits limits_;
  std::chrono::duration<double> stall_timeout_;  // mission.stall_timeout
  PoseInbox watch_;
  std::unique_ptr<wire::Participant> participant_;
  std::unique_ptr<BeliefRecord> belief_;  // after the participant: gone before it
  std::unique_ptr<RobotRejections> robot_rejections_;  // the same
  std::unique_ptr<wire::ReannounceWhileStalled> reannounce_;  // made once the participant has its endpoints
  eprosima::fastdds::dds::DataWriter *clock_w_ = nullptr, *terrain_w_ = nullptr, *intruders_w_ = nullptr,
                                     *status_w_ = nullptr, *mission_w_ = nullptr;
  eprosima::fastdds::dds::DataReader *pose_r_ = nullptr, *team_r_ = nullptr, *report_r_ = nullptr, *plan_r_ = nullptr;

  std::map<int, RobotState> current_;  // roster: pose at tick k-1 (hello pose for a joiner)
  std::map<int, RobotState> joining_;  // hello received, joins at the next tick
  std::vector<long> reporters_;        // scouts that acted at the previous tick
  std::vector<Pose> trajectory_;
  std::vector<Cell> plan_;
  Grid<std::uint8_t> known_;
  std::vector<double> rtt_us_;
  double mission_s_ = 0;                                                 // tick 0 to the end
  std::optional<std::chrono::steady_clock::time_point> convoy_suspect_;  // liveliness lost at
  std::string convoy_cause_;                                             // why it was suspected
  std::vector<app::LostRobot> lost_;                                     // the report's robots_lost
  std::vector<const char*> unknown_cause_;                               // each one's cause if none is seen
};

}  // namespace escort::world
