// escort-bench-planner: D* Lite repairs against A* from scratch, on the per-tick cost changes of
// real missions (MissionRunner): the default mission (250 x 1000, 8 scouts, 15 intruders), the same
// with pessimistic unknown cells, the same with the paper's danger model (planner.danger_model paper:
// the 8-bit distance transform of the intruders in view, which changes many cells a tick), and a
// 1000 x 4000 mission. At every tick, A* plans from scratch
// on the very CostGrid D* Lite has just repaired, from the same cell; both costs are compared.
// The last line of output is one JSON object.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "escort/core/mission.hpp"
#include "escort/core/planner.hpp"

using namespace escort;
using SteadyClock = std::chrono::steady_clock;

namespace {

nlohmann::ordered_json runMission(int width, int height, const std::string& unknown, std::uint64_t seed,
                                  const std::string& danger_model = "bounded") {
  Config c;
  c.set("planner.danger_model", danger_model);
  c.set("map.width", std::to_string(width));
  c.set("map.height", std::to_string(height));
  c.set("planner.unknown", unknown);
  c.set("mission.seed", std::to_string(seed));
  c.set("mission.max_ticks", std::to_string(4 * height));
  MissionRunner m(c);
  std::vector<double> repair_ms;
  double total_d = 0, total_a = 0, first_plan_ms = 0;
  std::size_t mismatches = 0, changed = 0, compared = 0, changed_ticks = 0;
  while (!m.finished()) {
    m.step();
    const auto& plan = m.lastPlan();
    const double d_ms = m.convoy().timing().planning_us / 1000.0;
    changed += m.changedCells();
    changed_ticks += m.changedCells() > 0;
    if (plan.status != PlanStatus::OK) continue;  // the convoy backs out of a margin: nothing to compare
    const auto t0 = SteadyClock::now();
    const auto a = aStar(m.convoy().belief().costs(), plan.path.front(), m.convoy().goal());
    const double a_ms = std::chrono::duration<double, std::milli>(SteadyClock::now() - t0).count();
    ++compared;
    if (a.cost != plan.cost) ++mismatches;
    if (m.tick() == 1) {
      first_plan_ms = d_ms;
      continue;
    }
    repair_ms.push_back(d_ms);
    total_d += d_ms;
    total_a += a_ms;
    if (m.tick() % 500 == 0)
      std::fprintf(stderr, "  %dx%d %s tick %ld: repair %.3f ms, A* %.3f ms\n", width, height, unknown.c_str(),
                   m.tick(), d_ms, a_ms);
  }
  std::sort(repair_ms.begin(), repair_ms.end());
  auto pct = [&](double p) {
    return repair_ms.empty()
               ? 0.0
               : repair_ms[std::min(repair_ms.size() - 1, static_cast<std::size_t>(p * repair_ms.size()))];
  };
  nlohmann::ordered_json j;
  j["map"] = std::to_string(width) + "x" + std::to_string(height);
  j["unknown"] = unknown;
  j["danger_model"] = danger_model;
  j["ticks"] = m.tick();
  j["outcome"] = toString(m.world().metrics().outcome);
  j["first_plan_ms"] = first_plan_ms;
  j["median_repair_ms"] = pct(0.5);
  j["p99_repair_ms"] = pct(0.99);
  j["total_dstar_ms"] = total_d;
  j["total_astar_ms"] = total_a;
  j["ratio_vs_astar"] = total_d > 0 ? total_a / total_d : 0.0;
  j["ticks_compared"] = compared;
  j["changed_cells_per_tick"] = m.tick() > 0 ? static_cast<double>(changed) / m.tick() : 0.0;
  j["ticks_with_changes"] = changed_ticks;
  j["cost_mismatches"] = mismatches;
  // The planner's state per cell: the belief layers, the cost grid and D* Lite (heap included).
  j["bytes_per_cell"] = m.convoy().plannerBytesPerCell();
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  bool large = true, pessimistic = true, paper = true;
  std::uint64_t seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-large")
      large = false;
    else if (a == "--no-pessimistic")
      pessimistic = false;
    else if (a == "--no-paper")
      paper = false;
    else if (a == "--seed" && i + 1 < argc)
      seed = std::stoull(argv[++i]);
    else if (a == "--help" || a == "-h") {
      std::cout << "escort-bench-planner [--seed N] [--no-large] [--no-pessimistic] [--no-paper]\n"
                   "D* Lite repair vs A* from scratch on real missions' per-tick cost changes; the last\n"
                   "line is a JSON object (top level: the default mission).\n";
      return 0;
    } else {
      std::cerr << "escort-bench-planner: unknown argument " << a << "\n";
      return 2;
    }
  }
  std::fprintf(stderr, "escort-bench-planner: default mission 250x1000, 8 scouts, 15 intruders ...\n");
  auto j = runMission(250, 1000, "optimistic", seed);
  bool ok = j["cost_mismatches"] == 0;
  if (pessimistic) {
    std::fprintf(stderr, "escort-bench-planner: the same, pessimistic unknown cells ...\n");
    j["pessimistic"] = runMission(250, 1000, "pessimistic", seed);
    ok = ok && j["pessimistic"]["cost_mismatches"] == 0;
  }
  if (paper) {
    std::fprintf(stderr, "escort-bench-planner: the same, the paper's danger model ...\n");
    j["paper"] = runMission(250, 1000, "optimistic", seed, "paper");
    ok = ok && j["paper"]["cost_mismatches"] == 0;
  }
  if (large) {
    std::fprintf(stderr, "escort-bench-planner: 1000x4000 mission ...\n");
    j["large"] = runMission(1000, 4000, "optimistic", seed);
    ok = ok && j["large"]["cost_mismatches"] == 0;
  }
  j["stream"] = "mission";
  std::cout << j.dump() << std::endl;
  return ok ? 0 : 1;
}
