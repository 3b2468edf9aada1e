// The strategy overlays (tracker, quadrants, seek) and the debug panel's status line, drawn from
// real wall-following and quadrant runs on a recording canvas and checked against the strategy's
// StrategyDisplay, with the geometry recomputed here from the frame and the indices.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "core/behaviour/behaviour.h"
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
  RecordingCanvas draw(Overlay only) const {
    OverlaySet on;
    on.set(only, true);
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

/// Quadrant k's rectangle, computed from the frame and the index alone.
std::pair<Vec2, Vec2> quadrant_rect(const StrategyDisplay& d, int k) {
  const Aabb f = d.quadrant_frame;
  const int cx = k % d.quadrant_columns, cy = k / d.quadrant_columns;
  const double w = (f.max.x - f.min.x) / d.quadrant_columns;
  const double h = (f.max.y - f.min.y) / d.quadrant_rows;
  return {{f.min.x + cx * w, f.min.y + cy * h}, {f.min.x + (cx + 1) * w, f.min.y + (cy + 1) * h}};
}

TEST(StrategyOverlays, TrackerCellsAreTheWallFollowersAtItsCellSize) {
  for (const char* config : {"example", "cluttered"}) {
    SCOPED_TRACE(config);
    StrategyRun run(config, "wall-following");
    int drawn_frames = 0;
    std::size_t most = 0;
    for (int s = 0; s < 40; ++s) {
      run.second();
      const StrategyDisplay d = run.controller.sim().strategy().display();
      const RecordingCanvas canvas = run.draw(Overlay::tracker);
      if (d.tracker.empty()) {
        EXPECT_TRUE(canvas.shapes.empty());
        continue;
      }
      // Wall following's DDA runs over the behaviour's grid: its cells are the grid's.
      ASSERT_GT(d.tracker_cell, 0.0);
      ASSERT_EQ(canvas.shapes.size(), d.tracker.size()) << "at " << s + 1 << " s";
      const double g = d.tracker_cell;
      for (std::size_t k = 0; k < d.tracker.size(); ++k) {
        const RecordingCanvas::Shape& shape = canvas.shapes[k];
        EXPECT_EQ(shape.kind, "loop");
        EXPECT_EQ(shape.colour, palette::kTracker);
        const CellIndex c = d.tracker[k];
        expect_points_near(shape.points,
                           corners({c.i * g, c.j * g}, {(c.i + 1) * g, (c.j + 1) * g}),
                           "tracker cell " + std::to_string(k));
      }
      ++drawn_frames;
      most = std::max(most, d.tracker.size());
    }
    // A wall follower in these worlds tracks a wall most of the time, over several cells.
    EXPECT_GE(drawn_frames, 20);
    EXPECT_GE(most, 3u);
  }
}

class QuadrantOverlays : public ::testing::TestWithParam<const char*> {};

TEST_P(QuadrantOverlays, CellsCountsNeighboursAndChosenOverTheFrame) {
  for (const char* config : {"example", "cluttered"}) {
    SCOPED_TRACE(config);
    StrategyRun run(config, GetParam());
    int checked = 0;
    std::set<int> chosen_seen;
    for (int s = 0; s < 40; ++s) {
      run.second();
      const StrategyDisplay d = run.controller.sim().strategy().display();
      const RecordingCanvas canvas = run.draw(Overlay::quadrants);
      ASSERT_EQ(d.quadrant_columns, 5);  // the default parameters
      ASSERT_EQ(d.quadrant_rows, 5);
      const int cells = d.quadrant_columns * d.quadrant_rows;
      ASSERT_EQ(d.quadrant_counts.size(), static_cast<std::size_t>(cells));
      ASSERT_GT(d.quadrant_frame.max.x, d.quadrant_frame.min.x);
      ASSERT_GT(d.quadrant_frame.max.y, d.quadrant_frame.min.y);

      // Every quadrant's outline, in index order, over the frame.
      const auto outlines = canvas.of(palette::kQuadrantLine);
      ASSERT_EQ(outlines.size(), static_cast<std::size_t>(cells));
      for (int k = 0; k < cells; ++k) {
        const auto [lo, hi] = quadrant_rect(d, k);
        EXPECT_EQ(outlines[static_cast<std::size_t>(k)].kind, "loop");
        expect_points_near(outlines[static_cast<std::size_t>(k)].points, corners(lo, hi),
                           "quadrant " + std::to_string(k));
      }
      // Its count, on a tag standing on its centre.
      const auto texts = canvas.of(palette::kText);
      ASSERT_EQ(texts.size(), static_cast<std::size_t>(cells));
      std::uint64_t total = 0;
      for (int k = 0; k < cells; ++k) {
        const auto& t = texts[static_cast<std::size_t>(k)];
        const auto [lo, hi] = quadrant_rect(d, k);
        EXPECT_EQ(t.kind, "label");
        EXPECT_EQ(t.text, std::to_string(d.quadrant_counts[static_cast<std::size_t>(k)]));
        expect_points_near(t.points, {Vec2{(lo.x + hi.x) / 2, (lo.y + hi.y) / 2}},
                           "count " + std::to_string(k));
        total += d.quadrant_counts[static_cast<std::size_t>(k)];
      }
      // One count per decision on a non-empty grid: never more than the steps run.
      EXPECT_GT(total, 0u);
      EXPECT_LE(total, run.controller.sim().metrics().steps);

      // The neighbours considered, outlined; the chosen one, filled, is among them.
      const auto marked = canvas.of(palette::kQuadrantNeighbour);
      ASSERT_EQ(marked.size(), d.quadrant_neighbours.size());
      ASSERT_FALSE(d.quadrant_neighbours.empty());
      for (std::size_t n = 0; n < marked.size(); ++n) {
        const auto [lo, hi] = quadrant_rect(d, d.quadrant_neighbours[n]);
        expect_points_near(marked[n].points, corners(lo, hi), "neighbour " + std::to_string(n));
      }
      ASSERT_GE(d.quadrant_chosen, 0);
      EXPECT_NE(
          std::find(d.quadrant_neighbours.begin(), d.quadrant_neighbours.end(), d.quadrant_chosen),
          d.quadrant_neighbours.end());
      const auto fill = canvas.of(palette::kQuadrantChosen);
      ASSERT_EQ(fill.size(), 1u);
      EXPECT_EQ(fill[0].kind, "rect");
      const auto [lo, hi] = quadrant_rect(d, d.quadrant_chosen);
      expect_points_near(fill[0].points, {lo, hi}, "chosen");
      // The chosen quadrant has the fewest counts of those considered (eq. 4.8's first key).
      for (int q : d.quadrant_neighbours) {
        EXPECT_LE(d.quadrant_counts[static_cast<std::size_t>(d.quadrant_chosen)],
                  d.quadrant_counts[static_cast<std::size_t>(q)]);
      }
      EXPECT_EQ(canvas.shapes.size(), cells * 2u + marked.size() + 1u);  // nothing else
      chosen_seen.insert(d.quadrant_chosen);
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
    int unfixed = 0;
    for (int s = 0; s < 40; ++s) {
      run.second();
      const StrategyDisplay d = run.controller.sim().strategy().display();
      ASSERT_TRUE(d.seek);
      ASSERT_GE(d.quadrant_chosen, 0);
      const RecordingCanvas canvas = run.draw(Overlay::seek);
      ASSERT_EQ(canvas.shapes.size(), 2u);  // the line and its tip
      const Vec2 belief = run.controller.sim().behaviour().belief().position;
      const auto [lo, hi] = quadrant_rect(d, d.quadrant_chosen);
      const Vec2 centre{(lo.x + hi.x) / 2, (lo.y + hi.y) / 2};
      EXPECT_EQ(canvas.shapes[0].kind, "line");
      EXPECT_EQ(canvas.shapes[0].colour, palette::kSeek);
      expect_points_near(canvas.shapes[0].points, {belief, centre}, "seek line");
      EXPECT_EQ(canvas.shapes[1].kind, "dot");
      expect_points_near(canvas.shapes[1].points, {centre}, "seek tip");
      // The strategy's vector was taken from the belief it decided from, one step before the
      // one drawn from: off a beacon fix (which moves the belief to the truth) the two differ by
      // at most that step's believed motion.
      if (!run.controller.sim().last().fix) {
        const Vec2 off = belief + *d.seek - centre;
        EXPECT_LE(std::hypot(off.x, off.y), run.spec->robot.move_rate / run.spec->step_rate + kEps);
        ++unfixed;
      }
    }
    EXPECT_GE(unfixed, 30);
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
  for (std::size_t k = 0; k < canvas.shapes.size(); ++k) {
    const auto& s = canvas.shapes[k];
    if (s.kind == "label") {
      first_label = std::min(first_label, k);
      last_label = k;
    }
    if (s.colour == palette::kObstacle || s.colour == palette::kSeek ||
        s.colour == palette::kQuadrantNeighbour || s.colour == palette::kTruePath)
      last_under = k;
    if (s.colour == palette::kRobot && first_robot == 0) first_robot = k;
  }
  ASSERT_LT(first_label, canvas.shapes.size());
  EXPECT_EQ(last_label - first_label + 1, 25u);  // all 25 together
  EXPECT_GT(first_label, last_under);
  EXPECT_LT(last_label, first_robot);
}

TEST(StrategyOverlays, RandomWalkAndWallFollowingDrawNoQuadrantsOrSeek) {
  for (const char* strategy : {"random-walk", "wall-following"}) {
    SCOPED_TRACE(strategy);
    StrategyRun run("example", strategy);
    for (int s = 0; s < 5; ++s) run.second();
    EXPECT_TRUE(run.draw(Overlay::quadrants).shapes.empty());
    EXPECT_TRUE(run.draw(Overlay::seek).shapes.empty());
  }
  StrategyRun walk("example", "random-walk");
  for (int s = 0; s < 5; ++s) walk.second();
  EXPECT_TRUE(walk.draw(Overlay::tracker).shapes.empty());
}

TEST(StrategyOverlays, DebugPanelShowsTheStrategysStatusLine) {
  for (const char* strategy :
       {"wall-following", "random-avoidance", "direct-quadrants", "implied-quadrants"}) {
    SCOPED_TRACE(strategy);
    StrategyRun run("example", strategy);
    for (int s = 0; s < 20; ++s) {
      run.second();
      const StrategyDisplay d = run.controller.sim().strategy().display();
      ASSERT_FALSE(d.status.empty());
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
      EXPECT_EQ(shown, d.status);
      EXPECT_LE(first->size(), 60u) << *first;  // one clause a line keeps the panel narrow
      if (d.quadrant_chosen >= 0) {  // the quadrant strategies name the quadrant they seek
        const std::string q = "heading for quadrant (" +
                              std::to_string(d.quadrant_chosen % d.quadrant_columns) + ", " +
                              std::to_string(d.quadrant_chosen / d.quadrant_columns) + ")";
        EXPECT_NE(d.status.find(q), std::string::npos) << d.status;
      }
    }
  }
}

}  // namespace
}  // namespace scout::viewer
