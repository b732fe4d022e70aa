#include "spy_list.hpp"

#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "spy_discovery.hpp"

namespace escort::tools::spy {

using Json = nlohmann::ordered_json;
using namespace std::chrono_literals;

namespace {

struct ListOptions {
  double seconds = 2.0;
  bool qos = false, watch = false, json = false;
};

// Listens for discovery for @p seconds (0: until a stop signal), calling @p each every 50 ms.
void listen(double seconds, const std::function<void()>& each = {}) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while ((seconds <= 0 || std::chrono::steady_clock::now() < until) && !escort::wire::stopRequested()) {
    std::this_thread::sleep_for(50ms);
    if (each) each();
  }
}

// History is not announced in discovery: this is the topic's profile in the QoS file, as escort's
// own processes use it.
std::string profileHistory(const std::string& topic, bool writer) {
  namespace x = eprosima::fastrtps::xmlparser;
  eprosima::fastrtps::TopicAttributes t;
  bool ok;
  if (writer) {
    eprosima::fastrtps::PublisherAttributes a;
    ok = x::XMLProfileManager::fillPublisherAttributes(topic, a, false) == x::XMLP_ret::XML_OK;
    t = a.topic;
  } else {
    eprosima::fastrtps::SubscriberAttributes a;
    ok = x::XMLProfileManager::fillSubscriberAttributes(topic, a, false) == x::XMLP_ret::XML_OK;
    t = a.topic;
  }
  if (!ok) return "unknown";
  if (t.historyQos.kind == eprosima::fastdds::dds::KEEP_ALL_HISTORY_QOS) return "KEEP_ALL (profile)";
  return "KEEP_LAST " + std::to_string(t.historyQos.depth) + " (profile)";
}

Json endpointJson(const EndpointEntry& e, Discovery& d, const std::map<std::string, double>& leases) {
  const auto& rel = e.writer ? e.wqos.m_reliability : e.rqos.m_reliability;
  const auto& dur = e.writer ? e.wqos.m_durability : e.rqos.m_durability;
  const auto& dl = e.writer ? e.wqos.m_deadline : e.rqos.m_deadline;
  const auto& lv = e.writer ? e.wqos.m_liveliness : e.rqos.m_liveliness;
  const auto lease = leases.count(e.guid_prefix) ? leases.at(e.guid_prefix) : 0.0;
  return {{"kind", e.writer ? "writer" : "reader"},
          {"participant", d.ownerName(e.guid_prefix)},
          {"guid", e.guid},
          {"reliability", reliabilityName(rel)},
          {"durability", durabilityName(dur)},
          {"history", profileHistory(e.topic, e.writer)},
          {"deadline", durationName(dl.period)},
          {"liveliness", livelinessName(lv)},
          {"liveliness_lease", durationName(lv.lease_duration)},
          {"participant_lease_s", lease}};
}

Json snapshot(Discovery& d, bool qos) {
  Json j;
  j["participants"] = Json::array();
  std::map<std::string, double> leases;
  for (const auto& p : d.participants()) {
    leases[p.guid_prefix] = p.lease_s;
    if (!p.present) continue;
    j["participants"].push_back({{"name", p.name},
                                 {"host", p.host},
                                 {"pid", p.pid},
                                 {"user", p.user},
                                 {"guid_prefix", p.guid_prefix},
                                 {"lease_s", p.lease_s}});
  }
  std::map<std::string, Json> topics;
  auto add = [](Json& t, const char* key) { t[key] = t[key].get<int>() + 1; };
  for (const auto& e : d.endpointsSeen()) {  // what came and went while the spy listened, too
    auto& t = topics[e.topic];
    if (t.is_null())
      t = {{"topic", e.topic}, {"type", e.type},    {"writers", 0},
           {"readers", 0},     {"writers_seen", 0}, {"readers_seen", 0}};
    add(t, e.writer ? "writers_seen" : "readers_seen");
  }
  for (const auto& e : d.endpoints()) {
    auto& t = topics[e.topic];
    add(t, e.writer ? "writers" : "readers");
    if (qos) t["endpoints"].push_back(endpointJson(e, d, leases));
  }
  j["topics"] = Json::array();
  for (auto& [name, t] : topics) j["topics"].push_back(std::move(t));
  return j;
}

std::string pad(std::string s, std::size_t w) {
  if (s.size() < w) s.append(w - s.size(), ' ');
  return s + " ";
}

void printHuman(const Json& j) {
  std::cout << "PARTICIPANTS (" << j["participants"].size() << ")\n  " << pad("NAME", 20) << pad("HOST", 16)
            << pad("PID", 8) << pad("USER", 10) << "GUID PREFIX\n";
  for (const auto& p : j["participants"])
    std::cout << "  " << pad(p["name"], 20) << pad(p["host"], 16) << pad(std::to_string(p["pid"].get<long>()), 8)
              << pad(p["user"], 10) << p["guid_prefix"].get<std::string>() << "\n";
  std::cout << "TOPICS (" << j["topics"].size() << ")\n  " << pad("TOPIC", 20) << pad("TYPE", 28) << pad("WRITERS", 8)
            << "READERS\n";
  for (const auto& t : j["topics"]) {
    std::cout << "  " << pad(t["topic"], 20) << pad(t["type"], 28) << pad(std::to_string(t["writers"].get<int>()), 8)
              << t["readers"].get<int>() << "\n";
    if (!t.contains("endpoints")) continue;
    for (const auto& e : t["endpoints"]) {
      char lease[32];
      std::snprintf(lease, sizeof lease, "%g s", e["participant_lease_s"].get<double>());
      std::cout << "    " << (e["kind"] == "writer" ? "W " : "R ") << pad(e["participant"], 18)
                << pad(e["reliability"], 11) << pad(e["durability"], 15) << "history " << pad(e["history"], 18)
                << "deadline " << pad(e["deadline"], 5) << "liveliness " << e["liveliness"].get<std::string>() << " "
                << pad(e["liveliness_lease"], 5) << "lease " << lease << "\n";
    }
  }
}

int runList(const ListOptions& o, const Globals& g) {
  Discovery d;
  auto p = joinDomain(g, &d);
  if (o.watch) {
    listen(o.seconds, [&] {
      for (const auto& e : d.takeEvents()) std::cout << (o.json ? e.json().dump() : e.text()) << std::endl;
    });
    return 0;
  }
  listen(o.seconds);
  const Json j = snapshot(d, o.qos);
  if (o.json)
    std::cout << j.dump(2) << "\n";
  else
    printHuman(j);
  return 0;
}

struct QosCheckOptions {
  double seconds = 2.0;
  bool json = false;
};

int runQosCheck(const QosCheckOptions& o, const Globals& g) {
  Discovery d;
  auto p = joinDomain(g, &d);
  listen(o.seconds);
  const auto all = d.endpoints();
  Json out = Json::array();
  for (const auto& w : all) {
    if (!w.writer) continue;
    for (const auto& r : all) {
      if (r.writer || r.topic != w.topic) continue;
      const auto why = incompatibilities(w, r);
      if (why.empty()) continue;
      out.push_back({{"topic", w.topic},
                     {"writer", d.ownerName(w.guid_prefix)},
                     {"writer_guid", w.guid},
                     {"reader", d.ownerName(r.guid_prefix)},
                     {"reader_guid", r.guid},
                     {"why", why}});
    }
  }
  if (o.json) {
    for (const auto& x : out) std::cout << x.dump() << "\n";
  } else if (out.empty()) {
    std::cout << "qos-check: all " << all.size() << " endpoints: every writer/reader pair on a topic is compatible\n";
  } else {
    for (const auto& x : out) {
      std::cout << x["topic"].get<std::string>() << ": writer " << x["writer"].get<std::string>() << " -> reader "
                << x["reader"].get<std::string>() << "\n";
      for (const auto& w : x["why"]) std::cout << "    " << w.get<std::string>() << "\n";
    }
  }
  return out.empty() ? 0 : 1;
}

}  // namespace

Run setupList(CLI::App& cmd) {
  auto o = std::make_shared<ListOptions>();
  auto* secs = cmd.add_option("--seconds", o->seconds, "how long to listen (with --watch: 0, until Ctrl-C)")
                   ->capture_default_str();
  cmd.add_flag("--qos", o->qos, "each endpoint's reliability, durability, history, deadline, liveliness, lease");
  cmd.add_flag("--watch", o->watch, "print discovery events as they happen, with Fast DDS's reason");
  cmd.add_flag("--json", o->json, "JSON (one document; with --watch one object per line)");
  return [o, secs](const Globals& g) {
    ListOptions run = *o;
    if (run.watch && secs->count() == 0) run.seconds = 0;
    return runList(run, g);
  };
}

Run setupQosCheck(CLI::App& cmd) {
  auto o = std::make_shared<QosCheckOptions>();
  cmd.add_option("--seconds", o->seconds, "how long to listen for endpoints")->capture_default_str();
  cmd.add_flag("--json", o->json, "one JSON object per incompatible pair");
  return [o](const Globals& g) { return runQosCheck(*o, g); };
}

}  // namespace escort::tools::spy
