#include "escort/core/config.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "escort/core/error.hpp"

namespace escort {
namespace {

ConfigKey num(std::string key, ConfigType t, std::string def, double lo, double hi, std::string unit, std::string doc) {
  return ConfigKey{std::move(key), t, std::move(def), lo, hi, {}, std::move(unit), std::move(doc)};
}
ConfigKey choice(std::string key, std::string def, std::vector<std::string> choices, std::string doc) {
  return ConfigKey{std::move(key), ConfigType::CHOICE, std::move(def), 0, 0, std::move(choices), "", std::move(doc)};
}
ConfigKey boolean(std::string key, std::string def, std::string doc) {
  return ConfigKey{std::move(key), ConfigType::BOOL, std::move(def), 0, 0, {}, "", std::move(doc)};
}
constexpr auto I = ConfigType::INT;
constexpr auto D = ConfigType::DOUBLE;

std::vector<ConfigKey> makeSchema() {
  return {
      // The map (paper V: 250 x 1000, random streets, buildings, trees, Perlin heights).
      num("map.width", I, "250", 16, 8000, "cells", "generated map width (columns)"),
      num("map.height", I, "1000", 16, 8000, "cells", "generated map height (rows); start and goal on the short edges"),
      num("map.street_spacing", D, "140", 20, 2000, "cells", "mean distance between parallel streets"),
      num("map.building_density", D, "0.12", 0, 0.5, "share", "target share of the map covered by buildings"),
      num("map.tree_density", D, "0.0015", 0, 0.05, "1/cell", "tree clusters per cell"),
      boolean("map.main_street", "true",
              "a main street joins start and goal (false: none; the streets are the cross and side ones)"),
      // The mission.
      num("mission.seed", I, "1", 0, 4294967295.0, "", "seed of the map, the intruders and the tie-breaks"),
      num("mission.max_ticks", I, "4000", 1, 1000000, "ticks",
          "the mission ends with outcome timeout after this many ticks"),
      num("mission.scouts", I, "8", 0, 64, "robots", "number of scouts"),
      num("mission.goal_tolerance", D, "1.5", 0.5, 50, "cells", "the convoy has arrived when this close to the goal"),
      num("mission.clock_timeout", D, "10", 0.5, 3600, "seconds",
          "a robot that gets no clock for this long ends with a message (exit 1)"),
      num("mission.stall_timeout", D, "10", 0.5, 3600, "seconds",
          "a lockstep world that gets no team sample for this long ends the mission with outcome stalled"),
      // The convoy (paper III.D).
      num("convoy.v_convoy", D, "1", 0.05, 10, "cells/tick", "maximum convoy speed v_convoy"),
      num("convoy.r_convoy", D, "15", 1, 200, "cells", "convoy sensor range r_convoy"),
      num("convoy.size", I, "2", 0, 20, "cells", "convoy radius; obstacles are inflated by it when planning"),
      // The scouts (paper III.C, IV.B).
      num("scout.v_scout", D, "3", 0.05, 20, "cells/tick", "maximum scout speed v_scout"),
      num("scout.r_scout", D, "30", 1, 200, "cells", "scout terrain sensor range r_scout"),
      num("scout.r_scout_detect", D, "90", 1, 600, "cells",
          "scout intruder detection range r_scout_detect (paper: 3 r_scout)"),
      num("scout.omega_max", D, "0.6", 0.01, 3.14159, "radians/tick", "scout turn-rate limit"),
      num("scout.mc_enter", D, "1.6", 1.05, 10, "x d_safety",
          "switch to move-to-convoy beyond this many d_safety from the convoy"),
      num("scout.mc_leave", D, "1.25", 1, 10, "x d_safety",
          "back to circular formation once closer than this (hysteresis, < mc_enter)"),
      num("scout.ao_lookahead", D, "4", 1, 50, "cells", "an obstacle this close ahead starts obstacle avoidance"),
      // The intruders (paper III.B, IV.A).
      num("intruders.count", I, "15", 0, 1000, "intruders", "number of intruders"),
      num("intruders.r_I", D, "15", 1, 200, "cells", "intruder detection range r_I"),
      num("intruders.v_I", D, "0.5", 0, 10, "cells/tick", "maximum intruder speed v_I"),
      num("intruders.wander_turn", D, "0.3", 0, 3.14159, "radians/tick",
          "largest heading change per tick while wandering"),
      // Planner weights (paper IV.C); changeable mid-mission on escort/params.
      num("weights.distance", D, "1", 0, 1000, "", "weight of distance travelled"),
      num("weights.gradient", D, "0", 0, 1000, "", "weight of terrain gradient"),
      num("weights.distance_transform", D, "1", 0, 1000, "", "weight of intruder danger (distance transform)"),
      num("weights.traversability", D, "0", 0, 1000, "", "weight of off-street terrain (street costs 0, off-street 1)"),
      // The planner's belief (paper V: optimistic unknown terrain).
      choice("planner.unknown", "optimistic", {"optimistic", "pessimistic"},
             "unknown cells: optimistic = flat intruder-free street; pessimistic = off-street next to an intruder"),
      choice("planner.danger_model", "bounded", {"bounded", "paper"},
             "intruder danger: bounded = linear fall-off over danger_radius from intruders remembered "
             "intruder_memory ticks; paper = 8-bit distance transform of the intruders in view, on sensed cells"),
      num("planner.danger_radius", D, "30", 1, 500, "cells",
          "radius of influence of a known intruder on the danger layer (bounded model)"),
      num("planner.danger_hysteresis", I, "2", 1, 100, "cells",
          "an intruder is redrawn on the danger layer once it moved this far (bounded model)"),
      num("planner.intruder_memory", I, "60", 1, 1000000, "ticks",
          "a sighted intruder is forgotten this long after it was last seen (bounded model)"),
  };
}

std::string allowed(const ConfigKey& k) {
  std::ostringstream os;
  switch (k.type) {
    case ConfigType::INT:
      os << "an integer in [" << static_cast<long long>(k.min) << ", " << static_cast<long long>(k.max) << "]";
      break;
    case ConfigType::DOUBLE:
      os << "a number in [" << k.min << ", " << k.max << "]";
      break;
    case ConfigType::BOOL:
      os << "true or false";
      break;
    case ConfigType::CHOICE:
      os << "one of";
      for (const auto& c : k.choices) os << ' ' << c;
      break;
  }
  if (!k.unit.empty()) os << " (" << k.unit << ")";
  return os.str();
}

const ConfigKey& findKey(const std::string& key, const std::string& origin) {
  for (const auto& k : configSchema())
    if (k.key == key) return k;
  throw ConfigError(origin + ": unknown configuration key '" + key + "' (see config/default.yaml for every key)");
}

Config::Value parseValue(const ConfigKey& k, const std::string& text, const std::string& origin) {
  auto fail = [&]() -> Config::Value {
    throw ConfigError(origin + ": " + k.key + " = '" + text + "' is invalid: expected " + allowed(k));
  };
  switch (k.type) {
    case ConfigType::INT: {
      long long v = 0;
      auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || p != text.data() + text.size() || v < k.min || v > k.max) return fail();
      return static_cast<std::int64_t>(v);
    }
    case ConfigType::DOUBLE: {
      double v = 0;
      auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(v) || v < k.min || v > k.max)
        return fail();
      return v;
    }
    case ConfigType::BOOL:
      if (text == "true") return true;
      if (text == "false") return false;
      return fail();
    case ConfigType::CHOICE:
      for (const auto& c : k.choices)
        if (c == text) return c;
      return fail();
  }
  return fail();
}

}  // namespace

const std::vector<ConfigKey>& configSchema() {
  static const std::vector<ConfigKey> schema = makeSchema();
  return schema;
}

Config::Config() {
  for (const auto& k : configSchema()) values_[k.key] = parseValue(k, k.default_value, "schema");
}

void Config::set(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw ConfigError("--set " + assignment + ": expected key=value");
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

void Config::set(const std::string& key, const std::string& value, const std::string& origin) {
  const auto& k = findKey(key, origin);
  values_[k.key] = parseValue(k, value, origin);
}

std::int64_t Config::getInt(const std::string& key) const {
  const auto& v = values_.at(findKey(key, "Config::getInt").key);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return *i;
  throw ConfigError(key + " is not an integer key");
}
double Config::getDouble(const std::string& key) const {
  const auto& v = values_.at(findKey(key, "Config::getDouble").key);
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  throw ConfigError(key + " is not a numeric key");
}
bool Config::getBool(const std::string& key) const {
  const auto& v = values_.at(findKey(key, "Config::getBool").key);
  if (const auto* b = std::get_if<bool>(&v)) return *b;
  throw ConfigError(key + " is not a boolean key");
}
const std::string& Config::getString(const std::string& key) const {
  const auto& v = values_.at(findKey(key, "Config::getString").key);
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  throw ConfigError(key + " is not a choice key");
}

const Config::Value& Config::value(const std::string& key) const {
  return values_.at(findKey(key, "Config::value").key);
}

}  // namespace escort
