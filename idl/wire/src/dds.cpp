#include "escort/wire/dds.hpp"

#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>
#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "escort/core/data_dir.hpp"
#include "escort/core/error.hpp"
#include "escort/wire/security.hpp"
#include "escort/wire/participant_extras.hpp"

namespace escort::wire {

#ifdef ESCORT_TID_CACHE
namespace detail {
int tidCacheAnchor();  // tid_cache.cpp: its syscall() must be linked wherever a participant is
}
#endif
namespace detail {
int pdpLivelinessAnchor();  // pdp_liveliness.cpp: its lease check must be linked wherever a participant is
}

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

int resolveDomain(std::optional<int> cli) {
  int d = 0;
  if (cli) {
    d = *cli;
  } else if (const char* env = std::getenv("ESCORT_DOMAIN"); env && *env) {
    char* end = nullptr;
    const long v = std::strtol(env, &end, 10);
    if (*end != '\0') throw UsageError(std::string("ESCORT_DOMAIN='") + env + "' is not an integer in [0, 232]");
    d = static_cast<int>(v);
  }
  if (d < 0 || d > kMaxDomain)
    throw UsageError("DDS domain " + std::to_string(d) + " is out of range [0, " + std::to_string(kMaxDomain) + "]");
  return d;
}

std::string qosFile() {
  if (const char* env = std::getenv("ESCORT_QOS_FILE"); env && *env) return env;
  return dataDir() + "/escort_qos.xml";
}

const char* returnCodeName(ReturnCode_t rc) {
  static constexpr const char* kNames[] = {"OK",
                                           "ERROR",
                                           "UNSUPPORTED",
                                           "BAD_PARAMETER",
                                           "PRECONDITION_NOT_MET",
                                           "OUT_OF_RESOURCES",
                                           "NOT_ENABLED",
                                           "IMMUTABLE_POLICY",
                                           "INCONSISTENT_POLICY",
                                           "ALREADY_DELETED",
                                           "TIMEOUT",
                                           "NO_DATA",
                                           "ILLEGAL_OPERATION",
                                           "NOT_ALLOWED_BY_SECURITY"};
  const auto v = static_cast<std::size_t>(rc());
  return v < std::size(kNames) ? kNames[v] : "unknown";
}

namespace {
std::string failure(ReturnCode_t rc, const std::string& what) {
  return "DDS: " + what + " failed (return code " + std::to_string(rc()) + ", " + returnCodeName(rc) + ")";
}
}  // namespace

void check(ReturnCode_t rc, const std::string& what) {
  if (rc != ReturnCode_t::RETCODE_OK) throw Error(failure(rc, what));
}

bool okOrWarn(ReturnCode_t rc, const std::string& what) {
  if (rc == ReturnCode_t::RETCODE_OK) return true;
  static std::mutex mutex;
  static std::set<std::string> warned;
  std::lock_guard lock(mutex);
  if (warned.insert(what).second) std::fprintf(stderr, "escort: %s\n", failure(rc, what).c_str());
  return false;
}

namespace {
std::once_flag g_profiles_once;
std::atomic<bool> g_stop{false};

void loadProfiles() {
  std::call_once(g_profiles_once, [] {
    const auto file = qosFile();
    if (!std::filesystem::exists(file))
      throw ConfigError("DDS QoS profile file " + file + " not found (set ESCORT_QOS_FILE)");
    check(DomainParticipantFactory::get_instance()->load_XML_profiles_file(file), "loading QoS profiles " + file);
  });
}

// True when this host has no socket bound to UDP port @p port (nor a shared-memory port of that
// number, live or left by a killed process).
bool portUnused(unsigned port) {
  if (port > 65535) return false;
  if (std::filesystem::exists("/dev/shm/fastrtps_port" + std::to_string(port))) return false;
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return true;  // cannot tell: let Fast DDS find out
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool free = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return free;
}
}  // namespace

namespace {
std::mutex g_override_mutex;
std::optional<DomainParticipantQos> g_participant_override;

void setProperty(DomainParticipantQos& qos, const std::string& name, const std::string& value) {
  auto& props = qos.properties().properties();
  for (auto& p : props)
    if (p.name() == name) {
      p.value(value);
      p.propagate(true);
      return;
    }
  props.emplace_back(name, value, true);
}

// The participant QoS: escort's profile, or the --profile override; plus the physical data that
// lets a monitor tell host, user and pid of every participant.
void applyParticipantExtras(DomainParticipantQos& qos) {
  {
    std::lock_guard lock(g_override_mutex);
    if (g_participant_override) qos = *g_participant_override;
  }
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  const passwd* pw = ::getpwuid(::getuid());
  setProperty(qos, kPropertyHost, host);
  setProperty(qos, kPropertyUser, pw ? pw->pw_name : std::to_string(::getuid()));
  setProperty(qos, kPropertyProcess, std::to_string(::getpid()));
}
}  // namespace

// ESCORT_LEASE=S (escort-launch sets it with its discovery server): the participant lease instead of the profile's.
static void applyLease(DomainParticipantQos& qos) {
  const char* env = std::getenv("ESCORT_LEASE");
  if (!env || !*env) return;
  char* end = nullptr;
  const double lease = std::strtod(env, &end);
  if (*end != '\0' || !(lease >= 1 && lease <= 300))
    throw UsageError(std::string("ESCORT_LEASE='") + env + "': expected seconds in [1, 300]");
  // Announcements four times a lease, as with the profile's 1 s and 0.25 s.
  auto& d = qos.wire_protocol().builtin.discovery_config;
  d.leaseDuration = eprosima::fastrtps::Duration_t(lease);
  d.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(lease / 4);
}

void useParticipantProfileFile(const std::string& file) {
  loadProfiles();
  std::ifstream in(file);
  if (!in) throw ConfigError("Fast DDS profile file " + file + " cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  std::smatch m;
  const std::string xml = text.str();
  if (!std::regex_search(xml, m, std::regex("<participant[^>]*profile_name=\"([^\"]+)\"")))
    throw ConfigError("Fast DDS profile file " + file + " has no <participant profile_name=...>");
  auto* factory = DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK)
    throw ConfigError("Fast DDS profile file " + file + " does not load (see Fast DDS's error above)");
  DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(m[1].str(), qos) != ReturnCode_t::RETCODE_OK)
    throw ConfigError("Fast DDS profile file " + file + ": participant profile '" + m[1].str() + "' unusable");
  std::lock_guard lock(g_override_mutex);
  g_participant_override = qos;
}

int pickParticipantId(int domain, const eprosima::fastrtps::rtps::PortParameters& port, int seed) {
  // Fast DDS 2.9 gives a new participant the lowest free id, and so a process started after a
  // SIGKILL gets the dead one's ports. The peers still push into the dead process's shared-memory
  // port until their health check gives it up: a restarted scout received the terrain 1.4-2.3 s
  // after it started (5 runs), against 0.3-0.4 s with an id nobody had used (5 runs). Here the
  // search starts at an id drawn from the process id, and skips ids whose ports are bound or
  // whose shared-memory port file exists (a live process's, or one left by a killed process).
  constexpr int kIds = 120;  // ids 0..119 keep both ports inside the domain's range of 250
  const unsigned base = port.portBase + port.domainIDGain * static_cast<unsigned>(domain);
  for (int n = 0; n < kIds; ++n) {
    const int id = (((seed % kIds) + kIds) % kIds + n) % kIds;
    const unsigned meta = base + port.offsetd1 + port.participantIDGain * static_cast<unsigned>(id);
    const unsigned user = base + port.offsetd3 + port.participantIDGain * static_cast<unsigned>(id);
    if (portUnused(meta) && portUnused(user)) return id;
  }
  return -1;  // all taken: Fast DDS's own choice
}

int matchedReaders(DataWriter* writer) {
  PublicationMatchedStatus status;
  if (const ReturnCode_t rc = writer->get_publication_matched_status(status); rc != ReturnCode_t::RETCODE_OK) {
    okOrWarn(rc, "reading the matched readers of the writer on " + writer->get_topic()->get_name());
    return 0;  // the message is built on failure only: the world and the convoy ask every tick
  }
  return status.current_count;
}

int matchedWriters(DataReader* reader) {
  SubscriptionMatchedStatus status;
  if (const ReturnCode_t rc = reader->get_subscription_matched_status(status); rc != ReturnCode_t::RETCODE_OK) {
    okOrWarn(rc, "reading the matched writers of the reader on " + reader->get_topicdescription()->get_name());
    return 0;
  }
  return status.current_count;
}

namespace {
int waitFor(const std::function<int()>& matched, int count, double max_s, const std::function<void()>& idle) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(max_s);
  int n = matched();
  while (n < count && !stopRequested() && std::chrono::steady_clock::now() < until) {
    if (idle) idle();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    n = matched();
  }
  return n;
}
}  // namespace

int waitMatched(DataWriter* writer, int count, double max_s, const std::function<void()>& idle) {
  return waitFor([writer] { return matchedReaders(writer); }, count, max_s, idle);
}

int waitMatched(DataReader* reader, int count, double max_s, const std::function<void()>& idle) {
  return waitFor([reader] { return matchedWriters(reader); }, count, max_s, idle);
}

namespace detail {
// With security on, the participant's listener: it tells once per remote participant that it
// failed authentication (Fast DDS retries the handshake, and an outsider's every retry would be
// a line), and hands everything else to the application's listener, if any.
class SecurityLog : public DomainParticipantListener {
 public:
  SecurityLog(std::string name, DomainParticipantListener* app) : name_(std::move(name)), app_(app) {}

  void onParticipantAuthentication(DomainParticipant* p,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    using A = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo;
    {
      std::lock_guard lock(mutex_);
      pending_.erase(info.guid.guidPrefix);
      if (info.status == A::AUTHORIZED_PARTICIPANT) authorized_.insert(info.guid.guidPrefix);
    }
    if (info.status == A::UNAUTHORIZED_PARTICIPANT) {
      std::lock_guard lock(mutex_);
      if (refused_.insert(info.guid.guidPrefix).second) {
        std::ostringstream guid;
        guid << info.guid.guidPrefix;
        std::fprintf(stderr,
                     "%s: security: refused participant %s: it failed authentication (no certificate of the "
                     "mission's CA, or permissions not signed by the mission)\n",
                     name_.c_str(), guid.str().c_str());
      }
    }
    if (app_) app_->onParticipantAuthentication(p, std::move(info));
  }

  // The application's listener sees every other callback as if it were the participant's own.
  void on_participant_discovery(DomainParticipant* p, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& i) override {
    using D = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    {
      std::lock_guard lock(mutex_);
      const auto& prefix = i.info.m_guid.guidPrefix;
      if (i.status == D::DISCOVERED_PARTICIPANT && !authorized_.count(prefix))
        pending_.emplace(prefix, Pending{i.info.m_participantName.to_string(), std::chrono::steady_clock::now()});
      else if (i.status == D::REMOVED_PARTICIPANT || i.status == D::DROPPED_PARTICIPANT) {
        pending_.erase(prefix);
        authorized_.erase(prefix);
      }
    }
    if (app_) app_->on_participant_discovery(p, std::move(i));
  }
  void on_subscriber_discovery(DomainParticipant* p, eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& i) override {
    if (app_) app_->on_subscriber_discovery(p, std::move(i));
  }
  void on_publisher_discovery(DomainParticipant* p, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& i) override {
    if (app_) app_->on_publisher_discovery(p, std::move(i));
  }
  void on_publication_matched(DataWriter* w, const PublicationMatchedStatus& s) override {
    if (app_) app_->on_publication_matched(w, s);
  }
  void on_offered_deadline_missed(DataWriter* w, const OfferedDeadlineMissedStatus& s) override {
    if (app_) app_->on_offered_deadline_missed(w, s);
  }
  void on_offered_incompatible_qos(DataWriter* w, const OfferedIncompatibleQosStatus& s) override {
    if (app_) app_->on_offered_incompatible_qos(w, s);
  }
  void on_liveliness_lost(DataWriter* w, const LivelinessLostStatus& s) override {
    if (app_) app_->on_liveliness_lost(w, s);
  }
  void on_subscription_matched(DataReader* r, const SubscriptionMatchedStatus& s) override {
    if (app_) app_->on_subscription_matched(r, s);
  }
  void on_requested_deadline_missed(DataReader* r, const RequestedDeadlineMissedStatus& s) override {
    if (app_) app_->on_requested_deadline_missed(r, s);
  }
  void on_liveliness_changed(DataReader* r, const LivelinessChangedStatus& s) override {
    if (app_) app_->on_liveliness_changed(r, s);
  }
  void on_sample_rejected(DataReader* r, const SampleRejectedStatus& s) override {
    if (app_) app_->on_sample_rejected(r, s);
  }
  void on_requested_incompatible_qos(DataReader* r, const RequestedIncompatibleQosStatus& s) override {
    if (app_) app_->on_requested_incompatible_qos(r, s);
  }
  void on_sample_lost(DataReader* r, const SampleLostStatus& s) override {
    if (app_) app_->on_sample_lost(r, s);
  }
  void on_inconsistent_topic(Topic* t, InconsistentTopicStatus s) override {
    if (app_) app_->on_inconsistent_topic(t, s);
  }

  std::vector<std::string> stalledHandshakes(std::chrono::milliseconds older_than) {
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard lock(mutex_);
    std::vector<std::string> names;
    for (const auto& [prefix, p] : pending_)
      if (now - p.since > older_than) names.push_back(p.name);
    return names;
  }

 private:
  struct Pending {
    std::string name;  // its SPDP name: unauthenticated, so a claim only
    std::chrono::steady_clock::time_point since;
  };
  std::string name_;
  DomainParticipantListener* app_;
  std::mutex mutex_;
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> refused_;
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> authorized_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, Pending> pending_;  // discovered, not yet authenticated
};
}  // namespace detail

namespace {
// With security on (enableSecurity()), the plugins' properties and the listener that logs the
// refused participants; returns the listener the participant gets.
DomainParticipantListener* applySecurity(DomainParticipantQos& qos, const std::string& name,
                                         DomainParticipantListener* listener,
                                         std::unique_ptr<detail::SecurityLog>& log) {
  const auto& files = securityInUse();
  if (!files) return listener;
  addSecurityProperties(*files, qos.properties());
  log = std::make_unique<detail::SecurityLog>(name, listener);
  return log.get();
}
}  // namespace

Participant::Participant(int domain, const std::string& name, DomainParticipantListener* listener) : domain_(domain) {
  loadProfiles();
#ifdef ESCORT_TID_CACHE
  (void)detail::tidCacheAnchor();
#endif
  auto* factory = DomainParticipantFactory::get_instance();
  const std::string transport = std::getenv("ESCORT_TRANSPORT") ? std::getenv("ESCORT_TRANSPORT") : "";
  const bool lossy = transport.rfind("lossy:", 0) == 0;
  const std::string profile = (transport == "udp" || lossy) ? "escort_participant_udp" : "escort_participant";
  DomainParticipantQos qos;
  check(factory->get_participant_qos_from_profile(profile, qos), "reading participant profile " + profile);
  applyParticipantExtras(qos);
  applyLease(qos);
  qos.name(name);
  if (qos.wire_protocol().participant_id < 0)  // unless the profile names one
    qos.wire_protocol().participant_id =
        pickParticipantId(domain, qos.wire_protocol().port, static_cast<int>(::getpid()));
  if (lossy) {
    // A lossy link for tests: Fast DDS's test UDP transport drops this percentage of the user data
    // (DATA, DATA_FRAG, HEARTBEAT, ACKNACK, GAP) it sends; discovery is spared.
    char* end = nullptr;
    const long pct = std::strtol(transport.c_str() + 6, &end, 10);
    if (*end != '\0' || pct < 0 || pct > 90)
      throw UsageError("ESCORT_TRANSPORT=" + transport + ": expected lossy:P with P in [0, 90]");
    auto t = std::make_shared<eprosima::fastdds::rtps::test_UDPv4TransportDescriptor>();
    const auto p = static_cast<std::uint8_t>(pct);
    t->dropDataMessagesPercentage = p;
    t->dropDataFragMessagesPercentage = p;
    t->dropHeartbeatMessagesPercentage = p;
    t->dropAckNackMessagesPercentage = p;
    t->dropGapMessagesPercentage = p;
    qos.transport().user_transports.clear();
    qos.transport().user_transports.push_back(t);
    qos.transport().use_builtin_transports = false;
  }
  // Not data_on_readers nor data_available: Fast DDS would route every reader's data to the
  // participant's listener (data_on_readers even instead of a reader's own on_data_available).
  auto* const app_listener = listener;
  listener = applySecurity(qos, name, app_listener, security_log_);
  participant_ = factory->create_participant(
      domain, qos, listener,
      app_listener ? StatusMask::all() >> StatusMask::data_on_readers() >> StatusMask::data_available()
                   : StatusMask::none());
  if (!participant_)
    throw Error("DDS: cannot create participant '" + name + "' on domain " + std::to_string(domain) +
                (security_log_ ? " (DDS Security refused it: Fast DDS's message above says why)" : ""));
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw Error("DDS: cannot create publisher/subscriber for '" + name + "'");
}

std::vector<std::string> Participant::stalledHandshakes(std::chrono::milliseconds older_than) const {
  return security_log_ ? security_log_->stalledHandshakes(older_than) : std::vector<std::string>{};
}

bool Participant::handshakeStalled(const std::string& peer, std::chrono::milliseconds older_than) const {
  const auto names = stalledHandshakes(older_than);
  return std::find(names.begin(), names.end(), peer) != names.end();
}

std::chrono::milliseconds teardownLimit(int matched_endpoints) {
  return std::min(kTeardownLimitMax, kTeardownLimit + kTeardownPerMatch * std::max(0, matched_endpoints));
}

void teardownWithWatchdog(const std::function<void()>& teardown, std::chrono::milliseconds limit,
                          const std::string& what) {
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::thread watchdog([&] {
    std::unique_lock lock(m);
    if (cv.wait_for(lock, limit, [&] { return done; })) return;
    std::fprintf(stderr, "escort: %s did not finish in %lld ms (a Fast DDS 2.9 race in writer deletion); exiting\n",
                 what.c_str(), static_cast<long long>(limit.count()));
    std::_Exit(kExitTeardownHung);
  });
  teardown();
  {
    std::lock_guard lock(m);
    done = true;
  }
  cv.notify_one();
  watchdog.join();
}

Participant::~Participant() {
  (void)detail::pdpLivelinessAnchor();
  if (!participant_) return;
  // Fast DDS 2.9 race, caught here with gdb about once in ten missions: a reliable writer deleted
  // while its periodic heartbeat fires can leave the event thread looping in
  // StatefulWriter::add_gaps_for_holes_in_history_ with the writer's mutex held, which
  // RTPSWriter::deinit then waits for: the process never exits. The heartbeat runs only while a
  // sample is unacknowledged, so first let every writer be acknowledged (or its readers leave:
  // the lease is 1 s); and a watchdog ends the process should the teardown hang all the same.
  const std::string name = participant_->get_qos().name().to_string();
  std::vector<DataWriter*> writers;
  if (!publisher_->get_datawriters(writers))
    std::fprintf(stderr, "escort: DDS: listing the writers of '%s' before teardown failed\n", name.c_str());
  for (auto* w : writers)  // a timeout here: some reader may miss the last samples
    okOrWarn(w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0)),
             "waiting for every reader on " + w->get_topic()->get_name() + " to acknowledge before teardown");
  // Deleting unmatches every remote endpoint: at 64 scouts that outlasts a fixed limit under load.
  int matched = 0;
  for (auto* w : writers) matched += matchedReaders(w);
  std::vector<DataReader*> readers;
  if (okOrWarn(subscriber_->get_datareaders(readers), "listing the readers of '" + name + "' before teardown"))
    for (auto* r : readers) matched += matchedWriters(r);
  teardownWithWatchdog(
      [&] {
        okOrWarn(participant_->delete_contained_entities(), "deleting the entities of participant '" + name + "'");
        okOrWarn(DomainParticipantFactory::get_instance()->delete_participant(participant_),
                 "deleting participant '" + name + "'");
      },
      teardownLimit(matched), "deleting participant '" + name + "'");
}

int Participant::reannounce() {
  int n = 0;
  std::vector<DataWriter*> writers;
  if (publisher_->get_datawriters(writers))
    for (auto* w : writers) n += okOrWarn(w->set_qos(w->get_qos()), "announcing the writer on " + w->get_topic()->get_name() + " again");
  std::vector<DataReader*> readers;
  if (okOrWarn(subscriber_->get_datareaders(readers), "listing the readers to announce them again"))
    for (auto* r : readers)
      n += okOrWarn(r->set_qos(r->get_qos()), "announcing the reader on " + r->get_topicdescription()->get_name() + " again");
  return n;
}

bool discoveryServerInUse() {
  const char* env = std::getenv("ROS_DISCOVERY_SERVER");
  return env && *env;
}

ReannounceWhileStalled::ReannounceWhileStalled(Participant& p, std::string who, double period_s)
    : participant_(p),
      who_(std::move(who)),
      period_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(period_s))),
      on_(discoveryServerInUse()) {}

void ReannounceWhileStalled::poll(const std::function<bool()>& stalled) {
  if (!on_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!stalled()) {
    since_ = {};
    return;
  }
  if (since_ == std::chrono::steady_clock::time_point{}) since_ = now;
  if (now - since_ < period_) return;
  since_ = now;
  const int n = participant_.reannounce();
  if (times_++ == 0)
    std::fprintf(stderr, "%s: no match for %.0f s on the discovery server: announcing its %d endpoints again\n",
                 who_.c_str(), std::chrono::duration<double>(period_).count(), n);
}

namespace {
std::string refusal(bool secure) {
  return secure ? " (not in this identity's permissions, or the QoS profile is missing or invalid)"
                : " (QoS profile missing or invalid?)";
}
}  // namespace

Topic* Participant::makeTopic(const std::string& name, TypeSupport& type) {
  if (participant_->find_type(type.get_type_name()).empty())
    check(participant_->register_type(type), "registering type " + type.get_type_name());
  Topic* t = participant_->create_topic(name, type.get_type_name(), TOPIC_QOS_DEFAULT);
  if (!t) throw Error("DDS: cannot create topic " + name);
  topics_[name] = t;
  return t;
}

DataWriter* Participant::writer(Topic* t, DataWriterListener* listener, StatusMask mask) {
  DataWriter* w = publisher_->create_datawriter_with_profile(t, t->get_name(), listener, mask);
  if (!w) throw Error("DDS: cannot create writer on " + t->get_name() + refusal(security_log_ != nullptr));
  return w;
}

DataReader* Participant::reader(Topic* t, DataReaderListener* listener, StatusMask mask) {
  DataReader* r = subscriber_->create_datareader_with_profile(t, t->get_name(), listener, mask);
  if (!r) throw Error("DDS: cannot create reader on " + t->get_name() + refusal(security_log_ != nullptr));
  return r;
}

void installStopSignals() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction sa {};
    sa.sa_handler = [](int) { g_stop.store(true); };
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
  });
}

bool stopRequested() { return g_stop.load(); }

}  // namespace escort::wire
