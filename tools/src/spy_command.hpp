#pragma once
/// @file spy_command.hpp
/// @brief escort-spy's subcommands: each one is a row of the table in escort_spy.cpp, built from
/// a setup function that adds the subcommand's options and returns how to run it.
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>

#include "escort/wire/dds.hpp"

namespace escort::tools::spy {

/// @brief The global options, resolved once the command line is parsed.
struct Globals {
  int domain = 0;       ///< --domain, else $ESCORT_DOMAIN, else 0
  std::string profile;  ///< --profile FILE (a Fast DDS XML profile), empty for escort's own
};

/// @brief Runs a parsed subcommand; returns the process's exit code.
using Run = std::function<int(const Globals&)>;

/// @brief Adds a subcommand's options to @p cmd (binding them to state the returned Run owns).
using Setup = Run (*)(CLI::App& cmd);

/// @brief One row of the subcommand table.
struct Command {
  const char* name;
  const char* help;
  Setup setup;
};

/// @brief The spy's participant on g.domain, named "escort-spy", with the --profile's participant
/// QoS when one was given. @throws escort::Error / ConfigError as escort::wire::Participant does.
std::unique_ptr<escort::wire::Participant> joinDomain(
    const Globals& g, eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);

}  // namespace escort::tools::spy
