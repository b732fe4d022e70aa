#pragma once
/// @file participant_extras.hpp
/// @brief What every Participant adds to its participant QoS beyond escort's profile: the --profile
/// override of escort-spy, and the physical data (host, user, pid) that monitors show.
#include <string>

namespace escort::wire {

/// @brief Makes every Participant created after this call take its participant QoS from the first
/// participant profile of the Fast DDS XML file @p file (escort-spy --profile: e.g. a discovery-server
/// super client) instead of escort's own. @throws ConfigError naming the file when it has none.
void useParticipantProfileFile(const std::string& file);

/// @brief The discovery properties that carry a participant's host, user and process id (Fast DDS's
/// "physical data", fastdds/dds/core/policy/ParameterTypes.hpp); every escort participant sends them.
inline constexpr const char* kPropertyHost = "fastdds.physical_data.host";
inline constexpr const char* kPropertyUser = "fastdds.physical_data.user";
inline constexpr const char* kPropertyProcess = "fastdds.physical_data.process";

}  // namespace escort::wire
