#include "spy_discovery.hpp"

#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastrtps/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastrtps/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastrtps/rtps/writer/WriterDiscoveryInfo.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "escort/wire/dds.hpp"
#include "escort/wire/participant_extras.hpp"
#include "spy_echo.hpp"

namespace escort::tools::spy {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {
std::string prefixString(const rtps::GuidPrefix_t& p) {
  std::ostringstream s;
  s << p;
  return s.str();
}
}  // namespace

std::string reliabilityName(const fdds::ReliabilityQosPolicy& q) {
  return q.kind == fdds::RELIABLE_RELIABILITY_QOS ? "RELIABLE" : "BEST_EFFORT";
}
std::string durabilityName(const fdds::DurabilityQosPolicy& q) {
  switch (q.kind) {
    case fdds::VOLATILE_DURABILITY_QOS:
      return "VOLATILE";
    case fdds::TRANSIENT_LOCAL_DURABILITY_QOS:
      return "TRANSIENT_LOCAL";
    case fdds::TRANSIENT_DURABILITY_QOS:
      return "TRANSIENT";
    default:
      return "PERSISTENT";
  }
}
std::string livelinessName(const fdds::LivelinessQosPolicy& q) {
  switch (q.kind) {
    case fdds::AUTOMATIC_LIVELINESS_QOS:
      return "AUTOMATIC";
    case fdds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS:
      return "MANUAL_BY_PARTICIPANT";
    default:
      return "MANUAL_BY_TOPIC";
  }
}
std::string durationName(const eprosima::fastrtps::Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", d.to_ns() * 1e-9);
  return buf;
}

nlohmann::ordered_json DiscoveryEvent::json() const {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(when.time_since_epoch()).count();
  nlohmann::ordered_json j{{"time_ms", ms}, {"entity", entity}, {"change", change}, {"name", name}};
  if (!owner.empty()) j["participant"] = owner;
  j["guid"] = guid;
  j["reason"] = reason;
  return j;
}

std::string DiscoveryEvent::text() const {
  const auto t = std::chrono::system_clock::to_time_t(when);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(when.time_since_epoch()).count() % 1000;
  std::tm tm{};
  localtime_r(&t, &tm);
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "%02d:%02d:%02d.%03lld", tm.tm_hour, tm.tm_min, tm.tm_sec,
                static_cast<long long>(ms));
  std::string s = std::string(stamp) + "  " + entity + " " + change + "  " + name;
  if (!owner.empty()) s += " (" + owner + ")";
  return s + "  " + reason;
}

void Discovery::push(DiscoveryEvent e) {
  e.when = std::chrono::system_clock::now();
  events_.push_back(std::move(e));
  if (events_.size() > 10000) events_.pop_front();  // nobody drains: keep memory bounded
}

void Discovery::on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) {
  using S = rtps::ParticipantDiscoveryInfo;
  std::lock_guard lock(mutex_);
  const std::string prefix = prefixString(info.info.m_guid.guidPrefix);
  auto& p = participants_[prefix];
  p.guid_prefix = prefix;
  p.name = info.info.m_participantName.to_string();
  p.lease_s = info.info.m_leaseDuration.to_ns() * 1e-9;
  for (const auto& prop : info.info.m_properties) {
    if (prop.first() == escort::wire::kPropertyHost) p.host = prop.second();
    if (prop.first() == escort::wire::kPropertyUser) p.user = prop.second();
    if (prop.first() == escort::wire::kPropertyProcess) p.pid = std::strtol(prop.second().c_str(), nullptr, 10);
  }
  DiscoveryEvent e{{}, "participant", "new", "DISCOVERED_PARTICIPANT", p.name, "", prefix};
  switch (info.status) {
    case S::DISCOVERED_PARTICIPANT:
      p.present = true;
      p.gone.clear();
      break;
    case S::CHANGED_QOS_PARTICIPANT:
      e.change = "qos-changed";
      e.reason = "CHANGED_QOS_PARTICIPANT";
      break;
    case S::REMOVED_PARTICIPANT:
      p.present = false;
      p.gone = "clean exit";
      e.change = "gone";
      e.reason = "REMOVED_PARTICIPANT (clean exit)";
      break;
    default:  // DROPPED_PARTICIPANT
      p.present = false;
      p.gone = "lease expired";
      e.change = "gone";
      e.reason = "DROPPED_PARTICIPANT (lease expired)";
  }
  if (!p.host.empty() && e.change == "new") e.reason += " host " + p.host + " pid " + std::to_string(p.pid);
  push(std::move(e));
}

void Discovery::on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) {
  using S = rtps::WriterDiscoveryInfo;
  std::lock_guard lock(mutex_);
  const std::string guid = guidString(info.info.guid());
  const std::string prefix = prefixString(info.info.guid().guidPrefix);
  const auto owner = participants_.count(prefix) ? participants_[prefix].name : prefix;
  DiscoveryEvent e{{}, "writer", "new", "DISCOVERED_WRITER", info.info.topicName().to_string(), owner, guid};
  if (info.status == S::REMOVED_WRITER) {
    endpoints_.erase(guid);
    e.change = "gone";
    e.reason = "REMOVED_WRITER";
  } else {
    auto& w = endpoints_[guid];
    w = EndpointEntry{true, guid, prefix, e.name, info.info.typeName().to_string(), info.info.m_qos, {}};
    seen_[guid] = w;
    if (info.status == S::CHANGED_QOS_WRITER) e.change = "qos-changed", e.reason = "CHANGED_QOS_WRITER";
    e.reason += " [" + w.type + "]";
  }
  push(std::move(e));
}

void Discovery::on_subscriber_discovery(fdds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) {
  using S = rtps::ReaderDiscoveryInfo;
  std::lock_guard lock(mutex_);
  const std::string guid = guidString(info.info.guid());
  const std::string prefix = prefixString(info.info.guid().guidPrefix);
  const auto owner = participants_.count(prefix) ? participants_[prefix].name : prefix;
  DiscoveryEvent e{{}, "reader", "new", "DISCOVERED_READER", info.info.topicName().to_string(), owner, guid};
  if (info.status == S::REMOVED_READER) {
    endpoints_.erase(guid);
    e.change = "gone";
    e.reason = "REMOVED_READER";
  } else {
    auto& r = endpoints_[guid];
    r = EndpointEntry{false, guid, prefix, e.name, info.info.typeName().to_string(), {}, info.info.m_qos};
    seen_[guid] = r;
    if (info.status == S::CHANGED_QOS_READER) e.change = "qos-changed", e.reason = "CHANGED_QOS_READER";
    e.reason += " [" + r.type + "]";
  }
  push(std::move(e));
}

std::vector<ParticipantEntry> Discovery::participants() {
  std::lock_guard lock(mutex_);
  std::vector<ParticipantEntry> v;
  for (const auto& [k, p] : participants_) v.push_back(p);
  return v;
}

std::vector<EndpointEntry> Discovery::endpoints() {
  std::lock_guard lock(mutex_);
  std::vector<EndpointEntry> v;
  for (const auto& [k, e] : endpoints_) v.push_back(e);
  return v;
}

std::vector<EndpointEntry> Discovery::endpointsSeen() {
  std::lock_guard lock(mutex_);
  std::vector<EndpointEntry> v;
  for (const auto& [k, e] : seen_) v.push_back(e);
  return v;
}

std::vector<DiscoveryEvent> Discovery::takeEvents() {
  std::lock_guard lock(mutex_);
  std::vector<DiscoveryEvent> v(events_.begin(), events_.end());
  events_.clear();
  return v;
}

std::string Discovery::ownerName(const std::string& guid_prefix) {
  std::lock_guard lock(mutex_);
  auto it = participants_.find(guid_prefix);
  return it == participants_.end() ? guid_prefix : it->second.name;
}

std::vector<std::string> incompatibilities(const EndpointEntry& w, const EndpointEntry& r) {
  std::vector<std::string> why;
  const auto& o = w.wqos;
  const auto& q = r.rqos;
  if (w.type != r.type) why.push_back("type: writer " + w.type + ", reader " + r.type);
  if (q.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS && o.m_reliability.kind != q.m_reliability.kind)
    why.push_back("reliability: reader asks RELIABLE, writer offers BEST_EFFORT");
  if (o.m_durability.kind < q.m_durability.kind)
    why.push_back("durability: reader asks " + durabilityName(q.m_durability) + ", writer offers " +
                  durabilityName(o.m_durability));
  if (q.m_deadline.period < o.m_deadline.period)
    why.push_back("deadline: reader asks " + durationName(q.m_deadline.period) + ", writer offers " +
                  durationName(o.m_deadline.period));
  if (o.m_liveliness.kind < q.m_liveliness.kind)
    why.push_back("liveliness: reader asks " + livelinessName(q.m_liveliness) + ", writer offers " +
                  livelinessName(o.m_liveliness));
  if (q.m_liveliness.lease_duration < o.m_liveliness.lease_duration)
    why.push_back("liveliness lease: reader asks " + durationName(q.m_liveliness.lease_duration) + ", writer offers " +
                  durationName(o.m_liveliness.lease_duration));
  if (o.m_ownership.kind != q.m_ownership.kind) why.push_back("ownership: writer and reader differ");
  if (o.m_disablePositiveACKs.enabled && !q.m_disablePositiveACKs.enabled)
    why.push_back("disable positive ACKs: the writer has it, the reader does not (Fast DDS refuses)");
  return why;
}

}  // namespace escort::tools::spy
