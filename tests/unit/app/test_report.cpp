#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "escort/app/report.hpp"
#include "escort/core/mission.hpp"

using namespace escort;

namespace {
Config seeded(int seed) {
  Config c;
  c.set("mission.seed", std::to_string(seed));
  return c;
}
}  // namespace

TEST(Report, isDeterministic) {
  MissionRunner a(seeded(4)), b(seeded(4));
  a.run();
  b.run();
  EXPECT_EQ(app::reportJson(a), app::reportJson(b));
  MissionRunner c(seeded(5));
  c.run();
  EXPECT_NE(a.world().metrics().trajectory_digest, c.world().metrics().trajectory_digest);
}

TEST(Report, reportHasEveryField) {
  Config c = seeded(2);
  c.set("mission.scouts=4");
  MissionRunner m(c);
  m.run();
  const auto j = nlohmann::json::parse(app::reportJson(m));
  for (const char* k : {"outcome", "ticks", "convoy_path_length", "street_deviations", "convoy_exposure",
                        "convoy_contacts", "scout_exposure", "scout_contacts", "scout_exposure_per_scout",
                        "scout_contacts_per_scout", "formation", "config", "seed", "trajectory_digest"})
    EXPECT_TRUE(j.contains(k)) << k;
  for (const char* k : {"radial_error_mean", "radial_error_max", "spacing_error_mean", "largest_uncovered_arc_mean",
                        "largest_uncovered_arc_max"})
    EXPECT_TRUE(j["formation"].contains(k)) << k;
  EXPECT_EQ(j["scout_exposure_per_scout"].size(), 4u);
  EXPECT_EQ(j["outcome"], "goal_reached");
  EXPECT_GT(j["convoy_path_length"].get<double>(), 990.0);  // start and goal are 999 rows apart
  EXPECT_EQ(j["config"]["mission.scouts"], 4);
  long per = 0;
  for (const auto& [id, v] : j["scout_contacts_per_scout"].items()) per += v.get<long>();
  EXPECT_EQ(per, j["scout_contacts"].get<long>());
}

TEST(Report, listsLostRobotsAndPatchCounts) {
  MissionRunner m(seeded(3));
  m.run();
  const auto sim = nlohmann::json::parse(app::reportJson(m));
  EXPECT_TRUE(sim["robots_lost"].empty());
  // No transport in one process: every scout's report of every tick arrives.
  EXPECT_EQ(sim["patches_sent"], sim["patches_received"]);
  EXPECT_EQ(sim["patches_sent"].get<long>(), sim["ticks"].get<long>() * sim["scouts"].get<long>());
  EXPECT_EQ(sim["patches_lost"], 0);
  app::ReportExtras extras;
  extras.robots_lost = {{3, 120, "lease_expired", 1.5e9, std::nullopt}, {2, 130, "lease_expired", 1.5e9, 140}};
  extras.patches = {100, 98};
  const auto text = app::reportJson(m.world().metrics(), m.config(), 3, 8, extras);
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["patches_lost"], 2);
  ASSERT_EQ(j["robots_lost"].size(), 2u);
  EXPECT_EQ(j["robots_lost"][1]["rejoined_tick"], 140);
  EXPECT_FALSE(j["robots_lost"][0].contains("rejoined_tick"));
  // escort-launch marks what it killed; a kill the world never saw is added; the rest stays.
  const auto a = nlohmann::json::parse(app::annotateLost(text, {{3, 118}, {5, 200}}, "killed_by_launcher"));
  EXPECT_EQ(a["robots_lost"][0]["cause"], "killed_by_launcher");
  EXPECT_EQ(a["robots_lost"][0]["detected"], "lease_expired");
  EXPECT_EQ(a["robots_lost"][1]["cause"], "lease_expired");
  EXPECT_EQ(a["robots_lost"][2]["id"], 5);
  EXPECT_TRUE(a["robots_lost"][2]["detected"].is_null());
  EXPECT_EQ(a["trajectory_digest"], j["trajectory_digest"]);
  EXPECT_THROW(app::annotateLost("{}", {{3, 1}}, "x"), std::runtime_error);
}
