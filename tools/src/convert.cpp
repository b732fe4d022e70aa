#include "convert.hpp"

#include "escort/core/mission_params.hpp"
#include "escort/core/planner.hpp"

namespace escort::tools {
namespace {
const char* roleName(msg::Role r) { return r == msg::CONVOY ? "convoy" : "scout"; }
// The names are the core's own (toString), so that the spy and the reports speak alike.
const char* behaviourName(msg::Behaviour b) { return toString(static_cast<Behaviour>(b)); }
const char* planStatusName(msg::PlanStatus s) { return toString(static_cast<PlanStatus>(s)); }
nlohmann::ordered_json intruder(const msg::IntruderState& s) {
  return {{"id", s.id()},
          {"x", s.x()},
          {"y", s.y()},
          {"heading", s.heading()},
          {"mode", s.mode() == msg::PURSUE ? "pursue" : "wander"},
          {"target", s.target()}};
}
}  // namespace

nlohmann::ordered_json toJson(const msg::Clock& m) {
  nlohmann::ordered_json j{{"tick", m.tick()}, {"roster", m.roster()}, {"finished", m.finished()}};
  j["intruders"] = nlohmann::ordered_json::array();
  for (const auto& s : m.intruders()) j["intruders"].push_back(intruder(s));
  return j;
}
nlohmann::ordered_json toJson(const msg::Intruders& m) {
  nlohmann::ordered_json j{{"tick", m.tick()}};
  j["intruders"] = nlohmann::ordered_json::array();
  for (const auto& s : m.intruders()) j["intruders"].push_back(intruder(s));
  return j;
}
nlohmann::ordered_json toJson(const msg::TerrainTile& m) {
  return {{"tile_id", m.tile_id()},
          {"tile_count", m.tile_count()},
          {"map_width", m.map_width()},
          {"map_height", m.map_height()},
          {"x0", m.x0()},
          {"y0", m.y0()},
          {"width", m.width()},
          {"height", m.height()},
          {"cells", m.cells().size()},
          {"map_digest", m.map_digest()},
          {"start", {m.start_x(), m.start_y()}},
          {"goal", {m.goal_x(), m.goal_y()}}};
}
nlohmann::ordered_json toJson(const msg::RobotPose& m) {
  return {{"robot_id", m.robot_id()},
          {"role", roleName(m.role())},
          {"tick", m.tick()},
          {"x", m.x()},
          {"y", m.y()},
          {"heading", m.heading()},
          {"v", m.v()},
          {"omega", m.omega()},
          {"behaviour", behaviourName(m.behaviour())}};
}
nlohmann::ordered_json toJson(const msg::TeamPoses& m) {
  nlohmann::ordered_json j{{"tick", m.tick()}};
  j["poses"] = nlohmann::ordered_json::array();
  for (const auto& p : m.poses()) j["poses"].push_back(toJson(p));
  return j;
}
nlohmann::ordered_json toJson(const msg::Report& m) {
  nlohmann::ordered_json j{{"robot_id", m.robot_id()},
                           {"tick", m.tick()},
                           {"seq", m.seq()},
                           {"pose", toJson(m.pose())},
                           {"cells", m.cell_index().size()}};
  j["sightings"] = nlohmann::ordered_json::array();
  for (const auto& s : m.sightings()) j["sightings"].push_back({{"id", s.intruder_id()}, {"x", s.x()}, {"y", s.y()}});
  return j;
}
nlohmann::ordered_json toJson(const msg::Plan& m) {
  nlohmann::ordered_json j{
      {"tick", m.tick()}, {"status", planStatusName(m.status())}, {"cost", m.cost()}, {"path_length", m.path_length()}};
  auto& head = j["path_head"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < m.path().size() && i < 5; ++i) head.push_back({m.path()[i].x(), m.path()[i].y()});
  return j;
}
nlohmann::ordered_json toJson(const msg::Params& m) {
  return {{"revision", m.revision()},
          {"weights.distance", m.w_distance()},
          {"weights.gradient", m.w_gradient()},
          {"weights.distance_transform", m.w_distance_transform()},
          {"weights.traversability", m.w_traversability()}};
}
nlohmann::ordered_json toJson(const msg::Status& m) {
  const char* phase = m.phase() == msg::WAITING ? "waiting" : (m.phase() == msg::RUNNING ? "running" : "finished");
  nlohmann::ordered_json j{{"tick", m.tick()},
                           {"phase", phase},
                           {"convoy", {m.convoy_x(), m.convoy_y()}},
                           {"distance_to_goal", m.distance_to_goal()},
                           {"convoy_contacts", m.convoy_contacts()},
                           {"scout_contacts", m.scout_contacts()}};
  auto& rejected = j["rejected"] = nlohmann::ordered_json::object();
  for (const auto& r : m.rejected()) rejected[r.topic()][r.reason()] = r.count();
  if (!m.report_json().empty()) j["report"] = nlohmann::ordered_json::parse(m.report_json(), nullptr, false);
  return j;
}

nlohmann::ordered_json toJson(const msg::MissionConfig& m) {
  nlohmann::ordered_json j{{"digest", m.digest()}, {"entries", m.entries().size()}};
  auto& config = j["config"] = nlohmann::ordered_json::object();
  for (const auto& e : m.entries()) {
    const std::string text = e.value().to_string();
    auto v = nlohmann::ordered_json::parse(text, nullptr, false);
    config[e.key().to_string()] = (v.is_number() || v.is_boolean()) ? v : nlohmann::ordered_json(text);
  }
  return j;
}
nlohmann::ordered_json toJson(const msg::BeliefTile& m) {
  std::size_t known = 0;
  for (const auto k : m.known()) known += k != 0;
  return {{"tile_id", m.tile_id()}, {"tick", m.tick()},         {"map_width", m.map_width()},
          {"map_height", m.map_height()}, {"x0", m.x0()},        {"y0", m.y0()},
          {"width", m.width()},           {"height", m.height()}, {"tiles_known", m.tiles_known()},
          {"cells", m.known().size()},    {"known_cells", known}};
}

nlohmann::ordered_json toJson(const msg::RobotRejections& m) {
  nlohmann::ordered_json j{{"robot_id", m.robot_id()}};
  auto& rejected = j["rejected"] = nlohmann::ordered_json::object();
  for (const auto& r : m.rejected()) rejected[r.topic()][r.reason()] = r.count();
  return j;
}

}  // namespace escort::tools
