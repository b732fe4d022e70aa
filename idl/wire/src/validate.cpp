#include "escort/wire/validate.hpp"

#include <algorithm>
#include <cmath>

#include "escort/core/config.hpp"
#include "escort/core/error.hpp"
#include "escort/wire/mission.hpp"
#include "escort/wire/security.hpp"

namespace escort::wire {

namespace {

// Headings are not wrapped on the wire (a scout starts at up to 3 pi): bound them only where a
// double loses the precision trigonometry needs.
constexpr double kMaxHeading = 1e6;
// Ticks a convoy's report window reaches ahead of the tick it relays (TeamListener::kReportsAhead).
constexpr std::uint64_t kTeamTicksAhead = 64;

struct Range {
  double min, max;
};

// The schema is the source of truth for every range a number on the wire must respect.
Range schemaRange(const std::string& key) {
  for (const auto& k : configSchema())
    if (k.key == key) return {k.min, k.max};
  throw Error("validate: no schema key " + key);
}

const Range& mapRange() {
  static const Range r = [] {
    const auto w = schemaRange("map.width"), h = schemaRange("map.height");
    return Range{std::max(w.min, h.min), std::min(w.max, h.max)};
  }();
  return r;
}

bool finite(std::initializer_list<double> xs) {
  return std::all_of(xs.begin(), xs.end(), [](double x) { return std::isfinite(x); });
}

bool insideMap(double x, double y, const Limits& l) {
  return x >= -l.margin && y >= -l.margin && x <= l.map_width + l.margin && y <= l.map_height + l.margin;
}

bool cellInside(std::int64_t x, std::int64_t y, const Limits& l) {
  return x >= 0 && y >= 0 && x < l.map_width && y < l.map_height;
}

std::int64_t cellCount(const Limits& l) { return static_cast<std::int64_t>(l.map_width) * l.map_height; }

bool robotId(std::int64_t id, const Limits& l) { return id >= 0 && id <= l.max_robot_id; }

bool tickOk(std::uint64_t t, const Limits& l) { return t <= l.max_tick; }

// Sequences of robot ids as the world and the convoy write them: strictly increasing.
Reason increasingIds(const std::vector<std::int32_t>& ids, std::int64_t lo, const Limits& l) {
  if (ids.size() > static_cast<std::size_t>(l.max_robot_id) + 1) return Reason::BAD_LENGTH;
  std::int64_t prev = lo - 1;
  for (auto id : ids) {
    if (!robotId(id, l) || id < lo || id <= prev) return Reason::BAD_ID;
    prev = id;
  }
  return Reason::OK;
}

Reason intruders(const std::vector<msg::IntruderState>& v, const Limits& l) {
  if (v.size() > static_cast<std::size_t>(l.max_intruders)) return Reason::BAD_LENGTH;
  for (const auto& s : v)
    if (auto r = validate(s, l); r != Reason::OK) return r;
  return Reason::OK;
}

Reason weight(double w, const char* key) {
  if (!std::isfinite(w)) return Reason::NON_FINITE;
  const auto r = schemaRange(key);
  return w >= r.min && w <= r.max ? Reason::OK : Reason::BAD_WEIGHT;
}

}  // namespace

const char* toString(Reason r) {
  switch (r) {
    case Reason::OK:
      return "ok";
    case Reason::NON_FINITE:
      return "non_finite";
    case Reason::OUT_OF_MAP:
      return "out_of_map";
    case Reason::OUT_OF_RANGE:
      return "out_of_range";
    case Reason::TOO_FAST:
      return "too_fast";
    case Reason::TICK_WINDOW:
      return "tick_window";
    case Reason::BAD_LENGTH:
      return "bad_length";
    case Reason::BAD_RECT:
      return "bad_rect";
    case Reason::BAD_MAP_SIZE:
      return "bad_map_size";
    case Reason::BAD_WEIGHT:
      return "bad_weight";
    case Reason::BAD_REVISION:
      return "bad_revision";
    case Reason::BAD_ID:
      return "bad_id";
    case Reason::BAD_ENUM:
      return "bad_enum";
    case Reason::BAD_VALUE:
      return "bad_value";
    case Reason::WRONG_WRITER:
      return "wrong_writer";
    case Reason::UNDECODABLE:
      return "undecodable";
    case Reason::BAD_KEY:
      return "bad_key";
  }
  return "unknown";
}

Limits limitsFor(const MissionParams& p, int map_width, int map_height) {
  Limits l;
  l.map_width = map_width;
  l.map_height = map_height;
  l.max_robot_id = static_cast<int>(schemaRange("mission.scouts").max);
  l.max_intruders = static_cast<int>(schemaRange("intruders.count").max);
  l.max_tick = static_cast<std::uint64_t>(p.max_ticks) + 2;  // the final clock is max_ticks + 1
  l.v_convoy = p.v_convoy;
  l.v_scout = p.v_scout;
  l.omega_max = p.omega_max;
  l.r_sense = p.r_scout;
  l.r_detect = p.r_scout_detect;
  return l;
}

Reason validate(const msg::RobotPose& m, const Limits& l) {
  if (!robotId(m.robot_id(), l)) return Reason::BAD_ID;
  if (m.role() != msg::CONVOY && m.role() != msg::SCOUT) return Reason::BAD_ENUM;
  if ((m.role() == msg::CONVOY) != (m.robot_id() == kConvoyId)) return Reason::BAD_ID;
  if (static_cast<std::uint32_t>(m.behaviour()) > msg::STOPPED) return Reason::BAD_ENUM;
  if (m.tick() != msg::HELLO_TICK && !tickOk(m.tick(), l)) return Reason::TICK_WINDOW;
  if (!finite({m.x(), m.y(), m.heading(), m.v(), m.omega()})) return Reason::NON_FINITE;
  if (!insideMap(m.x(), m.y(), l)) return Reason::OUT_OF_MAP;
  if (std::abs(m.heading()) > kMaxHeading) return Reason::BAD_VALUE;
  const double v_max = m.robot_id() == kConvoyId ? l.v_convoy : l.v_scout;
  if (std::abs(m.v()) > v_max + l.slack || std::abs(m.omega()) > std::max(l.omega_max, 0.0) + l.slack)
    return Reason::TOO_FAST;
  return Reason::OK;
}

Reason validate(const msg::IntruderState& m, const Limits& l) {
  if (m.id() < 0 || m.id() >= l.max_intruders) return Reason::BAD_ID;
  if (m.mode() != msg::WANDER && m.mode() != msg::PURSUE) return Reason::BAD_ENUM;
  if (m.target() < -1 || m.target() > l.max_robot_id) return Reason::BAD_ID;
  if (!finite({m.x(), m.y(), m.heading()})) return Reason::NON_FINITE;
  if (!insideMap(m.x(), m.y(), l)) return Reason::OUT_OF_MAP;
  if (std::abs(m.heading()) > kMaxHeading) return Reason::BAD_VALUE;
  return Reason::OK;
}

Reason validate(const msg::Clock& m, const Limits& l) {
  if (!tickOk(m.tick(), l)) return Reason::TICK_WINDOW;
  if (auto r = increasingIds(m.roster(), 0, l); r != Reason::OK) return r;
  if (m.poses().size() != m.roster().size()) return Reason::BAD_LENGTH;
  for (std::size_t i = 0; i < m.poses().size(); ++i) {
    const auto& p = m.poses()[i];
    if (p.robot_id() != m.roster()[i]) return Reason::BAD_ID;
    if (auto r = validate(p, l); r != Reason::OK) return r;
    if (p.tick() != m.tick() - 1) return Reason::TICK_WINDOW;  // tick 0: HELLO_TICK, the hello poses
  }
  if (auto r = increasingIds(m.reporters(), 1, l); r != Reason::OK) return r;
  return intruders(m.intruders(), l);
}

Reason validate(const msg::Intruders& m, const Limits& l) {
  if (!tickOk(m.tick(), l)) return Reason::TICK_WINDOW;
  return intruders(m.intruders(), l);
}

Reason validate(const msg::TerrainTile& m, const Limits* l) {
  const auto& range = mapRange();
  const std::int64_t W = m.map_width(), H = m.map_height(), T = msg::TILE_SIZE;
  if (W < range.min || W > range.max || H < range.min || H > range.max) return Reason::BAD_MAP_SIZE;
  if (l && (W != l->map_width || H != l->map_height)) return Reason::BAD_MAP_SIZE;
  // 64-bit sums of 32-bit fields: x0 = 0xFFFFFF80 plus a width cannot wrap back into the map.
  const std::int64_t x0 = m.x0(), y0 = m.y0(), w = m.width(), h = m.height();
  if (w < 1 || h < 1 || w > T || h > T || x0 + w > W || y0 + h > H) return Reason::BAD_RECT;
  if (x0 % T != 0 || y0 % T != 0 || (w != T && x0 + w != W) || (h != T && y0 + h != H)) return Reason::BAD_RECT;
  const std::int64_t nx = (W + T - 1) / T, ny = (H + T - 1) / T;
  if (m.tile_count() != nx * ny || m.tile_id() != (y0 / T) * nx + x0 / T) return Reason::BAD_RECT;
  if (static_cast<std::int64_t>(m.cells().size()) != w * h) return Reason::BAD_LENGTH;
  const Limits inside{static_cast<int>(W), static_cast<int>(H)};
  if (!cellInside(m.start_x(), m.start_y(), inside) || !cellInside(m.goal_x(), m.goal_y(), inside))
    return Reason::OUT_OF_MAP;
  return Reason::OK;
}

Reason validate(const msg::Report& m, const Limits& l) {
  if (m.robot_id() < 1 || m.robot_id() > l.max_robot_id) return Reason::BAD_ID;
  const auto& p = m.pose();
  if (p.robot_id() != m.robot_id()) return Reason::BAD_ID;
  if (!tickOk(m.tick(), l) || p.tick() != m.tick()) return Reason::TICK_WINDOW;
  if (m.seq() > m.tick()) return Reason::BAD_VALUE;  // one report a tick at most, from tick 0 on
  if (auto r = validate(p, l); r != Reason::OK) return r;
  const auto& cells = m.cell_index();
  if (cells.size() != m.value().size() || static_cast<std::int64_t>(cells.size()) > cellCount(l))
    return Reason::BAD_LENGTH;
  // A scout senses around the cell it stood in before its step (ScoutBrain::sense): r_sense from
  // its pose one step earlier, the cell's centre up to half a diagonal away.
  const double reach = l.r_sense + l.v_scout + 1 + l.slack, reach2 = reach * reach;
  const auto n = static_cast<std::uint64_t>(cellCount(l));
  const auto w = static_cast<std::uint32_t>(l.map_width);
  for (auto i : cells) {  // on the convoy's critical path: squared distances, no hypot
    if (i >= n) return Reason::OUT_OF_MAP;
    const double dx = static_cast<double>(i % w) + 0.5 - p.x(), dy = static_cast<double>(i / w) + 0.5 - p.y();
    if (dx * dx + dy * dy > reach2) return Reason::OUT_OF_RANGE;
  }
  if (m.sightings().size() > static_cast<std::size_t>(l.max_intruders)) return Reason::BAD_LENGTH;
  for (const auto& s : m.sightings()) {
    if (s.intruder_id() < 0 || s.intruder_id() >= l.max_intruders) return Reason::BAD_ID;
    if (!finite({s.x(), s.y()})) return Reason::NON_FINITE;
    if (!insideMap(s.x(), s.y(), l)) return Reason::OUT_OF_MAP;
    if (std::hypot(s.x() - p.x(), s.y() - p.y()) > l.r_detect + l.v_scout + l.slack) return Reason::OUT_OF_RANGE;
  }
  return Reason::OK;
}

Reason validate(const msg::TeamPoses& m, const Limits& l) {
  if (!tickOk(m.tick(), l)) return Reason::TICK_WINDOW;
  const auto& poses = m.poses();
  if (poses.empty() || poses.size() > static_cast<std::size_t>(l.max_robot_id) + 1) return Reason::BAD_LENGTH;
  std::int64_t prev = kConvoyId;  // the convoy first, then scouts by strictly increasing id (no copy per tick)
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (auto r = validate(poses[i], l); r != Reason::OK) return r;
    const auto id = poses[i].robot_id();
    if (i == 0 ? id != kConvoyId : (!robotId(id, l) || id <= prev)) return Reason::BAD_ID;
    prev = id;
  }
  if (poses[0].tick() != m.tick()) return Reason::TICK_WINDOW;
  // A writer's seq never passes its tick, and one id has one writer at a time: at most scouts times
  // ticks reports, the ticks of the reports a free-running convoy took ahead of its relay included.
  const auto most = (m.tick() + 1 + kTeamTicksAhead) * static_cast<std::uint64_t>(l.max_robot_id);
  if (m.patches_received() > m.patches_sent() || m.patches_sent() > most) return Reason::BAD_VALUE;
  return Reason::OK;
}

Reason validate(const msg::Plan& m, const Limits& l) {
  if (!tickOk(m.tick(), l)) return Reason::TICK_WINDOW;
  if (static_cast<std::uint32_t>(m.status()) > msg::NO_PATH) return Reason::BAD_ENUM;
  if (!std::isfinite(m.cost())) return Reason::NON_FINITE;
  if (m.status() == msg::OK ? m.cost() < 0 : m.cost() != -1.0) return Reason::BAD_VALUE;
  if (m.path().size() > 4096 || m.path().size() > m.path_length() || m.path_length() > cellCount(l))
    return Reason::BAD_LENGTH;
  for (const auto& w : m.path())
    if (!cellInside(w.x(), w.y(), l)) return Reason::OUT_OF_MAP;
  return Reason::OK;
}

Reason validate(const msg::Params& m) {
  for (auto [w, key] : {std::pair{m.w_distance(), "weights.distance"}, std::pair{m.w_gradient(), "weights.gradient"},
                        std::pair{m.w_distance_transform(), "weights.distance_transform"},
                        std::pair{m.w_traversability(), "weights.traversability"}})
    if (auto r = weight(w, key); r != Reason::OK) return r;
  return Reason::OK;
}

Reason validate(const msg::Status& m, const Limits& l) {
  if (!tickOk(m.tick(), l)) return Reason::TICK_WINDOW;
  if (static_cast<std::uint32_t>(m.phase()) > msg::FINISHED) return Reason::BAD_ENUM;
  if (!finite({m.convoy_x(), m.convoy_y(), m.distance_to_goal()})) return Reason::NON_FINITE;
  if (!insideMap(m.convoy_x(), m.convoy_y(), l)) return Reason::OUT_OF_MAP;
  if (m.distance_to_goal() < 0 || m.report_json().size() > (1u << 20)) return Reason::BAD_VALUE;
  return Reason::OK;
}

Reason validate(const msg::MissionConfig& m, Config* out) {
  const auto& schema = configSchema();
  if (m.entries().size() > 256) return Reason::BAD_LENGTH;  // the IDL bound
  if (m.entries().size() != schema.size()) return Reason::BAD_KEY;
  std::set<std::string> seen;
  Config c;
  for (const auto& e : m.entries()) {
    const std::string key = e.key().to_string();
    if (!seen.insert(key).second) return Reason::BAD_KEY;
    try {
      c.set(key, e.value().to_string(), "escort/mission");
    } catch (const ConfigError&) {  // an unknown key, or a value the schema does not allow
      const bool known = std::any_of(schema.begin(), schema.end(), [&](const ConfigKey& k) { return k.key == key; });
      return known ? Reason::BAD_VALUE : Reason::BAD_KEY;
    }
  }
  try {
    (void)missionParams(c);  // whatever missionParams() checks beyond single keys
  } catch (const ConfigError&) {
    return Reason::BAD_VALUE;
  }
  if (m.digest() != missionDigest(m)) return Reason::BAD_VALUE;
  if (out) *out = std::move(c);
  return Reason::OK;
}

Reason validate(const msg::BeliefTile& m, const Limits& l) {
  const std::int64_t W = m.map_width(), H = m.map_height(), T = msg::TILE_SIZE;
  if (W != l.map_width || H != l.map_height) return Reason::BAD_MAP_SIZE;
  // 64-bit sums of 32-bit fields, as for terrain tiles: no unsigned wrap back into the map.
  const std::int64_t x0 = m.x0(), y0 = m.y0(), w = m.width(), h = m.height();
  if (w < 1 || h < 1 || w > T || h > T || x0 + w > W || y0 + h > H) return Reason::BAD_RECT;
  if (x0 % T != 0 || y0 % T != 0 || (w != T && x0 + w != W) || (h != T && y0 + h != H)) return Reason::BAD_RECT;
  const std::int64_t nx = (W + T - 1) / T, ny = (H + T - 1) / T;
  if (m.tile_id() != (y0 / T) * nx + x0 / T) return Reason::BAD_RECT;
  if (m.tiles_known() > nx * ny) return Reason::BAD_VALUE;
  if (!tickOk(m.tick(), l)) return Reason::TICK_WINDOW;
  const auto n = static_cast<std::size_t>(w * h);
  if (m.known().size() != n || m.value().size() != n) return Reason::BAD_LENGTH;
  if (std::any_of(m.known().begin(), m.known().end(), [](std::uint8_t k) { return k > 1; })) return Reason::BAD_VALUE;
  return Reason::OK;
}

Reason validate(const msg::RobotRejections& m, const Limits& l) {
  if (m.robot_id() < 0 || m.robot_id() > l.max_robot_id) return Reason::BAD_ID;
  if (m.rejected().size() > 32) return Reason::BAD_LENGTH;  // the IDL bound
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& e : m.rejected()) {
    const std::string topic = e.topic().to_string(), reason = e.reason().to_string();
    const bool topic_ok = topic.rfind("escort/", 0) == 0 && topic.size() > 7 &&
                          std::all_of(topic.begin(), topic.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == '_' || c == '/'; });
    bool reason_ok = false;
    for (int r = static_cast<int>(Reason::NON_FINITE); r <= static_cast<int>(Reason::BAD_KEY); ++r)
      reason_ok = reason_ok || reason == toString(static_cast<Reason>(r));
    if (!topic_ok || !reason_ok || !seen.insert({topic, reason}).second) return Reason::BAD_KEY;
    if (e.count() < 1 || e.count() > (std::uint64_t{1} << 53)) return Reason::BAD_VALUE;  // exact in a double (JSON)
  }
  return Reason::OK;
}

void TickWindow::advance(std::uint64_t tick) {
  if (!now_ || tick > *now_) now_ = tick;
}

Reason TickWindow::check(std::uint64_t tick) const {
  if (tick > max_tick_) return Reason::TICK_WINDOW;
  if (!now_) return Reason::OK;
  const std::uint64_t lo = *now_ >= behind_ ? *now_ - behind_ : 0;
  return tick >= lo && (tick <= *now_ || tick - *now_ <= ahead_) ? Reason::OK : Reason::TICK_WINDOW;
}

Reason SpeedGate::check(const msg::RobotPose& m) {
  const int id = m.robot_id();
  const bool hello = m.tick() == msg::HELLO_TICK;
  auto it = last_.find(id);
  if (it != last_.end()) {
    std::uint64_t dt = 1;
    if (!hello && it->second.tick) {
      if (m.tick() < *it->second.tick) return Reason::TICK_WINDOW;
      dt = m.tick() - *it->second.tick;
    }
    const double v = id == kConvoyId ? limits_.v_convoy : limits_.v_scout;
    const double reach = v * static_cast<double>(dt) + limits_.slack;
    if (std::hypot(m.x() - it->second.x, m.y() - it->second.y) > reach) return Reason::TOO_FAST;
  }
  Last next{hello ? std::nullopt : std::optional<std::uint64_t>(m.tick()), m.x(), m.y()};
  last_[id] = next;
  return Reason::OK;
}

Reason RevisionGate::accept(std::uint64_t revision) {
  const std::uint64_t step = revision - last_;  // unsigned: wrap-safe
  if (step < 1 || step > kWindow) return Reason::BAD_REVISION;
  last_ = revision;
  return Reason::OK;
}

Reason CounterGate::check(std::uint64_t sent, std::uint64_t received) const {
  return sent < sent_ || received < received_ ? Reason::BAD_VALUE : Reason::OK;
}

void CounterGate::accept(std::uint64_t sent, std::uint64_t received) {
  sent_ = sent;
  received_ = received;
}

Reason IdentityTable::claim(int robot_id, const Guid& writer) {
  if (robot_id < 0) return Reason::BAD_ID;
  if (!mayBeRobot(robot_id, writer.guidPrefix)) return Reason::WRONG_WRITER;  // with security: not its certificate
  std::lock_guard lock(mutex_);
  auto [it, fresh] = owner_.try_emplace(robot_id, writer.guidPrefix);
  return fresh || it->second == writer.guidPrefix ? Reason::OK : Reason::WRONG_WRITER;
}

Reason IdentityTable::check(int robot_id, const Guid& writer) const {
  std::lock_guard lock(mutex_);
  auto it = owner_.find(robot_id);
  return it != owner_.end() && it->second == writer.guidPrefix ? Reason::OK : Reason::WRONG_WRITER;
}

std::vector<int> IdentityTable::release(const Guid& writer) {
  std::lock_guard lock(mutex_);
  std::vector<int> freed;
  for (auto it = owner_.begin(); it != owner_.end();)
    if (it->second == writer.guidPrefix) {
      freed.push_back(it->first);
      it = owner_.erase(it);
    } else {
      ++it;
    }
  return freed;
}

void IdentityTable::release(int robot_id) {
  std::lock_guard lock(mutex_);
  owner_.erase(robot_id);
}

std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> IdentityTable::holder(int robot_id) const {
  std::lock_guard lock(mutex_);
  auto it = owner_.find(robot_id);
  if (it == owner_.end()) return std::nullopt;
  return it->second;
}

bool Rejections::note(const std::string& topic, Reason reason, const Guid& writer) {
  if (reason == Reason::OK) return false;
  std::lock_guard lock(mutex_);
  ++counts_[topic][toString(reason)];
  return seen_.emplace(topic, reason, writer).second;
}

Rejections::Snapshot Rejections::snapshot() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

long Rejections::total() const {
  std::lock_guard lock(mutex_);
  long n = 0;
  for (const auto& [topic, reasons] : counts_)
    for (const auto& [reason, count] : reasons) n += count;
  return n;
}

bool& detail::undecodableFlag() {
  thread_local bool flag = false;
  return flag;
}

std::vector<msg::Rejection> toRejectionMsgs(const Rejections::Snapshot& counts, std::size_t max) {
  std::vector<msg::Rejection> out;
  for (const auto& [topic, reasons] : counts)
    for (const auto& [reason, n] : reasons) {
      if (out.size() >= max) return out;
      msg::Rejection r;
      r.topic(topic.substr(0, 32));
      r.reason(reason.substr(0, 32));
      r.count(static_cast<unsigned long long>(n));
      out.push_back(std::move(r));
    }
  return out;
}

}  // namespace escort::wire
