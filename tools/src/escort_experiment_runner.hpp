#pragma once
/// @file escort_experiment_runner.hpp
/// @brief Runs a study's missions on worker processes (fork), each an in-process MissionRunner, and
/// appends every finished mission's row to missions.csv as it arrives.
///
/// Processes rather than threads: a mission holds no state shared with another, and a worker that
/// crashes costs one mission, not the study. Workers take one mission at a time from the parent
/// (the longest missions, 16 scouts, take several times the shortest), send back the row, and die
/// with the parent (PR_SET_PDEATHSIG). Only the parent writes the file, one write() a row.
/// SIGINT / SIGTERM stop the run: rows already sent are still written, running missions are lost
/// and run again on resume.
#include <cstddef>
#include <vector>

#include "escort/core/mission.hpp"
#include "escort_experiment_csv.hpp"
#include "escort_experiment_spec.hpp"

namespace escort::experiment {

/// @brief How to run.
struct RunSettings {
  int jobs = 1;                  ///< worker processes
  bool quiet = false;            ///< no progress output
  std::size_t already_done = 0;  ///< missions of this run's part finished before (the progress total)
  bool reuse_maps = true;        ///< a worker generates a map once for consecutive missions on it
};

/// @brief What a run did, and what it cost.
struct RunStats {
  std::size_t finished = 0;   ///< rows written
  std::size_t failed = 0;     ///< missions that threw or whose worker died
  bool interrupted = false;   ///< SIGINT or SIGTERM
  double elapsed_s = 0;       ///< wall time of the run
  double missions_s = 0;      ///< sum of the missions' wall time (the workers' useful time)
  double worker_other_s = 0;  ///< workers' time around the missions (configuration, report, row)
  double parent_cpu_s = 0;    ///< the parent's CPU time (dispatch, CSV, progress)
  double workers_cpu_s = 0;   ///< the workers' CPU time (missions included)
  TickBreakdown ticks;        ///< the missions' time per part of a tick, summed
};

/// @brief Runs the missions @p todo (indices as in missionAt) of @p spec's @p cells, appending
/// each finished one to @p out. Installs SIGINT and SIGTERM handlers for the run's duration.
RunStats runMissions(const ExperimentSpec& spec, const std::vector<Cell>& cells, const std::vector<std::size_t>& todo,
                     const RunSettings& settings, MissionsFile& out);

}  // namespace escort::experiment
