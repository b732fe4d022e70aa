#pragma once
/// @file escort_experiment_spec.hpp
/// @brief An experiment spec (config/experiments/*.yaml): fixed parameters, swept parameters, team
/// sizes, linked keys and repeats; the cells it spans and each mission's configuration.
///
/// A mission is identified by (cell, repeat): the cell is one combination of the swept values and a
/// team size, and its seed is seed_base + repeat, so that every cell of a study sees the same maps
/// and intruders (the paired comparison of the paper's section V).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "escort/core/config.hpp"

namespace escort::experiment {

/// @brief One swept key and its values (canonical text, as Config prints them).
struct Sweep {
  std::string key;
  std::vector<std::string> values;
};

/// @brief A key derived from another: key = factor * source (the paper's r_scout_detect = 3 r_scout).
struct Link {
  std::string key;
  double factor = 1;
  std::string source;
  std::string expression;  ///< as written in the spec
};

/// @brief A parsed, validated experiment spec.
struct ExperimentSpec {
  std::string file;   ///< where it came from (named in every error)
  std::string study;  ///< intruder_avoidance, sensor_range, street_preference or a name of one's own
  std::vector<std::pair<std::string, std::string>> fixed;  ///< key, canonical value
  std::vector<Sweep> sweeps;
  std::vector<int> team_sizes;  ///< mission.scouts of every cell
  std::vector<Link> links;
  int repeats = 1;
  std::uint64_t seed_base = 1;  ///< the seed of repeat r is seed_base + r
};

/// @brief One cell: a value per sweep (in spec order) and a team size.
struct Cell {
  std::vector<std::string> values;
  int scouts = 0;
};

/// @brief One mission of a study.
struct MissionId {
  std::size_t cell = 0;
  int repeat = 0;
};

/// @brief Parses and validates @p path: every key in the schema, every value in range for every
/// cell, links to known numeric keys, no empty sweep. @throws ConfigError naming the file and key.
ExperimentSpec parseSpec(const std::string& path);

/// @brief Applies "key=value" overrides (run --set) to the fixed parameters, then revalidates.
/// @throws ConfigError naming the key.
void overrideFixed(ExperimentSpec& spec, const std::vector<std::string>& assignments);

/// @brief Checks every cell's configuration at the first and the last repeat. @throws ConfigError.
void validate(const ExperimentSpec& spec);

/// @brief Every cell, the first sweep outermost and the team size innermost.
std::vector<Cell> cells(const ExperimentSpec& spec);

/// @brief Mission @p index of the study: repeat-major, so that a study cut short covers every cell.
MissionId missionAt(std::size_t index, std::size_t cell_count);

/// @brief The configuration of @p cell at @p repeat. @throws ConfigError.
Config missionConfig(const ExperimentSpec& spec, const Cell& cell, int repeat);

/// @brief The seed of @p repeat.
std::uint64_t seedOf(const ExperimentSpec& spec, int repeat);

/// @brief A value as text, the way the spec, the CSV files and Config agree on it ("2", "0.5", "true").
std::string valueText(const Config::Value& v);

/// @brief The spec as YAML (loadable by parseSpec), as stored in an output directory.
std::string specYaml(const ExperimentSpec& spec);

/// @brief What makes two output directories one study: the study, fixed parameters, links, swept
/// keys and seed base (values, team sizes and repeats may grow between runs).
std::string identity(const ExperimentSpec& spec);

/// @brief Parses a shard "K/N" (1 <= K <= N). @throws UsageError.
std::pair<int, int> parseShard(const std::string& text);

}  // namespace escort::experiment
