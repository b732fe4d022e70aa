#pragma once
/// @file spy_rate.hpp
/// @brief `escort-spy hz` (sample rate: mean, min, max, std of the intervals over a window) and
/// `escort-spy bw` (bytes/s and mean serialized size), for named topics or --all as they appear.
#include "spy_command.hpp"

namespace escort::tools::spy {

/// @brief `hz [TOPIC... | --all] [--window S] [--seconds S] [--interval S] [--json]`.
Run setupHz(CLI::App& cmd);
/// @brief `bw [TOPIC... | --all] [--window S] [--seconds S] [--interval S] [--json]`.
Run setupBw(CLI::App& cmd);

}  // namespace escort::tools::spy
