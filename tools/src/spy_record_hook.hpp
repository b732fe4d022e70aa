#pragma once
/// @file spy_record_hook.hpp
/// @brief `record`, `play` and `echo --from` as rows of escort-spy's subcommand table
/// (spy_command.hpp); the work is spy_record.hpp's.
#include "spy_command.hpp"
#include "spy_echo.hpp"

namespace escort::tools::spy {

/// @brief `escort-spy record FILE [TOPIC...]`: the mission's samples into an SQLite recording.
Run setupRecord(CLI::App& cmd);
/// @brief `escort-spy play FILE [--rate X] [--domain D] [--loop]`: a recording republished.
Run setupPlay(CLI::App& cmd);
/// @brief `escort-spy echo TOPIC --from FILE`: a recording's samples printed as live echo prints
/// them (o.count, o.print); returns the exit code (1 when o.timeout > 0 and nothing was printed).
int echoFromFile(const EchoCommandOptions& o);

}  // namespace escort::tools::spy
