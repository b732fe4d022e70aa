#pragma once
/// @file outcome.hpp
/// @brief How a finished mission is told: its one-line summary and its exit code, the same from
/// escort-world (its metrics) and escort-launch (the world's report).
#include <string>

#include "escort/core/world.hpp"

namespace escort::app {

/// @brief "outcome timeout after 30 ticks: path 29.0 cells, 0 street deviations, ...", without a
/// newline: the last line escort-world and escort-launch print.
std::string outcomeLine(const MissionMetrics& m);

/// @brief The metrics outcomeLine() prints, read from a report written by reportJson() (the
/// per-scout figures, the formation and the digest are left at their defaults); a null number (a
/// NaN written as JSON) is read as NaN, or 0 for a count.
/// @throws std::runtime_error when @p report_json is not such a report.
MissionMetrics reportSummary(const std::string& report_json);

/// @brief The Outcome that toString() names @p name. @throws std::runtime_error for any other name.
Outcome outcomeNamed(const std::string& name);

/// @brief kExitOk when the convoy reached the goal, kExitFailure for every other outcome.
int exitCodeOf(Outcome outcome);

}  // namespace escort::app
