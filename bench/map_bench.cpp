// Map-world benchmarks (docs/config.md, "Map environments"). Run: build/bin/scout_map_bench
//   BM_MapLoadIndex   load a 600 × 600-pixel map_server map (PGM + YAML) and build its
//                     environment (outline, edge grid, collider): ms per map
//   BM_MapIndex       the environment build alone
//   BM_MapRayCast/0   the map's traced outline in an EdgeGrid (the design not chosen): rays/s
//   BM_MapRayCast/1   Environment::cast: walls, polygons, and a walk over the bitmap's pixels
//                     column by column (PixelCaster, the design chosen): rays/s
//   BM_MapRayCast/2   pixel_ray alone, the pixel walk PixelCaster returns the numbers of: rays/s
//   BM_MapCollision   footprint checks/s
//   BM_MapRun         a 120 s random-walk run with two beacons: x_realtime
//   BM_ScanCast/W/F   180-beam 360° scans (maxRange 3.5) from random free origins in world W
//                     (0: the 600 × 600 map, 1: configs/cluttered.xml, 2: configs/example.xml),
//                     F = 0: N single Environment::cast calls, F = 1: Environment::cast_fan,
//                     both with the directions' sin/cos; F = 2: cast_fan of directions computed
//                     beforehand (16 headings), F = 3: the directions alone
//   BM_PixelFan/F     the map's pixels alone for those scans: F = 0 PixelCaster per ray, F = 1
//                     PixelFan (the fan over the map's boundary, not used by cast_fan)
//   BM_LidarRun       the 120 s run with a 180-beam 360° 10 Hz lidar (maxRange 3.5), the
//                     occupancy map on and every range mapped in the thesis grid: x_realtime
//   BM_LidarPart/K    that run's work replayed apart: 0 casting (the lidar's sense), 1 the
//                     occupancy map's inserts, 2 the thesis grid's map_point of every range,
//                     3 the same through map_points, one call a scan (what the run does);
//                     x_realtime of that part alone (the rest is the run minus 0, 1 and 3)
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/occupancy/occupancy.h"
#include "core/random/rng.h"
#include "core/sensor/lidar.h"
#include "core/sim/simulation.h"
#include "io/config.h"
#include "io/map_yaml.h"

namespace scout {
namespace {

namespace fs = std::filesystem;

constexpr int kSide = 600;
constexpr double kResolution = 0.05;

/// A 600 × 600 floor at 0.05 m (30 m square, origin (−15, −15)): outer walls, a 6 m grid of
/// room walls with doorways, and small random clutter until the outline has about 16,000 edges.
ObstacleBitmap generated_map() {
  ObstacleBitmap m;
  m.columns = m.rows = kSide;
  m.resolution = kResolution;
  m.origin = {-15, -15};
  m.obstacle.assign(static_cast<std::size_t>(kSide) * kSide, 0);
  const auto set = [&](int i, int b) {
    if (i >= 0 && b >= 0 && i < kSide && b < kSide) {
      m.obstacle[static_cast<std::size_t>(b) * kSide + static_cast<std::size_t>(i)] = 1;
    }
  };
  for (int k = 0; k < kSide; ++k) {
    for (int t = 0; t < 4; ++t) {
      set(k, t), set(k, kSide - 1 - t), set(t, k), set(kSide - 1 - t, k);
    }
  }
  for (int wall = 120; wall < kSide; wall += 120) {
    for (int k = 0; k < kSide; ++k) {
      if (k % 120 > 50 && k % 120 < 70) continue;  // doorways
      for (int t = 0; t < 4; ++t) set(wall + t, k), set(k, wall + t);
    }
  }
  Rng rng(600, Stream::motion);
  while (pixel_outline(m).size() < 16000) {
    for (int n = 0; n < 100; ++n) {
      const int i = static_cast<int>(rng.next_u32() % kSide),
                b = static_cast<int>(rng.next_u32() % kSide);
      const int w = 1 + static_cast<int>(rng.next_u32() % 5),
                h = 1 + static_cast<int>(rng.next_u32() % 5);
      for (int y = b; y < b + h; ++y) {
        for (int x = i; x < i + w; ++x) set(x, y);
      }
    }
  }
  return m;
}

/// The generated map written as map_server files in a temporary folder; the YAML's path.
const std::string& map_yaml() {
  static const std::string path = [] {
    const ObstacleBitmap m = generated_map();
    const fs::path dir =
        fs::temp_directory_path() / ("scout-map-bench-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::string pgm = "P5\n600 600\n255\n";
    for (int j = 0; j < kSide; ++j) {
      for (int i = 0; i < kSide; ++i) pgm += m.at(i, kSide - 1 - j) ? '\0' : static_cast<char>(254);
    }
    std::ofstream(dir / "floor.pgm", std::ios::binary) << pgm;
    std::ofstream(dir / "floor.yaml")
        << "image: floor.pgm\nresolution: 0.05\norigin: [-15, -15, 0]\n"
           "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    static const fs::path folder = dir;
    std::atexit([] { fs::remove_all(folder); });
    return (dir / "floor.yaml").string();
  }();
  return path;
}

std::shared_ptr<const ObstacleBitmap> loaded_map() {
  static const auto map =
      std::make_shared<const ObstacleBitmap>(io::load_map(map_yaml(), io::UnknownPixels::obstacle));
  return map;
}

/// The map world with two beacons, robot and behaviour from configs/maps/office.xml.
std::shared_ptr<const ScenarioSpec> map_scenario() {
  static const auto spec = [] {
    io::Config c = io::load_config(std::string(SCOUT_SOURCE_DIR) + "/configs/maps/office.xml");
    ScenarioSpec s = c.scenario;
    const auto map = loaded_map();
    s.environment = {};
    s.environment.name = "floor";
    s.environment.origin = map->origin;
    s.environment.width = map->width();
    s.environment.height = map->height();
    s.environment.map = map;
    for (const Vec2 c0 : {Vec2{-9, -12}, Vec2{9, 12}}) {
      s.environment.obstacles.push_back(
          {{c0, c0 + Vec2{0.4, 0}, c0 + Vec2{0.4, 0.4}, c0 + Vec2{0, 0.4}}, true});
    }
    s.environment.start.reset();
    // A free start: the first pose on a spiral from the centre where the footprint is free.
    const auto env = build_environment(s.environment);
    for (double r = 0;; r += 0.05) {
      const Pose p{{r * std::cos(r), r * std::sin(r)}, 0.0};
      if (!start_pose_defect(*env, s.robot, p)) {
        s.start = p;
        break;
      }
    }
    s.runtime = 120;
    s.stuck_time = 1e9;
    s.strategy = "random-walk";
    s.strategy_params = default_params(*find_strategy("random-walk"));
    return std::make_shared<const ScenarioSpec>(s);
  }();
  return spec;
}

std::shared_ptr<const Environment> map_environment() {
  static const auto env = build_environment(map_scenario()->environment);
  return env;
}

void BM_MapLoadIndex(benchmark::State& state) {
  map_yaml();
  std::size_t edges = 0;
  for (auto _ : state) {
    auto map = std::make_shared<const ObstacleBitmap>(
        io::load_map(map_yaml(), io::UnknownPixels::obstacle));
    const Environment env(map->origin, map->width(), map->height(), {}, map);
    edges = env.edges().stored_edges();
    benchmark::DoNotOptimize(edges);
  }
  state.SetLabel(std::to_string(pixel_outline(*loaded_map()).size()) + " boundary edges");
}
BENCHMARK(BM_MapLoadIndex)->Unit(benchmark::kMillisecond);

void BM_MapIndex(benchmark::State& state) {
  const auto map = loaded_map();
  for (auto _ : state) {
    const Environment env(map->origin, map->width(), map->height(), {}, map);
    benchmark::DoNotOptimize(env.edges().stored_edges());
  }
}
BENCHMARK(BM_MapIndex)->Unit(benchmark::kMillisecond);

void BM_MapRayCast(benchmark::State& state) {
  const auto env = map_environment();
  const ObstacleBitmap& m = *env->map();
  Rng rng(1, Stream::motion);
  std::vector<Vec2> origins, dirs;
  while (origins.size() < 4096) {
    const Vec2 p{m.origin.x + rng.uniform(0, m.width()), m.origin.y + rng.uniform(0, m.height())};
    const int i = static_cast<int>((p.x - m.origin.x) / m.resolution);
    const int b = static_cast<int>((p.y - m.origin.y) / m.resolution);
    if (!m.at(i, b)) origins.push_back(p);
  }
  for (int k = 0; k < 4096; ++k) dirs.push_back(direction(rng.uniform(0, 2 * kPi)));
  // The outline in an edge grid, with the border's edges: what cast() would walk without the
  // pixel walk. The two agree (beacons aside): counted, not assumed.
  const EdgeGrid outline({}, pixel_outline(m), 0, Aabb{env->lower_left(), env->upper_right()});
  int disagree = 0;
  for (int k = 0; k < 4096; ++k) {
    const auto a = outline.cast(origins[k], dirs[k]);
    const auto hit = env->cast(origins[k], dirs[k]);
    disagree += !a || !hit || (std::abs(hit->distance - a->distance) > 1e-9 && !hit->beacon);
  }
  const int design = static_cast<int>(state.range(0));
  static const char* const kNames[] = {"outline edge grid", "Environment::cast, column walk",
                                       "pixel_ray, pixel walk"};
  state.SetLabel(std::string(kNames[design]) +
                 (design == 0 ? ", " + std::to_string(outline.stored_edges()) + " stored edges"
                              : std::string()) +
                 ", " + std::to_string(disagree) + " disagreements in 4096");
  std::size_t k = 0;
  double sum = 0;
  for (auto _ : state) {
    const Vec2 o = origins[k & 4095], d = dirs[(k * 7) & 4095];
    if (design == 2) {
      sum += pixel_ray(m, o, d, {1.0 / d.x, 1.0 / d.y}, 1e9).value_or(0.0);
    } else {
      const auto hit = design == 1 ? env->cast(o, d) : outline.cast(o, d);
      sum += hit ? hit->distance : 0.0;
    }
    ++k;
  }
  benchmark::DoNotOptimize(sum);
  state.counters["rays/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MapRayCast)->DenseRange(0, 2)->Unit(benchmark::kNanosecond);

void BM_MapCollision(benchmark::State& state) {
  const auto env = map_environment();
  const ScenarioSpec& s = *map_scenario();
  Rng rng(2, Stream::motion);
  std::vector<std::array<Vec2, 4>> prints;
  while (prints.size() < 4096) {
    const Pose p{{env->lower_left().x + rng.uniform(0, env->width()),
                  env->lower_left().y + rng.uniform(0, env->height())},
                 rng.uniform(0, 2 * kPi)};
    prints.push_back(footprint(p, s.robot.width, s.robot.height));
  }
  std::size_t k = 0, hits = 0;
  for (auto _ : state) hits += env->collides(prints[k++ & 4095]);
  benchmark::DoNotOptimize(hits);
  state.counters["checks/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MapCollision);

void BM_MapRun(benchmark::State& state) {
  const auto spec = map_scenario();
  const auto env = map_environment();
  std::uint64_t seed = 1;
  double simulated = 0;
  for (auto _ : state) {
    Simulation sim(spec, env, seed++);
    while (!sim.finished()) sim.step();
    simulated += sim.metrics().sim_time;
    benchmark::DoNotOptimize(sim.metrics().path_length);
  }
  state.SetLabel("120 s random-walk, two beacons");
  state.counters["x_realtime"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MapRun)->Unit(benchmark::kMillisecond);

/// The polygon worlds of the bundled configs, for the scan casts.
std::shared_ptr<const Environment> polygon_environment(int k) {
  static const auto envs = [] {
    std::vector<std::shared_ptr<const Environment>> out;
    for (const char* name : {"/configs/cluttered.xml", "/configs/example.xml"}) {
      const io::Config c = io::load_config(std::string(SCOUT_SOURCE_DIR) + name);
      out.push_back(build_environment(c.scenario.environment));
    }
    return out;
  }();
  return envs[static_cast<std::size_t>(k)];
}

void BM_ScanCast(benchmark::State& state) {
  const int world = static_cast<int>(state.range(0));
  const int design = static_cast<int>(state.range(1));
  const auto env = world == 0 ? map_environment() : polygon_environment(world - 1);
  const ObstacleBitmap* m = env->map();
  Rng rng(3, Stream::motion);
  std::vector<Vec2> origins;
  while (origins.size() < 256) {
    const Vec2 p{env->lower_left().x + rng.uniform(0, env->width()),
                 env->lower_left().y + rng.uniform(0, env->height())};
    if (m != nullptr && m->at(static_cast<int>((p.x - m->origin.x) / m->resolution),
                              static_cast<int>((p.y - m->origin.y) / m->resolution))) {
      continue;
    }
    origins.push_back(p);
  }
  constexpr int kBeams = 180;
  const double max_range = 3.5;
  // The directions as the lidar computes them (Lidar::directions).
  LidarParams params;
  params.beams = kBeams;
  params.fov = 2 * kPi;
  params.max_range = max_range;
  const Lidar lidar(params);
  const auto scan = [&](double heading, Vec2* dirs) {
    lidar.directions(heading, std::span<Vec2>(dirs, kBeams));
  };
  std::vector<Vec2> dirs(kBeams);
  // For F = 2: the scans of 16 headings, computed once.
  std::vector<Vec2> ready(16 * kBeams);
  for (int h = 0; h < 16; ++h) scan(h * (kPi / 180.0), ready.data() + h * kBeams);
  std::vector<std::optional<RayHit>> hits(kBeams);
  std::size_t k = 0;
  double sum = 0;
  for (auto _ : state) {
    const Vec2 o = origins[k & 255];
    if (design == 2) {
      const std::span<const Vec2> d(ready.data() + (k & 15) * kBeams, kBeams);
      env->cast_fan(o, d, max_range, hits);
    } else {
      scan(static_cast<double>(k % 360) * (kPi / 180.0), dirs.data());
      if (design == 1) {
        env->cast_fan(o, dirs, max_range, hits);
      } else if (design == 0) {
        for (int b = 0; b < kBeams; ++b)
          hits[static_cast<std::size_t>(b)] =
              env->cast(o, dirs[static_cast<std::size_t>(b)], max_range);
      } else {
        sum += dirs[k % kBeams].x;
      }
    }
    if (design != 3) {
      for (const auto& h : hits) sum += h ? h->distance : 0.0;
    }
    ++k;
  }
  benchmark::DoNotOptimize(sum);
  static const char* const kDesigns[] = {", single casts (directions included)",
                                         ", cast_fan (directions included)",
                                         ", cast_fan (directions ready)", ", directions alone"};
  state.SetLabel(std::string(world == 0   ? "600x600 map"
                             : world == 1 ? "cluttered"
                                          : "example") +
                 kDesigns[design]);
  state.counters["rays/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kBeams,
                                                benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ScanCast)->ArgsProduct({{0, 1, 2}, {0, 1, 2, 3}})->Unit(benchmark::kMicrosecond);

/// The map's pixels alone, 180-beam scans (maxRange 3.5, directions computed beforehand) from
/// the scans' origins: F = 0 PixelCaster::cast per ray, F = 1 PixelFan::cast of the fan.
void BM_PixelFan(benchmark::State& state) {
  const bool fan = state.range(0) == 1;
  const ObstacleBitmap& m = *loaded_map();
  const PixelCaster caster(m);
  const PixelFan pixel_fan(m);
  Rng rng(3, Stream::motion);
  std::vector<Vec2> origins;
  while (origins.size() < 256) {
    const Vec2 p{m.origin.x + rng.uniform(0, m.width()), m.origin.y + rng.uniform(0, m.height())};
    if (m.at(static_cast<int>((p.x - m.origin.x) / m.resolution),
             static_cast<int>((p.y - m.origin.y) / m.resolution))) {
      continue;
    }
    origins.push_back(p);
  }
  constexpr int kBeams = 180;
  const double max_range = 3.5;
  std::vector<std::vector<Vec2>> scans(16);
  for (int h = 0; h < 16; ++h) {
    for (int b = 0; b < kBeams; ++b) {
      scans[h].push_back(direction(wrap_two_pi(h * (kPi / 180.0) - kPi + b * (2 * kPi / kBeams))));
    }
  }
  FanRays rays;
  std::vector<double> t(kBeams);
  std::size_t k = 0;
  double sum = 0;
  for (auto _ : state) {
    const Vec2 o = origins[k & 255];
    const std::vector<Vec2>& dirs = scans[k & 15];
    if (fan) {
      rays.dir = dirs;
      rays.inv.resize(kBeams);
      rays.stop.resize(kBeams);
      rays.alone.resize(kBeams);
      for (int b = 0; b < kBeams; ++b) {
        rays.inv[b] = {1.0 / dirs[b].x, 1.0 / dirs[b].y};
        rays.stop[b] = max_range;
        // A ray along an axis is cast alone, as cast_fan would.
        rays.alone[b] = dirs[b].x == 0.0 || dirs[b].y == 0.0;
      }
      rays.bucket();
      pixel_fan.cast(o, rays, max_range, t);
      for (int b = 0; b < kBeams; ++b) {
        if (rays.alone[b] != 0) {
          t[b] = caster.cast(o, dirs[b], rays.inv[b], max_range)
                     .value_or(std::numeric_limits<double>::infinity());
        }
      }
    } else {
      for (int b = 0; b < kBeams; ++b) {
        t[b] = caster.cast(o, dirs[b], {1.0 / dirs[b].x, 1.0 / dirs[b].y}, max_range)
                   .value_or(std::numeric_limits<double>::infinity());
      }
    }
    for (double v : t) sum += std::isfinite(v) ? v : 0.0;
    ++k;
  }
  benchmark::DoNotOptimize(sum);
  state.SetLabel(fan ? "600x600 map pixels, PixelFan" : "600x600 map pixels, PixelCaster per ray");
  state.counters["rays/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kBeams,
                                                benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PixelFan)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

/// The map run with the lidar of docs/sensors.md's benchmark: 180 beams, 360°, 10 Hz, 3.5.
std::shared_ptr<const ScenarioSpec> lidar_scenario() {
  static const auto spec = [] {
    ScenarioSpec s = *map_scenario();
    s.lidar_beams = 180;
    s.lidar.fov = 2 * kPi;
    s.lidar.rate = 10;
    s.lidar.max_range = 3.5;
    return std::make_shared<const ScenarioSpec>(s);
  }();
  return spec;
}

void BM_LidarRun(benchmark::State& state) {
  const auto spec = lidar_scenario();
  const auto env = map_environment();
  std::uint64_t seed = 1;
  double simulated = 0;
  std::size_t points = 0;
  for (auto _ : state) {
    Simulation sim(spec, env, seed++);
    while (!sim.finished()) sim.step();
    simulated += sim.metrics().sim_time;
    points = sim.behaviour().grid().points().size();
    benchmark::DoNotOptimize(sim.metrics().path_length);
  }
  state.SetLabel("120 s random-walk, 180 beams at 10 Hz, occupancy cell " +
                 std::to_string(occupancy_params(*spec).cell) + ", " + std::to_string(points) +
                 " mapped points");
  state.counters["x_realtime"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LidarRun)->Unit(benchmark::kMillisecond);

/// One scan of a recorded run: the true pose, the belief and its variances, the beams.
struct RecordedScan {
  Pose truth, belief;
  double var_x = 0, var_y = 0;
  std::vector<Beam> beams;
};

const std::vector<RecordedScan>& recorded_scans() {
  static const auto scans = [] {
    std::vector<RecordedScan> out;
    Simulation sim(lidar_scenario(), map_environment(), 1);
    while (!sim.finished()) {
      const StepRecord& r = sim.step();
      if (r.scan.empty()) continue;
      out.push_back({r.pose, r.belief, r.var_x, r.var_y, {r.scan.begin(), r.scan.end()}});
    }
    return out;
  }();
  return scans;
}

void BM_LidarPart(benchmark::State& state) {
  const auto spec = lidar_scenario();
  const auto env = map_environment();
  const auto& scans = recorded_scans();
  const double seconds = static_cast<double>(scans.size()) / spec->lidar.rate;
  const int part = static_cast<int>(state.range(0));
  double simulated = 0;
  for (auto _ : state) {
    if (part == 0) {
      const auto sensor = make_sensor(*spec);
      auto s = sensor->start();
      Rng rng(1, Stream::sensor);
      std::vector<Beam> beams;
      const double dt = 1.0 / spec->lidar.rate;  // one step a scan
      for (const RecordedScan& r : scans) {
        beams.clear();
        sensor->sense(*env, r.truth, dt, *s, rng, beams);
        benchmark::DoNotOptimize(beams.data());
      }
    } else if (part == 1) {
      OccupancyGrid g(occupancy_params(*spec));
      for (const RecordedScan& r : scans) {
        for (const Beam& b : r.beams) {
          g.insert(r.belief.position, direction(wrap_two_pi(r.belief.heading + b.bearing)),
                   b.range ? &*b.range : nullptr);
        }
      }
      benchmark::DoNotOptimize(g.known_cells());
    } else if (part == 3) {
      GridModel g(spec->grid);
      std::vector<Vec2> means;
      std::vector<std::uint8_t> mapped;
      for (const RecordedScan& r : scans) {
        means.clear();
        for (const Beam& b : r.beams) {
          if (!b.range) continue;
          means.push_back(r.belief.position +
                          *b.range * direction(wrap_two_pi(r.belief.heading + b.bearing)));
        }
        g.map_points(means, r.var_x, r.var_y, mapped);
      }
      benchmark::DoNotOptimize(g.completeness());
    } else {
      GridModel g(spec->grid);
      for (const RecordedScan& r : scans) {
        for (const Beam& b : r.beams) {
          if (!b.range) continue;
          g.map_point(
              r.belief.position + *b.range * direction(wrap_two_pi(r.belief.heading + b.bearing)),
              r.var_x, r.var_y);
        }
      }
      benchmark::DoNotOptimize(g.completeness());
    }
    simulated += seconds;
  }
  state.SetLabel(part == 0   ? "casting"
                 : part == 1 ? "occupancy"
                 : part == 2 ? "thesis grid, map_point per range"
                             : "thesis grid, map_points per scan (what the run does)");
  state.counters["x_realtime"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LidarPart)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace scout

BENCHMARK_MAIN();
