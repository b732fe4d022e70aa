#include "escort/wire/mission.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>

namespace escort::wire {

namespace {
constexpr std::uint32_t T = msg::TILE_SIZE;

struct Rect {
  int x0, y0, w, h;
};
Rect tileRect(int map_width, int map_height, std::uint32_t tile_id) {
  const int nx = static_cast<int>((map_width + T - 1) / T);
  const int x0 = static_cast<int>(tile_id % nx) * static_cast<int>(T),
            y0 = static_cast<int>(tile_id / nx) * static_cast<int>(T);
  return {x0, y0, std::min<int>(T, map_width - x0), std::min<int>(T, map_height - y0)};
}
}  // namespace

std::string configValueText(const Config::Value& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, std::get<double>(v));  // shortest round trip
  return std::string(buf, ec == std::errc() ? end : buf);
}

std::uint64_t missionDigest(const msg::MissionConfig& m) {
  std::uint64_t h = 14695981039346656037ull;
  const auto add = [&](const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  };
  for (const auto& e : m.entries()) {
    add(e.key().to_string());
    add("=");
    add(e.value().to_string());
    add("\n");
  }
  return h;
}

msg::MissionConfig toMissionMsg(const Config& config) {
  msg::MissionConfig m;
  for (const auto& k : configSchema()) {
    msg::KeyValue kv;
    kv.key(k.key);
    kv.value(configValueText(config.value(k.key)));
    m.entries().push_back(std::move(kv));
  }
  m.digest(missionDigest(m));
  return m;
}

std::uint32_t beliefTileCount(int map_width, int map_height) {
  return ((static_cast<std::uint32_t>(map_width) + T - 1) / T) * ((static_cast<std::uint32_t>(map_height) + T - 1) / T);
}

msg::BeliefTile toBeliefTile(const BeliefMap& belief, std::uint32_t tile_id, std::uint64_t tick) {
  const auto r = tileRect(belief.width(), belief.height(), tile_id);
  msg::BeliefTile t;
  t.tile_id(tile_id);
  t.map_width(static_cast<std::uint32_t>(belief.width()));
  t.map_height(static_cast<std::uint32_t>(belief.height()));
  t.x0(static_cast<std::uint32_t>(r.x0));
  t.y0(static_cast<std::uint32_t>(r.y0));
  t.width(static_cast<std::uint32_t>(r.w));
  t.height(static_cast<std::uint32_t>(r.h));
  t.tick(tick);
  std::vector<std::uint8_t> known(static_cast<std::size_t>(r.w) * r.h), value(known.size());
  const auto& mask = belief.knownMask();
  const auto& terrain = belief.terrainLayer();
  for (int y = 0; y < r.h; ++y)
    for (int x = 0; x < r.w; ++x) {
      const auto i = mask.index(r.x0 + x, r.y0 + y);
      const auto j = static_cast<std::size_t>(y) * r.w + x;
      known[j] = mask.at(i) ? 1 : 0;
      value[j] = known[j] ? terrain.at(i) : 0;
    }
  t.known(std::move(known));
  t.value(std::move(value));
  return t;
}

void addKnownCells(const msg::BeliefTile& t, MapPatch& patch) {
  for (std::uint32_t y = 0; y < t.height(); ++y)
    for (std::uint32_t x = 0; x < t.width(); ++x) {
      const std::size_t j = static_cast<std::size_t>(y) * t.width() + x;
      if (!t.known()[j]) continue;
      patch.cells.push_back((t.y0() + y) * t.map_width() + t.x0() + x);
      patch.values.push_back(t.value()[j]);
    }
}

std::vector<std::uint32_t> BeliefDiff::takeChanged(const BeliefMap& belief) {
  const auto& mask = belief.knownMask().values();
  if (shadow_.size() != mask.size()) shadow_.assign(mask.size(), 0);
  std::vector<std::uint32_t> changed;
  const std::uint32_t n = beliefTileCount(belief.width(), belief.height());
  for (std::uint32_t id = 0; id < n; ++id) {
    const auto r = tileRect(belief.width(), belief.height(), id);
    bool differs = false;
    for (int y = 0; y < r.h && !differs; ++y) {
      const auto i = static_cast<std::size_t>(r.y0 + y) * belief.width() + r.x0;
      differs = std::memcmp(&mask[i], &shadow_[i], static_cast<std::size_t>(r.w)) != 0;
    }
    if (!differs) continue;
    changed.push_back(id);
    for (int y = 0; y < r.h; ++y) {
      const auto i = static_cast<std::size_t>(r.y0 + y) * belief.width() + r.x0;
      std::memcpy(&shadow_[i], &mask[i], static_cast<std::size_t>(r.w));
    }
  }
  return changed;
}

}  // namespace escort::wire
