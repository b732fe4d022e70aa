#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "escort/core/error.hpp"
#include "escort/core/rng.hpp"
#include "escort/core/scout.hpp"
#include "escort/core/terrain.hpp"

using namespace escort;

namespace {

MissionParams params() { return missionParams(Config()); }

struct Ring {
  double radial_max = 0;   // cells
  double spacing_max = 0;  // relative to 2 pi / N
};

Ring measure(const std::vector<RobotState>& scouts, double cx, double cy, double ds) {
  Ring r;
  std::vector<double> a;
  for (const auto& s : scouts) {
    r.radial_max = std::max(r.radial_max, std::abs(std::hypot(s.pose.x - cx, s.pose.y - cy) - ds));
    a.push_back(std::atan2(s.pose.y - cy, s.pose.x - cx));
  }
  std::sort(a.begin(), a.end());
  const double ideal = 2 * M_PI / static_cast<double>(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double gap = std::fmod(a[(i + 1) % a.size()] - a[i] + 4 * M_PI, 2 * M_PI);
    r.spacing_max = std::max(r.spacing_max, std::abs(gap - ideal) / ideal);
  }
  return r;
}

// Scouts around a convoy on open ground; the convoy moves at `speed` cells/tick along +y.
class FormationHarness {
 public:
  FormationHarness(int n, double speed, std::uint64_t seed)
      : p_(params()), terrain_(400, 1400, encodeStreet(0.2)), speed_(speed) {
    SplitMix rng{seed};
    convoy_ = {kConvoyId, {200.5, 150.5, M_PI / 2, speed, 0}, Behaviour::FOLLOW_PLAN};
    for (int id = 1; id <= n; ++id) {
      const double a = rng.uniform(-M_PI, M_PI), r = rng.uniform(3, 20);
      brains_.emplace(id, ScoutBrain(id,
                                     {convoy_.pose.x + r * std::cos(a), convoy_.pose.y + r * std::sin(a),
                                      rng.uniform(-M_PI, M_PI), 0, 0},
                                     p_, terrain_.width(), terrain_.height()));
      states_[id] = {id, brains_.at(id).pose(), Behaviour::NONE};
    }
  }
  void step() {
    std::vector<RobotState> prev;
    for (const auto& [id, s] : states_) prev.push_back(s);
    for (auto& [id, b] : brains_) {
      ScoutInputs in{tick_, &terrain_, &intruders_, convoy_, prev};
      states_[id] = b.step(in).state;
    }
    convoy_.pose.y += speed_;
    ++tick_;
  }
  void kill(int id) {
    brains_.erase(id);
    states_.erase(id);
  }
  std::vector<RobotState> scouts() const {
    std::vector<RobotState> v;
    for (const auto& [id, s] : states_) v.push_back(s);
    return v;
  }
  Ring ring() const { return measure(scouts(), convoy_.pose.x, convoy_.pose.y, p_.dSafety()); }

 private:
  MissionParams p_;
  Grid<std::uint8_t> terrain_;
  std::vector<IntruderState> intruders_;
  RobotState convoy_;
  std::map<int, ScoutBrain> brains_;
  std::map<int, RobotState> states_;
  double speed_;
  long tick_ = 0;
};

}  // namespace

TEST(ScoutFormation, convergesAroundAStillConvoyForTwoToSixteenScouts) {
  for (int n : {2, 3, 4, 6, 8, 12, 16}) {
    FormationHarness h(n, 0.0, 100 + n);
    for (int t = 0; t < 600; ++t) h.step();
    const auto r = h.ring();
    EXPECT_LT(r.radial_max, 2.0) << n << " scouts";
    EXPECT_LT(r.spacing_max, 0.10) << n << " scouts";
  }
}

TEST(ScoutFormation, holdsTheRingAroundAMovingConvoy) {
  for (int n : {4, 8}) {
    FormationHarness h(n, 1.0, 7 + n);
    for (int t = 0; t < 400; ++t) h.step();
    Ring worst;
    for (int t = 0; t < 200; ++t) {
      h.step();
      const auto r = h.ring();
      worst.radial_max = std::max(worst.radial_max, r.radial_max);
      worst.spacing_max = std::max(worst.spacing_max, r.spacing_max);
    }
    EXPECT_LT(worst.radial_max, 3.0) << n << " scouts";
    EXPECT_LT(worst.spacing_max, 0.15) << n << " scouts";
  }
}

TEST(ScoutFormation, reSpreadsEvenlyAfterScoutsAreLost) {
  FormationHarness h(8, 0.0, 3);
  for (int t = 0; t < 600; ++t) h.step();
  ASSERT_LT(h.ring().spacing_max, 0.10);
  h.kill(2);
  h.kill(3);
  h.kill(7);  // three at once
  for (int t = 0; t < 600; ++t) h.step();
  const auto r = h.ring();
  EXPECT_EQ(h.scouts().size(), 5u);
  EXPECT_LT(r.radial_max, 2.0);
  EXPECT_LT(r.spacing_max, 0.10);
}

TEST(ScoutFormation, bisectorOfNeighbours) {
  std::vector<RobotState> ring = {{1, {10, 0, 0, 0, 0}, {}}, {2, {0, 10, 0, 0, 0}, {}}, {3, {-10, 0, 0, 0, 0}, {}}};
  EXPECT_NEAR(formationAngle(2, 0, 0, ring), M_PI / 2, 1e-9);       // between 0 and pi
  EXPECT_NEAR(formationAngle(3, 0, 0, ring), -3 * M_PI / 4, 1e-9);  // between pi and 0 the long way: 5 pi / 4
  std::vector<RobotState> two = {{1, {10, 0, 0, 0, 0}, {}}, {2, {0, 10, 0, 0, 0}, {}}};
  EXPECT_NEAR(formationAngle(1, 0, 0, two), wrapAngle(M_PI / 2 + M_PI), 1e-9);  // opposite the other
}

TEST(ScoutObstacleAvoidance, getsRoundAUShapedBuilding) {
  // A U open away from the scout: the scout starts inside the U's pocket; the convoy is on the
  // other side of its closed end, so the straight way is blocked and only going round works.
  auto p = params();
  Grid<std::uint8_t> terrain(200, 300, encodeOffStreet(0.3));
  for (int x = 60; x <= 140; ++x) terrain(x, 150) = kObstacle;                   // the closed end
  for (int y = 80; y <= 150; ++y) terrain(60, y) = terrain(140, y) = kObstacle;  // the arms
  std::vector<IntruderState> none;
  ScoutBrain scout(1, {100.5, 130.5, M_PI / 2, 0, 0}, p, 200, 300);
  RobotState convoy{kConvoyId, {100.5, 240.5, M_PI / 2, 0, 0}, Behaviour::STOPPED};
  bool entered_obstacle = false, used_ao = false;
  double best = 1e9;
  for (long t = 0; t < 400; ++t) {
    ScoutInputs in{t, &terrain, &none, convoy, {}};
    const auto out = scout.step(in);
    used_ao = used_ao || out.state.behaviour == Behaviour::AVOID_OBSTACLE;
    entered_obstacle = entered_obstacle || isObstacle(terrain[cellAt(out.state.pose.x, out.state.pose.y)]);
    best = std::min(best, std::abs(std::hypot(out.state.pose.x - 100.5, out.state.pose.y - 240.5) - p.dSafety()));
  }
  EXPECT_TRUE(used_ao);
  EXPECT_FALSE(entered_obstacle);
  EXPECT_LT(best, 3.0) << "the scout never reached the ring around the convoy";
  EXPECT_GT(scout.pose().y, 150.0) << "the scout is still on the wrong side of the building";
}

TEST(ScoutSensing, reportsOnlyNewCellsAndIntrudersInSight) {
  auto p = params();
  Grid<std::uint8_t> terrain(200, 200, encodeOffStreet(0.3));
  for (int y = 0; y < 200; ++y) terrain(120, y) = kObstacle;  // a wall
  std::vector<IntruderState> intruders = {{0, 150.5, 100.5, 0, false, -1}, {1, 60.5, 100.5, 0, false, -1}};
  ScoutBrain scout(1, {100.5, 100.5, 0, 0, 0}, p, 200, 200);
  RobotState convoy{kConvoyId, {100.5, 100.5, 0, 0, 0}, Behaviour::STOPPED};
  ScoutInputs in{0, &terrain, &intruders, convoy, {}};
  const auto first = scout.step(in);
  EXPECT_GT(first.patch.cells.size(), 2000u);
  ASSERT_EQ(first.sightings.size(), 1u);  // intruder 0 is behind the wall
  EXPECT_EQ(first.sightings[0].id, 1);
  const auto second = scout.step(in);
  EXPECT_LT(second.patch.cells.size(), first.patch.cells.size() / 4) << "cells already known are not reported again";
}

TEST(Fuzzy, controllersHaveTheDesignedSigns) {
  const auto c = ScoutControllers::load();
  EXPECT_GT(c.speed(0.8, 0.0), 0.3);    // far ahead: speed up
  EXPECT_LT(c.speed(0.0, -0.8), -0.3);  // closing fast at the goal: brake
  EXPECT_NEAR(c.speed(0.0, 0.0), 0.0, 1e-9);
  EXPECT_LT(c.turn_cf(0.5, 0.0), 0.0);  // rotated left of the reference: turn right
  EXPECT_GT(c.turn_cf(0.0, 0.5), 0.0);  // goal to the left: turn left
  EXPECT_GT(c.turn_mc(0.5, 0.0), 0.0);  // convoy to the left: turn left more
  // Smooth: a small change of input, a small change of output.
  EXPECT_LT(std::abs(c.speed(0.31, 0.1) - c.speed(0.30, 0.1)), 0.05);
}

TEST(Fuzzy, badRuleBaseIsAConfigError) { EXPECT_THROW(FuzzyController("/nonexistent/rules.fll"), ConfigError); }

RC_GTEST_PROP(Fuzzy, flatEvaluatorEqualsTheEngineBitForBit, ()) {
  static const std::vector<FuzzyController> controllers = [] {
    std::vector<FuzzyController> v;
    for (const char* f : {"scout_speed.fll", "scout_turn_cf.fll", "scout_turn_mc.fll"})
      v.emplace_back(fuzzyRuleDir() + "/" + f);
    return v;
  }();
  const double a = *rc::gen::inRange(-150000, 150001) / 100000.0, b = *rc::gen::inRange(-150000, 150001) / 100000.0;
  for (const auto& c : controllers) {
    RC_ASSERT(c.flat());
    RC_ASSERT(c(a, b) == c.viaEngine(a, b));
  }
}

TEST(Fuzzy, otherRuleBasesRunThroughTheEngine) {
  // A Minimum conjunction is outside the flat evaluator's shape: the engine evaluates it.
  std::ifstream in(fuzzyRuleDir() + "/scout_speed.fll");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("AlgebraicProduct");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("AlgebraicProduct").size(), "Minimum");
  const auto path = std::filesystem::temp_directory_path() / "escort-test-minimum.fll";
  std::ofstream(path) << text;
  const FuzzyController c(path.string());
  EXPECT_FALSE(c.flat());
  EXPECT_EQ(c(0.4, -0.2), c.viaEngine(0.4, -0.2));
  EXPECT_GT(c(0.8, 0.0), 0.3);
  std::filesystem::remove(path);
}
