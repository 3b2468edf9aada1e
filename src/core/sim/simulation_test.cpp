#include "core/sim/simulation.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <cstring>
#include <memory>

#include "core/check.h"
#include "core/sim/step_clock.h"

namespace scout {
namespace {

std::shared_ptr<ScenarioSpec> small_world() {
  auto s = std::make_shared<ScenarioSpec>();
  s->environment.name = "unit";
  s->environment.width = 30;
  s->environment.height = 20;
  s->environment.obstacles = {
      {{{10, 5}, {14, 5}, {14, 9}, {10, 9}}, true},
      {{{20, 12}, {26, 12}, {26, 13}, {21, 13}, {21, 17}, {20, 17}}, false},
  };
  s->start = {{4, 4}, 0.3};
  s->runtime = 60;
  return s;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(Simulation, SameSeedSameStepsDifferentSeedDifferentSteps) {
  const auto spec = small_world();
  spec->stuck_time = 1e6;  // the whole minute, even if the walk gets wedged
  const auto env = build_environment(spec->environment);
  Simulation a(spec, env, 42), b(spec, env, 42), c(spec, env, 43);
  bool differs = false;
  while (!a.finished()) {
    const StepRecord& ra = a.step();
    const StepRecord& rb = b.step();
    const StepRecord& rc = c.step();
    ASSERT_TRUE(same_bits(ra.pose.position.x, rb.pose.position.x));
    ASSERT_TRUE(same_bits(ra.pose.position.y, rb.pose.position.y));
    ASSERT_TRUE(same_bits(ra.pose.heading, rb.pose.heading));
    ASSERT_TRUE(same_bits(ra.motion.actual, rb.motion.actual));
    ASSERT_EQ(ra.lidar.range, rb.lidar.range);
    differs |= ra.pose.position != rc.pose.position;
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(a.metrics().steps, 3600u);
  EXPECT_GT(a.metrics().collisions, 0u);  // 60 s of random walk in a 30×20 box bumps
}

TEST(Simulation, StepCountTimeAndBeamPhase) {
  auto spec = small_world();
  spec->runtime = 2.5;
  spec->step_rate = 40;
  spec->detector.lidar_rate = degrees_to_radians(100);
  const auto env = build_environment(spec->environment);
  Simulation run(spec, env, 7);
  EXPECT_EQ(run.total_steps(), 100u);
  std::uint64_t k = 0;
  while (!run.finished()) {
    const StepRecord& r = run.step();
    ++k;
    EXPECT_EQ(r.step, k);
    EXPECT_DOUBLE_EQ(r.time, static_cast<double>(k) / 40.0);
    // The beam turns with the robot: absolute angle = heading + k·rate·dt.
    const double expected =
        wrap_two_pi(r.pose.heading + static_cast<double>(k) * degrees_to_radians(100) / 40.0);
    const double diff = std::remainder(r.lidar.angle - expected, 2 * kPi);
    EXPECT_NEAR(diff, 0.0, 1e-9);
  }
  EXPECT_EQ(k, 100u);
}

TEST(Simulation, LidarMeasuresFromTheTruePoseAndPathLengthSumsMoves) {
  const auto spec = small_world();
  const auto env = build_environment(spec->environment);
  Simulation run(spec, env, 11);
  double path = 0;
  while (!run.finished()) {
    const StepRecord& r = run.step();
    ASSERT_TRUE(r.lidar.range.has_value());  // walls guarantee a hit
    const auto hit = env->cast(r.pose.position, direction(r.lidar.angle));
    EXPECT_EQ(*r.lidar.range, hit->distance);
    EXPECT_EQ(r.lidar.beacon, hit->beacon);
    const bool move =
        r.command.kind == CommandKind::forward || r.command.kind == CommandKind::backward;
    if (move && !r.motion.collided) path += std::abs(r.motion.actual);
    EXPECT_LE(r.command.amount,
              (r.command.kind == CommandKind::left || r.command.kind == CommandKind::right)
                  ? spec->robot.turn_rate / spec->step_rate + 1e-15
                  : spec->robot.move_rate / spec->step_rate + 1e-15);
  }
  EXPECT_NEAR(run.metrics().path_length, path, 1e-9 * path);
}

TEST(Simulation, MaxRangeHidesFarHits) {
  auto spec = small_world();
  spec->detector.max_range = 3.0;
  const auto env = build_environment(spec->environment);
  Simulation run(spec, env, 5);
  int misses = 0, hits = 0;
  for (int i = 0; i < 600; ++i) {
    const StepRecord& r = run.step();
    if (r.lidar.range) {
      ++hits;
      EXPECT_LE(*r.lidar.range, 3.0);
    } else {
      ++misses;
      EXPECT_FALSE(r.lidar.beacon);
      EXPECT_GT(env->cast(r.pose.position, direction(r.lidar.angle))->distance, 3.0);
    }
  }
  EXPECT_GT(misses, 0);
  EXPECT_GT(hits, 0);
}

TEST(Simulation, StartPoseDefects) {
  const auto spec = small_world();
  const auto env = build_environment(spec->environment);
  EXPECT_FALSE(start_pose_defect(*env, spec->robot, {{4, 4}, 0}));
  EXPECT_TRUE(start_pose_defect(*env, spec->robot, {{12, 7}, 0}));   // inside the beacon
  EXPECT_TRUE(start_pose_defect(*env, spec->robot, {{0.5, 4}, 0}));  // sticks out of the border
  EXPECT_TRUE(start_pose_defect(*env, spec->robot, {{9.2, 7}, 0}));  // front overlaps the beacon
}

// The accumulator: whatever the frame pacing, the number of steps run after T seconds of real time
// is floor(T·speed / dt) (up to one step of rounding), and the states are the same run's states.
TEST(StepClock, FramePacingDoesNotChangeTheTrajectory) {
  const auto spec = small_world();
  const auto env = build_environment(spec->environment);
  const double dt = 1.0 / spec->step_rate;
  Simulation reference(spec, env, 99);
  for (int i = 0; i < 1200; ++i) reference.step();

  for (const auto& [frame, speed] :
       {std::pair{1.0 / 60, 1.0}, {1.0 / 144, 1.0}, {1.0 / 23, 2.0}, {0.1, 5.0}, {0.037, 10.0}}) {
    StepClock clock(dt);
    Simulation run(spec, env, 99);
    std::int64_t steps = 0;
    while (steps < 1200) {
      const std::int64_t due =
          std::min<std::int64_t>(clock.advance(frame, speed, 1000), 1200 - steps);
      for (std::int64_t k = 0; k < due; ++k) run.step();
      steps += due;
    }
    EXPECT_EQ(run.pose(), reference.pose()) << frame << " " << speed;
  }
}

TEST(StepClock, CountsStepsAndCapsSlowFrames) {
  StepClock clock(0.25);
  EXPECT_EQ(clock.advance(0.6, 1.0, 100), 2);
  EXPECT_NEAR(clock.fraction(), 0.4, 1e-12);
  EXPECT_EQ(clock.advance(0.15, 1.0, 100), 1);  // 0.1 + 0.15 = 0.25
  EXPECT_EQ(clock.advance(100.0, 1.0, 3), 3);   // capped; the surplus is dropped
  EXPECT_EQ(clock.fraction(), 0.0);
  EXPECT_EQ(clock.advance(0.1, 10.0, 100), 4);
}

}  // namespace
}  // namespace scout

namespace scout {
namespace {

TEST(Simulation, InvalidSpecsAreRejectedByAlwaysOnChecks) {
  auto spec = small_world();
  const auto env = build_environment(spec->environment);
  spec->step_rate = std::nan("");
  EXPECT_THROW(Simulation(spec, env, 1), InvariantError);
  spec->step_rate = 60;
  spec->runtime = -1;
  EXPECT_THROW(Simulation(spec, env, 1), InvariantError);
  spec->runtime = 1;
  spec->strategy = "no-such-strategy";
  EXPECT_THROW(Simulation(spec, env, 1), InvariantError);
  EXPECT_THROW(Environment(std::numeric_limits<double>::infinity(), 10, {}), InvariantError);
}

}  // namespace
}  // namespace scout

namespace scout {
namespace {

// The wiring of docs/overview.md#the-step-loop: after a run with many fixes, every record's
// measured point, as re-derived from its current (smoothed) position, is exactly the grid's point
// for it, and the grid equals a fresh one built from those points.
TEST(Simulation, GridHoldsEveryRecordsCurrentPoint) {
  const auto spec = small_world();
  const auto env = build_environment(spec->environment);
  Simulation sim(spec, env, 21);
  while (!sim.finished()) sim.step();
  ASSERT_GT(sim.metrics().fixes, 10u);
  const Behaviour& b = sim.behaviour();
  const auto records = b.localisation().records();
  const auto points = b.grid().points();
  GridModel fresh(spec->grid);
  std::size_t mapped = 0, smoothed = 0;
  for (std::size_t k = 0; k < records.size(); ++k) {
    const auto p = records[k].measured_point();
    ASSERT_EQ(b.first_points()[k + 1] - b.first_points()[k], p.has_value() ? 1u : 0u) << k;
    if (!p) continue;
    const MappedPoint& g = points[b.first_points()[k]];
    ASSERT_EQ(g.mean, *p) << "record " << k;
    ASSERT_EQ(g.var_x, records[k].var_x);
    ASSERT_EQ(g.var_y, records[k].var_y);
    fresh.map_point(g.mean, g.var_x, g.var_y);
    ++mapped;
    smoothed += records[k].var_x > 0 && k + 1 < records.size() && records[k + 1].var_x == 0;
  }
  EXPECT_EQ(mapped, points.size());
  EXPECT_GT(smoothed, 0u);
  // Mapped afresh in id order the points reach the same granularity here (the split rule sees
  // them in the same order), and then every cell is equal.
  ASSERT_EQ(fresh.cell_size(), b.grid().cell_size());
  std::vector<double> a, c;
  b.grid().copy_values(a);
  fresh.copy_values(c);
  EXPECT_EQ(a, c);
  EXPECT_EQ(b.grid().completeness(), fresh.completeness());
  // The per-second samples: one per whole second, each the state at that step.
  ASSERT_EQ(sim.samples().size(), 60u);
  EXPECT_EQ(sim.samples().back().time, 60.0);
  EXPECT_EQ(sim.samples().back().completeness, sim.metrics().completeness);
}

TEST(Behaviour, CollisionQueryUsesTheBeliefAndTheGrid) {
  RobotParams robot;
  robot.width = 2;
  robot.height = 1;
  robot.noise = 0;
  Behaviour b(robot, {{5, 5}, 0}, GridParams{0.5, 0.5, 1.0});
  // Certain readings straight ahead map a wall of cells at x ∈ [6.5, 7).
  for (int k = 0; k < 20; ++k) {
    LidarReading reading;
    reading.range = 1.6;
    reading.angle = 0;
    b.update(static_cast<std::uint64_t>(k + 1), Command::none(), {}, reading, 0.0, {{5, 5}, 0});
  }
  EXPECT_EQ(b.collision(Command::forward(0.2)), 0.0);  // front reaches 6.2: free cells
  EXPECT_EQ(b.collision(Command::forward(0.6)), 1.0);  // front reaches 6.6: the wall, clamped
  EXPECT_EQ(b.collision(Command::backward(0.6)), 0.0);
  EXPECT_EQ(b.collision(Command::none()), 0.0);
}

/// A box 2.2 × 1.8 inside out: the 2 × 1.5 robot fits with 0.1 to spare lengthwise and
/// 0.15 across, too narrow to turn (its half-diagonal is 1.25).
std::shared_ptr<ScenarioSpec> wedged(const std::string& strategy) {
  auto s = std::make_shared<ScenarioSpec>();
  s->environment.name = "trap";
  s->environment.width = 20;
  s->environment.height = 10;
  // A frame around the pocket [9, 11.2] × [4, 5.8]: four bars.
  s->environment.obstacles = {
      {{{8, 3}, {12.2, 3}, {12.2, 4}, {8, 4}}, false},
      {{{8, 5.8}, {12.2, 5.8}, {12.2, 6.8}, {8, 6.8}}, false},
      {{{8, 4}, {9, 4}, {9, 5.8}, {8, 5.8}}, false},
      {{{11.2, 4}, {12.2, 4}, {12.2, 5.8}, {11.2, 5.8}}, false},
  };
  s->start = {{10.1, 4.9}, 0.0};
  s->strategy = strategy;
  s->runtime = 60;
  return s;
}

TEST(Simulation, AWedgedRobotExitsEarlyAtExactlyTheStuckTime) {
  for (const StrategyInfo& info : strategies()) {
    SCOPED_TRACE(info.name);
    const auto spec = wedged(info.name);
    const auto env = build_environment(spec->environment);
    ASSERT_FALSE(start_pose_defect(*env, spec->robot, spec->start));
    Simulation run(spec, env, 5);
    double farthest = 0;
    while (!run.finished()) {
      run.step();
      farthest = std::max(farthest, length(run.pose().position - spec->start.position));
    }
    EXPECT_LT(farthest, 0.2);
    if (info.name == "frontier") {
      // Its map of the pocket has no frontier left after the first beams: complete, not stuck.
      EXPECT_TRUE(run.metrics().complete);
      EXPECT_FALSE(run.metrics().early_exit);
      continue;
    }
    // It can never get 2 (its width) from where it started, so the anchor never moves and the
    // test ends at step 10 s × 60 Hz = 600.
    EXPECT_TRUE(run.metrics().early_exit);
    EXPECT_EQ(run.metrics().steps, 600u);
    EXPECT_DOUBLE_EQ(run.metrics().exit_time, 10.0);
    EXPECT_DOUBLE_EQ(run.metrics().sim_time, 10.0);
  }
}

TEST(Simulation, StuckDistanceAndTimeAreConfigurable) {
  auto spec = wedged("random-walk");
  spec->stuck_time = 2.5;
  const auto env = build_environment(spec->environment);
  Simulation quick(spec, env, 5);
  while (!quick.finished()) quick.step();
  EXPECT_EQ(quick.metrics().steps, 150u);
  spec = wedged("random-walk");
  spec->stuck_distance = 0.01;  // the noisy jiggle in the pocket counts as moving
  Simulation jiggle(spec, env, 5);
  while (!jiggle.finished()) jiggle.step();
  EXPECT_GT(jiggle.metrics().steps, 600u);
}

// A lidar run: scans on the scheduled steps only, each a beacon sighting when any beam sees a
// beacon, every range a mapped point of its step at the belief plus the range along the believed
// heading plus the beam's bearing, and the viewer's beams the latest scan between scans.
TEST(Simulation, ALidarMapsEveryRangeOfEachScan) {
  auto spec = std::make_shared<ScenarioSpec>(*small_world());
  spec->lidar_beams = 24;
  spec->lidar.rate = 12;  // every fifth step at 60 Hz
  spec->lidar.max_range = 8;
  spec->runtime = 20;
  spec->stuck_time = 1e6;
  const auto env = build_environment(spec->environment);
  Simulation sim(spec, env, 5);
  std::size_t points = 0, fixes = 0, sightings = 0;
  while (!sim.finished()) {
    const StepRecord& r = sim.step();
    const bool scan = (r.step - 1) % 5 == 0;
    ASSERT_EQ(r.scan.size(), scan ? 24u : 0u) << r.step;
    ASSERT_EQ(sim.shown_beams().size(), 24u);
    if (!scan) continue;
    const bool sighted = std::any_of(r.scan.begin(), r.scan.end(),
                                     [](const Beam& b) { return b.range && b.beacon; });
    sightings += sighted;
    fixes += r.fix;
    ASSERT_EQ(r.fix, sighted) << r.step;
    const auto first = sim.behaviour().first_points();
    const std::size_t k = first.size() - 2;  // this step's record
    std::size_t id = first[k];
    for (const Beam& b : r.scan) {
      if (!b.range) continue;
      // Before any later smoothing, the point is exactly the belief's.
      const Vec2 want =
          r.belief.position + *b.range * direction(wrap_two_pi(r.belief.heading + b.bearing));
      ASSERT_EQ(sim.behaviour().grid().points()[id].mean, want) << r.step;
      ++id;
      ++points;
    }
    ASSERT_EQ(id, first[k + 1]);
  }
  EXPECT_EQ(sim.behaviour().grid().points().size(), points);
  EXPECT_GT(points, 1000u);
  EXPECT_GT(sightings, 0u);
  EXPECT_EQ(fixes, sim.metrics().fixes);
  EXPECT_GT(sim.behaviour().occupancy().known_cells(), 100u);
}

}  // namespace
}  // namespace scout

namespace scout {
namespace {

// Past kMaxSamples per-second samples (docs/model.md#memory), every other one goes and the
// interval doubles: at 1 Hz, 2^16 + 10 seconds leave the even seconds up to 2^16, then every
// second one after.
// The occupancy map is built only when something needs it (docs/sensors.md); it never changes
// a run: the same seed gives the same steps and metrics with it and without.
TEST(Simulation, TheOccupancyMapIsBuiltOnlyWhenWantedAndChangesNothing) {
  const auto spec = small_world();
  spec->runtime = 20;
  const auto env = build_environment(spec->environment);
  EXPECT_FALSE(occupancy_wanted(*spec));
  auto with = std::make_shared<ScenarioSpec>(*spec);
  with->build_occupancy = true;
  EXPECT_TRUE(occupancy_wanted(*with));
  auto cell = std::make_shared<ScenarioSpec>(*spec);
  cell->occupancy_cell = 0.25;
  EXPECT_TRUE(occupancy_wanted(*cell));
  auto lidar = std::make_shared<ScenarioSpec>(*spec);
  lidar->lidar_beams = 8;
  EXPECT_TRUE(occupancy_wanted(*lidar));

  Simulation a(spec, env, 7), b(with, env, 7);
  while (!a.finished()) {
    const StepRecord ra = a.step();
    const StepRecord& rb = b.step();
    ASSERT_TRUE(same_bits(ra.pose.position.x, rb.pose.position.x)) << ra.step;
    ASSERT_TRUE(same_bits(ra.belief.position.y, rb.belief.position.y)) << ra.step;
  }
  ASSERT_TRUE(b.finished());
  EXPECT_FALSE(a.behaviour().builds_occupancy());
  EXPECT_EQ(a.behaviour().occupancy().known_cells(), 0u);
  EXPECT_TRUE(b.behaviour().builds_occupancy());
  EXPECT_GT(b.behaviour().occupancy().known_cells(), 100u);
  EXPECT_TRUE(same_bits(a.metrics().completeness, b.metrics().completeness));
  EXPECT_TRUE(same_bits(a.metrics().accuracy, b.metrics().accuracy));
  EXPECT_TRUE(same_bits(a.metrics().coverage, b.metrics().coverage));
}

// The occupancy map's F1s (docs/truth.md): NULL without the map; with it, the scores over the
// environment's extent, which any larger window of the lattice gives too (the cells beyond the
// extent are not scored, the unknown ones claim nothing).
TEST(Simulation, TheOccupancyScoresExistOnlyWithTheMap) {
  auto spec = std::make_shared<ScenarioSpec>(*small_world());
  spec->runtime = 20;
  const auto env = build_environment(spec->environment);
  Simulation thesis(spec, env, 3);
  while (!thesis.finished()) thesis.step();
  EXPECT_FALSE(thesis.metrics().occupancy_f1.has_value());
  EXPECT_FALSE(thesis.metrics().free_f1.has_value());

  spec->lidar_beams = 90;
  spec->lidar.max_range = 12;
  Simulation lidar(spec, env, 3);
  while (!lidar.finished()) lidar.step();
  const OccupancyGrid& g = lidar.behaviour().occupancy();
  std::vector<CellClass> classes;
  g.copy_classes(0, 0, g.lattice_columns(), g.lattice_rows(), classes);
  std::vector<std::uint8_t> values;
  for (CellClass k : classes) values.push_back(static_cast<std::uint8_t>(k));
  const OccupancyScore whole =
      score_occupancy(*env, env->lower_left(), env->width(), env->height(),
                      {g.anchor(), g.cell_size(), g.lattice_columns(), g.lattice_rows(), values});
  ASSERT_TRUE(lidar.metrics().occupancy_f1.has_value());
  ASSERT_TRUE(lidar.metrics().free_f1.has_value());
  EXPECT_EQ(*lidar.metrics().occupancy_f1, whole.occupied.f1);
  EXPECT_EQ(*lidar.metrics().free_f1, whole.free.f1);
  // A lidar sweeping the small world for 20 s claims most of its free space correctly.
  EXPECT_GT(whole.free.cells, 2000u);
  EXPECT_GT(whole.free.f1, 0.5);
  EXPECT_GT(whole.occupied.true_positive, 10u);
}

TEST(SimulationMemory, MapSamplesAreThinnedToHalfTheRateAtTheirCap) {
  auto spec = small_world();
  spec->step_rate = 1;
  spec->runtime = static_cast<double>(Simulation::kMaxSamples + 10);
  spec->stuck_time = 1e9;
  const auto env = build_environment(spec->environment);
  Simulation sim(spec, env, 5);
  std::vector<MapSample> expected;
  while (!sim.finished()) {
    const StepRecord& r = sim.step();
    const auto t = static_cast<std::uint64_t>(r.time);
    if (t % 2 == 0) expected.push_back({r.time, r.completeness, r.accuracy});
  }
  ASSERT_EQ(sim.metrics().steps, Simulation::kMaxSamples + 10);
  ASSERT_EQ(sim.samples().size(), expected.size());
  EXPECT_EQ(sim.samples().size(), Simulation::kMaxSamples / 2 + 5);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    ASSERT_EQ(sim.samples()[k].time, expected[k].time) << k;
    ASSERT_EQ(sim.samples()[k].completeness, expected[k].completeness) << k;
  }
}

}  // namespace
}  // namespace scout
