#pragma once
/// @file report.hpp
/// @brief The mission report (JSON): the metrics, "seed", "scouts", "trajectory_digest", "config"
/// and "rejected".
/// The same text from escort-sim and escort-world is the equivalence test's proof.
#include <cstdint>
#include <map>
#include <string>

#include "escort/core/config.hpp"
#include "escort/core/mission.hpp"
#include "escort/core/world.hpp"

namespace escort::app {

/// @brief Rejected samples: topic -> reason -> count (wire::Rejections::Snapshot's shape).
using RejectionCounts = std::map<std::string, std::map<std::string, long>>;

/// @brief The report of a mission scored as @p m under @p config. Its last member, "rejected", is
/// always written (an empty object without rejections) so that escort-sim's and escort-world's
/// reports of one mission stay the same text.
std::string reportJson(const MissionMetrics& m, const Config& config, std::uint64_t seed, int scouts,
                       const RejectionCounts& rejected = {});

/// @brief The report of an in-process mission.
std::string reportJson(const MissionRunner& mission);

}  // namespace escort::app
