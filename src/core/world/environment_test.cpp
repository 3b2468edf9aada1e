#include "core/world/environment.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/random/rng.h"
#include "core/robot/robot.h"

namespace scout {
namespace {

TEST(Environment, WallsAbutTheBorder) {
  const Environment env(50, 30, {});
  ASSERT_EQ(env.obstacles().size(), 4u);
  EXPECT_EQ(env.configured_obstacles(), 0u);
  double area = 0;
  for (const Polygon& w : env.obstacles()) area += std::abs(signed_area(w.vertices));
  // The ring [−1, 51] × [−1, 31] minus [0, 50] × [0, 30].
  EXPECT_DOUBLE_EQ(area, 52.0 * 32.0 - 50.0 * 30.0);
  for (const Polygon& w : env.obstacles()) {
    EXPECT_FALSE(w.bounds.interiors_overlap(Aabb{{0, 0}, {50, 30}}));
  }
}

/// The binned collision test gives exactly the answer of testing every obstacle, for random
/// footprints in random worlds (many near or over obstacle boundaries).
TEST(Environment, BinnedCollisionEqualsTestingEveryObstacle) {
  Rng rng(2718, Stream::motion);
  int collisions = 0, free = 0;
  for (int world = 0; world < 20; ++world) {
    const double w = rng.uniform(10, 100), h = rng.uniform(10, 100);
    std::vector<Polygon> polys;
    const int n = 1 + static_cast<int>(rng.next_u32() % 60);
    for (int k = 0; k < n; ++k) {
      const Vec2 c{rng.uniform(-5, w + 5), rng.uniform(-5, h + 5)};
      const double r = rng.uniform(0.1, 8.0);
      std::vector<Vec2> v;
      const int m = 3 + static_cast<int>(rng.next_u32() % 6);
      for (int i = 0; i < m; ++i) {
        v.push_back(c + (r * rng.uniform(0.2, 1.0)) * direction(2 * kPi * (i + 0.5) / m));
      }
      polys.emplace_back(v, false);
    }
    const Environment env(w, h, polys);
    for (int q = 0; q < 2000; ++q) {
      const Pose pose{{rng.uniform(0, w), rng.uniform(0, h)}, rng.uniform(0, 2 * kPi)};
      const auto fp = footprint(pose, rng.uniform(0.1, 4), rng.uniform(0.1, 3));
      bool expected = false;
      for (Vec2 p : fp) expected |= p.x < 0 || p.x > w || p.y < 0 || p.y > h;
      for (const Polygon& p : polys) {
        expected |= convex_overlaps(fp, bounds_of(fp), p.vertices, p.bounds);
      }
      ASSERT_EQ(env.collides(fp), expected) << "world " << world << " query " << q;
      (expected ? collisions : free)++;
    }
  }
  EXPECT_GT(collisions, 1000);
  EXPECT_GT(free, 1000);
}

}  // namespace
}  // namespace scout
