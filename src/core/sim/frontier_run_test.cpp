// The frontier strategy in whole runs: completion ends the test with exit reason `complete`.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/sim/simulation.h"

namespace scout {
namespace {

/// A 20 × 10 box split by a wall from the floor to y = 6 at x ∈ [8, 9] (the right half hidden
/// from the start), a 360° lidar of 180 beams at 10 Hz, the frontier strategy.
std::shared_ptr<ScenarioSpec> box_with_lidar() {
  auto s = std::make_shared<ScenarioSpec>();
  s->environment.name = "box";
  s->environment.width = 20;
  s->environment.height = 10;
  s->environment.obstacles = {{{{8, 0}, {9, 0}, {9, 6}, {8, 6}}, false}};
  s->start = {{3, 3}, 0.0};
  s->runtime = 120;
  s->strategy = "frontier";
  s->lidar_beams = 180;
  s->lidar.beams = 180;
  return s;
}

TEST(FrontierRun, AHiddenHalfIsExploredThenTheTestEnds) {
  const auto spec = box_with_lidar();
  const auto env = build_environment(spec->environment);
  Simulation a(spec, env, 5);
  a.step();
  EXPECT_LT(a.last().coverage, 0.8);  // the first scan sees the left half only
  while (!a.finished()) a.step();
  const RunMetrics& m = a.metrics();
  EXPECT_TRUE(m.complete);
  EXPECT_FALSE(m.early_exit);
  EXPECT_LT(m.sim_time, spec->runtime);
  EXPECT_GT(m.sim_time, 1.0);   // it had to drive round the wall
  EXPECT_GE(m.coverage, 0.99);  // and saw the hidden half before it stopped
  const RunRecord r = record_of(m);
  const RunField* reason = find_field(run_schema(), "exit_reason");
  ASSERT_NE(reason, nullptr);
  EXPECT_EQ(std::get<std::string>(reason->get(r)), "complete");
  // The same seed: the same run.
  Simulation b(spec, env, 5);
  while (!b.finished()) b.step();
  EXPECT_EQ(b.metrics().steps, m.steps);
  EXPECT_EQ(b.pose().position, a.pose().position);
}

// The right half is seen through a gap of 1 unit in the dividing wall, narrower than the robot
// (2 × 1.5): frontiers are left that no path reaches. The robot looks round a whole turn on the
// spot (4 s at 90°/s) for the map to open a way, and then ends the test complete; it did not
// stop at the first plan that found nothing reachable.
TEST(FrontierRun, UnreachableFrontiersEndTheTestAfterAWholeTurnOnTheSpot) {
  auto spec = box_with_lidar();
  spec->environment.obstacles = {{{{8, 0}, {9, 0}, {9, 4.5}, {8, 4.5}}, false},
                                 {{{8, 5.5}, {9, 5.5}, {9, 10}, {8, 10}}, false}};
  const auto env = build_environment(spec->environment);
  Simulation a(spec, env, 5);
  double last_move = 0.0;     // when the robot last drove
  double turned_after = 0.0;  // radians turned on the spot since then
  while (!a.finished()) {
    a.step();
    const CommandKind k = a.last().command.kind;
    if (k == CommandKind::forward || k == CommandKind::backward) {
      last_move = a.last().time;
      turned_after = 0.0;
    } else if (k == CommandKind::left || k == CommandKind::right) {
      turned_after += a.last().command.amount;
    }
  }
  const RunMetrics& m = a.metrics();
  EXPECT_TRUE(m.complete);
  EXPECT_FALSE(m.early_exit);
  EXPECT_LT(m.coverage, 0.95);  // the right half is not all seen through the gap
  EXPECT_GE(turned_after, 2 * kPi - 1e-9);
  EXPECT_GE(m.sim_time - last_move, 4.0 - 1e-9);
}

TEST(FrontierRun, ExitReasonOfEachEnding) {
  const RunField* reason = find_field(run_schema(), "exit_reason");
  ASSERT_NE(reason, nullptr);
  RunRecord r;
  EXPECT_TRUE(std::holds_alternative<std::monostate>(reason->get(r)));
  r.early_exit = true;
  EXPECT_EQ(std::get<std::string>(reason->get(r)), "stuck");
  RunRecord back;
  reason->set(back, FieldValue(std::string("complete")));
  EXPECT_TRUE(back.complete);
  EXPECT_FALSE(back.early_exit);
}

}  // namespace
}  // namespace scout
