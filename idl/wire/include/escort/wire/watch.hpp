#pragma once
/// @file watch.hpp
/// @brief How escort processes learn that a peer died: MANUAL_BY_TOPIC liveliness of its pose
/// writer (not AUTOMATIC: Fast DDS bug #4373 can hide one dead writer while others live) and, as a
/// second witness, the removal of its participant. Callbacks come on DDS threads; the main loop
/// drains what they saw.
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace escort::wire {

/// @brief The world's participant name.
inline constexpr const char* kWorldParticipantName = "escort-world";
/// @brief Participant names of escort's processes: "escort-convoy", "escort-scout-<id>", ...
std::string robotParticipantName(int robot_id);
/// @brief The robot id of a participant name, or -1.
int robotIdOfParticipant(const std::string& name);

/// @brief Collects dead robots: pose writers whose liveliness was lost or that went away while
/// alive, and robot participants that were removed or dropped. Attach it to the pose reader and to the participant.
class PeerWatch : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  /// @brief Learns which robot writes through @p publication (from a pose sample's SampleInfo).
  void bind(const eprosima::fastrtps::rtps::InstanceHandle_t& publication, int robot_id);
  /// @brief The robots found dead since the last call.
  std::vector<int> takeDead();
  /// @brief True while a participant named @p name is known (discovered and not removed).
  bool present(const std::string& name);

  void on_liveliness_changed(eprosima::fastdds::dds::DataReader* reader,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& status) override;
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

 private:
  std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, int> writers_;
  std::set<int> dead_;
  std::set<std::string> present_;
};

}  // namespace escort::wire
