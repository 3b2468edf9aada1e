// The coherent fan (Environment::cast_fan, PixelFan, EdgeFan) against single casts bit for bit:
// random polygon worlds with beacons and touching obstacles, random bitmaps, and the degenerate
// cases of the pixel walk (origins on pixel corners and edges, beams along pixel edges, through
// lattice points, at multiples of 45°, a range ending exactly on an edge); and that the shared
// work is really done (few rays cast alone) and the fallback is taken where it must be.

#include "core/world/scan_fan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "core/random/rng.h"
#include "core/world/environment.h"

namespace scout {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Casts the fan and every ray alone; counts the rays that differ in any bit of the result.
int fan_mismatches(const Environment& env, Vec2 o, const std::vector<Vec2>& dirs,
                   double max_range) {
  std::vector<std::optional<RayHit>> fan(dirs.size());
  env.cast_fan(o, dirs, max_range, fan);
  int bad = 0;
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    const auto one = env.cast(o, dirs[k], max_range);
    const bool same =
        fan[k].has_value() == one.has_value() &&
        (!one || (same_bits(fan[k]->distance, one->distance) && fan[k]->obstacle == one->obstacle &&
                  fan[k]->beacon == one->beacon));
    if (!same) {
      ADD_FAILURE() << "origin (" << o.x << ", " << o.y << ") ray " << k << " dir (" << dirs[k].x
                    << ", " << dirs[k].y << ") max " << max_range << ": fan "
                    << (fan[k] ? fan[k]->distance : -1.0) << " single "
                    << (one ? one->distance : -1.0);
      ++bad;
    }
  }
  return bad;
}

/// A lidar's directions: n beams over 360° from `heading`, as Lidar computes them.
std::vector<Vec2> scan(double heading, int n) {
  std::vector<Vec2> dirs;
  for (int k = 0; k < n; ++k) {
    dirs.push_back(direction(wrap_two_pi(heading - kPi + k * (2 * kPi / n))));
  }
  return dirs;
}

std::vector<Polygon> random_polygons(Rng& rng, double w, double h, int count) {
  std::vector<Polygon> polygons;
  for (int k = 0; k < count; ++k) {
    const Vec2 c{rng.uniform(0.5, w - 0.5), rng.uniform(0.5, h - 0.5)};
    if (k % 3 == 0) {
      const double bw = rng.uniform(0.2, 2), bh = rng.uniform(0.2, 2);
      polygons.emplace_back(
          std::vector<Vec2>{c, c + Vec2{bw, 0}, c + Vec2{bw, bh}, c + Vec2{0, bh}}, k % 2 == 0);
      // A box sharing the first one's right side: equal distances on two obstacles.
      if (k % 6 == 0) {
        const Vec2 d = c + Vec2{bw, 0};
        polygons.emplace_back(
            std::vector<Vec2>{d, d + Vec2{bw, 0}, d + Vec2{bw, bh}, d + Vec2{0, bh}}, false);
      }
    } else {
      const Vec2 a = c + Vec2{rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)};
      const Vec2 b = c + Vec2{rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)};
      if (std::abs(orient(c, a, b)) < 0.05) continue;
      polygons.emplace_back(std::vector<Vec2>{c, a, b}, k % 5 == 0);
    }
  }
  return polygons;
}

TEST(ScanFan, PseudoAngleIncreasesWithTheAngle) {
  double last = -1;
  for (int k = 0; k < 3600; ++k) {
    const double a = k * (2 * kPi / 3600);
    const double p = pseudo_angle(direction(a));
    EXPECT_GE(p, 0.0);
    EXPECT_LT(p, 4.0);
    if (k > 0) {
      EXPECT_GT(p, last) << k;
    }
    last = p;
  }
  EXPECT_EQ(pseudo_angle({1, 0}), 0.0);
  EXPECT_EQ(pseudo_angle({0, 1}), 1.0);
  EXPECT_EQ(pseudo_angle({-1, 0}), 2.0);
  EXPECT_EQ(pseudo_angle({0, -1}), 3.0);
}

TEST(ScanFan, EqualsSingleCastsOnRandomPolygonWorlds) {
  std::size_t rays = 0, alone = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    Rng rng(seed, Stream::motion);
    const double w = rng.uniform(10, 40), h = rng.uniform(10, 30);
    const Environment env(w, h, random_polygons(rng, w, h, 80));
    for (int s = 0; s < 60; ++s) {
      const Vec2 o{rng.uniform(0, w), rng.uniform(0, h)};
      const double max_range = s % 3 == 0 ? 3.5 : (s % 3 == 1 ? 8.0 : kInf);
      const auto dirs = scan(rng.uniform(0, 2 * kPi), s % 2 ? 180 : 361);
      EXPECT_EQ(fan_mismatches(env, o, dirs, max_range), 0);
      rays += dirs.size();
      alone += Environment::fan_alone_count();
    }
  }
  // The fan really does the work: only near ties and the stop go alone.
  EXPECT_LT(alone, rays / 100);
}

TEST(ScanFan, EqualsSingleCastsFromPolygonVerticesAndAlongEdges) {
  // Origins on vertices and edges, rays through vertices: the near ties are cast alone.
  Rng rng(11, Stream::motion);
  const Environment env(20, 20, random_polygons(rng, 20, 20, 40));
  std::vector<Vec2> vertices;
  for (std::size_t p = 0; p < env.configured_obstacles(); ++p) {
    for (Vec2 v : env.obstacles()[p].vertices) vertices.push_back(v);
  }
  std::size_t alone = 0;
  for (int s = 0; s < 40; ++s) {
    const Vec2 a = vertices[rng.next_u32() % vertices.size()];
    const Vec2 b = vertices[rng.next_u32() % vertices.size()];
    const Vec2 o = s % 2 ? a : a + 0.5 * (b - a);
    auto dirs = scan(rng.uniform(0, 2 * kPi), 90);
    for (int k = 0; k < 30; ++k) {
      const Vec2 to = vertices[rng.next_u32() % vertices.size()] - o;
      if (length(to) > 0) dirs.push_back((1.0 / length(to)) * to);
    }
    EXPECT_EQ(fan_mismatches(env, o, dirs, s % 3 ? 6.0 : kInf), 0);
    alone += Environment::fan_alone_count();
  }
  EXPECT_GT(alone, 0u);
}

TEST(ScanFan, NearTiesAndTheStopAreCastAlone) {
  // A box and a beacon box inside it sharing the side x = 4 over y in [0.8, 1.2]: a ray from
  // (2, 1) meeting that side meets two edges of two obstacles at one distance.
  const Environment env(10, 10,
                        {Polygon({{4, 0.5}, {5, 0.5}, {5, 1.5}, {4, 1.5}}, false),
                         Polygon({{4, 0.8}, {4.5, 0.8}, {4.5, 1.2}, {4, 1.2}}, true)});
  const Vec2 o{2, 1};
  std::vector<Vec2> dirs = scan(0.5, 16);  // none meets the shared side
  dirs.push_back({1, 0});                  // along an axis: alone
  EXPECT_EQ(fan_mismatches(env, o, dirs, 8.0), 0);
  EXPECT_EQ(Environment::fan_alone_count(), 1u);
  dirs.back() = direction(0.05);  // the shared side: alone
  EXPECT_EQ(fan_mismatches(env, o, dirs, 8.0), 0);
  EXPECT_EQ(Environment::fan_alone_count(), 1u);
  const auto tie = env.cast(o, dirs.back(), kInf);
  ASSERT_TRUE(tie);
  EXPECT_TRUE(tie->beacon);
  // A range ending exactly where a ray meets the outer box's near side: alone; just short of
  // it too.
  dirs.back() = direction(0.2);
  const auto one = env.cast(o, dirs.back(), kInf);
  ASSERT_TRUE(one);
  EXPECT_EQ(one->obstacle, 0u);
  EXPECT_EQ(fan_mismatches(env, o, dirs, one->distance), 0);
  EXPECT_EQ(Environment::fan_alone_count(), 1u);
  EXPECT_EQ(fan_mismatches(env, o, dirs, std::nextafter(one->distance, 0.0)), 0);
  EXPECT_EQ(Environment::fan_alone_count(), 1u);
  // Well clear of both: the fan decides every ray.
  EXPECT_EQ(fan_mismatches(env, o, dirs, 8.0), 0);
  EXPECT_EQ(Environment::fan_alone_count(), 0u);
  // Fewer than 8 rays: all alone.
  const std::vector<Vec2> few(dirs.begin(), dirs.begin() + 5);
  EXPECT_EQ(fan_mismatches(env, o, few, 8.0), 0);
  EXPECT_EQ(Environment::fan_alone_count(), 5u);
}

std::shared_ptr<ObstacleBitmap> random_bitmap(Rng& rng, int columns, int rows, double resolution,
                                              Vec2 origin, int blocks) {
  auto m = std::make_shared<ObstacleBitmap>();
  m->columns = columns;
  m->rows = rows;
  m->resolution = resolution;
  m->origin = origin;
  m->obstacle.assign(static_cast<std::size_t>(columns) * rows, 0);
  for (int n = 0; n < blocks; ++n) {
    const int i = static_cast<int>(rng.next_u32() % columns);
    const int b = static_cast<int>(rng.next_u32() % rows);
    const int w = 1 + static_cast<int>(rng.next_u32() % 4),
              h = 1 + static_cast<int>(rng.next_u32() % 4);
    for (int y = b; y < std::min(rows, b + h); ++y) {
      for (int x = i; x < std::min(columns, i + w); ++x) {
        m->obstacle[static_cast<std::size_t>(y) * columns + x] = 1;
      }
    }
  }
  // Single pixels touching only at corners, too.
  for (int n = 0; n < blocks / 2; ++n) {
    const int i = static_cast<int>(rng.next_u32() % (columns - 1));
    const int b = static_cast<int>(rng.next_u32() % (rows - 1));
    m->obstacle[static_cast<std::size_t>(b) * columns + i] = 1;
    m->obstacle[static_cast<std::size_t>(b + 1) * columns + i + 1] = 1;
  }
  return m;
}

/// Adversarial rays from o over a bitmap: a scan, the eight multiples of 45° exactly, rays
/// along both axes, rays through lattice points nearby.
std::vector<Vec2> adversarial_dirs(Rng& rng, const ObstacleBitmap& m, Vec2 o) {
  std::vector<Vec2> dirs = scan(rng.uniform(0, 2 * kPi), 180);
  const double s = std::sqrt(0.5);
  for (Vec2 d : {Vec2{1, 0}, Vec2{s, s}, Vec2{0, 1}, Vec2{-s, s}, Vec2{-1, 0}, Vec2{-s, -s},
                 Vec2{0, -1}, Vec2{s, -s}}) {
    dirs.push_back(d);
  }
  for (int k = 0; k < 8; ++k) dirs.push_back(direction(k * (kPi / 4)));
  for (int k = 0; k < 40; ++k) {
    const int i = static_cast<int>(rng.next_u32() % (m.columns + 1));
    const int b = static_cast<int>(rng.next_u32() % (m.rows + 1));
    const Vec2 to = Vec2{m.x_edge(i), m.y_edge(b)} - o;
    if (length(to) > 0) dirs.push_back((1.0 / length(to)) * to);
  }
  return dirs;
}

TEST(ScanFan, EqualsSingleCastsOnRandomBitmaps) {
  struct Layout {
    int columns, rows;
    double resolution;
    Vec2 origin;
  };
  for (const Layout& l : {Layout{64, 48, 0.25, {-3, 2}}, Layout{200, 150, 0.05, {-15, -15}},
                          Layout{90, 90, 0.1, {0, 0}}, Layout{37, 53, 0.3, {1.7, -4.1}}}) {
    Rng rng(static_cast<std::uint64_t>(l.columns), Stream::motion);
    auto m = random_bitmap(rng, l.columns, l.rows, l.resolution, l.origin, l.columns * l.rows / 40);
    const Vec2 lo = m->origin;
    const Polygon beacon(
        {lo + Vec2{1, 1}, lo + Vec2{1.4, 1}, lo + Vec2{1.4, 1.4}, lo + Vec2{1, 1.4}}, true);
    const Environment env(lo, m->width(), m->height(), {beacon}, m);
    for (int s = 0; s < 80; ++s) {
      Vec2 o{lo.x + rng.uniform(0, m->width()), lo.y + rng.uniform(0, m->height())};
      const int i = static_cast<int>(rng.next_u32() % m->columns);
      const int b = static_cast<int>(rng.next_u32() % m->rows);
      if (s % 4 == 1) o = {m->x_edge(i), m->y_edge(b)};  // a pixel corner
      if (s % 4 == 2) o.x = m->x_edge(i);                // on a column edge
      if (s % 4 == 3) o.y = m->y_edge(b);                // on a row edge
      const double max_range = s % 3 == 0 ? 3.5 : (s % 3 == 1 ? 1.0 : kInf);
      const std::vector<Vec2> dirs = adversarial_dirs(rng, *m, o);
      EXPECT_EQ(fan_mismatches(env, o, dirs, max_range), 0);
      // A map world's fan is single casts today (PixelFan measured slower,
      // bench/results/cast.txt); PixelFan itself is checked below.
      EXPECT_EQ(Environment::fan_alone_count(), dirs.size());
      // The range ending exactly where a ray first meets the map or a pixel edge line.
      const Vec2 d = direction(rng.uniform(0, 2 * kPi));
      const auto first = env.cast(o, d, kInf);
      std::vector<Vec2> with_d = scan(0.1, 90);
      with_d.push_back(d);
      if (first) {
        EXPECT_EQ(fan_mismatches(env, o, with_d, first->distance), 0);
      }
      const double edge_stop = (m->x_edge(std::min(i + 1, m->columns)) - o.x) * (1.0 / d.x);
      if (edge_stop > 0) {
        EXPECT_EQ(fan_mismatches(env, o, with_d, edge_stop), 0);
      }
    }
  }
}

TEST(ScanFan, PixelFanEqualsPixelRay) {
  // PixelFan alone against the plain pixel walk (not through PixelCaster).
  Rng rng(5, Stream::motion);
  auto m = random_bitmap(rng, 120, 80, 0.05, {-2, -1}, 400);
  const PixelFan fan(*m);
  FanRays rays;
  std::vector<double> t;
  int compared = 0, hits = 0;
  for (int s = 0; s < 200; ++s) {
    Vec2 o{m->origin.x + rng.uniform(0, m->width()), m->origin.y + rng.uniform(0, m->height())};
    if (s % 3 == 1) o = {m->x_edge(static_cast<int>(rng.next_u32() % 121)), o.y};
    if (s % 3 == 2) o = {m->x_edge(60), m->y_edge(static_cast<int>(rng.next_u32() % 81))};
    const double reach = s % 2 ? 2.0 : 10.0;
    rays.dir = scan(rng.uniform(0, 2 * kPi), 120);
    const double h = std::sqrt(0.5);
    for (Vec2 d : {Vec2{h, h}, Vec2{-h, h}, Vec2{-h, -h}, Vec2{h, -h}, direction(kPi / 2),
                   direction(kPi), direction(1.5 * kPi), direction(kPi / 4)}) {
      rays.dir.push_back(d);
    }
    for (int k = 0; k < 20; ++k) {
      const Vec2 to = Vec2{m->x_edge(static_cast<int>(rng.next_u32() % 121)),
                           m->y_edge(static_cast<int>(rng.next_u32() % 81))} -
                      o;
      if (to.x != 0 && to.y != 0) rays.dir.push_back((1.0 / length(to)) * to);
    }
    const std::size_t n = rays.dir.size();
    rays.inv.resize(n);
    rays.stop.resize(n);
    rays.alone.assign(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
      rays.inv[k] = {1.0 / rays.dir[k].x, 1.0 / rays.dir[k].y};
      rays.stop[k] = reach * (k % 2 ? 1.0 : 0.5);
    }
    rays.bucket();
    fan.cast(o, rays, reach, t);
    for (std::size_t k = 0; k < n; ++k) {
      const auto want = pixel_ray(*m, o, rays.dir[k], rays.inv[k], rays.stop[k]);
      ASSERT_EQ(want.has_value(), std::isfinite(t[k])) << s << " " << k;
      if (want) {
        ASSERT_TRUE(same_bits(*want, t[k])) << s << " " << k << " " << *want << " " << t[k];
        ++hits;
      }
      ++compared;
    }
  }
  EXPECT_GT(hits, compared / 4);
}

}  // namespace
}  // namespace scout
