#pragma once
/// @file view_state.hpp
/// @brief What escort-view knows of a mission, built only from the topics' samples (so that it is
/// the same on any host): the true map from the terrain tiles, the team from the clock, the known
/// cells and sighted intruders from the reports, the plan, the status. Every sample is validated
/// (escort::wire validators) before it is used; rejections are counted.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "escort/core/grid.hpp"
#include "escort/core/mission_params.hpp"
#include "escort/core/terrain.hpp"
#include "escort/msg/escort.h"
#include "escort/wire/convert.hpp"
#include "escort/wire/validate.hpp"

namespace escort::tools::view {

/// @brief A position the convoy had at a tick.
struct TrackPoint {
  std::uint64_t tick = 0;
  Pose pose;
};

/// @brief An intruder a scout reported, and when.
struct Sighted {
  Cell cell;
  std::uint64_t tick = 0;
};

/// @brief The latest escort/status.
struct StatusLine {
  std::uint64_t tick = 0;
  msg::MissionPhase phase = msg::WAITING;
  double convoy_x = 0, convoy_y = 0;  ///< cells
  double distance_to_goal = 0;        ///< cells
  std::uint32_t convoy_contacts = 0, scout_contacts = 0;
  std::string outcome;  ///< the report's outcome once finished
};

/// @brief The viewer's picture of the mission; fed by the DDS loop, read by the drawing.
class ViewState {
 public:
  using Guid = eprosima::fastrtps::rtps::GUID_t;

  /// @brief Adds a terrain tile; the map exists once every tile of one map came.
  void onTile(const msg::TerrainTile& t, const Guid& writer);
  void onClock(const msg::Clock& c, const Guid& writer);
  void onReport(const msg::Report& r, const Guid& writer);
  void onPlan(const msg::Plan& p, const Guid& writer);
  void onStatus(const msg::Status& s, const Guid& writer);
  /// @brief A mission's configuration (escort/mission), kept per writer: mission() is the one of the
  /// terrain's writer (the world whose map is drawn), whichever of the two came first.
  void onMission(const msg::MissionConfig& m, const Guid& writer);
  /// @brief Counts a sample that could not be decoded.
  void onUndecodable(const std::string& topic, const Guid& writer);

  const TerrainMap* map() const { return map_ ? &*map_ : nullptr; }
  const Grid<std::uint8_t>& known() const { return known_; }
  /// @brief The convoy's positions so far, by tick.
  const std::vector<TrackPoint>& track() const { return track_; }
  /// @brief The convoy now: the newest of the clock's pose and the status's position.
  std::optional<Pose> convoy() const;
  /// @brief The tick of convoy().
  std::uint64_t convoyTick() const { return convoy_tick_; }
  const std::map<int, RobotState>& scouts() const { return scouts_; }
  const std::vector<IntruderState>& intruders() const { return intruders_; }
  /// @brief Intruders the scouts reported (id -> last sighting), for the danger layer.
  const std::map<int, Sighted>& sighted() const { return sighted_; }
  const std::vector<Cell>& plan() const { return plan_; }
  const std::optional<StatusLine>& status() const { return status_; }
  /// @brief The parameters of the drawn mission's escort/mission (before the map: the latest one);
  /// nullptr while none came.
  const MissionParams* mission() const;
  /// @brief Changes since the last call (true once after any accepted sample).
  bool takeChanged();
  /// @brief Rejected samples: topic -> reason -> count.
  wire::Rejections::Snapshot rejected() const { return rejections_.snapshot(); }

 private:
  bool accept(const char* topic, wire::Reason r, const Guid& writer);

  wire::TerrainAssembler assembler_;
  std::optional<TerrainMap> map_;
  std::optional<wire::Limits> limits_;
  Grid<std::uint8_t> known_;
  std::vector<TrackPoint> track_;
  std::optional<Pose> convoy_;
  std::uint64_t convoy_tick_ = 0;
  std::map<int, RobotState> scouts_;
  std::vector<IntruderState> intruders_;
  std::map<int, Sighted> sighted_;
  std::uint64_t map_digest_ = 0;
  std::vector<Cell> plan_;
  std::uint64_t plan_tick_ = 0;
  std::optional<StatusLine> status_;
  struct Mission {
    std::uint64_t digest = 0;
    MissionParams params;
  };
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, Mission> missions_;  // by writer
  std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> world_, last_mission_;  // the terrain's writer; the newest
  bool changed_ = false;
  wire::Rejections rejections_;
};

}  // namespace escort::tools::view
