#include "escort/app/config_file.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>

#include "escort/core/error.hpp"

namespace escort::app {
namespace {

void flatten(const YAML::Node& node, const std::string& prefix, std::vector<std::pair<std::string, YAML::Node>>& out,
             const std::string& path) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      // A key that is itself a sequence or a map (`? [a, b]`) has no dotted name (found by fuzz_config).
      if (!kv.first.IsScalar())
        throw ConfigError(path + ": " + (prefix.empty() ? "the top level" : prefix) + " has a key that is not a name");
      const auto name = kv.first.Scalar();
      flatten(kv.second, prefix.empty() ? name : prefix + "." + name, out, path);
    }
  } else if (node.IsScalar()) {
    out.emplace_back(prefix, node);
  } else if (!node.IsNull()) {
    throw ConfigError(path + ": " + prefix + " must be a scalar value or a map");
  }
}

// As text Config::set parses back to the same value (doubles: the shortest round trip).
std::string valueText(const Config::Value& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, std::get<double>(v));
  return std::string(buf, ec == std::errc() ? end : buf);
}

}  // namespace

Config loadConfig(const std::string& yaml_file, const std::vector<std::string>& sets, ConfigOrigins* origins) {
  Config c;
  if (!yaml_file.empty()) mergeConfigFile(c, yaml_file, origins);
  for (const auto& s : sets) {
    c.set(s);
    if (origins) (*origins)[s.substr(0, s.find('='))] = "--set";  // c.set() checked the form
  }
  return c;
}

bool isProcessLocal(const std::string& key) { return key == "mission.clock_timeout" || key == "mission.stall_timeout"; }

Config adoptMission(const Config& own, const ConfigOrigins& origins, const Config& world) {
  Config adopted = world;
  for (const auto& k : configSchema()) {
    if (isProcessLocal(k.key)) {
      adopted.set(k.key, valueText(own.value(k.key)), "own");
      continue;
    }
    const auto it = origins.find(k.key);
    if (it == origins.end() || own.value(k.key) == world.value(k.key)) continue;
    throw ConfigError(k.key + "=" + valueText(own.value(k.key)) + " (" + it->second + ") conflicts with the world's " +
                      valueText(world.value(k.key)) + "; drop it or start the world with it");
  }
  return adopted;
}

void mergeConfigFile(Config& config, const std::string& path, ConfigOrigins* origins) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open configuration file");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not valid YAML: " + e.what());
  }
  std::vector<std::pair<std::string, YAML::Node>> flat;
  if (!root.IsNull()) {
    if (!root.IsMap()) throw ConfigError(path + ": the top level must be a map of keys");
    flatten(root, "", flat, path);
  }
  for (const auto& [key, node] : flat) {
    config.set(key, node.Scalar(), path);
    if (origins) (*origins)[key] = path;
  }
}

std::string configYaml(const Config& config) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  std::string section;
  for (const auto& k : configSchema()) {
    const auto dot = k.key.find('.');
    const auto sec = k.key.substr(0, dot);
    if (sec != section) {
      if (!section.empty()) out << YAML::EndMap;
      out << YAML::Key << sec << YAML::Value << YAML::BeginMap;
      section = sec;
    }
    out << YAML::Key << k.key.substr(dot + 1) << YAML::Value;
    std::visit([&](const auto& v) { out << v; }, config.value(k.key));
  }
  if (!section.empty()) out << YAML::EndMap;
  out << YAML::EndMap;
  return out.c_str();
}

std::string configJson(const Config& config) {
  nlohmann::ordered_json j;
  for (const auto& k : configSchema()) std::visit([&](const auto& v) { j[k.key] = v; }, config.value(k.key));
  return j.dump();
}

}  // namespace escort::app
