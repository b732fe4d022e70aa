#pragma once
/// @file config_file.hpp
/// @brief Config from and to text: YAML files (nested maps flatten to dotted keys) and JSON.
#include <string>
#include <vector>

#include "escort/core/config.hpp"

namespace escort::app {

/// @brief Defaults, overridden by @p yaml_file when non-empty, then by each "key=value".
/// @throws ConfigError naming the file or key at fault.
Config loadConfig(const std::string& yaml_file, const std::vector<std::string>& sets = {});

/// @brief Merges a YAML file into @p config. @throws ConfigError (unreadable, bad YAML, bad key or value).
void mergeConfigFile(Config& config, const std::string& path);

/// @brief The configuration as nested YAML text (loadable again).
std::string configYaml(const Config& config);

/// @brief The configuration as a flat JSON object text {"key": value, ...}, in schema order.
std::string configJson(const Config& config);

}  // namespace escort::app
