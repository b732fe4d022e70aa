// escort-bench-planner: D* Lite repairs against A* from scratch on the same per-tick cost changes.
//
// The stream of changes is synthetic until the mission runner records one (issue 4): a convoy that
// follows its own D* Lite plan at 1 cell/tick, 8 scouts on a circle of radius d_safety = 45 around
// it sensing discs of radius 30 (the convoy 15) with line of sight on the true terrain, and 15
// intruders random-walking at 0.5 cells/tick, sighted within 90 cells of a scout. Every tick the
// belief map's changed cells go to D* Lite; A* plans from scratch on the same CostGrid; both costs
// are compared. The last line of output is one JSON object.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "escort/core/belief_map.hpp"
#include "escort/core/dstar_lite.hpp"
#include "escort/core/map_generator.hpp"
#include "escort/core/planner.hpp"
#include "escort/core/visibility.hpp"

using namespace escort;
using SteadyClock = std::chrono::steady_clock;

namespace {

double ms(SteadyClock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

nlohmann::ordered_json runStream(int width, int height, std::uint64_t seed, int max_ticks, UnknownPolicy unknown,
                                 bool verbose) {
  MapGeneratorParams mp;
  mp.width = width;
  mp.height = height;
  mp.seed = seed;
  const auto map = generateMap(mp);
  BeliefParams bp;
  bp.unknown = unknown;
  BeliefMap belief(width, height, bp);
  FootprintSensor sensor(width, height);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0, width - 1), uy(0, height - 1), turn(-0.3, 0.3);
  struct Walker {
    double x, y, heading;
  };
  std::vector<Walker> intruders;
  for (int i = 0; i < 15; ++i) intruders.push_back({ux(rng), uy(rng), turn(rng) * 20});

  auto sense = [&](Cell c, double r) {
    const auto& seen = sensor.sense(map.cells, c, r);
    std::vector<std::uint8_t> values(seen.size());
    for (std::size_t k = 0; k < seen.size(); ++k) values[k] = map.cells.at(seen[k]);
    belief.applyPatch(seen, values);
  };

  Cell convoy = map.start;
  DStarLite dstar(belief.costs(), convoy, map.goal);
  std::vector<double> repair_ms;
  double total_d = 0, total_a = 0, first_plan_ms = 0;
  double changes_ms = 0;
  std::size_t mismatches = 0, changed_total = 0, expanded_d = 0, expanded_a = 0;
  int tick = 0;
  for (; tick < max_ticks && !(convoy == map.goal); ++tick) {
    // Sensing: the convoy and 8 scouts on the formation circle.
    sense(convoy, 15);
    for (int s = 0; s < 8; ++s) {
      const double a = 2 * M_PI * s / 8 + tick * 0.01;
      const Cell c{std::clamp(static_cast<int>(convoy.x + 45 * std::cos(a)), 0, width - 1),
                   std::clamp(static_cast<int>(convoy.y + 45 * std::sin(a)), 0, height - 1)};
      sense(c, 30);
    }
    // Intruders: random walk, sighted within 90 cells of the convoy's formation.
    std::vector<IntruderSighting> sightings;
    for (std::size_t i = 0; i < intruders.size(); ++i) {
      auto& w = intruders[i];
      w.heading += turn(rng);
      w.x = std::clamp(w.x + 0.5 * std::cos(w.heading), 0.0, width - 1.0);
      w.y = std::clamp(w.y + 0.5 * std::sin(w.heading), 0.0, height - 1.0);
      if (std::hypot(w.x - convoy.x, w.y - convoy.y) < 45 + 90) sightings.push_back({static_cast<int>(i), w.x, w.y});
    }
    belief.applySightings(tick, sightings);
    belief.update(tick);
    const auto changes = belief.takeChanges();
    changed_total += changes.size();

    const auto t0 = SteadyClock::now();
    dstar.moveStart(convoy);
    dstar.cellsChanged(changes);
    const auto tc = SteadyClock::now();
    const auto plan = dstar.plan();
    if (tick) changes_ms += ms(tc - t0);
    const auto t1 = SteadyClock::now();
    const auto astar = aStar(belief.costs(), convoy, map.goal);
    const auto t2 = SteadyClock::now();
    if (tick == 0) {
      first_plan_ms = ms(t1 - t0);
    } else {
      repair_ms.push_back(ms(t1 - t0));
      total_d += ms(t1 - t0);
      total_a += ms(t2 - t1);
      expanded_d += plan.expanded;
      expanded_a += astar.expanded;
    }
    if (plan.cost != astar.cost || plan.status != astar.status) ++mismatches;
    if (plan.status != PlanStatus::OK || plan.path.size() < 2) break;
    convoy = plan.path[1];
    if (verbose && tick % 200 == 0)
      std::fprintf(stderr, "  %dx%d tick %d: %zu changed cells, repair %.3f ms, A* %.3f ms\n", width, height, tick,
                   changes.size(), ms(t1 - t0), ms(t2 - t1));
  }
  std::vector<double> sorted = repair_ms;
  std::sort(sorted.begin(), sorted.end());
  auto pct = [&](double p) { return sorted.empty() ? 0.0 : sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(p * sorted.size()))]; };
  const double bytes = dstar.bytesPerCell() + CostGrid::kBytesPerCell + 6 /* belief layers */;
  nlohmann::ordered_json j;
  j["map"] = std::to_string(width) + "x" + std::to_string(height);
  j["unknown"] = unknown == UnknownPolicy::OPTIMISTIC ? "optimistic" : "pessimistic";
  j["ticks"] = tick;
  j["reached_goal"] = convoy == map.goal;
  j["changed_cells_per_tick"] = tick ? static_cast<double>(changed_total) / tick : 0.0;
  j["first_plan_ms"] = first_plan_ms;
  j["median_repair_ms"] = pct(0.5);
  j["p99_repair_ms"] = pct(0.99);
  j["total_dstar_ms"] = total_d;
  j["total_astar_ms"] = total_a;
  j["dstar_cells_changed_ms"] = changes_ms;
  j["ratio_vs_astar"] = total_d > 0 ? total_a / total_d : 0.0;
  j["expanded_ratio_vs_astar"] = expanded_d ? static_cast<double>(expanded_a) / expanded_d : 0.0;
  j["cost_mismatches"] = mismatches;
  j["bytes_per_cell"] = bytes;
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  bool large = true;
  int seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-large") large = false;
    else if (a == "--seed" && i + 1 < argc) seed = std::stoi(argv[++i]);
    else if (a == "--help" || a == "-h") {
      std::cout << "escort-bench-planner [--seed N] [--no-large]\n"
                   "D* Lite repair vs A* from scratch on a mission's per-tick cost changes (250x1000 and\n"
                   "1000x4000); the last line is a JSON object.\n";
      return 0;
    } else {
      std::cerr << "escort-bench-planner: unknown argument " << a << "\n";
      return 2;
    }
  }
  std::fprintf(stderr, "escort-bench-planner: 250x1000, 8 scouts, 15 intruders ...\n");
  const auto s = static_cast<std::uint64_t>(seed);
  auto j = runStream(250, 1000, s, 4000, UnknownPolicy::OPTIMISTIC, true);
  std::fprintf(stderr, "escort-bench-planner: 250x1000, pessimistic unknown cells ...\n");
  j["pessimistic"] = runStream(250, 1000, s, 4000, UnknownPolicy::PESSIMISTIC, true);
  if (large) {
    std::fprintf(stderr, "escort-bench-planner: 1000x4000 ...\n");
    j["large"] = runStream(1000, 4000, s, 12000, UnknownPolicy::OPTIMISTIC, true);
  }
  j["stream"] = "synthetic";
  std::cout << j.dump() << std::endl;
  const bool ok = j["cost_mismatches"] == 0 && j["pessimistic"]["cost_mismatches"] == 0 &&
                  (!large || j["large"]["cost_mismatches"] == 0);
  return ok ? 0 : 1;
}
