// Kernel and whole-run benchmarks. Run: build/bin/scout_bench [--benchmark_filter=…]
//   BM_RayCast/<world>   rays per second per core (counter rays/s) from free points in a world
//   BM_Collision/<world> footprint collision checks per second
//   BM_Run/<world>/<strategy>  a whole 120 s headless run (counter x_realtime); strategies in
//                        registry order: wall-following, random-avoidance, direct-quadrants,
//                        implied-quadrants, random-walk
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "core/behaviour/behaviour.h"
#include "core/random/rng.h"
#include "core/sim/simulation.h"
#include "io/config.h"

namespace scout {
namespace {

struct World {
  std::string name;
  std::shared_ptr<const ScenarioSpec> spec;
  std::shared_ptr<const Environment> env;
};

/// A 200×200 world of 300 random star-shaped polygons with 5–12 vertices (≈ 2,500 edges).
ScenarioSpec large_world() {
  ScenarioSpec s;
  s.environment.name = "large";
  s.environment.width = 200;
  s.environment.height = 200;
  Rng rng(2000, Stream::motion);
  for (int k = 0; k < 300; ++k) {
    const Vec2 c{rng.uniform(5, 195), rng.uniform(5, 195)};
    const int n = 5 + static_cast<int>(rng.next_u32() % 8);
    const double r0 = rng.uniform(0.5, 3.0);
    ObstacleSpec o;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * (i + rng.uniform(0.1, 0.9)) / n;
      o.vertices.push_back(c + (r0 * rng.uniform(0.3, 1.0)) * direction(a));
    }
    s.environment.obstacles.push_back(o);
  }
  s.start = {{1.5, 1.5}, 0};
  return s;
}

const std::vector<World>& worlds() {
  static const std::vector<World> all = [] {
    std::vector<World> w;
    for (const char* name : {"example", "referenced", "cluttered"}) {
      const io::Config c =
          io::load_config(std::string(SCOUT_SOURCE_DIR) + "/configs/" + name + ".xml");
      auto spec = std::make_shared<const ScenarioSpec>(c.scenario);
      w.push_back({name, spec, build_environment(spec->environment)});
    }
    auto spec = std::make_shared<const ScenarioSpec>(large_world());
    w.push_back({"large", spec, build_environment(spec->environment)});
    return w;
  }();
  return all;
}

/// Points in free space (outside every obstacle), where a robot's centre can be.
std::vector<Vec2> free_points(const Environment& env, std::size_t n, Rng& rng) {
  std::vector<Vec2> pts;
  while (pts.size() < n) {
    const Vec2 p{rng.uniform(0, env.width()), rng.uniform(0, env.height())};
    bool free = true;
    for (const Polygon& o : env.obstacles()) free = free && !strictly_inside(o.vertices, p);
    if (free) pts.push_back(p);
  }
  return pts;
}

void BM_RayCast(benchmark::State& state) {
  const World& w = worlds()[static_cast<std::size_t>(state.range(0))];
  state.SetLabel(w.name + ", " + std::to_string(w.env->edges().stored_edges()) + " stored edges");
  Rng rng(1, Stream::motion);
  const std::vector<Vec2> origins = free_points(*w.env, 4096, rng);
  std::vector<Vec2> dirs(4096);
  for (Vec2& d : dirs) d = direction(rng.uniform(0, 2 * kPi));
  std::size_t i = 0;
  double sum = 0;
  for (auto _ : state) {
    const auto hit = w.env->cast(origins[i & 4095], dirs[(i * 7) & 4095]);
    sum += hit ? hit->distance : 0.0;
    ++i;
  }
  benchmark::DoNotOptimize(sum);
  state.counters["rays/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RayCast)->DenseRange(0, 3)->Unit(benchmark::kNanosecond);

/// The detector's own workload: the rotating beam from the poses of a recorded 120 s
/// random-walk run (consecutive rays share an origin neighbourhood and advance 6° per step).
void BM_BeamSweep(benchmark::State& state) {
  const World& w = worlds()[static_cast<std::size_t>(state.range(0))];
  state.SetLabel(w.name);
  auto spec = std::make_shared<ScenarioSpec>(*w.spec);
  spec->runtime = 120;
  spec->strategy = "random-walk";
  Simulation sim(spec, w.env, 7);
  std::vector<std::pair<Vec2, Vec2>> rays;
  while (!sim.finished()) {
    const StepRecord& r = sim.step();
    rays.emplace_back(r.pose.position, direction(r.lidar.angle));
  }
  std::size_t i = 0;
  double sum = 0;
  for (auto _ : state) {
    const auto& [o, d] = rays[i];
    const auto hit = w.env->cast(o, d);
    sum += hit ? hit->distance : 0.0;
    if (++i == rays.size()) i = 0;
  }
  benchmark::DoNotOptimize(sum);
  state.counters["rays/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BeamSweep)->DenseRange(0, 3)->Unit(benchmark::kNanosecond);

void BM_Collision(benchmark::State& state) {
  const World& w = worlds()[static_cast<std::size_t>(state.range(0))];
  state.SetLabel(w.name);
  Rng rng(2, Stream::motion);
  const std::vector<Vec2> origins = free_points(*w.env, 4096, rng);
  std::vector<std::array<Vec2, 4>> prints;
  for (Vec2 p : origins) prints.push_back(footprint({p, rng.uniform(0, 2 * kPi)}, 2.0, 1.5));
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += w.env->collides(prints[i++ & 4095]);
  benchmark::DoNotOptimize(hits);
  state.counters["checks/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Collision)->DenseRange(0, 3);

void BM_Run(benchmark::State& state) {
  const World& w = worlds()[static_cast<std::size_t>(state.range(0))];
  const StrategyInfo& strategy = strategies()[static_cast<std::size_t>(state.range(1))];
  auto spec = std::make_shared<ScenarioSpec>(*w.spec);
  spec->runtime = 120;
  spec->stuck_time = 1e9;  // whole runs: a run's cost, not how soon it gets stuck
  spec->strategy = strategy.name;
  spec->strategy_params = default_params(strategy);
  state.SetLabel(w.name + ", 120 s " + strategy.name);
  std::uint64_t seed = 1;
  double simulated = 0;
  // The ground truth's grid built once, as a batch does (docs/truth.md, "Cost").
  const auto truth = build_truth(*spec, *w.env);
  for (auto _ : state) {
    Simulation sim(spec, w.env, seed++, truth);
    while (!sim.finished()) sim.step();
    simulated += sim.metrics().sim_time;
    benchmark::DoNotOptimize(sim.metrics().path_length);
  }
  state.counters["x_realtime"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Run)
    ->ArgsProduct({benchmark::CreateDenseRange(0, 3, 1), benchmark::CreateDenseRange(0, 4, 1)})
    ->Unit(benchmark::kMillisecond);

/// One strategy decision on the map of a 60 s run of the same strategy in the cluttered world:
/// the strategy's own cost per step (its sensing, collision queries and bookkeeping).
void BM_Decide(benchmark::State& state) {
  const World& w = worlds()[2];
  const StrategyInfo& strategy = strategies()[static_cast<std::size_t>(state.range(0))];
  auto spec = std::make_shared<ScenarioSpec>(*w.spec);
  spec->runtime = 60;
  spec->stuck_time = 1e9;
  spec->strategy = strategy.name;
  spec->strategy_params = default_params(strategy);
  Simulation sim(spec, w.env, 3);
  while (!sim.finished()) sim.step();
  auto decider = strategy.make(spec->strategy_params);
  Rng rng(1, Stream::strategy);
  std::uint64_t step = 0;
  for (auto _ : state) {
    const StrategyView view{spec->robot, sim.dt(), step++, false, sim.behaviour(), 0.0};
    benchmark::DoNotOptimize(decider->decide(view, rng));
  }
  state.SetLabel(strategy.name);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_Decide)->DenseRange(0, 4);

/// The behaviour alone (localisation, fixes and smoothing, grid mapping): a recorded 120 s
/// random-walk run's per-step inputs replayed into a fresh Behaviour. Compared with BM_Run it
/// shows the grid's share of a run.
void BM_BehaviourReplay(benchmark::State& state) {
  const World& w = worlds()[static_cast<std::size_t>(state.range(0))];
  auto spec = std::make_shared<ScenarioSpec>(*w.spec);
  spec->runtime = 120;
  spec->strategy = "random-walk";
  Simulation sim(spec, w.env, 1);
  struct Input {
    StepRecord record;
    double phase;
  };
  std::vector<Input> inputs;
  double phase = 0;
  while (!sim.finished()) {
    const StepRecord& r = sim.step();
    phase = wrap_two_pi(phase + spec->detector.lidar_rate * sim.dt());
    inputs.push_back({r, phase});
  }
  std::uint64_t fixes = 0;
  for (auto _ : state) {
    Behaviour b(spec->robot, spec->start, spec->grid);
    for (const Input& in : inputs) {
      b.update(in.record.step, in.record.command, in.record.motion, in.record.lidar, in.phase,
               in.record.pose);
    }
    fixes += b.current().fix;
    benchmark::DoNotOptimize(b.grid().completeness());
  }
  benchmark::DoNotOptimize(fixes);
  state.SetLabel(w.name + ", " + std::to_string(sim.metrics().fixes) + " fixes");
}
BENCHMARK(BM_BehaviourReplay)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace scout

BENCHMARK_MAIN();
