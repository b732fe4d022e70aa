#pragma once
/// @file spy_map.hpp
/// @brief `escort-spy map`: a live top-down terminal view of the convoy's knowledge (terrain from
/// escort/terrain, known cells from the reports' patches, robots, sighted intruders, the plan).
#include "spy_command.hpp"

namespace escort::tools::spy {

/// @brief `map [--follow ID] [--scale N] [--once] [--wait S] [--no-colour]`; keys + - 0 q.
Run setupMap(CLI::App& cmd);

}  // namespace escort::tools::spy
