#pragma once
/// @file config.hpp
/// @brief Every parameter of the mission, its type, default, unit and allowed range.
///
/// The schema (configSchema()) is the single source of truth; config/default.yaml mirrors it and a
/// unit test keeps the two equal. Values come from the schema defaults, then a YAML file
/// (escort::app::loadConfig: --config FILE), then repeatable --set key=value.
/// An unknown key, a wrong type or an out-of-range value throws ConfigError naming the key and
/// what is allowed.
#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace escort {

/// @brief Kind of a configuration value.
enum class ConfigType { INT, DOUBLE, BOOL, CHOICE };

/// @brief One key of the schema.
struct ConfigKey {
  std::string key;  ///< dotted name, e.g. "scout.r_scout"
  ConfigType type;
  std::string default_value;         ///< as written in YAML
  double min = 0;                    ///< inclusive lower bound (INT, DOUBLE)
  double max = 0;                    ///< inclusive upper bound (INT, DOUBLE)
  std::vector<std::string> choices;  ///< allowed values (CHOICE)
  std::string unit;                  ///< "cells", "cells/tick", "ticks", "radians", "" ...
  std::string doc;                   ///< one line
};

/// @brief The whole schema, in the order of config/default.yaml.
const std::vector<ConfigKey>& configSchema();

/// @brief A validated set of values for every schema key.
class Config {
 public:
  using Value = std::variant<std::int64_t, double, bool, std::string>;

  /// @brief All schema defaults.
  Config();
  /// @brief Applies one "key=value". @throws ConfigError.
  void set(const std::string& assignment);
  /// @brief Sets @p key from its textual @p value. @throws ConfigError.
  void set(const std::string& key, const std::string& value, const std::string& origin = "--set");

  std::int64_t getInt(const std::string& key) const;
  double getDouble(const std::string& key) const;  ///< also reads INT keys
  bool getBool(const std::string& key) const;
  const std::string& getString(const std::string& key) const;  ///< CHOICE keys

  /// @brief The value of @p key. @throws ConfigError for a key not in the schema.
  const Value& value(const std::string& key) const;

 private:
  std::map<std::string, Value> values_;
};

}  // namespace escort
