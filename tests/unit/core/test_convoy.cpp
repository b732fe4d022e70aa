#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "escort/core/convoy.hpp"
#include "escort/core/map_generator.hpp"
#include "escort/core/mission.hpp"
#include "escort/core/scout.hpp"
#include "escort/core/world.hpp"

using namespace escort;

namespace {

// A mission driven tick by tick as MissionRunner does. With `early`, the convoy is driven as the
// distributed convoy drives it: prepare() for tick k+1 with the scouts' reports of tick k as soon as
// tick k is over, then step() at tick k+1 with no reports. Returns the convoy's pose of every tick.
std::vector<Pose> convoyTrack(int seed, bool early) {
  Config config;
  config.set("mission.seed", std::to_string(seed));
  const auto params = missionParams(config);
  World world(generateMap(mapGeneratorParams(config)), params);
  ConvoyBrain convoy(world.map(), params);
  std::map<int, ScoutBrain> scouts;
  std::map<int, RobotState> scout_state;
  const auto controllers = fuzzyRuleDir();
  for (int id = 1; id <= params.scouts; ++id) {
    const Pose p0 = initialScoutPose(world.map(), id, params.scouts);
    scouts.emplace(
        id, ScoutBrain(id, p0, params, world.map().width(), world.map().height(), ScoutControllers::load(controllers)));
    scout_state[id] = {id, p0, Behaviour::NONE};
  }
  RobotState convoy_state{kConvoyId, convoy.pose(), Behaviour::NONE};
  std::vector<ScoutReport> reports_prev;
  std::vector<Pose> track;
  const auto& terrain = world.map().cells;
  for (long k = 0; k < params.max_ticks; ++k) {
    std::vector<RobotState> prev;
    for (const auto& [id, s] : scout_state) prev.push_back(s);
    std::vector<ScoutReport> reports;
    for (auto& [id, brain] : scouts) {
      auto out = brain.step({k, &terrain, &world.intruders(), convoy_state, prev});
      scout_state[id] = out.state;
      reports.push_back({id, k, std::move(out.patch), std::move(out.sightings)});
    }
    ConvoyInputs in{k, &terrain, &world.intruders(), {}, std::nullopt};
    if (!early || k == 0) in.reports = std::move(reports_prev);
    EXPECT_EQ(convoy.preparedTick().has_value(), early && k > 0) << "tick " << k;
    convoy_state = convoy.step(in).state;
    track.push_back(convoy_state.pose);
    std::vector<RobotState> now;
    for (const auto& [id, s] : scout_state) now.push_back(s);
    world.score(k, convoy_state, now);
    if (world.judge(k, convoy_state) != Outcome::RUNNING) break;
    world.stepIntruders(convoy_state, now);
    if (early) {  // what the distributed convoy does once it has relayed the team poses of tick k
      ConvoyInputs next{k + 1, &terrain, nullptr, std::move(reports), std::nullopt};
      convoy.prepare(next);
    } else {
      reports_prev = std::move(reports);
    }
  }
  return track;
}

}  // namespace

// The distributed convoy fuses and replans before the clock of the next tick arrives; escort-sim's
// convoy does it all in step(). Both must move the convoy identically, tick by tick.
TEST(Convoy, preparingATickEarlyMovesTheConvoyAsStepAlone) {
  for (int seed = 1; seed <= 3; ++seed) {
    const auto a = convoyTrack(seed, false), b = convoyTrack(seed, true);
    ASSERT_EQ(a.size(), b.size()) << "seed " << seed;
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a[k].x, b[k].x) << "seed " << seed << " tick " << k;
      ASSERT_EQ(a[k].y, b[k].y) << "seed " << seed << " tick " << k;
      ASSERT_EQ(a[k].heading, b[k].heading) << "seed " << seed << " tick " << k;
    }
  }
}

// The hand-driven loop above is MissionRunner's: the same trajectory (so the test drives the convoy
// as escort-sim does).
TEST(Convoy, theHandDrivenMissionIsMissionRunners) {
  Config config;
  config.set("mission.seed", "2");
  MissionRunner m(config);
  m.run();
  const auto a = convoyTrack(2, false);
  const auto& t = m.convoyTrajectory();  // starts with the pose before tick 0
  ASSERT_EQ(t.size(), a.size() + 1);
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(t[k + 1].x, a[k].x) << "tick " << k;
}
