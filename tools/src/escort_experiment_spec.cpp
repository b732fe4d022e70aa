#include "escort_experiment_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "escort/core/error.hpp"

namespace escort::experiment {
namespace {

const ConfigKey* schemaKey(const std::string& key) {
  for (const auto& k : configSchema())
    if (k.key == key) return &k;
  return nullptr;
}

// Dotted keys from nested maps; a sequence or a scalar ends a key.
void flatten(const YAML::Node& node, const std::string& prefix, std::vector<std::pair<std::string, YAML::Node>>& out,
             const std::string& where) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const auto name = kv.first.as<std::string>();
      flatten(kv.second, prefix.empty() ? name : prefix + "." + name, out, where);
    }
  } else if (node.IsNull()) {
    throw ConfigError(where + ": " + prefix + " has no value");
  } else {
    out.emplace_back(prefix, node);
  }
}

std::vector<std::pair<std::string, YAML::Node>> section(const YAML::Node& root, const std::string& name,
                                                        const std::string& file) {
  std::vector<std::pair<std::string, YAML::Node>> out;
  const auto node = root[name];
  if (!node || node.IsNull()) return out;
  if (!node.IsMap()) throw ConfigError(file + ": " + name + " must be a map of configuration keys");
  flatten(node, "", out, file + ": " + name);
  return out;
}

std::string scalar(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar()) throw ConfigError(file + ": " + key + " must be a single value");
  return node.Scalar();
}

long long integerOf(const YAML::Node& node, const std::string& file, const std::string& key, long long lo,
                    long long hi) {
  const auto text = scalar(node, file, key);
  long long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
    throw ConfigError(file + ": " + key + " = '" + text + "' is invalid: expected an integer in [" +
                      std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

// The canonical text of @p text as a value of @p key (Config checks key, type and range).
std::string canonical(const std::string& key, const std::string& text, const std::string& origin) {
  Config c;
  c.set(key, text, origin);
  return valueText(c.value(key));
}

std::string numberText(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

Link parseLink(const std::string& key, const std::string& expr, const std::string& file) {
  static const std::regex scaled(R"(^\s*([-+0-9.eE]+)\s*\*\s*([A-Za-z_][A-Za-z0-9_.]*)\s*$)");
  static const std::regex scaled_after(R"(^\s*([A-Za-z_][A-Za-z0-9_.]*)\s*\*\s*([-+0-9.eE]+)\s*$)");
  static const std::regex plain(R"(^\s*([A-Za-z_][A-Za-z0-9_.]*)\s*$)");
  Link link{key, 1, "", expr};
  std::smatch m;
  std::string factor = "1";
  if (std::regex_match(expr, m, scaled)) {
    factor = m[1];
    link.source = m[2];
  } else if (std::regex_match(expr, m, scaled_after)) {
    link.source = m[1];
    factor = m[2];
  } else if (std::regex_match(expr, m, plain)) {
    link.source = m[1];
  } else {
    throw ConfigError(file + ": linked " + key + " = '" + expr + "': expected '<number> * <key>' or '<key>'");
  }
  const auto [end, ec] = std::from_chars(factor.data(), factor.data() + factor.size(), link.factor);
  if (ec != std::errc() || end != factor.data() + factor.size() || !std::isfinite(link.factor))
    throw ConfigError(file + ": linked " + key + " = '" + expr + "': '" + factor + "' is not a number");
  if (!schemaKey(key)) throw ConfigError(file + ": linked key '" + key + "' is not a configuration key");
  const auto* src = schemaKey(link.source);
  if (!src)
    throw ConfigError(file + ": linked " + key + " = '" + expr + "' links to an unknown key '" + link.source + "'");
  if (src->type != ConfigType::INT && src->type != ConfigType::DOUBLE)
    throw ConfigError(file + ": linked " + key + " = '" + expr + "': " + link.source + " is not numeric");
  return link;
}

void readTop(ExperimentSpec& spec, const YAML::Node& root) {
  static const std::set<std::string> known = {"study", "description", "repeats", "seed_base",
                                              "fixed", "sweep",       "linked",  "team_sizes"};
  for (const auto& kv : root) {
    const auto name = kv.first.as<std::string>();
    if (!known.count(name))
      throw ConfigError(spec.file + ": unknown spec key '" + name +
                        "' (expected study, description, repeats, seed_base, fixed, sweep, linked, team_sizes)");
  }
  if (root["study"]) spec.study = scalar(root["study"], spec.file, "study");
  if (root["repeats"]) spec.repeats = static_cast<int>(integerOf(root["repeats"], spec.file, "repeats", 1, 1000000));
  if (root["seed_base"])
    spec.seed_base = static_cast<std::uint64_t>(integerOf(root["seed_base"], spec.file, "seed_base", 0, 4294967295LL));
}

void readSweeps(ExperimentSpec& spec, const YAML::Node& root) {
  for (const auto& [key, node] : section(root, "sweep", spec.file)) {
    Sweep s{key, {}};
    if (node.IsScalar()) {
      s.values.push_back(canonical(key, node.Scalar(), spec.file + ": sweep"));
    } else if (node.IsSequence()) {
      for (const auto& v : node) s.values.push_back(canonical(key, scalar(v, spec.file, "sweep " + key), spec.file));
    }
    if (s.values.empty()) throw ConfigError(spec.file + ": the sweep of " + key + " is empty");
    for (std::size_t i = 0; i < s.values.size(); ++i)
      if (std::count(s.values.begin(), s.values.end(), s.values[i]) > 1)
        throw ConfigError(spec.file + ": the sweep of " + key + " lists " + s.values[i] + " twice");
    spec.sweeps.push_back(std::move(s));
  }
}

void readTeamSizes(ExperimentSpec& spec, const YAML::Node& root) {
  const auto node = root["team_sizes"];
  if (!node) return;
  if (!node.IsSequence() || node.size() == 0)
    throw ConfigError(spec.file + ": team_sizes must be a non-empty list of scout counts (mission.scouts)");
  for (const auto& v : node) {
    const int n =
        std::stoi(canonical("mission.scouts", scalar(v, spec.file, "team_sizes"), spec.file + ": team_sizes"));
    if (std::count(spec.team_sizes.begin(), spec.team_sizes.end(), n))
      throw ConfigError(spec.file + ": team_sizes lists " + std::to_string(n) + " twice");
    spec.team_sizes.push_back(n);
  }
}

// A key may be set in one place only; the seed belongs to the repeats.
void checkOverlaps(const ExperimentSpec& spec) {
  std::set<std::string> seen;
  auto claim = [&](const std::string& key, const std::string& where) {
    if (key == "mission.seed")
      throw ConfigError(spec.file + ": " + where + " mission.seed: the seeds come from the repeats (seed_base)");
    if (key == "mission.scouts" && !spec.team_sizes.empty())
      throw ConfigError(spec.file + ": " + where + " mission.scouts: the team sizes are given by team_sizes");
    if (!seen.insert(key).second) throw ConfigError(spec.file + ": " + key + " is set twice (" + where + ")");
  };
  for (const auto& [k, v] : spec.fixed) claim(k, "fixed");
  for (const auto& s : spec.sweeps) claim(s.key, "sweep");
  for (const auto& l : spec.links) claim(l.key, "linked");
}

}  // namespace

std::string valueText(const Config::Value& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) return numberText(*d);
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  return std::get<std::string>(v);
}

ExperimentSpec parseSpec(const std::string& path) {
  ExperimentSpec spec;
  spec.file = path;
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open experiment spec");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw ConfigError(path + ": an experiment spec is a map (study, fixed, sweep, team_sizes, ...)");
  readTop(spec, root);
  for (const auto& [key, node] : section(root, "fixed", path))
    spec.fixed.emplace_back(key, canonical(key, scalar(node, path, key), path + ": fixed"));
  readSweeps(spec, root);
  readTeamSizes(spec, root);
  for (const auto& [key, node] : section(root, "linked", path))
    spec.links.push_back(parseLink(key, scalar(node, path, key), path));
  if (spec.study.empty()) spec.study = spec.sweeps.empty() ? "team_size" : spec.sweeps.front().key;
  checkOverlaps(spec);
  validate(spec);
  return spec;
}

void overrideFixed(ExperimentSpec& spec, const std::vector<std::string>& assignments) {
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) throw ConfigError("--set " + a + ": expected key=value");
    const auto key = a.substr(0, eq);
    const auto value = canonical(key, a.substr(eq + 1), "--set");
    auto it = std::find_if(spec.fixed.begin(), spec.fixed.end(), [&](const auto& kv) { return kv.first == key; });
    if (it != spec.fixed.end())
      it->second = value;
    else
      spec.fixed.emplace_back(key, value);
  }
  checkOverlaps(spec);
  validate(spec);
}

void validate(const ExperimentSpec& spec) {
  for (const auto& cell : cells(spec)) {
    missionConfig(spec, cell, 0);
    missionConfig(spec, cell, spec.repeats - 1);
  }
}

std::vector<Cell> cells(const ExperimentSpec& spec) {
  std::vector<Cell> out{Cell{}};
  for (const auto& s : spec.sweeps) {
    std::vector<Cell> next;
    for (const auto& c : out)
      for (const auto& v : s.values) {
        next.push_back(c);
        next.back().values.push_back(v);
      }
    out = std::move(next);
  }
  std::vector<int> sizes = spec.team_sizes;
  if (sizes.empty()) {
    Config c;
    for (const auto& [k, v] : spec.fixed) c.set(k, v, spec.file);
    sizes.push_back(static_cast<int>(c.getInt("mission.scouts")));
  }
  std::vector<Cell> with_sizes;
  for (const auto& c : out)
    for (int n : sizes) {
      with_sizes.push_back(c);
      with_sizes.back().scouts = n;
    }
  return with_sizes;
}

MissionId missionAt(std::size_t index, std::size_t cell_count) {
  return MissionId{index % cell_count, static_cast<int>(index / cell_count)};
}

std::uint64_t seedOf(const ExperimentSpec& spec, int repeat) {
  return spec.seed_base + static_cast<std::uint64_t>(repeat);
}

Config missionConfig(const ExperimentSpec& spec, const Cell& cell, int repeat) {
  Config c;
  for (const auto& [k, v] : spec.fixed) c.set(k, v, spec.file);
  for (std::size_t i = 0; i < spec.sweeps.size(); ++i) c.set(spec.sweeps[i].key, cell.values.at(i), spec.file);
  c.set("mission.scouts", std::to_string(cell.scouts), spec.file);
  for (const auto& l : spec.links) {
    const double v = l.factor * c.getDouble(l.source);
    const bool integer = schemaKey(l.key)->type == ConfigType::INT;
    c.set(l.key, integer ? std::to_string(std::llround(v)) : numberText(v), spec.file + ": linked " + l.expression);
  }
  c.set("mission.seed", std::to_string(seedOf(spec, repeat)), spec.file + ": seed_base + repeat");
  return c;
}

std::string specYaml(const ExperimentSpec& spec) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "study" << YAML::Value << spec.study;
  out << YAML::Key << "repeats" << YAML::Value << spec.repeats;
  out << YAML::Key << "seed_base" << YAML::Value << spec.seed_base;
  out << YAML::Key << "fixed" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : spec.fixed) out << YAML::Key << k << YAML::Value << v;
  out << YAML::EndMap << YAML::Key << "sweep" << YAML::Value << YAML::BeginMap;
  for (const auto& s : spec.sweeps) out << YAML::Key << s.key << YAML::Value << YAML::Flow << s.values;
  out << YAML::EndMap;
  if (!spec.team_sizes.empty()) out << YAML::Key << "team_sizes" << YAML::Value << YAML::Flow << spec.team_sizes;
  out << YAML::Key << "linked" << YAML::Value << YAML::BeginMap;
  for (const auto& l : spec.links) out << YAML::Key << l.key << YAML::Value << l.expression;
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string identity(const ExperimentSpec& spec) {
  std::ostringstream s;
  s << "study " << spec.study << "\nseed_base " << spec.seed_base << "\n";
  auto fixed = spec.fixed;
  std::sort(fixed.begin(), fixed.end());
  for (const auto& [k, v] : fixed) s << "fixed " << k << " = " << v << "\n";
  for (const auto& l : spec.links)
    s << "linked " << l.key << " = " << numberText(l.factor) << " * " << l.source << "\n";
  for (const auto& sw : spec.sweeps) s << "sweep " << sw.key << "\n";
  return s.str();
}

std::pair<int, int> parseShard(const std::string& text) {
  static const std::regex re(R"(^([0-9]{1,6})/([0-9]{1,6})$)");
  std::smatch m;
  if (std::regex_match(text, m, re)) {
    const int k = std::stoi(m[1]), n = std::stoi(m[2]);
    if (n >= 1 && k >= 1 && k <= n) return {k, n};
  }
  throw UsageError("--shard " + text + ": expected K/N with 1 <= K <= N (the K-th of N parts)");
}

}  // namespace escort::experiment
