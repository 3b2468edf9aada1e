// Frontier exploration's decision (docs/strategies.md, "Frontier exploration"): one plan, i.e.
// frontier detection, clustering, inflation and the shortest-path search, on a map of 600 × 600
// cells of 0.05 units (a 30 × 30 world). Run: build/bin/scout_frontier_bench
//   BM_FrontierPlan/0   the map all seen but a 1-cell-wide unknown strip at its far edge, rooms of
//                       5 × 5 units with doorways: 360,000 cells, every pass over them at full
//                       size (the search itself stops early: a doorway in the outer wall at
//                       x = 0 borders the unknown next to the robot)
//   BM_FrontierPlan/1   the same map seen only within 8 units of the robot (a stored rectangle
//                       of about 256 × 256 cells): the usual case
// Counters: cells/s (map cells per second of planning).
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/occupancy/occupancy.h"
#include "core/strategy/frontier.h"

namespace scout {
namespace {

constexpr int kCells = 600;
constexpr double kCell = 0.05;
constexpr double kSide = kCells * kCell;

/// Whether the point is on a wall of the 5 × 5 rooms (walls 0.1 thick, a 1.5-unit doorway in the
/// middle of each wall).
bool wall(Vec2 p) {
  const auto on = [](double v) { return std::fmod(v, 5.0) < 0.1; };
  const auto door = [](double v) {
    const double m = std::fmod(v, 5.0);
    return m > 1.75 && m < 3.25;
  };
  return (on(p.x) && !door(p.y)) || (on(p.y) && !door(p.x));
}

OccupancyGrid synthetic_map(bool near_only, Vec2 robot) {
  OccupancyParams params;
  params.cell = kCell;
  params.limit_min = {0, 0};
  params.limit_max = {kSide, kSide};
  OccupancyGrid map(params);
  for (int j = 0; j < kCells; ++j) {
    for (int i = 0; i < kCells - 1; ++i) {  // the last column stays unknown: the frontier
      const Vec2 c{(i + 0.5) * kCell, (j + 0.5) * kCell};
      if (near_only && length(c - robot) > 8.0) continue;
      if (wall(c)) {
        map.insert_hit(c, c);
      } else {
        map.insert_miss(c, c);
      }
    }
  }
  return map;
}

void BM_FrontierPlan(benchmark::State& state) {
  const Vec2 robot{2.5, 2.5};
  const OccupancyGrid map = synthetic_map(state.range(0) == 1, robot);
  FrontierParams params;
  params.inflation = 0.5 * std::hypot(0.3, 0.3);  // the office robot's 0.3 × 0.3
  params.reached = 0.15;
  double t = 0.0;
  for (auto _ : state) {
    FrontierExplorer explorer(params);
    explorer.plan(map, robot, t);
    benchmark::DoNotOptimize(explorer.goal());
    t += 1.0;
  }
  state.counters["cells/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(map.columns() * map.rows()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FrontierPlan)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace scout

BENCHMARK_MAIN();
