// Grid model benchmarks (docs/overview.md#grid, #performance-targets). Run:
// build/bin/scout_grid_bench [--benchmark_filter=…]
//   BM_MapPoint/<k>           7,200 map_points at g = 0.5, variances uniform on [k/100, k/10]
//                             (counters cells/s: box cells evaluated per second; points/s)
//   BM_UpdatePointsReplay     the 120 smoothings of a synthetic run (60 points each, the points
//                             mapped since the previous one): time per run, updated points/s
//   BM_UpdatePointsRecompute  a smoothing of 60 points deep in a 7,200-point grid
//   BM_CollisionQuery/<0|1>   one collision(before, after) of a 2 × 1.5 robot stepping 1/30 unit
//   BM_GridRun                a synthetic 120 s run at 60 Hz: 7,200 map_points, a smoothing of
//                             the last 60 points every 60 steps, a collision query per step, from
//                             the default GridParams (2, 0.5, 0.5); time per run and its split
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/grid/grid.h"
#include "core/random/rng.h"
#include "core/robot/robot.h"

namespace scout {
namespace {

constexpr double kWorld = 50.0;
constexpr int kSteps = 7200;
constexpr int kRunLength = 60;  ///< Steps between beacon fixes, each smoothing the run before.

/// The cells of the box μ ± 3σ on one axis at cell size g.
double box_cells(double mean, double var, double g) {
  const double r = 3.0 * std::sqrt(var);
  return std::floor((mean + r) / g) - std::floor((mean - r) / g) + 1.0;
}

/// Where a ray from p at `angle` leaves [0, W]²: the walls of an empty square world.
Vec2 wall_hit(Vec2 p, double angle) {
  const Vec2 d = direction(angle);
  double t = 1e300;
  if (d.x > 0) t = std::min(t, (kWorld - p.x) / d.x);
  if (d.x < 0) t = std::min(t, -p.x / d.x);
  if (d.y > 0) t = std::min(t, (kWorld - p.y) / d.y);
  if (d.y < 0) t = std::min(t, -p.y / d.y);
  return p + t * d;
}

/// A synthetic run: a robot wandering in a 50 × 50 square, its beam turning 6° per step and
/// hitting the walls; the point variance grows by a constant per step from 0 at each fix to
/// 0.5 before the next (typical σ² 0.05–0.5). `smoothed` holds, per fix, the fused estimates of
/// the run's points (variance f·b/(f + b) of the forward and backward variances, the mean
/// nudged by up to 0.05).
struct SyntheticRun {
  std::vector<MappedPoint> points;
  std::vector<Pose> poses;
  std::vector<std::vector<PointUpdate>> smoothed;  ///< After step 60k − 1, for k = 1, 2, …
};

const SyntheticRun& synthetic_run() {
  static const SyntheticRun run = [] {
    SyntheticRun r;
    Rng rng(7, Stream::motion);
    Pose pose{{25, 25}, 0};
    const double step = 2.0 / 60, dv = 0.5 / kRunLength;
    for (int k = 0; k < kSteps; ++k) {
      pose.heading += rng.uniform(-0.05, 0.05);
      const Vec2 next = pose.position + step * direction(pose.heading);
      if (next.x < 3 || next.x > kWorld - 3 || next.y < 3 || next.y > kWorld - 3) {
        pose.heading += rng.uniform(1.5, 4.5);
      } else {
        pose.position = next;
      }
      const double var = dv * (k % kRunLength + 1);
      const double beam = degrees_to_radians(6.0 * k);
      r.points.push_back({wall_hit(pose.position, beam), var, var});
      r.poses.push_back(pose);
      if (k % kRunLength == kRunLength - 1) {
        std::vector<PointUpdate> ups;
        for (int m = k - kRunLength + 1; m <= k; ++m) {
          const auto id = static_cast<std::size_t>(m);
          const double f = r.points[id].var_x, b = dv * (k - m);
          const double fused = f * b / (f + b);
          ups.push_back(
              {id, r.points[id].mean + Vec2{rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)},
               fused, fused});
        }
        r.smoothed.push_back(std::move(ups));
      }
    }
    return r;
  }();
  return run;
}

void BM_MapPoint(benchmark::State& state) {
  const double var_max = static_cast<double>(state.range(0)) / 10.0;
  Rng rng(1, Stream::motion);
  std::vector<MappedPoint> pts;
  double cells = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    const MappedPoint p{{rng.uniform(0, kWorld), rng.uniform(0, kWorld)},
                        rng.uniform(var_max / 10, var_max),
                        rng.uniform(var_max / 10, var_max)};
    cells += box_cells(p.mean.x, p.var_x, 0.5) * box_cells(p.mean.y, p.var_y, 0.5);
    pts.push_back(p);
  }
  for (auto _ : state) {
    GridModel grid(0.5, 0.5, 1.0);
    for (const MappedPoint& p : pts) grid.map_point(p.mean, p.var_x, p.var_y);
    benchmark::DoNotOptimize(grid.accuracy());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["cells/s"] = benchmark::Counter(cells * n, benchmark::Counter::kIsRate);
  state.counters["points/s"] = benchmark::Counter(kSteps * n, benchmark::Counter::kIsRate);
  state.SetLabel("var " + std::to_string(var_max / 10).substr(0, 4) + "-" +
                 std::to_string(var_max).substr(0, 4) + ", 7200 points per iteration");
}
BENCHMARK(BM_MapPoint)->Arg(5)->Arg(50)->Unit(benchmark::kMillisecond);

/// The replay path: a whole synthetic run per iteration, timing only its 120 update_points calls
/// (each the 60 points mapped since the previous one). Time is per run; points/s counts updated
/// points.
void BM_UpdatePointsReplay(benchmark::State& state) {
  const SyntheticRun& run = synthetic_run();
  std::size_t points = 0;
  for (auto _ : state) {
    GridModel grid(0.5, 0.5, 1.0);
    double seconds = 0.0;
    for (int k = 0; k < kSteps; ++k) {
      const MappedPoint& p = run.points[static_cast<std::size_t>(k)];
      grid.map_point(p.mean, p.var_x, p.var_y);
      if (k % kRunLength == kRunLength - 1) {
        const auto& ups = run.smoothed[static_cast<std::size_t>(k / kRunLength)];
        const auto t0 = std::chrono::steady_clock::now();
        grid.update_points(ups);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        points += ups.size();
      }
    }
    state.SetIterationTime(seconds);
  }
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
  state.SetLabel("120 smoothings of 60 points per run, g = 0.5");
}
BENCHMARK(BM_UpdatePointsReplay)->UseManualTime()->Unit(benchmark::kMillisecond);

/// The recompute path: smoothing runs deep in the history of a 7,200-point grid (not the points
/// mapped since the previous update), alternating with their undo.
void BM_UpdatePointsRecompute(benchmark::State& state) {
  const SyntheticRun& run = synthetic_run();
  GridModel grid(0.5, 0.5, 1.0);
  for (const MappedPoint& p : run.points) grid.map_point(p.mean, p.var_x, p.var_y);
  // Alternate a smoothing run and its undo, walking through the runs, so the grid stays put.
  std::vector<std::vector<PointUpdate>> undo;
  for (const auto& ups : run.smoothed) {
    std::vector<PointUpdate> back;
    for (const PointUpdate& u : ups) {
      const MappedPoint& p = run.points[u.id];
      back.push_back({u.id, p.mean, p.var_x, p.var_y});
    }
    undo.push_back(std::move(back));
  }
  std::size_t k = 0, points = 0;
  for (auto _ : state) {
    const std::size_t r = (k / 2) % run.smoothed.size();
    const auto& ups = k % 2 == 0 ? run.smoothed[r] : undo[r];
    grid.update_points(ups);
    points += ups.size();
    ++k;
  }
  benchmark::DoNotOptimize(grid.accuracy());
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
  state.SetLabel("60 points per update, 7200 in the grid");
}
BENCHMARK(BM_UpdatePointsRecompute)->Unit(benchmark::kMicrosecond);

/// One collision query of a 2 × 1.5 robot stepping 1/30 unit forward, in the grid of the whole
/// synthetic run: /0 from the run's own poses (mostly open space, where the tile counts end the
/// query early), /1 from each pose moved along its heading to 1.6 units short of the wall it
/// faces (the step enters mapped cells).
void BM_CollisionQuery(benchmark::State& state) {
  const SyntheticRun& run = synthetic_run();
  GridModel grid(0.5, 0.5, 1.0);
  for (const MappedPoint& p : run.points) grid.map_point(p.mean, p.var_x, p.var_y);
  std::vector<std::array<std::array<Vec2, 4>, 2>> moves;
  for (const Pose& p : run.poses) {
    const Vec2 f = direction(p.heading);
    const Vec2 at = state.range(0) == 0 ? p.position : wall_hit(p.position, p.heading) - 1.6 * f;
    moves.push_back({footprint(at, f, 2.0, 1.5), footprint(at + (2.0 / 60) * f, f, 2.0, 1.5)});
  }
  std::size_t i = 0, positive = 0;
  double sum = 0.0;
  for (auto _ : state) {
    const auto& m = moves[i];
    const double c = grid.collision(m[0], m[1]);
    sum += c;
    positive += c > 0.0;
    if (++i == moves.size()) i = 0;
  }
  benchmark::DoNotOptimize(sum);
  state.counters["queries/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["positive"] =
      static_cast<double>(positive) / static_cast<double>(state.iterations());
  state.SetLabel(state.range(0) == 0 ? "run poses" : "facing a wall");
}
BENCHMARK(BM_CollisionQuery)->Arg(0)->Arg(1);

/// The grid's work in a whole run, from the default GridParams (2, 0.5, 0.5). Steps are taken in
/// blocks of 60: the block's map_points, then its collision queries (so a query sees the grid
/// after its block's points rather than interleaved, the same work), then the smoothing; the
/// counters split the time per run (ms) between the three.
void BM_GridRun(benchmark::State& state) {
  const SyntheticRun& run = synthetic_run();
  using Clock = std::chrono::steady_clock;
  double map_s = 0.0, query_s = 0.0, update_s = 0.0;
  for (auto _ : state) {
    GridModel grid(2.0, 0.5, 0.5);
    double sum = 0.0;
    for (int block = 0; block < kSteps / kRunLength; ++block) {
      const auto t0 = Clock::now();
      for (int k = block * kRunLength; k < (block + 1) * kRunLength; ++k) {
        const MappedPoint& p = run.points[static_cast<std::size_t>(k)];
        grid.map_point(p.mean, p.var_x, p.var_y);
      }
      const auto t1 = Clock::now();
      for (int k = block * kRunLength; k < (block + 1) * kRunLength; ++k) {
        const Pose& pose = run.poses[static_cast<std::size_t>(k)];
        const Vec2 f = direction(pose.heading);
        sum += grid.collision(footprint(pose.position, f, 2.0, 1.5),
                              footprint(pose.position + (2.0 / 60) * f, f, 2.0, 1.5));
      }
      const auto t2 = Clock::now();
      grid.update_points(run.smoothed[static_cast<std::size_t>(block)]);
      const auto t3 = Clock::now();
      map_s += std::chrono::duration<double>(t1 - t0).count();
      query_s += std::chrono::duration<double>(t2 - t1).count();
      update_s += std::chrono::duration<double>(t3 - t2).count();
    }
    benchmark::DoNotOptimize(sum);
    state.counters["cell_size"] = grid.cell_size();
    state.counters["completeness"] = grid.completeness();
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["map_ms"] = 1e3 * map_s / runs;
  state.counters["query_ms"] = 1e3 * query_s / runs;
  state.counters["update_ms"] = 1e3 * update_s / runs;
  state.counters["x_realtime"] = benchmark::Counter(120.0 * runs, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GridRun)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace scout

BENCHMARK_MAIN();
