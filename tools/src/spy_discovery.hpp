#pragma once
/// @file spy_discovery.hpp
/// @brief What discovery tells escort-spy: the participants (name, host, user, pid, lease), the
/// endpoints with their announced QoS, and the events as they come, with Fast DDS's reason.
#include <chrono>
#include <deque>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/qos/WriterQos.hpp>
#include <fastdds/dds/subscriber/qos/ReaderQos.hpp>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace escort::tools::spy {

/// @brief A remote participant as discovery announced it.
struct ParticipantEntry {
  std::string guid_prefix;  ///< "01.0f.3c.5a.10.27.00.00.01.00.00.00"
  std::string name;         ///< "escort-scout-2"
  std::string host, user;   ///< from the physical-data properties ("" when not sent)
  long pid = -1;            ///< likewise, -1 when not sent
  double lease_s = 0;       ///< its participant lease duration
  bool present = true;      ///< false once removed or dropped
  std::string gone;         ///< why it went: "clean exit" or "lease expired"
};

/// @brief A remote writer or reader with the QoS it announced.
struct EndpointEntry {
  bool writer = true;
  std::string guid;  ///< "prefix|entity"
  std::string guid_prefix;
  std::string topic, type;
  eprosima::fastdds::dds::WriterQos wqos;  ///< writers only
  eprosima::fastdds::dds::ReaderQos rqos;  ///< readers only
};

/// @brief One discovery event.
struct DiscoveryEvent {
  std::chrono::system_clock::time_point when;
  std::string entity;  ///< "participant", "writer", "reader"
  std::string change;  ///< "new", "gone", "qos-changed"
  std::string reason;  ///< Fast DDS's status, e.g. "DROPPED_PARTICIPANT (lease expired)"
  std::string name;    ///< participant name, or topic name of an endpoint
  std::string owner;   ///< an endpoint's participant name (or its GUID prefix)
  std::string guid;
  nlohmann::ordered_json json() const;  ///< the event as one JSON object
  std::string text() const;             ///< the event as one line
};

/// @brief The participant listener that keeps the picture. Thread-safe: callbacks come on DDS threads.
class Discovery : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;

  /// @brief Every participant seen (gone ones too, marked).
  std::vector<ParticipantEntry> participants();
  /// @brief The endpoints present now.
  std::vector<EndpointEntry> endpoints();
  /// @brief Every endpoint discovered since the start, gone ones too (a mission may end while we listen).
  std::vector<EndpointEntry> endpointsSeen();
  /// @brief The events since the last call.
  std::vector<DiscoveryEvent> takeEvents();
  /// @brief The participant name of a GUID prefix, or the prefix itself when unknown.
  std::string ownerName(const std::string& guid_prefix);

 private:
  void push(DiscoveryEvent e);
  std::mutex mutex_;
  std::map<std::string, ParticipantEntry> participants_;  // by GUID prefix
  std::map<std::string, EndpointEntry> endpoints_;        // by GUID
  std::map<std::string, EndpointEntry> seen_;             // by GUID, never erased
  std::deque<DiscoveryEvent> events_;
};

/// @brief Human names of QoS values: "RELIABLE", "TRANSIENT_LOCAL", "MANUAL_BY_TOPIC", "2 s", "inf".
std::string reliabilityName(const eprosima::fastdds::dds::ReliabilityQosPolicy& q);
std::string durabilityName(const eprosima::fastdds::dds::DurabilityQosPolicy& q);
std::string livelinessName(const eprosima::fastdds::dds::LivelinessQosPolicy& q);
std::string durationName(const eprosima::fastrtps::Duration_t& d);

/// @brief Why @p w and @p r (same topic) cannot match, one reason each; empty when compatible.
/// The rules of the DDS spec's Requested/Offered table, as Fast DDS 2.9's EDP checks them.
std::vector<std::string> incompatibilities(const EndpointEntry& w, const EndpointEntry& r);

}  // namespace escort::tools::spy
