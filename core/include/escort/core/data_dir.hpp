#pragma once
/// @file data_dir.hpp
/// @brief Where escort's read-only data lives (fuzzy rule bases, the DDS QoS profile, default.yaml).
#include <string>

namespace escort {

/// @brief $ESCORT_DATA_DIR, else <directory of the running program>/../share/escort: the layout of
/// `cmake --install`, which the build tree mirrors (build/share/escort links to config/).
std::string dataDir();

}  // namespace escort
