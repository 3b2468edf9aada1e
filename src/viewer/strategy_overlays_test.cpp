// The strategies' layers (tracker, quadrants, seek) and the debug panel's status line, drawn
// from real runs of every strategy on a recording canvas: the scene hands each layer to the
// strategy's draw(), and what the strategies draw is checked against geometry recomputed here.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include "core/behaviour/behaviour.h"
#include "core/strategy/quadrants.h"
#include "core/strategy/wall_following.h"
#include "io/config.h"
#include "viewer/recording_canvas.h"
#include "viewer/scene.h"

namespace scout::viewer {
namespace {

constexpr double kEps = 1e-9;

/// A run of configs/`config` with `strategy` (its default parameters), test 0.
struct StrategyRun {
  std::shared_ptr<const ScenarioSpec> spec;
  std::shared_ptr<const Environment> env;
  SimController controller;
  SceneCache cache;

  static std::shared_ptr<const ScenarioSpec> make_spec(const std::string& config,
                                                       const std::string& strategy) {
    const io::Config c =
        io::load_config(std::string(SCOUT_SOURCE_DIR) + "/configs/" + config + ".xml");
    ScenarioSpec s = c.scenario;
    const StrategyInfo* info = find_strategy(strategy);
    if (!info) throw std::runtime_error("strategy not registered: " + strategy);
    s.strategy = info->name;
    s.strategy_params = default_params(*info);
    return std::make_shared<const ScenarioSpec>(std::move(s));
  }
  StrategyRun(const std::string& config, const std::string& strategy)
      : StrategyRun(make_spec(config, strategy)) {}
  explicit StrategyRun(std::shared_ptr<const ScenarioSpec> s)
      : spec(s), env(build_environment(s->environment)), controller(s, env, 0), cache(*env) {
    controller.set_speed(Speed::x10);
  }
  /// One simulated second (a tenth of a second at 10×).
  void second() { controller.frame(0.1); }
  RecordingCanvas draw(std::string_view only) const {
    OverlaySet on;
    on.set(*find_overlay(only), true);
    RecordingCanvas canvas;
    draw_world(controller, on, cache, canvas);
    return canvas;
  }
};

/// The four corners of [lo, hi] in the order the scene draws a rectangle's outline.
std::vector<Vec2> corners(Vec2 lo, Vec2 hi) {
  return {lo, Vec2{hi.x, lo.y}, hi, Vec2{lo.x, hi.y}};
}

void expect_points_near(const std::vector<Vec2>& got, const std::vector<Vec2>& want,
                        const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_NEAR(got[k].x, want[k].x, kEps) << what << " point " << k;
    EXPECT_NEAR(got[k].y, want[k].y, kEps) << what << " point " << k;
  }
}

/// Quadrant k's rectangle of a `columns`-wide structure over `frame`, from the index alone.
std::pair<Vec2, Vec2> quadrant_rect(const Aabb& f, int columns, int rows, int k) {
  const int cx = k % columns, cy = k / columns;
  const double w = (f.max.x - f.min.x) / columns;
  const double h = (f.max.y - f.min.y) / rows;
  return {{f.min.x + cx * w, f.min.y + cy * h}, {f.min.x + (cx + 1) * w, f.min.y + (cy + 1) * h}};
}

bool same(const RecordingCanvas::Shape& a, const RecordingCanvas::Shape& b) {
  return a.kind == b.kind && a.points == b.points && a.colour == b.colour && a.text == b.text;
}

TEST(StrategyOverlays, TheSceneHandsEachLayerToTheStrategysDrawAtItsStage) {
  for (const StrategyInfo& strategy : strategies()) {
    SCOPED_TRACE(strategy.name);
    StrategyRun run("cluttered", strategy.name);
    for (int s = 0; s < 15; ++s) run.second();
    const Simulation& sim = run.controller.sim();
    // Nothing of the strategy's with only the viewer's own overlays on.
    OverlaySet viewer_only = OverlaySet::all();
    for (const DrawLayer& l : strategy.layers) viewer_only.set(*find_overlay(l.name), false);
    std::size_t drawn = 0;
    for (std::size_t k = 0; k < strategy.layers.size(); ++k) {
      SCOPED_TRACE(strategy.layers[k].name);
      LayerSet one;
      one.set(k, true);
      RecordingCanvas direct;
      for (DrawStage stage : {DrawStage::map, DrawStage::cells, DrawStage::top})
        sim.strategy().draw(direct, sim.behaviour(), one, stage);
      const RecordingCanvas scene = run.draw(strategy.layers[k].name);
      ASSERT_EQ(scene.shapes.size(), direct.shapes.size());
      for (std::size_t n = 0; n < scene.shapes.size(); ++n)
        EXPECT_TRUE(same(scene.shapes[n], direct.shapes[n])) << n;
      drawn += direct.shapes.size();
    }
    EXPECT_EQ(drawn > 0, !strategy.layers.empty());
    // All overlays on: the viewer's shapes, then the strategy's in between at their stages; with
    // the strategy's layers off, exactly the viewer's.
    RecordingCanvas all, viewer;
    draw_world(run.controller, OverlaySet::all(), run.cache, all);
    draw_world(run.controller, viewer_only, run.cache, viewer);
    EXPECT_EQ(all.shapes.size(), viewer.shapes.size() + drawn);
  }
}

TEST(StrategyOverlays, TrackerCellsAreAContiguousWalkOfGridCells) {
  for (const char* config : {"example", "cluttered"}) {
    SCOPED_TRACE(config);
    StrategyRun run(config, "wall-following");
    int drawn_frames = 0, at_grid_size = 0;
    std::size_t most = 0;
    for (int s = 0; s < 40; ++s) {
      run.second();
      const RecordingCanvas canvas = run.draw("tracker");
      if (canvas.shapes.empty()) continue;
      // Wall following's DDA runs over the behaviour's grid: its cells are the grid's, at the
      // cell size of the step it decided in (the grid may split a level in the step after).
      const double now = run.controller.sim().behaviour().grid().cell_size();
      const Vec2 lo0 = canvas.shapes[0].points[0], hi0 = canvas.shapes[0].points[2];
      const double g = hi0.x - lo0.x;
      EXPECT_TRUE(g == now || g == 2 * now) << g << " vs " << now;
      at_grid_size += g == now ? 1 : 0;
      CellIndex previous{};
      for (std::size_t k = 0; k < canvas.shapes.size(); ++k) {
        const RecordingCanvas::Shape& shape = canvas.shapes[k];
        EXPECT_EQ(shape.kind, "loop");
        EXPECT_EQ(shape.colour, kTrackerColour);
        const CellIndex c{static_cast<int>(std::lround(shape.points[0].x / g)),
                          static_cast<int>(std::lround(shape.points[0].y / g))};
        expect_points_near(shape.points,
                           corners({c.i * g, c.j * g}, {(c.i + 1) * g, (c.j + 1) * g}),
                           "tracker cell " + std::to_string(k));
        if (k > 0) {  // a walk: each cell touches the one before
          EXPECT_LE(std::abs(c.i - previous.i), 1) << k;
          EXPECT_LE(std::abs(c.j - previous.j), 1) << k;
          EXPECT_FALSE(c.i == previous.i && c.j == previous.j) << k;
        }
        previous = c;
      }
      ++drawn_frames;
      most = std::max(most, canvas.shapes.size());
    }
    // A wall follower in these worlds tracks a wall most of the time, over several cells.
    EXPECT_GE(drawn_frames, 20);
    EXPECT_GE(at_grid_size, drawn_frames - 2);  // the grid splits a level in few of the steps
    EXPECT_GE(most, 3u);
  }
}

class QuadrantOverlays : public ::testing::TestWithParam<const char*> {};

/// The quadrant index in "heading for quadrant (x, y)" of a status line, or -1.
int chosen_in_status(const std::string& status, int columns) {
  const auto at = status.find("heading for quadrant (");
  int x = -1, y = -1;
  if (at == std::string::npos ||
      std::sscanf(status.c_str() + at, "heading for quadrant (%d, %d)", &x, &y) != 2)
    return -1;
  return x + columns * y;
}

TEST_P(QuadrantOverlays, CellsCountsNeighboursAndChosenTileTheGridsExtent) {
  for (const char* config : {"example", "cluttered"}) {
    SCOPED_TRACE(config);
    StrategyRun run(config, GetParam());
    int checked = 0;
    std::set<int> chosen_seen;
    for (int s = 0; s < 40; ++s) {
      run.second();
      const Simulation& sim = run.controller.sim();
      const RecordingCanvas canvas = run.draw("quadrants");
      constexpr int kColumns = 5, kRows = 5, kCells = 25;  // the default parameters

      // Every quadrant's outline, in index order, tiling one frame: the grid's extent when the
      // strategy decided, inside the extent now (it only grows).
      const auto outlines = canvas.of(kQuadrantLineColour);
      ASSERT_EQ(outlines.size(), static_cast<std::size_t>(kCells));
      const Aabb frame{outlines.front().points[0], outlines.back().points[2]};
      const Aabb extent = QuadrantCounts::frame(sim.behaviour().grid());
      ASSERT_GT(frame.max.x, frame.min.x);
      ASSERT_GT(frame.max.y, frame.min.y);
      EXPECT_GE(frame.min.x, extent.min.x - kEps);
      EXPECT_GE(frame.min.y, extent.min.y - kEps);
      EXPECT_LE(frame.max.x, extent.max.x + kEps);
      EXPECT_LE(frame.max.y, extent.max.y + kEps);
      for (int k = 0; k < kCells; ++k) {
        const auto [lo, hi] = quadrant_rect(frame, kColumns, kRows, k);
        EXPECT_EQ(outlines[static_cast<std::size_t>(k)].kind, "loop");
        expect_points_near(outlines[static_cast<std::size_t>(k)].points, corners(lo, hi),
                           "quadrant " + std::to_string(k));
      }
      // Its count, on a tag standing on its centre.
      const auto texts = canvas.of(kQuadrantCountColour);
      ASSERT_EQ(texts.size(), static_cast<std::size_t>(kCells));
      std::vector<std::uint64_t> counts;
      for (int k = 0; k < kCells; ++k) {
        const auto& t = texts[static_cast<std::size_t>(k)];
        const auto [lo, hi] = quadrant_rect(frame, kColumns, kRows, k);
        EXPECT_EQ(t.kind, "label");
        counts.push_back(std::stoull(t.text));
        EXPECT_EQ(t.text, std::to_string(counts.back()));
        expect_points_near(t.points, {Vec2{(lo.x + hi.x) / 2, (lo.y + hi.y) / 2}},
                           "count " + std::to_string(k));
      }
      // One count per decision on a non-empty grid: never more than the steps run.
      const std::uint64_t total = std::accumulate(counts.begin(), counts.end(), std::uint64_t{0});
      EXPECT_GT(total, 0u);
      EXPECT_LE(total, sim.metrics().steps);

      // The neighbours considered, outlined: quadrants around one (8, fewer at the boundary).
      const auto marked = canvas.of(kQuadrantNeighbourColour);
      ASSERT_GE(marked.size(), 3u);
      ASSERT_LE(marked.size(), 8u);
      std::vector<int> neighbours;
      for (const auto& m : marked) {
        int found = -1;
        for (int k = 0; k < kCells; ++k)
          if (outlines[static_cast<std::size_t>(k)].points == m.points) found = k;
        ASSERT_GE(found, 0);
        neighbours.push_back(found);
      }
      for (int a : neighbours)
        for (int b : neighbours) {
          EXPECT_LE(std::abs(a % kColumns - b % kColumns), 2);
          EXPECT_LE(std::abs(a / kColumns - b / kColumns), 2);
        }
      // The chosen one, filled, is among them, has the fewest counts of them (eq. 4.8's first
      // key), and is the one the status line names.
      const auto fill = canvas.of(kQuadrantChosenColour);
      ASSERT_EQ(fill.size(), 1u);
      EXPECT_EQ(fill[0].kind, "rect");
      const int chosen = chosen_in_status(sim.strategy().status(), kColumns);
      ASSERT_GE(chosen, 0) << sim.strategy().status();
      const auto [lo, hi] = quadrant_rect(frame, kColumns, kRows, chosen);
      expect_points_near(fill[0].points, {lo, hi}, "chosen");
      EXPECT_NE(std::find(neighbours.begin(), neighbours.end(), chosen), neighbours.end());
      for (int q : neighbours) {
        EXPECT_LE(counts[static_cast<std::size_t>(chosen)], counts[static_cast<std::size_t>(q)]);
      }
      EXPECT_EQ(canvas.shapes.size(), kCells * 2u + marked.size() + 1u);  // nothing else
      chosen_seen.insert(chosen);
      ++checked;
    }
    EXPECT_EQ(checked, 40);
    EXPECT_NEAR(run.controller.sim().metrics().sim_time, 40.0, 1e-6);  // 40 simulated seconds
    EXPECT_GE(chosen_seen.size(), 2u);  // the robot moves on between quadrants
  }
}

TEST_P(QuadrantOverlays, SeekRunsFromTheBeliefToTheChosenCentre) {
  for (const char* config : {"example", "cluttered"}) {
    SCOPED_TRACE(config);
    StrategyRun run(config, GetParam());
    for (int s = 0; s < 40; ++s) {
      run.second();
      const RecordingCanvas canvas = run.draw("seek");
      ASSERT_EQ(canvas.shapes.size(), 2u);  // the line and its tip
      const auto fill = run.draw("quadrants").of(kQuadrantChosenColour);
      ASSERT_EQ(fill.size(), 1u);
      const Vec2 belief = run.controller.sim().behaviour().belief().position;
      const Vec2 centre = 0.5 * (fill[0].points[0] + fill[0].points[1]);
      EXPECT_EQ(canvas.shapes[0].kind, "line");
      EXPECT_EQ(canvas.shapes[0].colour, kSeekColour);
      expect_points_near(canvas.shapes[0].points, {belief, centre}, "seek line");
      EXPECT_EQ(canvas.shapes[1].kind, "dot");
      expect_points_near(canvas.shapes[1].points, {centre}, "seek tip");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Strategies, QuadrantOverlays,
                         ::testing::Values("direct-quadrants", "implied-quadrants"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           std::string n = p.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(StrategyOverlays, CountsReadOverObstaclesAndTheSeekArrowButUnderTheRobot) {
  StrategyRun run("cluttered", "direct-quadrants");
  for (int s = 0; s < 10; ++s) run.second();
  RecordingCanvas canvas;
  draw_world(run.controller, OverlaySet::all(), run.cache, canvas);
  std::size_t first_label = canvas.shapes.size(), last_label = 0, last_under = 0, first_robot = 0;
  std::size_t last_outline = 0, first_obstacle = canvas.shapes.size();
  for (std::size_t k = 0; k < canvas.shapes.size(); ++k) {
    const auto& s = canvas.shapes[k];
    if (s.kind == "label") {
      first_label = std::min(first_label, k);
      last_label = k;
    }
    if (s.colour == palette::kObstacle || s.colour == kSeekColour ||
        s.colour == kQuadrantNeighbourColour || s.colour == palette::kTruePath)
      last_under = k;
    if (s.colour == kQuadrantLineColour) last_outline = k;
    if (s.colour == palette::kObstacle) first_obstacle = std::min(first_obstacle, k);
    if (s.colour == palette::kRobot && first_robot == 0) first_robot = k;
  }
  ASSERT_LT(first_label, canvas.shapes.size());
  EXPECT_EQ(last_label - first_label + 1, 25u);  // all 25 together
  EXPECT_GT(first_label, last_under);
  EXPECT_LT(last_label, first_robot);
  EXPECT_LT(last_outline, first_obstacle);  // the structure lies under the obstacles
}

TEST(StrategyOverlays, RandomWalkAndWallFollowingDrawNoQuadrantsOrSeek) {
  for (const char* strategy : {"random-walk", "wall-following"}) {
    SCOPED_TRACE(strategy);
    StrategyRun run("example", strategy);
    for (int s = 0; s < 5; ++s) run.second();
    EXPECT_TRUE(run.draw("quadrants").shapes.empty());
    EXPECT_TRUE(run.draw("seek").shapes.empty());
  }
  StrategyRun walk("example", "random-walk");
  for (int s = 0; s < 5; ++s) walk.second();
  EXPECT_TRUE(walk.draw("tracker").shapes.empty());
}

// Each legend line a strategy's layer declares names a colour the layer really draws: over a
// 60 s run of the example world, some second's drawing of the layer has a shape in that colour,
// and the mark fits the shape (a filled area, a closed outline, an open line or a dot).
TEST(StrategyOverlays, EveryLegendKeyIsAColourTheLayerDraws) {
  std::size_t keys = 0;
  for (const char* strategy : {"wall-following", "direct-quadrants", "frontier"}) {
    SCOPED_TRACE(strategy);
    const StrategyInfo* info = find_strategy(strategy);
    ASSERT_NE(info, nullptr);
    StrategyRun run("example", strategy);
    std::set<std::pair<std::string, std::string>> seen;  // (layer, "kind r g b a")
    const auto tag = [](std::string_view kind, Rgba c) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " %d %d %d %d", c.r, c.g, c.b, c.a);
      return std::string(kind) + buf;
    };
    for (int s = 0; s < 60; ++s) {
      run.second();
      for (const DrawLayer& l : info->layers) {
        for (const auto& shape : run.draw(l.name).shapes) {
          seen.insert({l.name, tag(shape.kind, shape.colour)});
        }
      }
    }
    for (const DrawLayer& l : info->layers) {
      ASSERT_FALSE(l.keys.empty()) << l.name;
      for (const DrawLayer::Key& k : l.keys) {
        ++keys;
        // The recording canvas's kinds for each mark.
        std::vector<std::string_view> kinds;
        switch (k.mark) {
          case DrawLayer::Mark::fill:
            kinds = {"rect", "convex"};
            break;
          case DrawLayer::Mark::outline:
            kinds = {"loop"};
            break;
          case DrawLayer::Mark::line:
            kinds = {"line"};
            break;
          case DrawLayer::Mark::dot:
            kinds = {"dot"};
            break;
        }
        const bool drawn = std::any_of(kinds.begin(), kinds.end(), [&](std::string_view kind) {
          return seen.count({l.name, tag(kind, k.colour)}) > 0;
        });
        EXPECT_TRUE(drawn) << l.name << ": " << k.label;
      }
    }
  }
  EXPECT_EQ(keys, 9u);  // tracker 1, quadrants 3, seek 1, frontier cells 1, frontier plan 3
}

TEST(StrategyOverlays, DebugPanelShowsTheStrategysStatusLine) {
  for (const char* strategy :
       {"wall-following", "random-avoidance", "direct-quadrants", "implied-quadrants"}) {
    SCOPED_TRACE(strategy);
    StrategyRun run("example", strategy);
    for (int s = 0; s < 20; ++s) {
      run.second();
      const std::string status = run.controller.sim().strategy().status();
      ASSERT_FALSE(status.empty());
      // The panel's "strategy: " line and the indented ones after it, rejoined, are the status.
      const auto lines = debug_lines(run.controller);
      const auto first = std::find_if(lines.begin(), lines.end(), [](const std::string& l) {
        return l.starts_with("strategy: ");
      });
      ASSERT_NE(first, lines.end());
      std::string shown = first->substr(10);
      for (auto l = first + 1; l != lines.end() && l->starts_with("          "); ++l) {
        EXPECT_LE(l->size(), 60u) << *l;
        shown += "; " + l->substr(10);
      }
      EXPECT_EQ(shown, status);
      EXPECT_LE(first->size(), 60u) << *first;  // one clause a line keeps the panel narrow
    }
  }
}

}  // namespace
}  // namespace scout::viewer
