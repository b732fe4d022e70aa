#pragma once
/// @file config_file.hpp
/// @brief Config from and to text: YAML files (nested maps flatten to dotted keys) and JSON.
#include <map>
#include <string>
#include <vector>

#include "escort/core/config.hpp"

namespace escort::app {

/// @brief The keys a process was given explicitly, each with where: the --config file's path or "--set".
using ConfigOrigins = std::map<std::string, std::string>;

/// @brief Defaults, overridden by @p yaml_file when non-empty, then by each "key=value"; with
/// @p origins, where each explicit key came from. @throws ConfigError naming the file or key at fault.
Config loadConfig(const std::string& yaml_file, const std::vector<std::string>& sets = {},
                  ConfigOrigins* origins = nullptr);

/// @brief True for the keys that are each process's own, not the mission's: mission.clock_timeout
/// and mission.stall_timeout (how long this process waits before giving up). A robot keeps its
/// own value of these; every other key it takes from the world (adoptMission).
bool isProcessLocal(const std::string& key);

/// @brief The configuration a robot flies with: the world's @p world for every key of the
/// mission, its own @p own for the process-local ones. Keys it did not set explicitly are adopted
/// silently. @throws ConfigError (exit 2) naming the key and both values when a key of the mission
/// it set explicitly (@p origins) differs from the world's.
Config adoptMission(const Config& own, const ConfigOrigins& origins, const Config& world);

/// @brief Merges a YAML file into @p config (and its keys into @p origins, if given). @throws
/// ConfigError (unreadable, bad YAML, bad key or value).
void mergeConfigFile(Config& config, const std::string& path, ConfigOrigins* origins = nullptr);

/// @brief The configuration as nested YAML text (loadable again).
std::string configYaml(const Config& config);

/// @brief The configuration as a flat JSON object text {"key": value, ...}, in schema order.
std::string configJson(const Config& config);

}  // namespace escort::app
