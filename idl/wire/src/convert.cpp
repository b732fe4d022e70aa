#include "escort/wire/convert.hpp"

#include <algorithm>

#include "escort/core/error.hpp"

namespace escort::wire {

// The core's enums and the IDL's are converted by value: keep them in the same order.
static_assert(static_cast<int>(Behaviour::STOPPED) == msg::STOPPED &&
              static_cast<int>(Behaviour::AVOID_OBSTACLE) == msg::AVOID_OBSTACLE);
static_assert(static_cast<int>(PlanStatus::NO_PATH) == msg::NO_PATH &&
              static_cast<int>(PlanStatus::GOAL_BLOCKED) == msg::GOAL_BLOCKED);

msg::RobotPose toMsg(const RobotState& s, std::uint64_t tick) {
  msg::RobotPose m;
  m.robot_id(s.id);
  m.role(s.id == kConvoyId ? msg::CONVOY : msg::SCOUT);
  m.tick(tick);
  m.x(s.pose.x);
  m.y(s.pose.y);
  m.heading(s.pose.heading);
  m.v(s.pose.v);
  m.omega(s.pose.omega);
  m.behaviour(static_cast<msg::Behaviour>(s.behaviour));
  return m;
}

RobotState fromMsg(const msg::RobotPose& m) {
  return {m.robot_id(), {m.x(), m.y(), m.heading(), m.v(), m.omega()}, static_cast<Behaviour>(m.behaviour())};
}

msg::IntruderState toMsg(const IntruderState& s) {
  msg::IntruderState m;
  m.id(s.id);
  m.x(s.x);
  m.y(s.y);
  m.heading(s.heading);
  m.mode(s.pursuing ? msg::PURSUE : msg::WANDER);
  m.target(s.target);
  return m;
}

IntruderState fromMsg(const msg::IntruderState& m) {
  return {m.id(), m.x(), m.y(), m.heading(), m.mode() == msg::PURSUE, m.target()};
}

std::vector<IntruderState> fromMsg(const std::vector<msg::IntruderState>& m) {
  std::vector<IntruderState> out;
  out.reserve(m.size());
  for (const auto& s : m) out.push_back(fromMsg(s));
  return out;
}

msg::Report toMsg(const RobotState& s, std::uint64_t tick, std::uint64_t seq, const MapPatch& p,
                  const std::vector<IntruderSighting>& sightings) {
  msg::Report m;
  m.robot_id(s.id);
  m.tick(tick);
  m.seq(seq);
  m.pose(toMsg(s, tick));
  m.cell_index(p.cells);
  m.value(p.values);
  for (const auto& x : sightings) {
    msg::Sighting one;
    one.intruder_id(x.id);
    one.x(x.x);
    one.y(x.y);
    m.sightings().push_back(one);
  }
  return m;
}

std::vector<IntruderSighting> sightingsOf(const msg::Report& m) {
  std::vector<IntruderSighting> out;
  for (const auto& s : m.sightings()) out.push_back({s.intruder_id(), s.x(), s.y()});
  return out;
}

msg::Plan toMsg(std::uint64_t tick, const PlanResult& p) {
  msg::Plan m;
  m.tick(tick);
  m.status(static_cast<msg::PlanStatus>(p.status));
  m.cost(p.status == PlanStatus::OK ? static_cast<double>(p.cost) : -1.0);
  m.path_length(static_cast<std::uint32_t>(p.path.size()));
  const std::size_t n = std::min<std::size_t>(p.path.size(), 4096);
  for (std::size_t i = 0; i < n; ++i) {
    msg::Waypoint w;
    w.x(p.path[i].x);
    w.y(p.path[i].y);
    m.path().push_back(w);
  }
  return m;
}

msg::Params toMsg(std::uint64_t revision, const CostWeights& w) {
  msg::Params m;
  m.revision(revision);
  m.w_distance(w.distance);
  m.w_gradient(w.gradient);
  m.w_distance_transform(w.distance_transform);
  m.w_traversability(w.traversability);
  return m;
}

CostWeights fromMsg(const msg::Params& m) {
  return {m.w_distance(), m.w_gradient(), m.w_distance_transform(), m.w_traversability()};
}

std::vector<msg::TerrainTile> toTiles(const TerrainMap& map) {
  const int T = static_cast<int>(msg::TILE_SIZE);
  const int nx = (map.width() + T - 1) / T, ny = (map.height() + T - 1) / T;
  const auto dig = digest(map.cells);
  std::vector<msg::TerrainTile> tiles;
  for (int ty = 0; ty < ny; ++ty)
    for (int tx = 0; tx < nx; ++tx) {
      msg::TerrainTile t;
      t.tile_id(static_cast<std::uint32_t>(ty * nx + tx));
      t.map_width(static_cast<std::uint32_t>(map.width()));
      t.map_height(static_cast<std::uint32_t>(map.height()));
      t.x0(static_cast<std::uint32_t>(tx * T));
      t.y0(static_cast<std::uint32_t>(ty * T));
      t.width(static_cast<std::uint32_t>(std::min(T, map.width() - tx * T)));
      t.height(static_cast<std::uint32_t>(std::min(T, map.height() - ty * T)));
      t.tile_count(static_cast<std::uint32_t>(nx * ny));
      t.map_digest(dig);
      t.start_x(map.start.x);
      t.start_y(map.start.y);
      t.goal_x(map.goal.x);
      t.goal_y(map.goal.y);
      auto& cells = t.cells();
      cells.reserve(static_cast<std::size_t>(t.width()) * t.height());
      for (std::uint32_t y = 0; y < t.height(); ++y)
        for (std::uint32_t x = 0; x < t.width(); ++x)
          cells.push_back(map.cells(static_cast<int>(t.x0() + x), static_cast<int>(t.y0() + y)));
      tiles.push_back(std::move(t));
    }
  return tiles;
}

void TerrainAssembler::add(const msg::TerrainTile& t) {
  if (t.map_width() == 0 || t.map_height() == 0 ||
      t.cells().size() != static_cast<std::size_t>(t.width()) * t.height() || t.x0() + t.width() > t.map_width() ||
      t.y0() + t.height() > t.map_height() || t.tile_id() >= t.tile_count())
    return;  // malformed: ignore
  if (count_ != t.tile_count() || digest_ != t.map_digest() || map_.width() != static_cast<int>(t.map_width()) ||
      map_.height() != static_cast<int>(t.map_height())) {
    map_.cells = Grid<std::uint8_t>(static_cast<int>(t.map_width()), static_cast<int>(t.map_height()), 0);
    got_.assign(t.tile_count(), 0);
    have_ = 0;
    count_ = t.tile_count();
    digest_ = t.map_digest();
  }
  map_.start = {t.start_x(), t.start_y()};
  map_.goal = {t.goal_x(), t.goal_y()};
  for (std::uint32_t y = 0; y < t.height(); ++y)
    std::copy_n(&t.cells()[static_cast<std::size_t>(y) * t.width()], t.width(),
                &map_.cells(static_cast<int>(t.x0()), static_cast<int>(t.y0() + y)));
  if (!got_[t.tile_id()]) got_[t.tile_id()] = 1, ++have_;
}

TerrainMap TerrainAssembler::map() const {
  if (!complete())
    throw Error("terrain incomplete: " + std::to_string(have_) + " of " + std::to_string(count_) + " tiles");
  if (digest(map_.cells) != digest_) throw Error("terrain digest mismatch: the tiles do not make the world's map");
  return map_;
}

}  // namespace escort::wire
