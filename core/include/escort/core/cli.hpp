#pragma once
/// @file cli.hpp
/// @brief Options every escort program shares (--config, --set) and the exit-code contract:
/// 0 success, 1 mission failure, 2 bad input (usage, configuration, map).
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "escort/core/config.hpp"

namespace escort {

/// @brief Where --config and --set land.
struct ConfigOptions {
  std::string file;
  std::vector<std::string> sets;
  /// @brief Builds the Config. @throws ConfigError.
  Config load() const { return Config::load(file, sets); }
};

/// @brief Adds --config FILE and repeatable --set key=value to @p app.
void addConfigOptions(CLI::App& app, ConfigOptions& options);

/// @brief Parses the command line; on --help prints help and returns 0, on a parse error prints it
/// and returns 2; returns nullopt when the program should go on.
std::optional<int> parseArgs(CLI::App& app, int argc, char** argv);

/// @brief Runs @p body, mapping CLI11 parse errors, escort::Error and std::exception to a message
/// on stderr (prefixed by @p program) and the exit code: 2 for bad input, 1 otherwise.
int runMain(const std::string& program, const std::function<int()>& body);

}  // namespace escort
