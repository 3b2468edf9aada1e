// The ground truth's overlay (docs/viewer.md#overlays) on a small constructed world, against
// hand-computed rectangles and against the truth grid cell by cell.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/config.h"
#include "viewer/recording_canvas.h"
#include "viewer/scene.h"

namespace scout::viewer {
namespace {

/// configs/example.xml with a 12 × 8 world holding one 2 × 4 box, truth cells of `cell`.
std::string small_world(double cell) {
  std::ifstream in(std::string(SCOUT_SOURCE_DIR) + "/configs/example.xml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto env0 = text.find("<environment width=\"50\"");
  const auto env1 = text.find("</environment>");
  text.replace(env0, env1 + 14 - env0,
               R"(<environment width="12" height="8"><polygon><vertex x="4" y="2"/>)"
               R"(<vertex x="6" y="2"/><vertex x="6" y="6"/><vertex x="4" y="6"/>)"
               R"(</polygon></environment>)");
  const std::string start = R"(<vertex x="5" y="5" angle="0"/>)";
  text.replace(text.find(start), start.size(), R"(<vertex x="2" y="2" angle="90"/>)");
  char truth[64];
  std::snprintf(truth, sizeof truth, "<tests>1</tests><truthCell>%g</truthCell>", cell);
  text.replace(text.find("<tests>1</tests>"), 16, truth);
  return text;
}

class TruthOverlay : public ::testing::Test {
 protected:
  TruthOverlay() {
    // One file per test and process: ctest runs tests in parallel.
    path_ = std::filesystem::temp_directory_path() /
            ("scout-truth-overlay-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".xml");
  }
  ~TruthOverlay() override { std::filesystem::remove(path_); }
  io::Config load(double cell) {
    std::ofstream(path_) << small_world(cell);
    return io::load_config(path_.string());
  }
  std::filesystem::path path_;
};

TEST_F(TruthOverlay, DrawsEachRowsRunsOfObservedCellsAndNothingElse) {
  const io::Config config = load(1.0);
  const auto env = build_environment(config.scenario.environment);
  TruthGrid truth = *build_truth(config.scenario, *env);
  ASSERT_EQ(truth.columns(), 12);
  ASSERT_EQ(truth.rows(), 8);
  RecordingCanvas empty;
  draw_truth(truth, empty);
  EXPECT_TRUE(empty.shapes.empty());
  // Row 0 end to end; row 3 through the box (cells 4 and 5 are not free).
  truth.observe({0.5, 0.5}, {11.5, 0.5});
  truth.observe({0.5, 3.5}, {11.5, 3.5});
  RecordingCanvas canvas;
  draw_truth(truth, canvas);
  ASSERT_EQ(canvas.shapes.size(), 3u);
  const std::vector<std::pair<Vec2, Vec2>> want = {
      {{0, 0}, {12, 1}}, {{0, 3}, {4, 4}}, {{6, 3}, {12, 4}}};
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(canvas.shapes[k].kind, "rect");
    EXPECT_EQ(canvas.shapes[k].colour, palette::kTruthCell);
    EXPECT_EQ(canvas.shapes[k].points[0], want[k].first) << k;
    EXPECT_EQ(canvas.shapes[k].points[1], want[k].second) << k;
  }
}

TEST_F(TruthOverlay, CoversExactlyTheObservedCellsOfARun) {
  const io::Config config = load(0.25);
  const auto spec = std::make_shared<const ScenarioSpec>(config.scenario);
  const auto env = build_environment(spec->environment);
  SimController c(spec, env, 0);
  c.set_speed(Speed::x10);
  for (int i = 0; i < 30; ++i) c.frame(0.1);  // 30 s
  const TruthGrid& truth = c.sim().truth();
  ASSERT_GT(truth.observed_count(), 100u);
  ASSERT_LT(truth.observed_count(), truth.reachable_count());  // a test with cells of each kind
  OverlaySet on;
  on.set(Overlay::truth, true);
  RecordingCanvas canvas;
  draw_world(c, on, SceneCache(*env), canvas);
  ASSERT_EQ(canvas.count(palette::kTruthCell), canvas.shapes.size());
  // Every cell's centre is inside exactly one rectangle when observed, none otherwise; the
  // rectangles' areas add up to the observed cells'.
  const Lattice& l = truth.lattice();
  double area = 0;
  for (const auto& s : canvas.shapes)
    area += (s.points[1].x - s.points[0].x) * (s.points[1].y - s.points[0].y);
  EXPECT_NEAR(area, static_cast<double>(truth.observed_count()) * l.cell * l.cell, 1e-9);
  for (int j = 0; j < l.rows; ++j) {
    for (int i = 0; i < l.columns; ++i) {
      const Vec2 p{l.edge_x(i) + l.cell / 2, l.edge_y(j) + l.cell / 2};
      int inside = 0;
      for (const auto& s : canvas.shapes) {
        inside += p.x > s.points[0].x && p.x < s.points[1].x && p.y > s.points[0].y &&
                  p.y < s.points[1].y;
      }
      ASSERT_EQ(inside, truth.observed(i, j) ? 1 : 0) << i << "," << j;
    }
  }
  // Off by default.
  EXPECT_FALSE(OverlaySet::from_config(config.display.overlays).on(Overlay::truth));
}

}  // namespace
}  // namespace scout::viewer
