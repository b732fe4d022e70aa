#pragma once
/// @file escort_experiment_summary.hpp
/// @brief summary.csv: mean, standard error and n of every metric in every cell, from the rows of
/// one run or of several shards merged.
///
/// One line per (cell, metric): the cell columns of missions.csv, then metric, n, mean, se (the
/// standard error of the mean, sample standard deviation / sqrt(n); empty when n < 2). The metrics
/// are the report's numeric fields and three derived ones: goal_reached (share of missions), and
/// scout_contacts_per_scout_avg and scout_exposure_per_scout_avg (total / mission.scouts, the
/// paper's "average per scout", Fig. 15, 18, 21; not defined without scouts).
#include <cstddef>
#include <string>
#include <vector>

#include "escort_experiment_csv.hpp"

namespace escort::experiment {

/// @brief The missions of several tables (equal headers), each (cell, repeat) once, sorted by cell
/// (numerically, column by column) and repeat.
struct MergedMissions {
  Table table;
  std::size_t cell_columns = 0;
  std::size_t duplicates = 0;  ///< rows dropped because an earlier table held their (cell, repeat)
};

/// @brief Merges @p tables. @throws UsageError when their columns differ or lack "repeat".
MergedMissions mergeMissions(const std::vector<Table>& tables);

/// @brief The summary.csv text of @p missions.
std::string summaryCsv(const MergedMissions& missions);

/// @brief The missions.csv text of @p missions (header and rows, in merged order).
std::string missionsCsv(const MergedMissions& missions);

}  // namespace escort::experiment
