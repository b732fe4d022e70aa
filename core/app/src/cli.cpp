#include "escort/app/cli.hpp"

#include <iostream>

#include "escort/core/error.hpp"

namespace escort::app {

void addConfigOptions(CLI::App& app, ConfigOptions& options) {
  app.add_option("--config", options.file, "YAML configuration file (every key: config/default.yaml)");
  app.add_option("--set", options.sets, "override one configuration key, key=value (repeatable)")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void addSecurityOption(CLI::App& app, std::optional<std::string>& dir) {
  app.add_option("--security", dir,
                 "DDS Security: the key directory of escort-pki init (default: $ESCORT_SECURITY; none: no security)");
}

std::optional<int> parseArgs(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  return std::nullopt;
}

int runMain(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const Error& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << program << ": fatal: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace escort::app
