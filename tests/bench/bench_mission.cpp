// escort-bench-mission: a default mission (250 x 1000, 8 scouts, 15 intruders) in one process.
// Target: median <= 0.25 s on one core, peak memory <= 200 MB. The last line is one JSON object.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "escort/core/mission.hpp"

int main(int argc, char** argv) {
  int runs = 5;
  std::vector<std::string> sets;  // e.g. planner.danger_model=paper
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc)
      runs = std::max(1, std::stoi(argv[++i]));
    else if (a == "--set" && i + 1 < argc)
      sets.push_back(argv[++i]);
    else if (a == "--help" || a == "-h") {
      std::cout << "escort-bench-mission [--runs N] [--set key=value]...: N default missions (seeds 1..N) in one\n"
                   "process, with the keys set;\n"
                   "prints the median wall time, peak RSS and a per-tick breakdown as JSON.\n";
      return 0;
    } else {
      std::cerr << "escort-bench-mission: unknown argument " << a << "\n";
      return 2;
    }
  }
  std::vector<double> wall;
  escort::TickBreakdown sum;
  long ticks = 0;
  int reached = 0;
  for (int r = 1; r <= runs; ++r) {
    escort::Config c;
    for (const auto& kv : sets) c.set(kv);
    c.set("mission.seed", std::to_string(r));
    const auto t0 = std::chrono::steady_clock::now();
    escort::MissionRunner m(c);
    const auto& met = m.run();
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    const auto& b = m.breakdown();
    sum.scouts_s += b.scouts_s, sum.sensing_s += b.sensing_s, sum.fusion_s += b.fusion_s;
    sum.danger_s += b.danger_s, sum.planning_s += b.planning_s, sum.world_s += b.world_s;
    ticks += met.ticks;
    reached += met.outcome == escort::Outcome::GOAL_REACHED;
    std::fprintf(stderr, "  seed %d: %s in %ld ticks, %.3f s\n", r, escort::toString(met.outcome), met.ticks,
                 wall.back());
  }
  std::sort(wall.begin(), wall.end());
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double per_tick_us = 1e6 / static_cast<double>(ticks);
  nlohmann::ordered_json j;
  j["runs"] = runs;
  j["goal_reached"] = reached;
  j["median_mission_s"] = wall[wall.size() / 2];
  j["peak_rss_mb"] = ru.ru_maxrss / 1024.0;
  j["ticks"] = ticks / runs;
  j["per_tick_us"] = {{"scouts", sum.scouts_s * per_tick_us},     {"convoy_sensing", sum.sensing_s * per_tick_us},
                      {"fusion", sum.fusion_s * per_tick_us},     {"distance_transform", sum.danger_s * per_tick_us},
                      {"planning", sum.planning_s * per_tick_us}, {"world", sum.world_s * per_tick_us}};
  std::cout << j.dump() << std::endl;
  return 0;
}
