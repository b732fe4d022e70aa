#include "escort/app/report.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "escort/app/config_file.hpp"

namespace escort::app {

namespace {

nlohmann::ordered_json lostJson(const std::vector<LostRobot>& lost) {
  auto out = nlohmann::ordered_json::array();
  for (const auto& r : lost) {
    nlohmann::ordered_json e = {{"id", r.id}, {"tick", r.tick}, {"cause", r.cause}, {"detected_at", r.detected_at}};
    if (r.rejoined_tick) e["rejoined_tick"] = *r.rejoined_tick;
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace

std::string reportJson(const MissionMetrics& m, const Config& config, std::uint64_t seed, int scouts,
                       const ReportExtras& extras) {
  nlohmann::ordered_json j;
  j["outcome"] = toString(m.outcome);
  j["ticks"] = m.ticks;
  j["seed"] = seed;
  j["scouts"] = scouts;
  j["convoy_path_length"] = m.convoy_path_length;
  j["street_deviations"] = m.street_deviations;
  j["convoy_exposure"] = m.convoy_exposure;
  j["convoy_contacts"] = m.convoy_contacts;
  j["scout_exposure"] = m.scout_exposure;
  j["scout_contacts"] = m.scout_contacts;
  auto& pe = j["scout_exposure_per_scout"] = nlohmann::ordered_json::object();
  for (const auto& [id, v] : m.scout_exposure_per_scout) pe[std::to_string(id)] = v;
  auto& pc = j["scout_contacts_per_scout"] = nlohmann::ordered_json::object();
  for (const auto& [id, v] : m.scout_contacts_per_scout) pc[std::to_string(id)] = v;
  j["formation"] = {{"radial_error_mean", m.formation.radial_error_mean},
                    {"radial_error_max", m.formation.radial_error_max},
                    {"spacing_error_mean", m.formation.spacing_error_mean},
                    {"largest_uncovered_arc_mean", m.formation.largest_uncovered_arc_mean},
                    {"largest_uncovered_arc_max", m.formation.largest_uncovered_arc_max}};
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(m.trajectory_digest));
  j["trajectory_digest"] = hex;
  // Where each robot ended (by id; 0 the convoy), e.g. to find it on a picture; none before a tick.
  if (!m.final_states.empty()) {
    std::map<int, const Pose*> by_id;
    for (const auto& s : m.final_states) by_id[s.id] = &s.pose;
    auto& fp = j["final_poses"] = nlohmann::ordered_json::object();
    for (const auto& [id, p] : by_id) fp[std::to_string(id)] = {{"x", p->x}, {"y", p->y}, {"heading", p->heading}};
  }
  j["config"] = nlohmann::ordered_json::parse(configJson(config));
  j["robots_lost"] = lostJson(extras.robots_lost);
  j["patches_sent"] = extras.patches.sent;
  j["patches_received"] = extras.patches.received;
  j["patches_lost"] = extras.patches.sent - std::min(extras.patches.sent, extras.patches.received);
  auto& rj = j["rejected"] = nlohmann::ordered_json::object();
  for (const auto& [topic, reasons] : extras.rejected)
    for (const auto& [reason, count] : reasons) rj[topic][reason] = count;
  return j.dump(2);
}

std::string reportJson(const MissionRunner& mission) {
  const auto& m = mission.world().metrics();
  ReportExtras extras;
  const auto reports = static_cast<std::uint64_t>(mission.scouts().size()) * static_cast<std::uint64_t>(m.ticks);
  extras.patches = {reports, reports};
  return reportJson(m, mission.config(), mission.params().seed, mission.params().scouts, extras);
}

std::string annotateLost(const std::string& report_json, const std::map<int, long>& killed, const std::string& cause) {
  auto j = nlohmann::ordered_json::parse(report_json);
  if (!j.is_object() || !j.contains("robots_lost") || !j["robots_lost"].is_array())
    throw std::runtime_error("not a mission report (no robots_lost)");
  auto& lost = j["robots_lost"];
  for (const auto& [id, tick] : killed) {
    auto entry = std::find_if(lost.begin(), lost.end(), [&, id = id, tick = tick](const auto& e) {
      return e.value("id", -1) == id && e.value("tick", -1L) >= tick && !e.contains("detected");
    });
    if (entry == lost.end()) {  // killed after the world's last look (or unseen): the launcher knows
      lost.push_back({{"id", id}, {"tick", tick}, {"cause", cause}, {"detected", nullptr}});
      continue;
    }
    (*entry)["detected"] = (*entry)["cause"];
    (*entry)["cause"] = cause;
  }
  return j.dump(2);
}

}  // namespace escort::app
