#pragma once
/// @file dds.hpp
/// @brief The binding of escort's wire contract to Fast DDS: topic names, the QoS profile file,
/// and an RAII participant (the Fast DDS hello_world example's shape: entities created in order,
/// deleted with delete_contained_entities()). Linked by world/, robots/ and tools/ only.
#include <fastdds/rtps/common/PortParameters.h>

#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "escort/wire/guarded.hpp"

namespace escort::wire {

/// @brief Topic names (DESIGN.md); each is also the name of its QoS profile in escort_qos.xml.
namespace topic {
inline constexpr const char* kClock = "escort/clock";
inline constexpr const char* kTerrain = "escort/terrain";
inline constexpr const char* kIntruders = "escort/intruders";
inline constexpr const char* kPose = "escort/pose";
inline constexpr const char* kReport = "escort/report";
inline constexpr const char* kTeam = "escort/team";
inline constexpr const char* kPlan = "escort/plan";
inline constexpr const char* kParams = "escort/params";
inline constexpr const char* kStatus = "escort/status";
inline constexpr const char* kMission = "escort/mission";             ///< world -> robots: the configuration
inline constexpr const char* kBelief = "escort/belief";               ///< convoy -> world: its fused map
inline constexpr const char* kBeliefRecord = "escort/belief_record";  ///< world -> convoy: the record of it
inline constexpr const char* kRejections = "escort/rejections";      ///< robots -> world: what each refused
}  // namespace topic

/// @brief Largest DDS domain id escort accepts (the RTPS port mapping's limit is 232).
inline constexpr int kMaxDomain = 232;

/// @brief The domain id: @p cli when given, else $ESCORT_DOMAIN, else 0.
/// @throws UsageError when the value is not an integer in [0, kMaxDomain].
int resolveDomain(std::optional<int> cli);

/// @brief Path of the QoS profile file: $ESCORT_QOS_FILE, else dataDir()/escort_qos.xml.
std::string qosFile();

/// @brief The name of a Fast DDS return code, e.g. "TIMEOUT".
const char* returnCodeName(eprosima::fastrtps::types::ReturnCode_t rc);

/// @brief Throws escort::Error naming @p what when @p rc is not RETCODE_OK.
void check(eprosima::fastrtps::types::ReturnCode_t rc, const std::string& what);

/// @brief For calls whose failure must not stop the process (teardown, status queries): true when
/// @p rc is RETCODE_OK; otherwise prints "escort: DDS: <what> failed (...)" on stderr, the first
/// time only for each @p what (a call made every tick must not flood the log), and returns false.
bool okOrWarn(eprosima::fastrtps::types::ReturnCode_t rc, const std::string& what);

/// @brief How long a participant's teardown may take before the watchdog ends the process, plus
/// kTeardownPerMatch for each remote endpoint its own endpoints match (a 64-scout team's world
/// unmatches about a thousand), up to kTeardownLimitMax (escort-launch SIGKILLs after 15 s).
inline constexpr std::chrono::milliseconds kTeardownLimit{5000};
/// @brief The teardown limit's share of one matched remote endpoint.
inline constexpr std::chrono::milliseconds kTeardownPerMatch{10};
/// @brief The longest teardown limit, whatever the number of matched endpoints.
inline constexpr std::chrono::milliseconds kTeardownLimitMax{12000};

/// @brief kTeardownLimit plus kTeardownPerMatch per matched remote endpoint, at most kTeardownLimitMax.
std::chrono::milliseconds teardownLimit(int matched_endpoints);
/// @brief The exit code of a process whose teardown the watchdog cut: escort::app::kExitFailure
/// (escort_wire does not link escort_app), as a process that could not clean up did not succeed.
inline constexpr int kExitTeardownHung = 1;

/// @brief Runs @p teardown; should it not return within @p limit, prints so on stderr, naming
/// @p what, and ends the process at once with kExitTeardownHung (see ~Participant: a Fast DDS 2.9
/// race can hang a writer's deletion for ever).
void teardownWithWatchdog(const std::function<void()>& teardown, std::chrono::milliseconds limit,
                          const std::string& what);

/// @brief A participant id for a new participant on @p domain of this host: the first, from an id
/// drawn from @p seed, whose unicast ports (by @p port's formula) no socket holds and no Fast DDS
/// shared-memory port file names; -1 when every id is taken. Never the id of a participant killed
/// on this host while its shared-memory files remain (Fast DDS would reuse it, see dds.cpp).
int pickParticipantId(int domain, const eprosima::fastrtps::rtps::PortParameters& port, int seed);

/// @brief How many readers @p writer is matched with now.
int matchedReaders(eprosima::fastdds::dds::DataWriter* writer);
/// @brief How many writers @p reader is matched with now.
int matchedWriters(eprosima::fastdds::dds::DataReader* reader);

/// @brief Waits until @p writer matches at least @p count readers, a stop is requested or @p max_s
/// seconds pass, calling @p idle (if any) every 10 ms meanwhile. Returns the matched count.
int waitMatched(eprosima::fastdds::dds::DataWriter* writer, int count, double max_s,
                const std::function<void()>& idle = {});
/// @brief The same for a reader and the writers it matches.
int waitMatched(eprosima::fastdds::dds::DataReader* reader, int count, double max_s,
                const std::function<void()>& idle = {});

namespace detail {
class SecurityLog;  // dds.cpp: says once per remote participant that it failed authentication
}

/// @brief One DomainParticipant with one publisher and one subscriber, owned for its lifetime.
///
/// Loads the QoS profiles once per process. The participant profile is "escort_participant", or
/// "escort_participant_udp" when $ESCORT_TRANSPORT is "udp" (no shared memory: separate hosts,
/// network namespaces, containers). $ESCORT_TRANSPORT=lossy:P (tests) sends over Fast DDS's test
/// UDP transport, which drops P % of the user-data messages. After enableSecurity()
/// (security.hpp) it joins with DDS Security on, as that identity.
class Participant {
 public:
  /// @brief Joins @p domain as @p name. @throws escort::Error when any entity cannot be created.
  Participant(int domain, const std::string& name,
              eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// @brief The topic @p name carrying the type of @p PubSubType, created (and the type
  /// registered) on first use.
  template <typename PubSubType>
  eprosima::fastdds::dds::Topic* topic(const std::string& name) {
    auto it = topics_.find(name);
    if (it != topics_.end()) return it->second;
    eprosima::fastdds::dds::TypeSupport type(new Guarded<PubSubType>());  // decoding never throws
    return makeTopic(name, type);
  }

  /// @brief A writer on @p t with the QoS profile named like the topic.
  eprosima::fastdds::dds::DataWriter* writer(
      eprosima::fastdds::dds::Topic* t, eprosima::fastdds::dds::DataWriterListener* listener = nullptr,
      eprosima::fastdds::dds::StatusMask mask = eprosima::fastdds::dds::StatusMask::none());
  /// @brief A reader on @p t with the QoS profile named like the topic.
  eprosima::fastdds::dds::DataReader* reader(
      eprosima::fastdds::dds::Topic* t, eprosima::fastdds::dds::DataReaderListener* listener = nullptr,
      eprosima::fastdds::dds::StatusMask mask = eprosima::fastdds::dds::StatusMask::none());

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  int domain() const { return domain_; }

  /// @brief Announces every reader and writer again (each one's QoS set anew): Fast DDS 2.9's
  /// discovery server drops the endpoints of a client whose own announcement it has not processed
  /// yet ("has no associated participant. Skipping", fixed in Fast DDS 2.10.x+), and nobody ever
  /// matches them. Returns how many endpoints it announced.
  int reannounce();
  /// @brief With security on, the names (as they announce themselves) of the participants
  /// discovered more than @p older_than ago whose authentication has neither succeeded nor failed:
  /// Fast DDS 2.9 can leave a pair's PKI-DH handshake stuck for good (docs/performance.md), and then
  /// no endpoint of the pair ever matches. Empty without security.
  std::vector<std::string> stalledHandshakes(std::chrono::milliseconds older_than) const;
  /// @brief True when the participant named @p peer is among stalledHandshakes(@p older_than).
  bool handshakeStalled(const std::string& peer, std::chrono::milliseconds older_than) const;

 private:
  eprosima::fastdds::dds::Topic* makeTopic(const std::string& name, eprosima::fastdds::dds::TypeSupport& type);

  int domain_;
  std::unique_ptr<detail::SecurityLog> security_log_;  // the participant's listener when security is on
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

/// @brief True when Fast DDS makes participants clients of a discovery server ($ROS_DISCOVERY_SERVER).
bool discoveryServerInUse();

/// @brief Calls Participant::reannounce() on a discovery server while @p stalled, at most every
/// @p period_s, and says so once on stderr as @p who.
class ReannounceWhileStalled {
 public:
  ReannounceWhileStalled(Participant& p, std::string who, double period_s = 5.0);
  /// @brief Call it often: reannounces when @p stalled() has held for the period (asked only on a
  /// discovery server).
  void poll(const std::function<bool()>& stalled);

 private:
  Participant& participant_;
  std::string who_;
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point since_;
  bool on_ = false;
  int times_ = 0;
};

/// @brief Installs SIGINT/SIGTERM handlers that set a flag (async-signal-safe), once per process.
void installStopSignals();
/// @brief True once SIGINT or SIGTERM arrived.
bool stopRequested();

}  // namespace escort::wire
