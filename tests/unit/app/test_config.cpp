#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "escort/app/config_file.hpp"
#include "escort/core/config.hpp"
#include "escort/core/error.hpp"

using namespace escort;

namespace {
std::string writeTmp(const std::string& name, const std::string& text) {
  const auto p = (std::filesystem::temp_directory_path() / ("escort_cfg_" + name)).string();
  std::ofstream(p) << text;
  return p;
}
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Config, defaultsAreThePapers) {
  const Config c;
  EXPECT_DOUBLE_EQ(c.getDouble("convoy.v_convoy"), 1);
  EXPECT_DOUBLE_EQ(c.getDouble("convoy.r_convoy"), 15);
  EXPECT_DOUBLE_EQ(c.getDouble("scout.r_scout"), 30);
  EXPECT_DOUBLE_EQ(c.getDouble("scout.r_scout_detect"), 3 * c.getDouble("scout.r_scout"));
  EXPECT_DOUBLE_EQ(c.getDouble("scout.v_scout"), 3);
  EXPECT_DOUBLE_EQ(c.getDouble("intruders.r_I"), 15);
  EXPECT_DOUBLE_EQ(c.getDouble("intruders.v_I"), 0.5);
  EXPECT_EQ(c.getInt("intruders.count"), 15);
  EXPECT_DOUBLE_EQ(c.getDouble("weights.distance"), 1);
  EXPECT_DOUBLE_EQ(c.getDouble("weights.gradient"), 0);
  EXPECT_DOUBLE_EQ(c.getDouble("weights.traversability"), 0);
  EXPECT_DOUBLE_EQ(c.getDouble("weights.distance_transform"), 1);
  EXPECT_EQ(c.getString("planner.unknown"), "optimistic");
}

TEST(Config, defaultYamlMirrorsTheSchemaExactly) {
  const auto path = std::string(ESCORT_SOURCE_DIR) + "/config/default.yaml";
  const auto root = YAML::LoadFile(path);
  std::size_t n = 0;
  for (const auto& sec : root)
    for (const auto& kv : sec.second) {
      const auto key = sec.first.as<std::string>() + "." + kv.first.as<std::string>();
      bool found = false;
      for (const auto& k : configSchema())
        if (k.key == key) {
          found = true;
          EXPECT_EQ(kv.second.Scalar(), k.default_value) << key;
        }
      EXPECT_TRUE(found) << key << " is in default.yaml but not in the schema";
      ++n;
    }
  EXPECT_EQ(n, configSchema().size());
  EXPECT_NO_THROW(app::loadConfig(path));
}

TEST(Config, setOverridesAndFileMerges) {
  auto c = app::loadConfig(writeTmp("a.yaml", "scout:\n  r_scout: 40\nplanner:\n  unknown: pessimistic\n"),
                           {"weights.gradient=2.5", "mission.scouts=3"});
  EXPECT_DOUBLE_EQ(c.getDouble("scout.r_scout"), 40);
  EXPECT_EQ(c.getString("planner.unknown"), "pessimistic");
  EXPECT_DOUBLE_EQ(c.getDouble("weights.gradient"), 2.5);
  EXPECT_EQ(c.getInt("mission.scouts"), 3);
  // toYaml is loadable again and round-trips.
  auto d = app::loadConfig(writeTmp("b.yaml", app::configYaml(c)));
  EXPECT_EQ(app::configJson(d), app::configJson(c));
}

TEST(Config, unknownKeyIsNamed) {
  EXPECT_NE(errorOf([] { Config().set("scout.speed=3"); }).find("unknown configuration key 'scout.speed'"),
            std::string::npos);
  const auto f = writeTmp("c.yaml", "convoy:\n  colour: red\n");
  const auto e = errorOf([&] { app::loadConfig(f); });
  EXPECT_NE(e.find("convoy.colour"), std::string::npos) << e;
  EXPECT_NE(e.find(f), std::string::npos) << e;
}

TEST(Config, wrongTypeNamesKeyAndAllowedRange) {
  const auto e = errorOf([] { Config().set("mission.scouts=eight"); });
  EXPECT_NE(e.find("mission.scouts"), std::string::npos) << e;
  EXPECT_NE(e.find("an integer in [0, 64]"), std::string::npos) << e;
  EXPECT_NE(errorOf([] { Config().set("mission.scouts=2.5"); }), "");
  EXPECT_NE(errorOf([] { Config().set("planner.unknown=maybe"); }).find("optimistic pessimistic"), std::string::npos);
}

TEST(Config, outOfRangeNamesKeyAndAllowedRange) {
  const auto e = errorOf([] { Config().set("scout.v_scout=-1"); });
  EXPECT_NE(e.find("scout.v_scout"), std::string::npos) << e;
  EXPECT_NE(e.find("[0.05, 20]"), std::string::npos) << e;
  EXPECT_NE(errorOf([] { Config().set("weights.distance=nan"); }), "");
}

TEST(Config, badFilesAreErrors) {
  EXPECT_NE(errorOf([] { app::loadConfig("/nonexistent/escort.yaml"); }).find("cannot open"), std::string::npos);
  EXPECT_NE(errorOf([] { app::loadConfig(writeTmp("d.yaml", "a: [1, 2\n")); }).find("not valid YAML"),
            std::string::npos);
  EXPECT_NE(errorOf([] { Config().set("novalue"); }).find("key=value"), std::string::npos);
}

// ---- one mission, one configuration (issue 14) --------------------------------------------------

TEST(AdoptMission, theWorldsValuesReplaceWhatTheRobotDidNotSet) {
  Config world;
  world.set("weights.distance_transform", "4");
  world.set("mission.seed", "7");
  world.set("mission.clock_timeout", "99");
  app::ConfigOrigins origins;
  Config own = app::loadConfig("", {"mission.clock_timeout=3", "mission.seed=7"}, &origins);
  EXPECT_EQ(origins, (app::ConfigOrigins{{"mission.clock_timeout", "--set"}, {"mission.seed", "--set"}}));
  const auto adopted = app::adoptMission(own, origins, world);
  EXPECT_EQ(adopted.getDouble("weights.distance_transform"), 4);
  EXPECT_EQ(adopted.getInt("mission.seed"), 7);
  EXPECT_EQ(adopted.getDouble("mission.clock_timeout"), 3);  // process-local: the robot's own
}

TEST(AdoptMission, anExplicitConflictNamesTheKeyWhereAndBothValues) {
  Config world;
  world.set("weights.distance_transform", "4");
  app::ConfigOrigins origins;
  const auto own = app::loadConfig("", {"weights.distance_transform=1"}, &origins);
  try {
    app::adoptMission(own, origins, world);
    FAIL() << "no conflict reported";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(
        e.what(),
        "weights.distance_transform=1 (--set) conflicts with the world's 4; drop it or start the world with it");
  }
  const auto file = writeTmp("own.yaml", "mission:\n  seed: 8\n");
  origins.clear();
  const auto from_file = app::loadConfig(file, {}, &origins);
  EXPECT_EQ(origins.at("mission.seed"), file);
  EXPECT_THROW(app::adoptMission(from_file, origins, world), ConfigError);
}

// tests/fuzz/corpus/config/regression_key_is_a_sequence: yaml-cpp's bad conversion escaped as exit 1.
TEST(Config, aKeyThatIsNotANameIsAConfigError) {
  const auto path = writeTmp("key.yaml", "? [a, b]\n: 1\n");
  const auto e = errorOf([&] { app::loadConfig(path); });
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("not a name"), std::string::npos) << e;
  EXPECT_NE(errorOf([] { app::loadConfig(writeTmp("key2.yaml", "map: {[x]: 1}\n")); }).find("map has a key"),
            std::string::npos);
}
