#include "viewer/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/behaviour/behaviour.h"

namespace scout::viewer {
namespace {

constexpr double kRadToDeg = 180.0 / kPi;

void cell_rect(Canvas& canvas, CellIndex c, double g, Rgba colour, bool filled, float width) {
  const Vec2 lo{c.i * g, c.j * g}, hi{(c.i + 1) * g, (c.j + 1) * g};
  if (filled) {
    canvas.fill_rect(lo, hi, colour);
  } else {
    const std::array<Vec2, 4> r = {lo, Vec2{hi.x, lo.y}, hi, Vec2{lo.x, hi.y}};
    canvas.polyline(r, colour, width, true);
  }
}

void draw_polygon(Canvas& canvas, const std::vector<std::array<Vec2, 3>>& triangles, Rgba colour) {
  for (const auto& t : triangles) canvas.fill_convex(t, colour);
}

void draw_grid(const GridModel& grid, Canvas& canvas) {
  const double g = grid.cell_size();
  for (int r = 0; r < grid.rows(); ++r) {
    const int j = grid.j0() + r;
    for (int c = 0; c < grid.columns(); ++c) {
      const int i = grid.i0() + c;
      const double p = grid.value(i, j);
      if (p > 0) cell_rect(canvas, {i, j}, g, probability_shade(p), true, 0);
    }
  }
}

/// The occupancy map's known cells: free and occupied, row by row in runs of one class (unknown
/// cells are left as the background).
void draw_occupancy(const OccupancyGrid& map, Canvas& canvas) {
  const double g = map.cell_size();
  const Vec2 a = map.anchor();
  for (int j = map.j0(); j < map.j0() + map.rows(); ++j) {
    int i = map.i0();
    const int end = map.i0() + map.columns();
    while (i < end) {
      const CellClass k = map.classify(i, j);
      int run = i + 1;
      while (run < end && map.classify(run, j) == k) ++run;
      if (k != CellClass::unknown) {
        const Vec2 lo{a.x + i * g, a.y + j * g}, hi{a.x + run * g, a.y + (j + 1) * g};
        canvas.fill_rect(lo, hi,
                         k == CellClass::free ? palette::kFreeCell : palette::kOccupiedCell);
      }
      i = run;
    }
  }
}

}  // namespace

void draw_truth(const TruthGrid& truth, Canvas& canvas) {
  const Lattice& l = truth.lattice();
  for (int j = 0; j < l.rows; ++j) {
    int i = 0;
    while (i < l.columns) {
      if (!truth.observed(i, j)) {
        ++i;
        continue;
      }
      int run = i + 1;
      while (run < l.columns && truth.observed(run, j)) ++run;
      canvas.fill_rect({l.edge_x(i), l.edge_y(j)}, {l.edge_x(run), l.edge_y(j + 1)},
                       palette::kTruthCell);
      i = run;
    }
  }
}

namespace {

/// Which of the running strategy's layers are on.
LayerSet strategy_layers_on(const Simulation& sim, const OverlaySet& on) {
  LayerSet layers;
  const StrategyInfo* strategy = find_strategy(sim.spec().strategy);
  if (strategy == nullptr) return layers;
  for (std::size_t k = 0; k < strategy->layers.size(); ++k) {
    const auto o = find_overlay(strategy->layers[k].name);
    layers.set(k, o && on.on(*o));
  }
  return layers;
}

void draw_ellipses(std::span<const BeliefRecord> records, double step_rate, Canvas& canvas) {
  // One ellipse per simulated second (every step_rate-th record): the 1σ contour of the
  // belief's axis-aligned Gaussian, radii √σx², √σy².
  const auto every = static_cast<std::size_t>(std::max(1.0, std::round(step_rate)));
  std::array<Vec2, 24> pts;
  for (std::size_t k = 0; k < records.size(); k += every) {
    const BeliefRecord& r = records[k];
    const double rx = std::sqrt(r.var_x), ry = std::sqrt(r.var_y);
    if (!(rx > 0) && !(ry > 0)) continue;
    for (std::size_t s = 0; s < pts.size(); ++s) {
      const double a = 2 * kPi * static_cast<double>(s) / static_cast<double>(pts.size());
      pts[s] = {r.position.x + rx * std::cos(a), r.position.y + ry * std::sin(a)};
    }
    canvas.polyline(pts, palette::kEllipse, 1.0f, true);
  }
}

/// The obstacles (map tiles, polygons; beacons in their colour) and their vertices.
void draw_obstacles(const Environment& env, const OverlaySet& on, const SceneCache& cache,
                    Canvas& canvas) {
  if (on.on(Overlay::obstacles)) {
    for (std::size_t k = 0; k < cache.map_tiles.size(); ++k) {
      canvas.map_tile(k, cache.map_tiles[k], palette::kObstacle);
    }
  }
  const auto obstacles = env.obstacles();
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    if (on.on(Overlay::beacons) && obstacles[k].beacon) {
      draw_polygon(canvas, cache.triangles[k], palette::kBeacon);
    } else if (on.on(Overlay::obstacles)) {
      draw_polygon(canvas, cache.triangles[k], palette::kObstacle);
    }
  }
  if (on.on(Overlay::vertices)) {
    for (std::size_t k = 0; k < env.configured_obstacles(); ++k) {
      for (Vec2 v : obstacles[k].vertices) canvas.dot(v, 2.5f, palette::kVertex);
    }
  }
}

/// The true path (green) and the believed path (magenta) of the records.
void draw_paths(std::span<const Vec2> true_path, std::span<const BeliefRecord> records,
                Canvas& canvas) {
  canvas.polyline(true_path, palette::kTruePath, 1.5f, false);
  std::vector<Vec2> believed;
  believed.reserve(records.size());
  for (const BeliefRecord& r : records) believed.push_back(r.position);
  canvas.polyline(believed, palette::kBeliefPath, 1.0f, false);
}

/// Each beam with a range: the ray to its hit (lidar) and the hit (detector).
void draw_beams(std::span<const Beam> beams, const OverlaySet& on, Canvas& canvas) {
  for (const Beam& beam : beams) {
    if (!beam.range) continue;
    const Vec2 hit = beam.origin + *beam.range * Vec2{std::cos(beam.angle), std::sin(beam.angle)};
    if (on.on(Overlay::lidar)) {
      const std::array<Vec2, 2> ray = {beam.origin, hit};
      canvas.polyline(ray, palette::kLidar, 1.0f, false);
    }
    if (on.on(Overlay::detector)) canvas.dot(hit, 3.5f, palette::kDetector);
  }
}

/// The footprint at the true pose with its front edge, and the believed pose's outline.
void draw_robot(const Pose& pose, const Pose& belief, const RobotParams& robot, Canvas& canvas) {
  const auto body = footprint(pose, robot.width, robot.height);
  canvas.fill_convex(body, palette::kRobot);
  // Corners 0 and 1 are front-right and front-left: a thick front edge shows the heading.
  const std::array<Vec2, 2> front = {body[0], body[1]};
  canvas.polyline(front, palette::kRobotFront, 3.0f, false);
  canvas.polyline(footprint(belief, robot.width, robot.height), palette::kBelief, 1.5f, true);
}

}  // namespace

SceneCache::SceneCache(const Environment& env) {
  for (const Polygon& p : env.obstacles()) triangles.push_back(triangulate(p.vertices));
  const ObstacleBitmap* map = env.map();
  if (map == nullptr) return;
  for (int b0 = 0; b0 < map->rows; b0 += kMapTileSide) {
    for (int i0 = 0; i0 < map->columns; i0 += kMapTileSide) {
      MapTile tile;
      tile.columns = std::min(kMapTileSide, map->columns - i0);
      tile.rows = std::min(kMapTileSide, map->rows - b0);
      tile.lo = {map->x_edge(i0), map->y_edge(b0)};
      tile.hi = {map->x_edge(i0 + tile.columns), map->y_edge(b0 + tile.rows)};
      tile.rgba.resize(4 * static_cast<std::size_t>(tile.columns) *
                       static_cast<std::size_t>(tile.rows));
      std::uint8_t* out = tile.rgba.data();
      // Image row y (from the top) is bitmap row b0 + rows − 1 − y.
      for (int y = 0; y < tile.rows; ++y) {
        for (int x = 0; x < tile.columns; ++x, out += 4) {
          const std::uint8_t on = map->at(i0 + x, b0 + tile.rows - 1 - y) ? 255 : 0;
          out[0] = out[1] = out[2] = 255;
          out[3] = on;
        }
      }
      map_tiles.push_back(std::move(tile));
    }
  }
}

std::vector<CellIndex> collision_cells(const Simulation& sim) {
  const RobotParams& robot = sim.spec().robot;
  const Pose belief = sim.behaviour().belief();
  const IntendedMotion m =
      intended_motion(belief.heading, Command::forward(robot.move_rate * sim.dt()));
  const Pose after{belief.position + m.displacement, belief.heading + m.turn};
  std::vector<CellIndex> before_cells, after_cells, out;
  const GridModel& grid = sim.behaviour().grid();
  grid.overlay(footprint(belief, robot.width, robot.height), before_cells);
  grid.overlay(footprint(after, robot.width, robot.height), after_cells);
  for (CellIndex c : after_cells) {
    if (std::find(before_cells.begin(), before_cells.end(), c) == before_cells.end())
      out.push_back(c);
  }
  return out;
}

void draw_world(const SimController& controller, const OverlaySet& on, const SceneCache& cache,
                Canvas& canvas) {
  const Simulation& sim = controller.sim();
  const Environment& env = sim.environment();
  const Behaviour& behaviour = sim.behaviour();
  const GridModel& grid = behaviour.grid();
  const RobotParams& robot = sim.spec().robot;
  const Strategy& strategy = sim.strategy();
  const LayerSet layers = strategy_layers_on(sim, on);
  const Pose belief = behaviour.belief();

  if (on.on(Overlay::occupancy)) draw_occupancy(behaviour.occupancy(), canvas);
  if (on.on(Overlay::grid)) draw_grid(grid, canvas);
  if (on.on(Overlay::truth)) draw_truth(sim.truth(), canvas);
  if (layers.any()) strategy.draw(canvas, behaviour, layers, DrawStage::map);

  draw_obstacles(env, on, cache, canvas);
  if (on.on(Overlay::mappings)) {
    for (const MappedPoint& p : grid.points()) canvas.dot(p.mean, 1.5f, palette::kMapping);
  }
  if (on.on(Overlay::overlay)) {
    std::vector<CellIndex> cells;
    grid.overlay(footprint(belief, robot.width, robot.height), cells);
    for (CellIndex c : cells)
      cell_rect(canvas, c, grid.cell_size(), palette::kOverlayCell, false, 1.5f);
  }
  if (on.on(Overlay::collision)) {
    for (CellIndex c : collision_cells(sim))
      cell_rect(canvas, c, grid.cell_size(), palette::kCollisionCell, true, 0);
  }
  if (layers.any()) strategy.draw(canvas, behaviour, layers, DrawStage::cells);
  const auto records = behaviour.localisation().records();
  if (on.on(Overlay::path)) draw_paths(controller.true_path(), records, canvas);
  if (on.on(Overlay::ellipses)) draw_ellipses(records, sim.spec().step_rate, canvas);
  draw_beams(sim.shown_beams(), on, canvas);
  if (layers.any()) strategy.draw(canvas, behaviour, layers, DrawStage::top);
  if (on.on(Overlay::robot)) draw_robot(sim.pose(), belief, robot, canvas);
}

OverlaySet replay_drawn(const OverlaySet& on) {
  OverlaySet out;
  for (Overlay o : {Overlay::robot, Overlay::obstacles, Overlay::beacons, Overlay::vertices,
                    Overlay::path, Overlay::ellipses, Overlay::lidar, Overlay::detector,
                    Overlay::debug, Overlay::graph, Overlay::title, Overlay::legend})
    out.set(o, on.on(o));
  return out;
}

void draw_replay(const ReplayController& replay, const Environment& env, const ScenarioSpec& spec,
                 const OverlaySet& on, const SceneCache& cache, Canvas& canvas) {
  // draw_world's order, with the overlays a trace holds.
  draw_obstacles(env, on, cache, canvas);
  if (on.on(Overlay::path)) draw_paths(replay.true_path(), replay.records(), canvas);
  if (on.on(Overlay::ellipses)) draw_ellipses(replay.records(), spec.step_rate, canvas);
  draw_beams(replay.shown_beams(), on, canvas);
  if (on.on(Overlay::robot)) draw_robot(replay.pose(), replay.belief(), spec.robot, canvas);
}

std::vector<std::string> debug_lines(const SimController& c) {
  const Simulation& sim = c.sim();
  const RunMetrics& m = sim.metrics();
  const Pose pose = sim.pose();
  const BeliefRecord& b = sim.behaviour().current();
  char buf[256];
  std::vector<std::string> lines;
  auto add = [&](int n) {
    if (n > 0)
      lines.emplace_back(buf, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buf - 1));
  };
  add(std::snprintf(buf, sizeof buf, "test %llu  seed %llu  %s",
                    static_cast<unsigned long long>(c.test_index()),
                    static_cast<unsigned long long>(sim.seed()), sim.spec().strategy.c_str()));
  add(std::snprintf(buf, sizeof buf, "time %.3f s  step %llu / %llu%s%s", m.sim_time,
                    static_cast<unsigned long long>(m.steps),
                    static_cast<unsigned long long>(sim.total_steps()),
                    c.paused() ? "  paused" : "",
                    m.early_exit ? "  stuck" : (sim.finished() ? "  finished" : "")));
  add(std::snprintf(buf, sizeof buf, "pose   (%.3f, %.3f) %.1f°", pose.position.x, pose.position.y,
                    pose.heading * kRadToDeg));
  add(std::snprintf(buf, sizeof buf, "belief (%.3f, %.3f) %.1f°", b.position.x, b.position.y,
                    b.heading * kRadToDeg));
  add(std::snprintf(buf, sizeof buf, "var    x %.4f  y %.4f  fixes %llu", b.var_x, b.var_y,
                    static_cast<unsigned long long>(m.fixes)));
  add(std::snprintf(buf, sizeof buf, "completeness %.4f  accuracy %.4f  collisions %llu",
                    m.completeness, m.accuracy, static_cast<unsigned long long>(m.collisions)));
  add(std::snprintf(buf, sizeof buf, "cell %.4g  points %zu", sim.behaviour().grid().cell_size(),
                    sim.behaviour().grid().points().size()));
  // The status line, one clause ("; "-separated) a line so the panel stays narrow.
  const std::string status = sim.strategy().status();
  if (status.empty()) lines.emplace_back("strategy: -");
  for (std::size_t from = 0; from < status.size();) {
    const std::size_t end = std::min(status.find("; ", from), status.size());
    lines.push_back((from == 0 ? "strategy: " : "          ") + status.substr(from, end - from));
    from = end == status.size() ? end : end + 2;
  }
  add(std::snprintf(buf, sizeof buf, "speed %s  %s", std::string(label(c.speed())).c_str(),
                    c.rates().text().c_str()));
  return lines;
}

std::vector<std::string> replay_lines(const ReplayController& r) {
  const Pose pose = r.pose(), belief = r.belief();
  const TraceStep* s = r.current();
  char buf[256];
  std::vector<std::string> lines;
  auto add = [&](int n) {
    if (n > 0)
      lines.emplace_back(buf, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buf - 1));
  };
  add(std::snprintf(buf, sizeof buf, "replay of %s  seed %llu", r.trace().path.c_str(),
                    static_cast<unsigned long long>(r.trace().seed)));
  add(std::snprintf(buf, sizeof buf, "time %.3f s  step %llu / %llu%s", r.time(),
                    static_cast<unsigned long long>(r.position()),
                    static_cast<unsigned long long>(r.last()), r.paused() ? "  paused" : ""));
  add(std::snprintf(buf, sizeof buf, "pose   (%.3f, %.3f) %.1f°", pose.position.x, pose.position.y,
                    pose.heading * kRadToDeg));
  add(std::snprintf(buf, sizeof buf, "belief (%.3f, %.3f) %.1f°", belief.position.x,
                    belief.position.y, belief.heading * kRadToDeg));
  if (s != nullptr) {
    add(std::snprintf(buf, sizeof buf, "var    x %.4f  y %.4f%s%s", s->var_x, s->var_y,
                      s->fix ? "  fix" : "", s->motion.collided ? "  collided" : ""));
    add(std::snprintf(buf, sizeof buf, "completeness %.4f  accuracy %.4f  coverage %.4f",
                      s->completeness, s->accuracy, s->coverage));
  }
  add(std::snprintf(buf, sizeof buf, "speed %s  %s", std::string(label(r.speed())).c_str(),
                    r.rates().text().c_str()));
  return lines;
}

double nice_tick(double span, int max_ticks) {
  if (!(span > 0) || max_ticks < 1) return 1.0;
  double base = std::pow(10.0, std::floor(std::log10(span / max_ticks)));
  for (int guard = 0; guard < 4; ++guard, base *= 10) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (span / (m * base) <= max_ticks + 1e-9) return m * base;
    }
  }
  return base;
}

GraphAxis graph_x_axis(double latest_time) {
  GraphAxis a;
  a.max = std::max(1.0, latest_time);
  a.tick = nice_tick(a.max, 6);
  return a;
}

}  // namespace scout::viewer
