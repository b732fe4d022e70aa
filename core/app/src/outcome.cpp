#include "escort/app/outcome.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "escort/app/cli.hpp"

namespace escort::app {

std::string outcomeLine(const MissionMetrics& m) {
  char line[512];
  std::snprintf(line, sizeof line,
                "outcome %s after %ld ticks: path %.1f cells, %ld street deviations, convoy exposure %ld (%ld "
                "contacts), scout exposure %ld (%ld contacts)",
                toString(m.outcome), m.ticks, m.convoy_path_length, m.street_deviations, m.convoy_exposure,
                m.convoy_contacts, m.scout_exposure, m.scout_contacts);
  return line;
}

MissionMetrics reportSummary(const std::string& report_json) {
  MissionMetrics m;
  try {
    const auto j = nlohmann::json::parse(report_json);
    m.outcome = outcomeNamed(j.at("outcome").get<std::string>());
    m.ticks = j.at("ticks").get<long>();
    m.convoy_path_length = j.at("convoy_path_length").get<double>();
    m.street_deviations = j.at("street_deviations").get<long>();
    m.convoy_exposure = j.at("convoy_exposure").get<long>();
    m.convoy_contacts = j.at("convoy_contacts").get<long>();
    m.scout_exposure = j.at("scout_exposure").get<long>();
    m.scout_contacts = j.at("scout_contacts").get<long>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not a mission report: ") + e.what());
  }
  return m;
}

Outcome outcomeNamed(const std::string& name) {
  for (auto o : {Outcome::RUNNING, Outcome::GOAL_REACHED, Outcome::TIMEOUT, Outcome::CONVOY_LOST})
    if (name == toString(o)) return o;
  throw std::runtime_error("unknown mission outcome \"" + name + "\"");
}

int exitCodeOf(Outcome outcome) { return outcome == Outcome::GOAL_REACHED ? kExitOk : kExitFailure; }

}  // namespace escort::app
