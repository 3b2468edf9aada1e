#include "viewer/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/behaviour/behaviour.h"
#include "io/config.h"
#include "viewer/recording_canvas.h"

namespace scout::viewer {
namespace {

class Scene : public ::testing::Test {
 protected:
  Scene() : config_(io::load_config(std::string(SCOUT_SOURCE_DIR) + "/configs/example.xml")) {
    spec_ = std::make_shared<const ScenarioSpec>(config_.scenario);
    env_ = build_environment(spec_->environment);
  }
  io::Config config_;
  std::shared_ptr<const ScenarioSpec> spec_;
  std::shared_ptr<const Environment> env_;
};

TEST_F(Scene, RobotIsDrawnLastAtTheTruePose) {
  SimController c(spec_, env_, 0);
  c.frame(0.2);
  const SceneCache cache(*env_);
  RecordingCanvas canvas;
  draw_world(c, OverlaySet::all(), cache, canvas);
  // The last three shapes are the robot: body, front edge, believed outline.
  ASSERT_GE(canvas.shapes.size(), 3u);
  const auto& body = canvas.shapes[canvas.shapes.size() - 3];
  EXPECT_EQ(body.colour, palette::kRobot);
  const auto expected = footprint(c.sim().pose(), spec_->robot.width, spec_->robot.height);
  ASSERT_EQ(body.points.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(body.points[k], expected[k]);
  EXPECT_EQ(canvas.shapes.back().colour, palette::kBelief);
}

TEST_F(Scene, EachOverlayDrawsOnlyWhenOn) {
  SimController c(spec_, env_, 0);
  c.set_speed(Speed::x10);
  for (int i = 0; i < 40; ++i) c.frame(0.1);  // 40 s: points mapped, beacon fixes
  const SceneCache cache(*env_);
  RecordingCanvas none;
  draw_world(c, OverlaySet{}, cache, none);
  EXPECT_TRUE(none.shapes.empty());

  std::size_t triangles = 0, beacon_triangles = 0;
  for (std::size_t k = 0; k < env_->obstacles().size(); ++k) {
    (env_->obstacles()[k].beacon ? beacon_triangles : triangles) += cache.triangles[k].size();
  }
  ASSERT_GT(beacon_triangles, 0u);
  OverlaySet s;
  s.set(Overlay::obstacles, true);
  RecordingCanvas obstacles;
  draw_world(c, s, cache, obstacles);
  EXPECT_EQ(obstacles.count(palette::kObstacle), triangles + beacon_triangles);
  s.set(Overlay::beacons, true);
  RecordingCanvas both;
  draw_world(c, s, cache, both);
  EXPECT_EQ(both.count(palette::kObstacle), triangles);
  EXPECT_EQ(both.count(palette::kBeacon), beacon_triangles);

  OverlaySet m;
  m.set(Overlay::mappings, true);
  RecordingCanvas mapped;
  draw_world(c, m, cache, mapped);
  EXPECT_EQ(mapped.count(palette::kMapping), c.sim().behaviour().grid().points().size());
  EXPECT_GT(mapped.shapes.size(), 0u);

  OverlaySet g;
  g.set(Overlay::grid, true);
  RecordingCanvas grid;
  draw_world(c, g, cache, grid);
  const GridModel& model = c.sim().behaviour().grid();
  std::size_t nonzero = 0;
  for (int j = model.j0(); j < model.j0() + model.rows(); ++j)
    for (int i = model.i0(); i < model.i0() + model.columns(); ++i)
      nonzero += model.value(i, j) > 0;
  EXPECT_EQ(grid.shapes.size(), nonzero);
  EXPECT_NEAR(static_cast<double>(nonzero), model.completeness() * model.columns() * model.rows(),
              1e-9 * static_cast<double>(nonzero));

  OverlaySet p;
  p.set(Overlay::path, true);
  RecordingCanvas path;
  draw_world(c, p, cache, path);
  ASSERT_EQ(path.shapes.size(), 2u);
  EXPECT_EQ(path.shapes[0].points, c.true_path());
  EXPECT_EQ(path.shapes[1].points.size(), c.sim().behaviour().localisation().records().size());
}

TEST_F(Scene, CollisionCellsSumToTheCollisionQuery) {
  SimController c(spec_, env_, 0);
  c.set_speed(Speed::x10);
  const double forward = spec_->robot.move_rate / spec_->step_rate;
  int checked = 0, positive = 0;
  for (int frame = 0; frame < 60; ++frame) {
    c.frame(0.1);
    const auto cells = collision_cells(c.sim());
    const GridModel& grid = c.sim().behaviour().grid();
    double sum = 0;
    for (CellIndex cell : cells) sum += grid.value(cell.i, cell.j);
    // The behaviour's own query (docs/overview.md#collision-query) over the same move: min(1, Σ p).
    const double query = c.sim().behaviour().collision(Command::forward(forward));
    EXPECT_NEAR(std::min(1.0, sum), query, 1e-12);
    // No duplicates, and none of them under the footprint now.
    std::vector<CellIndex> before;
    grid.overlay(footprint(c.sim().behaviour().belief(), spec_->robot.width, spec_->robot.height),
                 before);
    for (std::size_t a = 0; a < cells.size(); ++a) {
      EXPECT_EQ(std::find(before.begin(), before.end(), cells[a]), before.end());
      for (std::size_t b = a + 1; b < cells.size(); ++b) EXPECT_FALSE(cells[a] == cells[b]);
    }
    ++checked;
    positive += query > 0;
  }
  EXPECT_EQ(checked, 60);
  EXPECT_GT(positive, 0);  // the walk meets mapped cells in 6 minutes' worth of frames
}

TEST_F(Scene, DebugLinesShowTimePoseAndBelief) {
  SimController c(spec_, env_, 0);
  c.frame(0.2);
  const auto lines = debug_lines(c);
  ASSERT_GE(lines.size(), 8u);
  EXPECT_NE(lines[1].find("time 0.200 s  step 12 / "), std::string::npos) << lines[1];
  char pose[64];
  std::snprintf(pose, sizeof pose, "(%.3f, %.3f)", c.sim().pose().position.x,
                c.sim().pose().position.y);
  EXPECT_NE(lines[2].find(pose), std::string::npos) << lines[2];
  EXPECT_NE(lines[0].find(std::to_string(c.sim().seed())), std::string::npos);
}

TEST(Graph, XAxisSpreadsTheDataOverTheWidth) {
  EXPECT_EQ(graph_x_axis(0).max, 1.0);
  EXPECT_EQ(graph_x_axis(37).max, 37.0);
  EXPECT_EQ(graph_x_axis(37).tick, 10.0);
  EXPECT_EQ(graph_x_axis(120).tick, 20.0);
  EXPECT_EQ(nice_tick(1, 6), 0.2);
  EXPECT_EQ(nice_tick(6, 6), 1.0);
  EXPECT_EQ(nice_tick(7, 6), 2.0);
  EXPECT_EQ(nice_tick(25, 6), 5.0);
  EXPECT_EQ(nice_tick(600, 6), 100.0);
  for (double span : {1.0, 3.0, 17.0, 120.0, 999.0, 12345.0}) {
    const double t = nice_tick(span, 6);
    EXPECT_LE(span / t, 6 + 1e-9);
    EXPECT_GT(span / t, 2.0 - 1e-9);  // never needlessly coarse: the next smaller nice step fails
  }
}

}  // namespace
}  // namespace scout::viewer
