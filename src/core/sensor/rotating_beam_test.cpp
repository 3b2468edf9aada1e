// The rotating single beam behind the sensor interface against the detector as it was before the
// interface (the phase advanced in the step, one cast, one Gaussian per hit), re-derived here.

#include "core/sensor/rotating_beam.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "core/sim/simulation.h"

namespace scout {
namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

std::shared_ptr<ScenarioSpec> world(double max_range, double range_noise) {
  auto s = std::make_shared<ScenarioSpec>();
  s->environment.name = "beam";
  s->environment.width = 30;
  s->environment.height = 20;
  s->environment.obstacles = {
      {{{10, 5}, {14, 5}, {14, 9}, {10, 9}}, true},
      {{{20, 12}, {26, 12}, {26, 13}, {21, 13}, {21, 17}, {20, 17}}, false},
  };
  s->start = {{4, 4}, 0.3};
  s->runtime = 60;
  s->stuck_time = 1e6;
  s->detector.lidar_rate = degrees_to_radians(137);
  s->detector.max_range = max_range;
  s->detector.range_noise = range_noise;
  return s;
}

TEST(RotatingBeam, BeamsOfARunAreTheOldDetectorsReadingsBitForBit) {
  struct Case {
    double max_range, range_noise;
  };
  for (const Case k : {Case{std::numeric_limits<double>::infinity(), 0.0}, Case{6.0, 0.01}}) {
    SCOPED_TRACE(k.max_range);
    const auto spec = world(k.max_range, k.range_noise);
    const auto env = build_environment(spec->environment);
    Simulation sim(spec, env, 11);
    Rng sensor(11, Stream::sensor);  // the run's sensor stream, replayed
    double phase = 0.0;
    std::size_t hits = 0, misses = 0, beacons = 0;
    while (!sim.finished()) {
      const StepRecord& r = sim.step();
      // The old step: φ advanced relative to the heading, then one cast from the true centre
      // along θ + φ, the range noised (clamped at 0) when there is a hit.
      phase = wrap_two_pi(phase + spec->detector.lidar_rate * sim.dt());
      const double angle = wrap_two_pi(r.pose.heading + phase);
      const auto hit = env->cast(r.pose.position, direction(angle), k.max_range);
      std::optional<double> range;
      if (hit) {
        range = hit->distance;
        if (k.range_noise > 0.0)
          range = std::max(0.0, *range + std::sqrt(k.range_noise) * sensor.gaussian());
      }
      ASSERT_EQ(sim.beams().size(), 1u);
      const Beam& b = sim.beams()[0];
      ASSERT_TRUE(same_bits(b.angle, angle)) << r.step;
      ASSERT_TRUE(same_bits(b.bearing, phase)) << r.step;
      ASSERT_EQ(b.origin, r.pose.position);
      ASSERT_EQ(b.range.has_value(), range.has_value()) << r.step;
      if (range) {
        ASSERT_TRUE(same_bits(*b.range, *range)) << r.step;
      }
      ASSERT_EQ(b.beacon, hit && hit->beacon);
      // The step's record holds the same reading.
      ASSERT_TRUE(same_bits(r.lidar.angle, angle));
      ASSERT_EQ(r.lidar.range, b.range);
      ASSERT_EQ(r.lidar.beacon, b.beacon);
      (range ? hits : misses) += 1;
      beacons += b.beacon ? 1 : 0;
    }
    EXPECT_EQ(hits + misses, 3600u);
    EXPECT_GT(beacons, 0u);
    if (std::isfinite(k.max_range)) {
      EXPECT_GT(misses, 0u);  // beyond 6 units sometimes
    } else {
      EXPECT_EQ(misses, 0u);  // walls guarantee a hit
    }
  }
}

TEST(RotatingBeam, TheSensorIsConstAndItsPhaseLivesInEachRunsState) {
  const auto spec = world(std::numeric_limits<double>::infinity(), 0.0);
  const auto env = build_environment(spec->environment);
  const RotatingBeam beam(spec->detector);
  auto a = beam.start(), b = beam.start();
  Rng ra(1, Stream::sensor), rb(1, Stream::sensor);
  const Pose pose{{5, 15}, 1.0};
  const double dt = 0.25;
  std::vector<Beam> out;
  for (int k = 1; k <= 3; ++k) beam.sense(*env, pose, dt, *a, ra, out);
  beam.sense(*env, pose, dt, *b, rb, out);
  ASSERT_EQ(out.size(), 4u);
  const double step = spec->detector.lidar_rate * dt;  // 34.25° a step
  EXPECT_DOUBLE_EQ(out[0].bearing, step);
  EXPECT_DOUBLE_EQ(out[2].bearing, 3 * step);
  EXPECT_DOUBLE_EQ(out[3].bearing, step);  // the second run starts from φ = 0
  EXPECT_DOUBLE_EQ(out[2].angle, 1.0 + 3 * step);
  // From (5, 15) at 1 rad + 102.75° (160°): the wall x = 0 first, at distance 5 / |cos|.
  EXPECT_NEAR(*out[2].range, 5.0 / std::abs(std::cos(out[2].angle)), 1e-12);
  EXPECT_FALSE(out[2].beacon);
}

}  // namespace
}  // namespace scout
