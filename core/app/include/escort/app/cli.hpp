#pragma once
/// @file cli.hpp
/// @brief Options every escort program shares (--config, --set) and the exit-code contract.
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "escort/app/config_file.hpp"

namespace escort::app {

/// @brief The exit codes of every escort program.
enum ExitCode : int {
  kExitOk = 0,        ///< success (a mission: goal reached)
  kExitFailure = 1,   ///< a mission that failed (timeout, convoy lost, world lost) or a runtime fault
  kExitBadInput = 2,  ///< bad usage, configuration, map or key material: nothing was started
};

/// @brief Where --config and --set land.
struct ConfigOptions {
  std::string file;
  std::vector<std::string> sets;
  /// @brief Builds the Config; with @p origins, where each explicit key came from. @throws ConfigError.
  Config load(ConfigOrigins* origins = nullptr) const { return loadConfig(file, sets, origins); }
};

/// @brief Adds --config FILE and repeatable --set key=value to @p app.
void addConfigOptions(CLI::App& app, ConfigOptions& options);

/// @brief Adds --security DIR to @p app: the DDS Security key directory scripts/escort-pki made
/// (default: $ESCORT_SECURITY; neither: no security). The program hands @p dir to
/// escort::wire::enableSecurity() with its identity.
void addSecurityOption(CLI::App& app, std::optional<std::string>& dir);

/// @brief Parses the command line; on --help prints help and returns 0, on a parse error prints it
/// and returns kExitBadInput; returns nullopt when the program should go on.
std::optional<int> parseArgs(CLI::App& app, int argc, char** argv);

/// @brief Runs @p body, mapping escort::InputError, escort::Error and std::exception to a message on
/// stderr (prefixed by @p program) and the exit code: kExitBadInput for bad input, kExitFailure otherwise.
int runMain(const std::string& program, const std::function<int()>& body);

}  // namespace escort::app
