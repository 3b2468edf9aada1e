// The viewer's scene cost without a window (docs/viewer.md#performance). Run:
// build/bin/scout_viewer_bench [--benchmark_filter=…]
//   BM_DrawWorld/<world>/<truth>  draw_world with every overlay but the truth cells (0) or with
//                                 them (1) after 120 s of a random walk, on a canvas that only
//                                 counts calls: the scene's CPU cost per frame (rects/s counter)
//   BM_DrawTruth/<world>          the truth overlay alone
// Worlds: 0 example, 1 cluttered (configs/*.xml).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "io/config.h"
#include "viewer/scene.h"

namespace scout::viewer {
namespace {

/// Counts the calls, so the benchmark measures the scene, not a renderer.
class CountingCanvas final : public Canvas {
 public:
  std::size_t calls = 0;
  void fill_convex(std::span<const Vec2>, Rgba) override { ++calls; }
  void fill_rect(Vec2, Vec2, Rgba) override { ++calls; }
  void polyline(std::span<const Vec2>, Rgba, float, bool) override { ++calls; }
  void dot(Vec2, float, Rgba) override { ++calls; }
  void text(Vec2, std::string_view, Rgba) override { ++calls; }
  void label(Vec2, std::string_view, Rgba) override { ++calls; }
  void map_tile(std::size_t, const MapTile&, Rgba) override { ++calls; }
};

struct Run {
  std::shared_ptr<const ScenarioSpec> spec;
  std::shared_ptr<const Environment> env;
  std::unique_ptr<SimController> controller;
  std::unique_ptr<SceneCache> cache;
};

const Run& run(int world) {
  static Run runs[2];
  Run& r = runs[world];
  if (!r.controller) {
    const char* name = world == 0 ? "example" : "cluttered";
    const io::Config config =
        io::load_config(std::string(SCOUT_SOURCE_DIR) + "/configs/" + name + ".xml");
    r.spec = std::make_shared<const ScenarioSpec>(config.scenario);
    r.env = build_environment(r.spec->environment);
    r.controller = std::make_unique<SimController>(r.spec, r.env, 3);
    r.controller->set_paused(true);
    for (int k = 0; k < 120 * 60 && !r.controller->sim().finished(); ++k)
      r.controller->single_step();
    r.cache = std::make_unique<SceneCache>(*r.env);
  }
  return r;
}

void BM_DrawWorld(benchmark::State& state) {
  const Run& r = run(static_cast<int>(state.range(0)));
  OverlaySet on = OverlaySet::all();
  on.set(Overlay::truth, state.range(1) != 0);
  std::size_t calls = 0;
  for (auto _ : state) {
    CountingCanvas canvas;
    draw_world(*r.controller, on, *r.cache, canvas);
    calls += canvas.calls;
    benchmark::DoNotOptimize(canvas.calls);
  }
  state.counters["calls/frame"] =
      static_cast<double>(calls) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DrawWorld)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);

void BM_DrawTruth(benchmark::State& state) {
  const Run& r = run(static_cast<int>(state.range(0)));
  const TruthGrid& truth = r.controller->sim().truth();
  std::size_t calls = 0;
  for (auto _ : state) {
    CountingCanvas canvas;
    draw_truth(truth, canvas);
    calls += canvas.calls;
  }
  state.counters["cells/s"] = benchmark::Counter(
      static_cast<double>(truth.columns()) * truth.rows() * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.counters["rects/frame"] =
      static_cast<double>(calls) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DrawTruth)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace scout::viewer
BENCHMARK_MAIN();
