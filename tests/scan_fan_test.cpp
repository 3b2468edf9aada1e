// The coherent fan (Environment::cast_fan, docs/sensors.md#casting) on the bundled worlds: the
// polygon configs and the map configs (office, tb3_sandbox), bit for bit against single casts.
// Against a brute force over every edge: src/core/sensor/lidar_test.cpp, through the lidar.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/random/rng.h"
#include "core/sim/simulation.h"
#include "io/config.h"
#include "support.h"

namespace scout {
namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(ScanFanWorlds, EqualsSingleCastsOnTheBundledWorlds) {
  for (const char* name : {"configs/cluttered.xml", "configs/example.xml",
                           "configs/maps/office.xml", "configs/maps/tb3_sandbox.xml"}) {
    SCOPED_TRACE(name);
    const io::Config config = io::load_config(testing::source_path(name));
    const auto env = build_environment(config.scenario.environment);
    const ObstacleBitmap* m = env->map();
    Rng rng(17, Stream::motion);
    std::size_t rays = 0, hits = 0, near_rays = 0, alone = 0;
    for (int s = 0; s < 150; ++s) {
      Vec2 o{env->lower_left().x + rng.uniform(0, env->width()),
             env->lower_left().y + rng.uniform(0, env->height())};
      if (m != nullptr && s % 5 == 0) {
        // A pixel corner.
        o = {m->x_edge(static_cast<int>(rng.next_u32() % m->columns)),
             m->y_edge(static_cast<int>(rng.next_u32() % m->rows))};
      }
      const double max_range = s % 2 ? 3.5 : std::numeric_limits<double>::infinity();
      const double heading = rng.uniform(0, 2 * kPi);
      std::vector<Vec2> dirs;
      for (int k = 0; k < 180; ++k) {
        dirs.push_back(direction(wrap_two_pi(heading - kPi + k * (2 * kPi / 180))));
      }
      std::vector<std::optional<RayHit>> fan(dirs.size());
      env->cast_fan(o, dirs, max_range, fan);
      if (max_range < 4) {
        near_rays += dirs.size();
        alone += Environment::fan_alone_count();
      }
      for (std::size_t k = 0; k < dirs.size(); ++k) {
        const auto one = env->cast(o, dirs[k], max_range);
        ASSERT_EQ(fan[k].has_value(), one.has_value()) << s << " " << k;
        ++rays;
        if (!one) continue;
        ++hits;
        ASSERT_TRUE(same_bits(fan[k]->distance, one->distance)) << s << " " << k;
        ASSERT_EQ(fan[k]->obstacle, one->obstacle) << s << " " << k;
        ASSERT_EQ(fan[k]->beacon, one->beacon) << s << " " << k;
      }
    }
    EXPECT_GT(hits, rays / 4);
    // In a polygon world, within 3.5, the fan did the work for (nearly) every ray (an unbounded
    // fan may be N single casts in a large world; a map world's rays are single casts).
    if (m == nullptr) {
      EXPECT_LT(alone, near_rays / 100);
    }
  }
}

}  // namespace
}  // namespace scout
