#pragma once
/// @file report.hpp
/// @brief The mission report (JSON): the metrics, "seed", "scouts", "trajectory_digest" and "config".
/// The same text from escort-sim and escort-world is the equivalence test's proof.
#include <cstdint>
#include <string>

#include "escort/core/config.hpp"
#include "escort/core/mission.hpp"
#include "escort/core/world.hpp"

namespace escort::app {

/// @brief The report of a mission scored as @p m under @p config.
std::string reportJson(const MissionMetrics& m, const Config& config, std::uint64_t seed, int scouts);

/// @brief The report of an in-process mission.
std::string reportJson(const MissionRunner& mission);

}  // namespace escort::app
