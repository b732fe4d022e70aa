#pragma once
/// @file report.hpp
/// @brief The mission report (JSON): the metrics, "seed", "scouts", "trajectory_digest", "config",
/// "robots_lost", "patches_sent", "patches_received", "patches_lost" and "rejected".
/// The same text from escort-sim and escort-world is the equivalence test's proof.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "escort/core/config.hpp"
#include "escort/core/mission.hpp"
#include "escort/core/world.hpp"

namespace escort::app {

/// @brief Rejected samples: topic -> reason -> count (wire::Rejections::Snapshot's shape).
using RejectionCounts = std::map<std::string, std::map<std::string, long>>;

/// @brief A robot that left the roster during the mission (issue 14), an entry of "robots_lost".
struct LostRobot {
  int id = 0;              ///< robot id (0: the convoy)
  long tick = 0;           ///< the tick at which it left the roster
  std::string cause;       ///< "lease_expired", "clean_exit", "missed_tick" (escort-launch: "killed_by_launcher")
  double detected_at = 0;  ///< wall time the world dropped it (Unix seconds)
  std::optional<long> rejoined_tick;  ///< the tick from which it acted again (a new join), if it did
};

/// @brief The scouts' reports (each carries a map patch, possibly empty, and the sightings) as the
/// convoy counted them against each writer's sequence numbers (Report.seq 0, 1, 2, ...): a report is
/// known to be sent once a later one of the same writer arrived (or itself did). Lost = sent - received.
struct PatchCounts {
  std::uint64_t sent = 0;
  std::uint64_t received = 0;
};

/// @brief What a mission's report says beyond the world's metrics.
struct ReportExtras {
  RejectionCounts rejected;            ///< the samples the world rejected
  std::vector<LostRobot> robots_lost;  ///< in the order they were lost
  PatchCounts patches;
};

/// @brief The report of a mission scored as @p m under @p config. Its last member, "rejected", is
/// always written (an empty object without rejections), and "robots_lost" ([] without losses), so
/// that escort-sim's and escort-world's reports of one mission stay the same text.
std::string reportJson(const MissionMetrics& m, const Config& config, std::uint64_t seed, int scouts,
                       const ReportExtras& extras = {});

/// @brief The report of an in-process mission: no robot is lost, and every scout's report of every
/// tick reaches the convoy (no transport: patches sent = received = scouts x ticks).
std::string reportJson(const MissionRunner& mission);

/// @brief @p report_json with the entries of its "robots_lost" given @p cause
/// for the robots in @p killed (id -> the tick the launcher killed it) lost at or after that tick,
/// the world's own cause kept as "detected"; a killed robot the world did not list is added. The
/// report's other text stays as it was. @throws std::runtime_error when it is not a report.
std::string annotateLost(const std::string& report_json, const std::map<int, long>& killed, const std::string& cause);

}  // namespace escort::app
