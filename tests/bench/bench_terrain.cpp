// escort-bench-terrain: map generation and the exact intruder distance transform.
#include <benchmark/benchmark.h>

#include <random>

#include "escort/core/intruder_layer.hpp"
#include "escort/core/map_generator.hpp"
#include "escort/core/visibility.hpp"

namespace {

void BM_GenerateMap(benchmark::State& state) {
  escort::MapGeneratorParams p;
  p.width = static_cast<int>(state.range(0));
  p.height = static_cast<int>(state.range(1));
  std::uint64_t seed = 1;
  for (auto _ : state) {
    p.seed = seed++;
    auto m = escort::generateMap(p);
    benchmark::DoNotOptimize(m.cells.data());
  }
  state.counters["cells"] = static_cast<double>(p.width) * p.height;
  state.counters["ns_per_cell"] =
      benchmark::Counter(static_cast<double>(p.width) * p.height,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_GenerateMap)->Args({250, 1000})->Args({4000, 4000})->Unit(benchmark::kMillisecond);

void BM_IntruderDistanceTransform(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  std::mt19937 rng(3);
  std::vector<escort::Cell> pts;
  for (int i = 0; i < 15; ++i) pts.push_back({static_cast<int>(rng() % w), static_cast<int>(rng() % h)});
  for (auto _ : state) {
    auto d = escort::intruderDistance(w, h, pts);
    benchmark::DoNotOptimize(d.data());
  }
}
BENCHMARK(BM_IntruderDistanceTransform)->Args({250, 1000})->Args({4000, 4000})->Unit(benchmark::kMillisecond);

void BM_ScoutFootprint(benchmark::State& state) {
  const auto m = escort::generateMap({});
  escort::FootprintSensor sensor(m.width(), m.height());
  int y = 40;
  for (auto _ : state) {
    const auto& seen = sensor.sense(m.cells, {125, y}, static_cast<double>(state.range(0)));
    benchmark::DoNotOptimize(seen.data());
    y = y >= 950 ? 40 : y + 1;
  }
}
BENCHMARK(BM_ScoutFootprint)->Arg(15)->Arg(30)->Arg(90)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
