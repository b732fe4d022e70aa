#include "escort/app/report.hpp"

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "escort/app/config_file.hpp"

namespace escort::app {

std::string reportJson(const MissionMetrics& m, const Config& config, std::uint64_t seed, int scouts,
                       const RejectionCounts& rejected) {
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
  auto& rj = j["rejected"] = nlohmann::ordered_json::object();
  for (const auto& [topic, reasons] : rejected)
    for (const auto& [reason, count] : reasons) rj[topic][reason] = count;
  return j.dump(2);
}

std::string reportJson(const MissionRunner& mission) {
  return reportJson(mission.world().metrics(), mission.config(), mission.params().seed, mission.params().scouts);
}

}  // namespace escort::app
