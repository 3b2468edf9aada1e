// The core's collision guarantee, checked from outside: random-walk driven for long runs through
// the cluttered world never lets the footprint overlap an obstacle or leave the environment,
// judged by the independent oracle (closed-region contact of a slightly shrunk footprint).
#include <gtest/gtest.h>

#include <memory>

#include "core/sim/simulation.h"
#include "io/config.h"
#include "oracle.h"
#include "support.h"

namespace scout {
namespace {

TEST(CollisionProperty, RandomWalkNeverOverlapsInTheClutteredWorld) {
  const io::Config config = io::load_config(testing::source_path("configs/cluttered.xml"));
  auto spec = std::make_shared<ScenarioSpec>(config.scenario);
  spec->runtime = 600;  // 36,000 steps per seed
  const auto env = build_environment(spec->environment);
  std::vector<oracle::Ring> rings;
  for (const ObstacleSpec& o : spec->environment.obstacles) rings.push_back(o.vertices);

  // Shrinking by 1e-9 lets exact touching pass while any overlap deeper than that is caught.
  const double shrink = 2e-9;
  std::uint64_t collisions = 0, near_contacts = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Simulation sim(spec, env, seed);
    while (!sim.finished()) {
      const StepRecord& r = sim.step();
      const oracle::Ring body = oracle::rectangle(
          r.pose.position, r.pose.heading, spec->robot.width - shrink, spec->robot.height - shrink);
      for (Vec2 p : body) {
        ASSERT_GE(p.x, 0.0) << "step " << r.step;
        ASSERT_LE(p.x, spec->environment.width) << "step " << r.step;
        ASSERT_GE(p.y, 0.0) << "step " << r.step;
        ASSERT_LE(p.y, spec->environment.height) << "step " << r.step;
      }
      const oracle::Ring halo = oracle::rectangle(
          r.pose.position, r.pose.heading, spec->robot.width + 0.1, spec->robot.height + 0.1);
      bool near = false;
      for (std::size_t k = 0; k < rings.size(); ++k) {
        ASSERT_FALSE(oracle::closed_regions_meet(body, rings[k]))
            << "seed " << seed << " step " << r.step << " overlaps obstacle " << k + 1;
        near = near || oracle::closed_regions_meet(halo, rings[k]);
      }
      near_contacts += near;
    }
    collisions += sim.metrics().collisions;
  }
  // The property is only meaningful if the walk pressed against obstacles often.
  EXPECT_GT(collisions, 100u);
  EXPECT_GT(near_contacts, 1000u);
}

}  // namespace
}  // namespace scout
