// The scanning lidar (docs/sensors.md): its LaserScan angles and schedule by hand, its ranges
// against a brute-force cast over every edge of the world (polygons, walls and a map's pixel
// squares, in long double) with the ranges coming from the coherent fan, its noise against a
// replayed sensor stream, and the coherent fan against single casts bit for bit.

#include "core/sensor/lidar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace scout {
namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

LidarParams params(int beams, double fov_degrees, double rate = 10.0) {
  LidarParams p;
  p.beams = beams;
  p.fov = degrees_to_radians(fov_degrees);
  p.rate = rate;
  return p;
}

TEST(Lidar, AnglesAreLaserScansWithoutADuplicateAt360) {
  const Lidar full(params(4, 360));
  EXPECT_DOUBLE_EQ(full.geometry().angle_min, -kPi);
  EXPECT_DOUBLE_EQ(full.geometry().angle_increment, kPi / 2);
  // −180°, −90°, 0°, 90°, wrapped into [0°, 360°): no beam at +180° repeats the first.
  const double want[] = {kPi, 1.5 * kPi, 0.0, 0.5 * kPi};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(full.bearing(k), want[k], 1e-15) << k;

  const Lidar fan(params(3, 90));
  EXPECT_DOUBLE_EQ(radians_to_degrees(fan.geometry().angle_min), -45.0);
  EXPECT_DOUBLE_EQ(radians_to_degrees(fan.geometry().angle_increment), 30.0);
  const double fan_want[] = {315.0, 345.0, 15.0};
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(radians_to_degrees(fan.bearing(k)), fan_want[k], 1e-12);
}

TEST(Lidar, DirectionsAreTheAnglesUnitVectorsWithinAFewUnitsInTheLastPlace) {
  // Against cos and sin of the beam's angle, in long double from the angle's own double. They
  // differ by rounding only: the angle's sum and wrap (half a unit in the last place of 2π,
  // 4.4·10⁻¹⁶, each), the bearing's sine and cosine, the turn's products and sums; 2·10⁻¹⁵ in
  // all, about 18 units of 2⁻⁵³. The next beam's direction is 0.035 away.
  const Lidar lidar(params(180, 360));
  std::vector<Vec2> dirs(180);
  Rng rng(11, Stream::motion);
  double worst = 0.0;
  for (int h = 0; h < 500; ++h) {
    const double heading = h < 4 ? h * (kPi / 2) : rng.uniform(0, 2 * kPi);
    lidar.directions(heading, dirs);
    for (int k = 0; k < 180; ++k) {
      const long double a = wrap_two_pi(heading + lidar.bearing(k));
      const Vec2 d = dirs[static_cast<std::size_t>(k)];
      worst = std::max({worst, static_cast<double>(std::abs(d.x - std::cos(a))),
                        static_cast<double>(std::abs(d.y - std::sin(a)))});
    }
  }
  EXPECT_LE(worst, 2e-15);
  EXPECT_GT(worst, 0.0);  // not the same numbers as direction(angle): turned, not recomputed
}

/// The steps (1-based) on which a lidar of `rate` scans in the first `steps` steps of `hz`.
std::vector<int> scan_steps(double rate, double hz, int steps) {
  const Environment env(10, 10, {});
  const Lidar lidar(params(2, 360, rate));
  auto state = lidar.start();
  Rng rng(1, Stream::sensor);
  std::vector<int> out;
  std::vector<Beam> beams;
  for (int k = 1; k <= steps; ++k) {
    beams.clear();
    lidar.sense(env, {{5, 5}, 0}, 1.0 / hz, *state, rng, beams);
    if (!beams.empty()) {
      EXPECT_EQ(beams.size(), 2u);
      out.push_back(k);
    }
  }
  return out;
}

TEST(Lidar, ScansOnTheFirstStepAndThenEachPeriod) {
  // 10 Hz at 60 Hz: every sixth step from the first.
  EXPECT_EQ(scan_steps(10, 60, 20), (std::vector<int>{1, 7, 13, 19}));
  // 7 Hz at 60 Hz: scan n on the first step k with (k − 1)/60 ≥ n/7: k − 1 = 0, 9 (8.57),
  // 18 (17.1), 26 (25.7).
  EXPECT_EQ(scan_steps(7, 60, 30), (std::vector<int>{1, 10, 19, 27}));
  // Faster than the step rate: one scan a step.
  EXPECT_EQ(scan_steps(100, 60, 4), (std::vector<int>{1, 2, 3, 4}));
}

using Edge = std::array<Vec2, 2>;

/// Nearest t ≥ 0 with o + t·d on any edge (Cramer in long double; collinear overlaps by their
/// nearest end), with whether a beacon edge lies at that distance (within tol).
std::optional<std::pair<long double, bool>> brute_cast(const std::vector<Edge>& edges,
                                                       const std::vector<bool>& beacon, Vec2 o,
                                                       Vec2 d, long double max_range) {
  std::optional<long double> best;
  std::vector<long double> ts(edges.size(), -1);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const long double ax = edges[k][0].x, ay = edges[k][0].y;
    const long double ex = edges[k][1].x - ax, ey = edges[k][1].y - ay;
    const long double dx = d.x, dy = d.y, rx = ax - o.x, ry = ay - o.y;
    const long double den = dx * ey - dy * ex;
    long double t = -1;
    if (den != 0) {
      const long double tt = (rx * ey - ry * ex) / den, u = (rx * dy - ry * dx) / den;
      if (u >= -1e-15L && u <= 1 + 1e-15L && tt >= 0) t = tt;
    } else if (rx * dy - ry * dx == 0) {
      const long double ta = rx * dx + ry * dy, tb = (rx + ex) * dx + (ry + ey) * dy;
      if (std::max(ta, tb) >= 0) t = std::max(0.0L, std::min(ta, tb));
    }
    ts[k] = t;
    if (t >= 0 && (!best || t < *best)) best = t;
  }
  if (!best || *best > max_range) return std::nullopt;
  bool b = false;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    if (ts[k] >= 0 && ts[k] - *best <= 1e-9L * (1 + *best) && beacon[k]) b = true;
  }
  return std::make_pair(*best, b);
}

void add_polygon(std::vector<Edge>& edges, std::vector<bool>& beacon, const Polygon& p) {
  for (std::size_t k = 0; k < p.vertices.size(); ++k) {
    edges.push_back({p.vertices[k], p.vertices[(k + 1) % p.vertices.size()]});
    beacon.push_back(p.beacon);
  }
}

/// Checks every beam of scans from random origins against the brute force over `edges`.
void expect_exact_scans(const Environment& env, const std::vector<Edge>& edges,
                        const std::vector<bool>& beacon, double max_range, int beams) {
  LidarParams p = params(beams, 360);
  p.max_range = max_range;
  const Lidar lidar(p);
  Rng rng(7, Stream::strategy);
  Rng sensor(7, Stream::sensor);
  std::vector<Beam> out;
  int hits = 0, beacons = 0;
  std::size_t alone = 0;  // rays the fan cast on their own
  for (int scan = 0; scan < 40; ++scan) {
    auto state = lidar.start();
    Pose pose{{env.lower_left().x + rng.uniform(0.01, 0.99) * env.width(),
               env.lower_left().y + rng.uniform(0.01, 0.99) * env.height()},
              rng.uniform(0, 2 * kPi)};
    // Not inside a map's obstacle pixel (a beam from there measures 0).
    const ObstacleBitmap* map = env.map();
    while (map != nullptr &&
           map->at(static_cast<int>((pose.position.x - map->origin.x) / map->resolution),
                   static_cast<int>((pose.position.y - map->origin.y) / map->resolution))) {
      pose.position = {env.lower_left().x + rng.uniform(0.01, 0.99) * env.width(),
                       env.lower_left().y + rng.uniform(0.01, 0.99) * env.height()};
    }
    out.clear();
    lidar.sense(env, pose, 0.1, *state, sensor, out);
    ASSERT_EQ(out.size(), static_cast<std::size_t>(beams));
    alone += Environment::fan_alone_count();
    for (int k = 0; k < beams; ++k) {
      const Beam& b = out[static_cast<std::size_t>(k)];
      EXPECT_TRUE(same_bits(b.bearing, lidar.bearing(k)));
      EXPECT_TRUE(same_bits(b.angle, wrap_two_pi(pose.heading + lidar.bearing(k))));
      // The brute force casts along the direction the lidar cast along, which is its angle's
      // within rounding (the direction test below).
      const Vec2 d = b.direction;
      EXPECT_NEAR(d.x, std::cos(b.angle), 2e-15);
      EXPECT_NEAR(d.y, std::sin(b.angle), 2e-15);
      const auto want = brute_cast(edges, beacon, pose.position, d, max_range);
      ASSERT_EQ(b.range.has_value(), want.has_value()) << scan << " beam " << k;
      if (!want) continue;
      ++hits;
      EXPECT_NEAR(*b.range, static_cast<double>(want->first), 1e-9 * (1 + *b.range))
          << scan << " beam " << k;
      if (!want->second) {
        EXPECT_FALSE(b.beacon) << scan << " beam " << k;
      }
      beacons += b.beacon;
    }
  }
  EXPECT_GT(hits, 40 * beams / 4);
  // In a polygon world the ranges checked are the coherent fan's, not single casts'.
  if (env.map() == nullptr) {
    EXPECT_LT(alone, static_cast<std::size_t>(40 * beams / 20));
  }
  if (std::find(beacon.begin(), beacon.end(), true) != beacon.end()) {
    EXPECT_GT(beacons, 0);
  }
}

TEST(Lidar, RangesEqualABruteForceCastOnClutteredPolygonWorlds) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    Rng rng(seed, Stream::motion);
    std::vector<Polygon> polygons;
    // Random triangles and axis-aligned boxes (some beacons), overlapping freely.
    for (int k = 0; k < 60; ++k) {
      const Vec2 c{rng.uniform(1, 39), rng.uniform(1, 29)};
      if (k % 2 == 0) {
        const double w = rng.uniform(0.2, 3), h = rng.uniform(0.2, 3);
        polygons.emplace_back(std::vector<Vec2>{c, c + Vec2{w, 0}, c + Vec2{w, h}, c + Vec2{0, h}},
                              k % 10 == 0);
      } else {
        const Vec2 a = c + Vec2{rng.uniform(-2, 2), rng.uniform(-2, 2)};
        const Vec2 b = c + Vec2{rng.uniform(-2, 2), rng.uniform(-2, 2)};
        if (std::abs(orient(c, a, b)) < 0.05) continue;
        polygons.emplace_back(std::vector<Vec2>{c, a, b}, false);
      }
    }
    const Environment env(40, 30, polygons);
    std::vector<Edge> edges;
    std::vector<bool> beacon;
    for (const Polygon& p : env.obstacles()) add_polygon(edges, beacon, p);
    expect_exact_scans(env, edges, beacon, std::numeric_limits<double>::infinity(), 180);
    expect_exact_scans(env, edges, beacon, 6.0, 37);
  }
}

TEST(Lidar, RangesEqualABruteForceCastOnAMapWorld) {
  // A 48 × 36-pixel map at 0.25 from (−3, 2): random blocks; every obstacle pixel's four sides
  // are the brute force's edges, with the walls and one beacon polygon.
  auto map = std::make_shared<ObstacleBitmap>();
  map->columns = 48;
  map->rows = 36;
  map->resolution = 0.25;
  map->origin = {-3, 2};
  map->obstacle.assign(48 * 36, 0);
  Rng rng(5, Stream::motion);
  for (int n = 0; n < 40; ++n) {
    const int i = static_cast<int>(rng.next_u32() % 46), b = static_cast<int>(rng.next_u32() % 34);
    const int w = 1 + static_cast<int>(rng.next_u32() % 3),
              h = 1 + static_cast<int>(rng.next_u32() % 3);
    for (int y = b; y < b + h; ++y) {
      for (int x = i; x < i + w; ++x) map->obstacle[static_cast<std::size_t>(y) * 48 + x] = 1;
    }
  }
  const Vec2 lo = map->origin;
  const Polygon beacon_box({{1, 6}, {1.5, 6}, {1.5, 6.5}, {1, 6.5}}, true);
  const Environment env(lo, map->width(), map->height(), {beacon_box}, map);
  std::vector<Edge> edges;
  std::vector<bool> beacon;
  for (const Polygon& p : env.obstacles()) add_polygon(edges, beacon, p);
  for (int b = 0; b < map->rows; ++b) {
    for (int i = 0; i < map->columns; ++i) {
      if (!map->at(i, b)) continue;
      const Vec2 a{map->x_edge(i), map->y_edge(b)}, c{map->x_edge(i + 1), map->y_edge(b + 1)};
      for (const Edge& e : {Edge{a, Vec2{c.x, a.y}}, Edge{Vec2{c.x, a.y}, c},
                            Edge{c, Vec2{a.x, c.y}}, Edge{Vec2{a.x, c.y}, a}}) {
        edges.push_back(e);
        beacon.push_back(false);
      }
    }
  }
  expect_exact_scans(env, edges, beacon, std::numeric_limits<double>::infinity(), 180);
  expect_exact_scans(env, edges, beacon, 2.0, 91);
}

TEST(Lidar, NoiseIsOneGaussianPerRangeInBeamOrderClampedAtZero) {
  const Environment env(20, 10, {});
  LidarParams p = params(90, 360);
  p.range_noise = 0.25;
  p.max_range = 6.0;
  const Lidar lidar(p);
  LidarParams exact = p;
  exact.range_noise = 0.0;
  const Lidar clean(exact);
  auto state = lidar.start(), clean_state = clean.start();
  Rng stream(3, Stream::sensor), replay(3, Stream::sensor), unused(3, Stream::sensor);
  std::vector<Beam> noisy, truth;
  const Pose pose{{4, 3}, 0.4};
  lidar.sense(env, pose, 0.1, *state, stream, noisy);
  clean.sense(env, pose, 0.1, *clean_state, unused, truth);
  ASSERT_EQ(noisy.size(), truth.size());
  int ranged = 0;
  for (std::size_t k = 0; k < noisy.size(); ++k) {
    ASSERT_EQ(noisy[k].range.has_value(), truth[k].range.has_value()) << k;
    if (!truth[k].range) continue;
    ++ranged;
    const double want = std::max(0.0, *truth[k].range + 0.5 * replay.gaussian());
    EXPECT_TRUE(same_bits(*noisy[k].range, want)) << k;
  }
  EXPECT_GT(ranged, 10);
  EXPECT_LT(ranged, 90);  // some beams reach beyond 6
  // The stream was used exactly once per range.
  EXPECT_EQ(stream.next_u32(), replay.next_u32());
}

TEST(Lidar, CoherentFanEqualsSingleCastsBitForBit) {
  auto map = std::make_shared<ObstacleBitmap>();
  map->columns = 64;
  map->rows = 64;
  map->resolution = 0.5;
  map->origin = {0, 0};
  map->obstacle.assign(64 * 64, 0);
  Rng rng(9, Stream::motion);
  for (int n = 0; n < 300; ++n) map->obstacle[rng.next_u32() % (64 * 64)] = 1;
  const Polygon beacon_box({{10, 10}, {11, 10}, {11, 11}, {10, 11}}, true);
  const Environment map_env({0, 0}, 32, 32, {beacon_box}, map);
  const Environment polygon_env(32, 32, {beacon_box, Polygon({{3, 20}, {9, 21}, {4, 27}}, false)});
  for (const Environment* env : {&map_env, &polygon_env}) {
    for (int scan = 0; scan < 50; ++scan) {
      // Origins on pixel edges and lattice points too; directions along the axes included.
      const Vec2 o = scan % 5 == 0
                         ? Vec2{std::floor(rng.uniform(1, 31)), std::floor(rng.uniform(1, 31))}
                         : Vec2{rng.uniform(0.5, 31.5), rng.uniform(0.5, 31.5)};
      const double max_range = scan % 2 ? 8.0 : std::numeric_limits<double>::infinity();
      std::vector<Vec2> dirs;
      const double heading = scan % 3 == 0 ? 0.0 : rng.uniform(0, 2 * kPi);
      for (int k = 0; k < 360; ++k) {
        dirs.push_back(direction(wrap_two_pi(heading + degrees_to_radians(k))));
      }
      dirs.push_back({1, 0});
      dirs.push_back({0, -1});
      std::vector<std::optional<RayHit>> fan(dirs.size());
      env->cast_fan(o, dirs, max_range, fan);
      for (std::size_t k = 0; k < dirs.size(); ++k) {
        const auto one = env->cast(o, dirs[k], max_range);
        ASSERT_EQ(fan[k].has_value(), one.has_value()) << k;
        if (!one) continue;
        ASSERT_TRUE(same_bits(fan[k]->distance, one->distance)) << k;
        ASSERT_EQ(fan[k]->obstacle, one->obstacle) << k;
        ASSERT_EQ(fan[k]->beacon, one->beacon) << k;
      }
    }
  }
}

}  // namespace
}  // namespace scout
