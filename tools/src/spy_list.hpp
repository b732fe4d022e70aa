#pragma once
/// @file spy_list.hpp
/// @brief `escort-spy list` (participants, topics, --qos, --watch) and `escort-spy qos-check`.
#include "spy_command.hpp"

namespace escort::tools::spy {

/// @brief `list [--seconds S] [--qos] [--watch] [--json]`.
Run setupList(CLI::App& cmd);
/// @brief `qos-check [--seconds S] [--json]`: writer/reader pairs that cannot match, and why; exit 1 if any.
Run setupQosCheck(CLI::App& cmd);

}  // namespace escort::tools::spy
