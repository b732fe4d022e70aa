// escort-scout: one scout robot as its own process, calling core's ScoutBrain and nothing else.
#include <cstdio>

#include "escort/app/cli.hpp"
#include "escort/core/scout.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "robot_link.hpp"

int main(int argc, char** argv) {
  return escort::app::runMain("escort-scout", [&] {
    CLI::App app{
        "escort-scout: one scout of a distributed escort mission (paper IV.B): senses, keeps the\n"
        "formation around the convoy and reports map patches and intruder sightings over DDS."};
    escort::app::ConfigOptions cfg;
    escort::app::addConfigOptions(app, cfg);
    int id = 0;
    std::optional<int> domain;
    double wait_s = 30;
    app.add_option("--id", id, "scout id, 1..64")->required()->check(CLI::Range(1, 64));
    app.add_option("--domain", domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
    app.add_option("--wait", wait_s, "seconds to wait for the world")->capture_default_str();
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;
    const auto config = cfg.load();
    const auto params = escort::missionParams(config);
    escort::wire::installStopSignals();
    const std::string me = "escort-scout-" + std::to_string(id);
    try {
      escort::robots::RobotLink link(escort::wire::resolveDomain(domain), id, wait_s, true);
      const auto map = link.waitTerrain();
      const int n = std::max(params.scouts, id);
      auto brain = std::make_unique<escort::ScoutBrain>(id, escort::initialScoutPose(map, id, n), params, map.width(),
                                                        map.height());
      escort::RobotState state{id, brain->pose(), escort::Behaviour::NONE};
      link.waitMatched(link.reportWriter(), 1, 3.0);  // the convoy
      link.hello(state);
      bool joined = false, placed = false, finished = false;
      std::uint64_t last_tick = escort::msg::HELLO_TICK;
      std::fprintf(stderr, "%s: terrain %d x %d received, announced\n", me.c_str(), map.width(), map.height());
      // One tick, in the thread that received the clock (RobotLink::onClock). Returns true when the
      // mission has finished.
      auto act = [&](const escort::msg::Clock& clock) {
        if (finished) return true;
        if (clock.finished()) {
          std::fprintf(stderr, "%s: mission finished\n", me.c_str());
          return finished = true;
        }
        if (last_tick != escort::msg::HELLO_TICK && clock.tick() <= last_tick) return false;
        if (!escort::robots::RobotLink::inRoster(clock, id)) {
          if (joined)
            std::fprintf(stderr, "%s: dropped from the roster at tick %llu; announcing again\n", me.c_str(),
                         static_cast<unsigned long long>(clock.tick()));
          joined = false;
          if (!placed && clock.tick() > 0) {  // joining a running mission: start next to the convoy
            if (auto convoy = escort::robots::RobotLink::poseIn(clock, escort::kConvoyId)) {
              brain = std::make_unique<escort::ScoutBrain>(
                  id, escort::initialScoutPose(map, convoy->pose.x, convoy->pose.y, id, n), params, map.width(),
                  map.height());
              state = {id, brain->pose(), escort::Behaviour::NONE};
            }
          }
          placed = true;
          link.hello(state);  // keepAlive() repeats it until the world takes the scout in
          return false;
        }
        if (!joined)
          std::fprintf(stderr, "%s: in the roster from tick %llu\n", me.c_str(),
                       static_cast<unsigned long long>(clock.tick()));
        joined = placed = true;
        last_tick = clock.tick();
        escort::ScoutInputs in;
        in.tick = static_cast<long>(clock.tick());
        in.terrain = &map.cells;
        const auto intruders = escort::wire::fromMsg(clock.intruders());
        in.intruders = &intruders;
        in.convoy = escort::robots::RobotLink::poseIn(clock, escort::kConvoyId)
                        .value_or(escort::RobotState{escort::kConvoyId, {}, escort::Behaviour::NONE});
        for (const auto& pose : clock.poses())
          if (pose.robot_id() != escort::kConvoyId) in.scouts.push_back(escort::wire::fromMsg(pose));
        const auto out = brain->step(in);
        state = out.state;
        link.report(state, clock.tick(), out.patch, out.sightings);
        return false;
      };
      link.onClock(act);
      struct StopClock {  // no handler runs once the locals it uses start to go
        escort::robots::RobotLink& link;
        ~StopClock() { link.stopClock(); }
      } stop_clock{link};
      // This thread keeps the pose written (liveliness, repeated hellos) and watches the world.
      while (!escort::wire::stopRequested()) {
        {
          auto held = link.lock();
          link.waitEvent(held, 0.1);
          if (finished) break;
          link.keepAlive();  // under the lock: it rewrites the pose the handler last set
        }
        link.checkWorld();
      }
      return 0;
    } catch (const escort::robots::WorldLost& e) {
      std::fprintf(stderr, "%s: %s\n", me.c_str(), e.what());
      return 1;
    }
  });
}
