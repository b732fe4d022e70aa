#pragma once
/// @file validate.hpp
/// @brief Input from the network is untrusted (STYLE.md 11, issue 14): one validator per topic type
/// of idl/escort.idl, the stateful checks a sample needs beyond its own fields (speed, tick window,
/// revision, identity), the rejection counters, and a take that survives undecodable samples.
///
/// Every validator returns a Reason, Reason::OK when the sample may be used. Units: cells, ticks,
/// cells/tick, radians.
#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <exception>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "escort/core/mission_params.hpp"
#include "escort/msg/escort.h"
#include "escort/wire/take.hpp"

namespace escort::wire {

/// @brief Why a sample was rejected (toString() gives the snake_case name used in counters).
enum class Reason {
  OK,
  NON_FINITE,    ///< a NaN or an infinity
  OUT_OF_MAP,    ///< a position, cell or waypoint outside the map (± the margin)
  OUT_OF_RANGE,  ///< a sensed cell or sighting beyond the sensor's reach from the reporter's pose
  TOO_FAST,      ///< a speed, turn rate or displacement beyond the robot's physical limits
  TICK_WINDOW,   ///< a tick in the far future, in the past, or inconsistent within the sample
  BAD_LENGTH,    ///< a sequence longer than the IDL bound or the map, or lengths that disagree
  BAD_RECT,      ///< a terrain tile whose rectangle leaves the map, is misaligned or misnumbered
  BAD_MAP_SIZE,  ///< a map size outside the schema's limits (map.width, map.height)
  BAD_WEIGHT,    ///< a planner weight outside the schema's range (weights.*)
  BAD_REVISION,  ///< a params revision that is not within the window after the last accepted one
  BAD_ID,        ///< a robot or intruder id out of range, duplicated, or in the wrong place
  BAD_ENUM,      ///< an enum value outside its IDL range
  BAD_VALUE,     ///< another number outside its meaningful range (a cost, a text length)
  WRONG_WRITER,  ///< a sample for a robot id from another participant than the one bound to it
  UNDECODABLE,   ///< the payload is not valid CDR of the topic's type
  BAD_KEY,       ///< a configuration key missing from the schema, duplicated or missing (escort/mission)
};

/// @brief "ok", "non_finite", "out_of_map", ... (the names of the `rejected` counters).
const char* toString(Reason r);

/// @brief What the validators check against: the mission's map and physical limits.
struct Limits {
  int map_width = 0, map_height = 0;   ///< cells
  double margin = 2;                   ///< cells a position may lie outside the map
  int max_robot_id = 64;               ///< scouts are 1..max_robot_id (mission.scouts' schema maximum)
  int max_intruders = 1000;            ///< intruder ids are 0..max_intruders-1 (intruders.count's maximum)
  std::uint64_t max_tick = 1000002;    ///< last tick any sample may name (mission.max_ticks + the final clock)
  double v_convoy = 10, v_scout = 20;  ///< cells/tick (defaults: the schema's maxima)
  double omega_max = 3.14159;          ///< radians/tick, a scout's turn-rate limit
  double r_sense = 200;                ///< cells, a scout's terrain sensor range (scout.r_scout)
  double r_detect = 600;               ///< cells, a scout's intruder detection range (scout.r_scout_detect)
  double slack = 0.5;                  ///< cells (or cells/tick): rounding allowance on every distance bound
};

/// @brief The limits of a mission of @p params on a @p map_width x @p map_height map.
Limits limitsFor(const MissionParams& params, int map_width, int map_height);

/// @name Stateless validators, one per topic type (and the nested types they carry).
/// @{
Reason validate(const msg::RobotPose& m, const Limits& l);
Reason validate(const msg::IntruderState& m, const Limits& l);
/// @brief Roster ids strictly increasing (as the world writes them), one pose per roster id in the
/// same order at tick - 1, reporters valid scout ids, intruders valid.
Reason validate(const msg::Clock& m, const Limits& l);
Reason validate(const msg::Intruders& m, const Limits& l);
/// @brief Map size within the schema's limits, the tile's rectangle inside the map in 64-bit
/// arithmetic (no unsigned wrap), aligned on TILE_SIZE, numbered row-major, width * height cells,
/// start and goal inside the map. With @p l (map size known), the tile must also be of that map.
Reason validate(const msg::TerrainTile& m, const Limits* l = nullptr);
/// @brief A scout's report: its pose at the report's tick, every cell inside the map and within
/// r_sense + v_scout of the pose, every sighting within r_detect + v_scout.
Reason validate(const msg::Report& m, const Limits& l);
/// @brief The convoy's pose first (at the sample's tick), then scouts by strictly increasing id;
/// patches received <= sent <= what the scouts can have sent by the tick (the CounterGate keeps
/// them monotone).
Reason validate(const msg::TeamPoses& m, const Limits& l);
/// @brief At most 4096 waypoints (the IDL bound), no more than path_length, inside the map; cost
/// finite, >= 0 when OK and -1 otherwise.
Reason validate(const msg::Plan& m, const Limits& l);
/// @brief Every weight finite and within its weights.* range of the schema (the revision is the
/// RevisionGate's).
Reason validate(const msg::Params& m);
Reason validate(const msg::Status& m, const Limits& l);
/// @brief escort/mission: every schema key exactly once (BAD_KEY otherwise, BAD_LENGTH beyond the
/// IDL bound), every value loadable by Config::set and the whole a valid mission (missionParams)
/// (BAD_VALUE: the ConfigError is caught), the digest that of the entries (BAD_VALUE). With @p out,
/// the configuration it carries (only when OK).
Reason validate(const msg::MissionConfig& m, Config* out = nullptr);
/// @brief escort/belief, escort/belief_record: a tile of the mission's map (l's size), its
/// rectangle checked like a terrain tile's (64-bit, aligned, numbered row-major), width * height
/// known flags (0 or 1) and values, a tick up to max_tick, tiles_known up to the map's tile count.
Reason validate(const msg::BeliefTile& m, const Limits& l);
/// @brief escort/rejections: a robot id up to max_robot_id, at most 32 entries, each an escort/
/// topic name and a Reason's name (toString) once, with a count from 1 to 2^53.
Reason validate(const msg::RobotRejections& m, const Limits& l);
/// @}

/// @brief Ticks accepted around a clock: [now - behind, now + ahead]. Before the first advance()
/// (a robot that has not seen a clock yet) any tick up to @p max_tick.
class TickWindow {
 public:
  TickWindow(std::uint64_t behind, std::uint64_t ahead, std::uint64_t max_tick = Limits{}.max_tick)
      : behind_(behind), ahead_(ahead), max_tick_(max_tick) {}
  /// @brief The clock is now at @p tick (never moves back).
  void advance(std::uint64_t tick);
  Reason check(std::uint64_t tick) const;
  std::optional<std::uint64_t> now() const { return now_; }

 private:
  std::uint64_t behind_, ahead_, max_tick_;
  std::optional<std::uint64_t> now_;
};

/// @brief Per robot id: a pose that moved farther than v·Δt + slack from the last accepted pose of
/// that robot is rejected (v: v_convoy for id 0, v_scout for scouts). A hello (HELLO_TICK) is
/// checked like a pose one tick after the last one, and the next pose is compared with it as if one
/// tick later.
class SpeedGate {
 public:
  explicit SpeedGate(const Limits& l) : limits_(l) {}
  /// @brief TOO_FAST, TICK_WINDOW (a tick before the last accepted one) or OK; OK makes @p m the
  /// reference of its robot. Validate @p m first (finite, id in range).
  Reason check(const msg::RobotPose& m);
  /// @brief Forgets robot @p id (lost, or left): its next pose is accepted wherever it is.
  void forget(int id) { last_.erase(id); }

 private:
  struct Last {
    std::optional<std::uint64_t> tick;  // empty after a hello
    double x, y;
  };
  Limits limits_;
  std::map<int, Last> last_;
};

/// @brief Params revisions: accepted only when 1 <= revision - last <= window in 64-bit unsigned
/// arithmetic (wrap-safe), so that a revision of 2^64-1 is rejected instead of outranking every
/// later one; the operator's next revision is the last accepted one + 1 (the convoy's echo).
class RevisionGate {
 public:
  static constexpr std::uint64_t kWindow = 1000;
  explicit RevisionGate(std::uint64_t last = 0) : last_(last) {}
  /// @brief BAD_REVISION or OK; OK makes @p revision the last accepted one.
  Reason accept(std::uint64_t revision);
  std::uint64_t last() const { return last_; }

 private:
  std::uint64_t last_;
};

/// @brief A sender's cumulative counters (escort/team's patches sent and received) never decrease.
class CounterGate {
 public:
  /// @brief BAD_VALUE when @p sent or @p received is below the last accepted value, else OK.
  Reason check(std::uint64_t sent, std::uint64_t received) const;
  /// @brief Makes @p sent and @p received the last accepted values (after check()).
  void accept(std::uint64_t sent, std::uint64_t received);

 private:
  std::uint64_t sent_ = 0, received_ = 0;
};

/// @brief Robot ids bound to the participant (GUID prefix) that announced them first, while it is
/// alive. Thread-safe: fed from listeners.
class IdentityTable {
 public:
  using Guid = eprosima::fastrtps::rtps::GUID_t;
  /// @brief Binds @p robot_id to @p writer's participant if free; WRONG_WRITER if another
  /// participant holds it or, with security on, @p writer did not authenticate with robot
  /// @p robot_id's certificate (mayBeRobot, security.hpp); BAD_ID if it is negative.
  Reason claim(int robot_id, const Guid& writer);
  /// @brief OK if @p robot_id is bound to @p writer's participant; WRONG_WRITER otherwise (also when unbound).
  Reason check(int robot_id, const Guid& writer) const;
  /// @brief Frees every id held by @p writer's participant (its liveliness was lost, or it left).
  /// Returns the ids freed.
  std::vector<int> release(const Guid& writer);
  /// @brief Frees @p robot_id whoever holds it.
  void release(int robot_id);
  /// @brief The participant holding @p robot_id, if any.
  std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> holder(int robot_id) const;

 private:
  mutable std::mutex mutex_;
  std::map<int, eprosima::fastrtps::rtps::GuidPrefix_t> owner_;
};

/// @brief Rejections counted per topic and reason; note() says when to log (once per offending
/// writer and reason on a topic). Thread-safe.
class Rejections {
 public:
  using Guid = eprosima::fastrtps::rtps::GUID_t;
  using Snapshot = std::map<std::string, std::map<std::string, long>>;
  /// @brief Counts one rejection; true only the first time @p writer is seen for @p reason on
  /// @p topic (the caller logs then). Reason::OK is not counted and returns false.
  bool note(const std::string& topic, Reason reason, const Guid& writer);
  /// @brief topic -> reason name -> count, for escort/status and the report.
  Snapshot snapshot() const;
  long total() const;

 private:
  mutable std::mutex mutex_;
  Snapshot counts_;
  std::set<std::tuple<std::string, Reason, Guid>> seen_;
};

/// @brief @p counts as escort/status' and escort/rejections' entries, at most @p max (the IDL bound).
std::vector<msg::Rejection> toRejectionMsgs(const Rejections::Snapshot& counts, std::size_t max = 32);

}  // namespace escort::wire
