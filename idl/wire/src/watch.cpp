#include "escort/wire/watch.hpp"

#include <fastrtps/rtps/participant/ParticipantDiscoveryInfo.h>

#include <cstdlib>

namespace escort::wire {

std::string robotParticipantName(int robot_id) {
  return robot_id == 0 ? "escort-convoy" : "escort-scout-" + std::to_string(robot_id);
}

int robotIdOfParticipant(const std::string& name) {
  if (name == "escort-convoy") return 0;
  const std::string prefix = "escort-scout-";
  if (name.rfind(prefix, 0) != 0) return -1;
  char* end = nullptr;
  const long id = std::strtol(name.c_str() + prefix.size(), &end, 10);
  return (*end == '\0' && id > 0) ? static_cast<int>(id) : -1;
}

void PeerWatch::bind(const eprosima::fastrtps::rtps::InstanceHandle_t& publication, int robot_id) {
  std::lock_guard lock(mutex_);
  writers_[publication] = robot_id;
}

std::vector<int> PeerWatch::takeDead() {
  std::lock_guard lock(mutex_);
  std::vector<int> out(dead_.begin(), dead_.end());
  dead_.clear();
  return out;
}

bool PeerWatch::present(const std::string& name) {
  std::lock_guard lock(mutex_);
  return present_.count(name) > 0;
}

void PeerWatch::on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                                      const eprosima::fastdds::dds::LivelinessChangedStatus& status) {
  // Not alive any more: its lease expired (not_alive + 1), or it went while alive (alive - 1 alone:
  // its participant was dropped or left before its writer's own lease ran out).
  if (status.not_alive_count_change <= 0 && status.alive_count_change >= 0) return;
  std::lock_guard lock(mutex_);
  auto it = writers_.find(status.last_publication_handle);
  if (it != writers_.end()) dead_.insert(it->second);
}

void PeerWatch::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                         eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using S = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  const std::string name = info.info.m_participantName.to_string();
  std::lock_guard lock(mutex_);
  if (info.status == S::DISCOVERED_PARTICIPANT) {
    present_.insert(name);
  } else if (info.status == S::REMOVED_PARTICIPANT || info.status == S::DROPPED_PARTICIPANT) {
    present_.erase(name);
    const int id = robotIdOfParticipant(name);
    if (id >= 0) dead_.insert(id);
  }
}

}  // namespace escort::wire
