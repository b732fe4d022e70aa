#include "escort/app/outcome.hpp"

#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <type_traits>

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

namespace {
// A NaN is written as null (nlohmann): read it back as NaN (or 0 for a count), never throw on it.
template <class T>
T numberAt(const nlohmann::json& j, const char* key) {
  const auto& v = j.at(key);
  if (v.is_null()) return std::is_floating_point_v<T> ? std::numeric_limits<T>::quiet_NaN() : T{};
  return v.get<T>();
}
}  // namespace

MissionMetrics reportSummary(const std::string& report_json) {
  MissionMetrics m;
  try {
    const auto j = nlohmann::json::parse(report_json);
    m.outcome = outcomeNamed(j.at("outcome").get<std::string>());
    m.ticks = numberAt<long>(j, "ticks");
    m.convoy_path_length = numberAt<double>(j, "convoy_path_length");
    m.street_deviations = numberAt<long>(j, "street_deviations");
    m.convoy_exposure = numberAt<long>(j, "convoy_exposure");
    m.convoy_contacts = numberAt<long>(j, "convoy_contacts");
    m.scout_exposure = numberAt<long>(j, "scout_exposure");
    m.scout_contacts = numberAt<long>(j, "scout_contacts");
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not a mission report: ") + e.what());
  }
  return m;
}

Outcome outcomeNamed(const std::string& name) {
  for (auto o : {Outcome::RUNNING, Outcome::GOAL_REACHED, Outcome::TIMEOUT, Outcome::CONVOY_LOST, Outcome::STALLED})
    if (name == toString(o)) return o;
  throw std::runtime_error("unknown mission outcome \"" + name + "\"");
}

int exitCodeOf(Outcome outcome) { return outcome == Outcome::GOAL_REACHED ? kExitOk : kExitFailure; }

}  // namespace escort::app
