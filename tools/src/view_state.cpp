#include "view_state.hpp"

#include <nlohmann/json.hpp>

#include "escort/core/error.hpp"

namespace escort::tools::view {

namespace {

// Before the map is known, a status is checked against the largest map the schema allows.
wire::Limits limitsBeforeMap() {
  wire::Limits l;
  l.map_width = l.map_height = 8000;
  return l;
}

}  // namespace

bool ViewState::accept(const char* topic, wire::Reason r, const Guid& writer) {
  if (r == wire::Reason::OK) return true;
  if (rejections_.note(topic, r, writer))
    std::fprintf(stderr, "escort-view: rejected a sample on %s (%s); counting, not logging more of these\n", topic,
                 wire::toString(r));
  return false;
}

void ViewState::onUndecodable(const std::string& topic, const Guid& writer) {
  accept(topic.c_str(), wire::Reason::UNDECODABLE, writer);
}

void ViewState::onTile(const msg::TerrainTile& t, const Guid& writer) {
  if (!accept(wire::topic::kTerrain, wire::validate(t), writer)) return;
  if (map_ && t.map_digest() == map_digest_) return;  // a tile of the map we have
  assembler_.add(t);
  if (!assembler_.complete()) return;
  try {
    map_ = assembler_.map();
  } catch (const Error&) {  // the digest does not match the tiles: wait for a consistent set
    accept(wire::topic::kTerrain, wire::Reason::BAD_VALUE, writer);
    return;
  }
  map_digest_ = t.map_digest();
  world_ = writer.guidPrefix;
  wire::Limits l;
  l.map_width = map_->width();
  l.map_height = map_->height();
  limits_ = l;
  known_ = Grid<std::uint8_t>(map_->width(), map_->height(), 0);
  track_.clear();
  changed_ = true;
}

void ViewState::onClock(const msg::Clock& c, const Guid& writer) {
  if (!limits_ || !accept(wire::topic::kClock, wire::validate(c, *limits_), writer)) return;
  scouts_.clear();
  for (const auto& p : c.poses()) {
    const RobotState s = wire::fromMsg(p);
    if (p.robot_id() != kConvoyId) {
      scouts_[s.id] = s;
      continue;
    }
    if (p.tick() == msg::HELLO_TICK || (convoy_ && p.tick() < convoy_tick_)) continue;
    convoy_ = s.pose;
    convoy_tick_ = p.tick();
    if (track_.empty() || track_.back().tick < p.tick()) track_.push_back({p.tick(), s.pose});
  }
  intruders_ = wire::fromMsg(c.intruders());
  changed_ = true;
}

void ViewState::onReport(const msg::Report& r, const Guid& writer) {
  if (!limits_ || !accept(wire::topic::kReport, wire::validate(r, *limits_), writer)) return;
  for (const auto i : r.cell_index()) known_.at(i) = 1;  // validated: inside the map
  for (const auto& s : r.sightings()) sighted_[s.intruder_id()] = {cellAt(s.x(), s.y()), r.tick()};
  changed_ = true;
}

void ViewState::onPlan(const msg::Plan& p, const Guid& writer) {
  if (!limits_ || !accept(wire::topic::kPlan, wire::validate(p, *limits_), writer)) return;
  if (p.tick() < plan_tick_) return;
  plan_tick_ = p.tick();
  plan_.clear();
  for (const auto& w : p.path()) plan_.push_back({w.x(), w.y()});
  changed_ = true;
}

void ViewState::onStatus(const msg::Status& s, const Guid& writer) {
  if (!accept(wire::topic::kStatus, wire::validate(s, limits_ ? *limits_ : limitsBeforeMap()), writer)) return;
  StatusLine line{s.tick(),           s.phase(), s.convoy_x(), s.convoy_y(), s.distance_to_goal(), s.convoy_contacts(),
                  s.scout_contacts(), {}};
  if (!s.report_json().empty()) {
    const auto report = nlohmann::json::parse(s.report_json(), nullptr, false);
    if (report.is_object() && report.contains("outcome") && report["outcome"].is_string())
      line.outcome = report["outcome"].get<std::string>();
  }
  status_ = line;
  if (s.phase() != msg::WAITING && (!convoy_ || s.tick() >= convoy_tick_)) {
    Pose p = convoy_.value_or(Pose{});
    p.x = s.convoy_x();
    p.y = s.convoy_y();
    convoy_ = p;
    convoy_tick_ = s.tick();
    if (track_.empty() || track_.back().tick < s.tick()) track_.push_back({s.tick(), p});
  }
  changed_ = true;
}

void ViewState::onMission(const msg::MissionConfig& m, const Guid& writer) {
  Config c;
  if (!accept(wire::topic::kMission, wire::validate(m, &c), writer)) return;
  auto& known = missions_[writer.guidPrefix];
  last_mission_ = writer.guidPrefix;
  if (known.digest == m.digest()) return;
  known = {m.digest(), missionParams(c)};
  changed_ = true;
}

const MissionParams* ViewState::mission() const {
  const auto& from = world_ ? world_ : last_mission_;
  if (!from) return nullptr;
  const auto it = missions_.find(*from);
  return it == missions_.end() ? nullptr : &it->second.params;
}

std::optional<Pose> ViewState::convoy() const { return convoy_; }

bool ViewState::takeChanged() {
  const bool c = changed_;
  changed_ = false;
  return c;
}

}  // namespace escort::tools::view
