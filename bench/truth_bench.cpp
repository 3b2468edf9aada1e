// Ground-truth benchmarks (docs/truth.md). Run: build/bin/scout_truth_bench [--benchmark_filter=…]
//   BM_TruthObserve/<world>  observe() of random beams (free origin to its hit) at c = 0.1
//                            (counters cells/s: cells the walk visits per second; beams/s)
//   BM_TruthSweep/<world>    the rotating beam of a recorded 120 s random-walk run, one beam per
//                            iteration, from the true position to its hit: the per-step cost
//   BM_TruthRun/<world>      a whole run's truth: build the grid (free cells, flood fill), then
//                            per step observe the beam and record the coverage series; compare
//                            the time per run with BM_Run/<world> of scout_bench
//   BM_TruthBuild/<world>    building the grid alone
//   BM_TruthCopy/<world>     copying a built grid (a batch's alternative to building per run)
// Worlds: 0 example, 1 referenced, 2 cluttered (configs/*.xml).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/random/rng.h"
#include "core/sim/simulation.h"
#include "core/truth/coverage_series.h"
#include "core/truth/truth_grid.h"
#include "io/config.h"

namespace scout {
namespace {

constexpr double kCell = 0.1;

struct World {
  std::string name;
  std::shared_ptr<const ScenarioSpec> spec;
  std::shared_ptr<const Environment> env;
  std::vector<std::pair<Vec2, Vec2>> sweep;  ///< The recorded run's beams: origin, end.
};

const std::vector<World>& worlds() {
  static const std::vector<World> all = [] {
    std::vector<World> w;
    for (const char* name : {"example", "referenced", "cluttered"}) {
      const io::Config c =
          io::load_config(std::string(SCOUT_SOURCE_DIR) + "/configs/" + name + ".xml");
      auto spec = std::make_shared<ScenarioSpec>(c.scenario);
      spec->runtime = 120;
      spec->stuck_time = 1e9;
      spec->strategy = "random-walk";
      auto env = build_environment(spec->environment);
      World world{name, spec, env, {}};
      Simulation sim(spec, env, 7);
      while (!sim.finished()) {
        const StepRecord& r = sim.step();
        const Vec2 o = r.pose.position;
        const Vec2 d = direction(r.lidar.angle);
        const auto hit = env->cast(o, d, spec->detector.max_range);
        world.sweep.emplace_back(o, o + (hit ? hit->distance : spec->detector.max_range) * d);
      }
      w.push_back(std::move(world));
    }
    return w;
  }();
  return all;
}

TruthGrid make_grid(const World& w) {
  return TruthGrid(*w.env, {0, 0}, w.env->width(), w.env->height(), kCell, w.spec->start.position);
}

std::size_t cells_walked(const TruthGrid& g, Vec2 a, Vec2 b) {
  std::size_t n = 0;
  for_each_interior_cell(g.lattice(), a, b, [&](int, int) { ++n; });
  return n;
}

std::size_t runs_walked(const TruthGrid& g, Vec2 a, Vec2 b) {
  std::size_t n = 0;
  const auto count = [&](int, int, int) { ++n; };
  for_each_interior_run(g.lattice(), a, b, count, count);
  return n;
}

void BM_TruthObserve(benchmark::State& state) {
  const World& w = worlds()[static_cast<std::size_t>(state.range(0))];
  TruthGrid grid = make_grid(w);
  Rng rng(1, Stream::motion);
  std::vector<std::pair<Vec2, Vec2>> beams;
  std::size_t cells = 0;
  while (beams.size() < 4096) {
    const Vec2 p{rng.uniform(0, w.env->width()), rng.uniform(0, w.env->height())};
    bool free = true;
    for (const Polygon& o : w.env->obstacles()) free = free && !strictly_inside(o.vertices, p);
    if (!free) continue;
    const Vec2 d = direction(rng.uniform(0, 2 * kPi));
    const auto hit = w.env->cast(p, d);
    beams.emplace_back(p, p + (hit ? hit->distance : 0.0) * d);
    cells += cells_walked(grid, beams.back().first, beams.back().second);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = beams[i++ & 4095];
    benchmark::DoNotOptimize(grid.observe(a, b));
  }
  const double per_beam = static_cast<double>(cells) / 4096.0;
  state.SetLabel(w.name + ", " + std::to_string(static_cast<int>(per_beam)) + " cells/beam");
  state.counters["cells/s"] = benchmark::Counter(per_beam * static_cast<double>(state.iterations()),
                                                 benchmark::Counter::kIsRate);
  state.counters["beams/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TruthObserve)->DenseRange(0, 2)->Unit(benchmark::kNanosecond);

void BM_TruthSweep(benchmark::State& state) {
  const World& w = worlds()[static_cast<std::size_t>(state.range(0))];
  TruthGrid grid = make_grid(w);
  std::size_t cells = 0, runs = 0;
  for (const auto& [a, b] : w.sweep) {
    cells += cells_walked(grid, a, b);
    runs += runs_walked(grid, a, b);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = w.sweep[i];
    benchmark::DoNotOptimize(grid.observe(a, b));
    if (++i == w.sweep.size()) i = 0;
  }
  const double per_beam = static_cast<double>(cells) / static_cast<double>(w.sweep.size());
  const double runs_per_beam = static_cast<double>(runs) / static_cast<double>(w.sweep.size());
  state.SetLabel(w.name + ", " + std::to_string(static_cast<int>(per_beam)) + " cells, " +
                 std::to_string(static_cast<int>(runs_per_beam)) + " runs per beam");
  state.counters["cells/s"] = benchmark::Counter(per_beam * static_cast<double>(state.iterations()),
                                                 benchmark::Counter::kIsRate);
  state.counters["beams/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TruthSweep)->DenseRange(0, 2)->Unit(benchmark::kNanosecond);

void BM_TruthRun(benchmark::State& state) {
  const World& w = worlds()[static_cast<std::size_t>(state.range(0))];
  const double dt = w.spec->runtime / static_cast<double>(w.sweep.size());
  double coverage = 0;
  for (auto _ : state) {
    TruthGrid grid = make_grid(w);
    CoverageSeries series;
    std::size_t step = 0;
    for (const auto& [a, b] : w.sweep) {
      grid.observe(a, b);
      series.record(static_cast<double>(++step) * dt, grid.observed_count(),
                    grid.reachable_count());
    }
    coverage = series.final_coverage();
    benchmark::DoNotOptimize(series);
  }
  state.SetLabel(w.name + ", final coverage " + std::to_string(coverage));
  state.counters["steps/s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * w.sweep.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TruthRun)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_TruthBuild(benchmark::State& state) {
  const World& w = worlds()[static_cast<std::size_t>(state.range(0))];
  std::size_t cells = 0;
  for (auto _ : state) {
    const TruthGrid grid = make_grid(w);
    cells = static_cast<std::size_t>(grid.columns()) * static_cast<std::size_t>(grid.rows());
    benchmark::DoNotOptimize(grid.reachable_count());
  }
  state.SetLabel(w.name + ", " + std::to_string(cells) + " cells");
  state.counters["cells/s"] = benchmark::Counter(static_cast<double>(cells * state.iterations()),
                                                 benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TruthBuild)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_TruthCopy(benchmark::State& state) {
  const World& w = worlds()[static_cast<std::size_t>(state.range(0))];
  const TruthGrid built = make_grid(w);
  for (auto _ : state) {
    TruthGrid copy = built;
    benchmark::DoNotOptimize(copy.observe(w.sweep[0].first, w.sweep[0].second));
    benchmark::ClobberMemory();
  }
  state.SetLabel(w.name + ", a prebuilt grid copied for a run");
}
BENCHMARK(BM_TruthCopy)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace scout

BENCHMARK_MAIN();
