// Frontier exploration's decision (docs/strategies.md, "Frontier exploration"): one plan, i.e.
// frontier detection, clustering, inflation and the shortest-path search, on a map of 600 × 600
// cells of 0.05 units (a 30 × 30 world). Run: build/bin/scout_frontier_bench
//   BM_FrontierPlan/0   the map all seen but a 1-cell-wide unknown strip at its far edge, rooms of
//                       5 × 5 units with doorways: 360,000 cells, every pass over them at full
//                       size (the search itself stops early: a doorway in the outer wall at
//                       x = 0 borders the unknown next to the robot)
//   BM_FrontierPlan/1   the same map seen only within 8 units of the robot (a stored rectangle
//                       of about 256 × 256 cells): the usual case
//   BM_FrontierDecision/N   a decision as in a run: one explorer kept from plan to plan, each
//                       plan after one 180-beam 360° scan (range 8, walls found by marching)
//                       from a robot walking east along y = 2.5 through the doorways, 0.1 units
//                       a plan (240 plans, 24 units); the scans' insertion is not timed. /0 on
//                       the map of BM_FrontierPlan/0, /1 on that of /1 (which grows as the robot
//                       sees more)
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

/// The explorer's tunables for the office robot's 0.3 × 0.3.
FrontierParams office_params() {
  FrontierParams params;
  params.inflation = 0.5 * std::hypot(0.3, 0.3);
  params.reached = 0.15;
  return params;
}

/// The counter cells/s: the map's stored cells over each plan's time.
void count_cells(benchmark::State& state, const OccupancyGrid& map) {
  state.counters["cells/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(map.columns() * map.rows()),
      benchmark::Counter::kIsRate);
}

void BM_FrontierPlan(benchmark::State& state) {
  const Vec2 robot{2.5, 2.5};
  const OccupancyGrid map = synthetic_map(state.range(0) == 1, robot);
  const FrontierParams params = office_params();
  double t = 0.0;
  for (auto _ : state) {
    FrontierExplorer explorer(params);
    explorer.plan(map, robot, t);
    benchmark::DoNotOptimize(explorer.goal());
    t += 1.0;
  }
  count_cells(state, map);
}
BENCHMARK(BM_FrontierPlan)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// One 180-beam 360° scan of range 8 from `o`: a hit at the first wall point (marched in steps
/// of half a cell), else a miss to the range (or to the map's last column, left unknown).
void scan(OccupancyGrid& map, Vec2 o, double phase) {
  constexpr int kBeams = 180;
  constexpr double kRange = 8.0;
  for (int b = 0; b < kBeams; ++b) {
    const double a = phase + 2.0 * 3.14159265358979323846 * b / kBeams;
    const Vec2 dir{std::cos(a), std::sin(a)};
    double r = 0.0;
    const auto inside = [&](double d) { return o.x + d * dir.x < kSide - 2 * kCell; };
    while (r < kRange && inside(r) && !wall(o + r * dir)) r += 0.5 * kCell;
    if (r < kRange && inside(r)) {
      map.insert_hit(o, o + r * dir);
    } else {
      map.insert_miss(o, o + r * dir);
    }
  }
}

constexpr int kDecisions = 240;

void BM_FrontierDecision(benchmark::State& state) {
  Vec2 robot{2.5, 2.5};
  OccupancyGrid map = synthetic_map(state.range(0) == 1, robot);
  FrontierExplorer explorer(office_params());
  explorer.plan(map, robot, 0.0);  // the first plan builds the layers
  double t = 0.0;
  int k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    robot.x = 2.5 + 0.1 * (k % kDecisions);
    scan(map, robot, 0.01 * k);
    ++k;
    state.ResumeTiming();
    explorer.plan(map, robot, t);
    benchmark::DoNotOptimize(explorer.goal());
    t += 1.0;
  }
  count_cells(state, map);
}
BENCHMARK(BM_FrontierDecision)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(kDecisions)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace scout

BENCHMARK_MAIN();
