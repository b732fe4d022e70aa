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

// The convoy off the centre of its cell, next to the inflation margin of a building, with its plan's
// next step a diagonal one: the straight line from its pose to that cell's centre can cut through
// a blocked cell. Then the next tick starts blocked (START_BLOCKED), the convoy backs out to the
// nearest clear cell, and the plan leads it into the margin again, for ever. Resumed at off-centre
// poses around the first buildings at half speed (the speed that leaves it off-centre), the convoy
// must never end a tick in a blocked cell, and must reach the goal.
TEST(Convoy, anOffCentrePoseNeverCutsIntoTheInflationMargin) {
  Config config;
  config.set("map.width", "60");
  config.set("map.height", "120");
  config.set("convoy.v_convoy", "0.5");
  config.set("intruders.count", "0");
  const auto params = missionParams(config);
  const auto map = generateMap(mapGeneratorParams(config));
  const std::vector<IntruderState> none;
  int tried = 0, blocked_ticks = 0, stuck = 0;
  for (int y = 10; y < 110; y += 3)
    for (int x = 2; x < 58; x += 3)
      for (const auto& [fx, fy] : {std::pair{0.1, 0.9}, std::pair{0.9, 0.1}, std::pair{0.8, 0.8}, std::pair{0.2, 0.2}}) {
        ConvoyBrain convoy(map, params);
        const Pose start{x + fx, y + fy, 0, 0, 0};
        // Only poses on clear ground that the convoy would plan from.
        if (isObstacle(map.cells.at(map.cells.index(Cell{x, y})))) continue;
        convoy.resumeAt(start);
        ConvoyInputs in{0, &map.cells, &none, {}, std::nullopt};
        const auto first = convoy.step(in);
        if (first.plan.status != PlanStatus::OK) continue;
        ++tried;
        bool arrived = first.arrived;
        for (long k = 1; k < 2000 && !arrived; ++k) {
          const auto out = convoy.step({k, &map.cells, &none, {}, std::nullopt});
          if (out.plan.status == PlanStatus::START_BLOCKED) ++blocked_ticks;
          arrived = out.arrived;
        }
        if (!arrived) ++stuck;
      }
  ASSERT_GT(tried, 100);
  EXPECT_EQ(stuck, 0) << "of " << tried << " resumed convoys";
  EXPECT_EQ(blocked_ticks, 0) << "ticks started in the inflation margin, " << tried << " resumed convoys";
}
