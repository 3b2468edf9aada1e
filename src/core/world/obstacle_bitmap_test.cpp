#include "core/world/obstacle_bitmap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/random/rng.h"
#include "core/robot/robot.h"
#include "core/world/environment.h"

namespace scout {
namespace {

/// A bitmap from rows written top row first ('#' obstacle), as an image shows it.
ObstacleBitmap from_rows(const std::vector<std::string>& top_down, double r, Vec2 origin) {
  ObstacleBitmap m;
  m.rows = static_cast<int>(top_down.size());
  m.columns = static_cast<int>(top_down.front().size());
  m.resolution = r;
  m.origin = origin;
  m.obstacle.resize(static_cast<std::size_t>(m.rows * m.columns));
  for (int b = 0; b < m.rows; ++b) {
    for (int i = 0; i < m.columns; ++i) {
      m.obstacle[static_cast<std::size_t>(b * m.columns + i)] =
          top_down[static_cast<std::size_t>(m.rows - 1 - b)][static_cast<std::size_t>(i)] == '#';
    }
  }
  return m;
}

/// Random blobs: each pixel an obstacle with probability `density`, then a few filled boxes.
ObstacleBitmap random_bitmap(Rng& rng, int columns, int rows, double r, Vec2 origin,
                             double density) {
  ObstacleBitmap m;
  m.columns = columns;
  m.rows = rows;
  m.resolution = r;
  m.origin = origin;
  m.obstacle.resize(static_cast<std::size_t>(columns * rows));
  for (auto& p : m.obstacle) p = rng.uniform(0, 1) < density ? 1 : 0;
  for (int k = 0; k < 4; ++k) {
    const int i0 = static_cast<int>(rng.next_u32() % static_cast<unsigned>(columns));
    const int b0 = static_cast<int>(rng.next_u32() % static_cast<unsigned>(rows));
    for (int b = b0; b < std::min(rows, b0 + 5); ++b) {
      for (int i = i0; i < std::min(columns, i0 + 7); ++i) {
        m.obstacle[static_cast<std::size_t>(b * columns + i)] = 1;
      }
    }
  }
  return m;
}

/// Boundary corners counted independently of the tracer: at each pixel corner, the 2 × 2 pixels
/// around it (outside counts as free) make one corner when 1 or 3 are obstacles and two when
/// exactly 2 diagonal ones are.
std::size_t brute_force_corners(const ObstacleBitmap& m) {
  std::size_t corners = 0;
  for (int b = 0; b <= m.rows; ++b) {
    for (int i = 0; i <= m.columns; ++i) {
      const bool sw = m.at(i - 1, b - 1), se = m.at(i, b - 1), nw = m.at(i - 1, b), ne = m.at(i, b);
      const int n = sw + se + nw + ne;
      if (n == 1 || n == 3) corners += 1;
      if (n == 2 && sw == ne) corners += 2;
    }
  }
  return corners;
}

/// Twice the area enclosed by the directed segments (shoelace over the boundary).
double outline_area(const std::vector<Segment>& segments) {
  double twice = 0;
  for (const Segment& s : segments) twice += cross(s.a, s.b);
  return 0.5 * twice;
}

TEST(PixelOutline, HandCountedShapes) {
  // One pixel: 4 edges, area r².
  const ObstacleBitmap one = from_rows({"...", ".#.", "..."}, 0.5, {-10, -10});
  EXPECT_EQ(pixel_outline(one).size(), 4u);
  EXPECT_EQ(outline_area(pixel_outline(one)), 0.25);
  // A 3 × 3 ring with a one-pixel hole: 4 outer + 4 hole edges, area 8 pixels.
  const ObstacleBitmap ring = from_rows({"###", "#.#", "###"}, 1.0, {0, 0});
  EXPECT_EQ(pixel_outline(ring).size(), 8u);
  EXPECT_EQ(outline_area(pixel_outline(ring)), 8.0);
  // Two pixels touching at a corner: two separate squares, 8 edges.
  const ObstacleBitmap diagonal = from_rows({"#.", ".#"}, 1.0, {0, 0});
  EXPECT_EQ(pixel_outline(diagonal).size(), 8u);
  EXPECT_EQ(outline_area(pixel_outline(diagonal)), 2.0);
  // An L of five pixels: collinear runs merged into 6 edges.
  const ObstacleBitmap ell = from_rows({"#..", "#..", "###"}, 1.0, {0, 0});
  const std::vector<Segment> ell_outline = pixel_outline(ell);
  EXPECT_EQ(ell_outline.size(), 6u);
  // The bottom edge is one segment from (0, 0) to (3, 0), directed east (obstacle on its left).
  EXPECT_NE(std::find_if(ell_outline.begin(), ell_outline.end(),
                         [](const Segment& s) {
                           return s.a == Vec2{0, 0} && s.b == Vec2{3, 0};
                         }),
            ell_outline.end());
}

TEST(PixelOutline, AreaAndEdgeCountOnRandomMaps) {
  Rng rng(11, Stream::motion);
  for (int map = 0; map < 40; ++map) {
    const int w = 1 + static_cast<int>(rng.next_u32() % 60);
    const int h = 1 + static_cast<int>(rng.next_u32() % 60);
    // Dyadic resolution and origin: every area is exact in floating point.
    const ObstacleBitmap m = random_bitmap(rng, w, h, 0.25, {-10, -10}, rng.uniform(0.05, 0.7));
    const std::vector<Segment> outline = pixel_outline(m);
    EXPECT_EQ(outline_area(outline), static_cast<double>(m.obstacle_pixels()) * 0.0625)
        << "map " << map;
    EXPECT_EQ(outline.size(), brute_force_corners(m)) << "map " << map;
    for (const Segment& s : outline) ASSERT_TRUE(s.a.x == s.b.x || s.a.y == s.b.y);
  }
}

/// The nearest entry into any obstacle pixel's square or exit from the extent, by testing every
/// pixel (slab method), for an origin in free space.
double brute_force_ray(const ObstacleBitmap& m, Vec2 o, Vec2 d) {
  const double inf = std::numeric_limits<double>::infinity();
  auto entry = [&](Vec2 lo, Vec2 hi) {
    double t0 = 0, t1 = inf;
    for (int axis = 0; axis < 2; ++axis) {
      const double oa = axis == 0 ? o.x : o.y, da = axis == 0 ? d.x : d.y;
      const double la = axis == 0 ? lo.x : lo.y, ha = axis == 0 ? hi.x : hi.y;
      if (da == 0) {
        if (oa < la || oa > ha) return inf;
        continue;
      }
      double a = (la - oa) / da, b = (ha - oa) / da;
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    return t0 <= t1 ? t0 : inf;
  };
  double best = inf;
  for (int b = 0; b < m.rows; ++b) {
    for (int i = 0; i < m.columns; ++i) {
      if (m.at(i, b)) {
        best =
            std::min(best, entry({m.x_edge(i), m.y_edge(b)}, {m.x_edge(i + 1), m.y_edge(b + 1)}));
      }
    }
  }
  // The border: the exit from the extent.
  const double tx =
      d.x > 0 ? (m.x_edge(m.columns) - o.x) / d.x : (d.x < 0 ? (m.x_edge(0) - o.x) / d.x : inf);
  const double ty =
      d.y > 0 ? (m.y_edge(m.rows) - o.y) / d.y : (d.y < 0 ? (m.y_edge(0) - o.y) / d.y : inf);
  return std::min({best, tx, ty});
}

std::shared_ptr<const ObstacleBitmap> shared(ObstacleBitmap m) {
  return std::make_shared<const ObstacleBitmap>(std::move(m));
}

Environment map_environment(std::shared_ptr<const ObstacleBitmap> m) {
  return Environment(m->origin, m->width(), m->height(), {}, m);
}

TEST(MapEnvironment, RaysEqualBruteForceOverEveryPixel) {
  Rng rng(12, Stream::sensor);
  int hits = 0;
  for (int map = 0; map < 12; ++map) {
    const int w = 5 + static_cast<int>(rng.next_u32() % 50);
    const int h = 5 + static_cast<int>(rng.next_u32() % 50);
    // A resolution that is not a power of two, and an origin away from (0, 0).
    const auto m = shared(random_bitmap(rng, w, h, 0.05 + 0.1 * rng.uniform(0, 1),
                                        {rng.uniform(-20, 20), rng.uniform(-20, 20)}, 0.1));
    const Environment env = map_environment(m);
    for (int q = 0; q < 400; ++q) {
      // An origin in a free pixel, anywhere in it.
      int i, b;
      do {
        i = static_cast<int>(rng.next_u32() % static_cast<unsigned>(w));
        b = static_cast<int>(rng.next_u32() % static_cast<unsigned>(h));
      } while (m->at(i, b));
      const Vec2 o{m->x_edge(i) + rng.uniform(0.01, 0.99) * m->resolution,
                   m->y_edge(b) + rng.uniform(0.01, 0.99) * m->resolution};
      const Vec2 d = direction(rng.uniform(0, 2 * kPi));
      const std::optional<RayHit> hit = env.cast(o, d);
      ASSERT_TRUE(hit.has_value());
      const double expected = brute_force_ray(*m, o, d);
      ASSERT_NEAR(hit->distance, expected, 1e-9) << "map " << map << " ray " << q;
      hits += hit->obstacle == Environment::kMapObstacle;
    }
  }
  EXPECT_GT(hits, 2000);
}

/// Rays along pixel edge lines and through pixel corners touch closed squares they do not enter:
/// the brute force over closed squares counts those touches as hits, and so must the cast.
TEST(MapEnvironment, GrazingAndCornerRaysEqualBruteForce) {
  Rng rng(14, Stream::sensor);
  int checked = 0;
  for (int map = 0; map < 20; ++map) {
    const int w = 5 + static_cast<int>(rng.next_u32() % 30);
    const int h = 5 + static_cast<int>(rng.next_u32() % 30);
    // Dyadic resolution and origin: pixel edges and diagonal steps are exact.
    const auto m = shared(random_bitmap(rng, w, h, 0.5, {-8, -4}, 0.15));
    const Environment env = map_environment(m);
    for (int q = 0; q < 400; ++q) {
      // An origin at a pixel corner or on a pixel edge, away from every obstacle pixel it
      // touches (a robot's centre never touches an obstacle).
      const int i = static_cast<int>(rng.next_u32() % static_cast<unsigned>(w));
      const int b = static_cast<int>(rng.next_u32() % static_cast<unsigned>(h));
      if (m->at(i, b) || m->at(i - 1, b) || m->at(i, b - 1) || m->at(i - 1, b - 1)) continue;
      const bool corner = rng.next_u32() % 2 == 0;
      const Vec2 o{m->x_edge(i), m->y_edge(b) + (corner ? 0.0 : 0.25)};
      static const Vec2 kDirs[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      const double s = std::sqrt(0.5);
      static const Vec2 kDiagonals[] = {{s, s}, {-s, s}, {s, -s}, {-s, -s}};
      for (const Vec2 d : kDirs) {
        ASSERT_NEAR(env.cast(o, d)->distance, brute_force_ray(*m, o, d), 1e-12)
            << "map " << map << " origin " << o.x << "," << o.y << " dir " << d.x << "," << d.y;
        ++checked;
      }
      if (!corner) continue;
      for (const Vec2 d : kDiagonals) {
        ASSERT_NEAR(env.cast(o, d)->distance, brute_force_ray(*m, o, d), 1e-9)
            << "map " << map << " origin " << o.x << "," << o.y << " dir " << d.x << "," << d.y;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 4000);
}

/// Casts `count` rays with each of the origins and directions the generators give through both
/// PixelCaster and pixel_ray, a fifth of them with a random t_stop up to `t_stop_scale`: they
/// must return the same number (or both none). Returns how many hit.
template <class Origin, class Direction>
int expect_caster_equals_pixel_walk(const ObstacleBitmap& m, Rng& rng, int count, Origin origin,
                                    Direction dir, double t_stop_scale = 1e9) {
  const PixelCaster caster(m);
  int hits = 0;
  for (int q = 0; q < count; ++q) {
    const Vec2 o = origin();
    const Vec2 d = dir();
    const Vec2 inv{1.0 / d.x, 1.0 / d.y};
    const double t_stop = rng.uniform(0, 1) < 0.2 ? rng.uniform(0, t_stop_scale) : 1e9;
    const std::optional<double> walked = pixel_ray(m, o, d, inv, t_stop);
    const std::optional<double> jumped = caster.cast(o, d, inv, t_stop);
    EXPECT_EQ(walked.has_value(), jumped.has_value())
        << "ray " << q << " from " << o.x << "," << o.y << " dir " << d.x << "," << d.y;
    if (walked && jumped) {
      EXPECT_EQ(*walked, *jumped) << "ray " << q << " from " << o.x << "," << o.y << " dir " << d.x
                                  << "," << d.y;
      ++hits;
    }
    if (::testing::Test::HasFailure()) return hits;
  }
  return hits;
}

/// A free pixel of `m` picked at random.
std::array<int, 2> free_pixel(const ObstacleBitmap& m, Rng& rng) {
  for (;;) {
    const int i = static_cast<int>(rng.next_u32() % static_cast<unsigned>(m.columns));
    const int b = static_cast<int>(rng.next_u32() % static_cast<unsigned>(m.rows));
    if (!m.at(i, b)) return {i, b};
  }
}

TEST(PixelCaster, RandomRaysEqualThePixelWalkAndBruteForce) {
  Rng rng(16, Stream::sensor);
  int hits = 0;
  for (int map = 0; map < 30; ++map) {
    // Sparse and dense maps (long runs of free columns, and hits in the first few); a
    // resolution that is not a power of two.
    const int w = 20 + static_cast<int>(rng.next_u32() % 150);
    const int h = 20 + static_cast<int>(rng.next_u32() % 150);
    const double r = 0.05 + 0.1 * rng.uniform(0, 1);
    const ObstacleBitmap m =
        random_bitmap(rng, w, h, r, {rng.uniform(-20, 20), rng.uniform(-20, 20)},
                      map % 2 == 0 ? rng.uniform(0.0, 0.01) : 0.1);
    hits += expect_caster_equals_pixel_walk(
        m, rng, 500,
        [&] {
          const auto [i, b] = free_pixel(m, rng);
          return Vec2{m.x_edge(i) + rng.uniform(0, 1) * r, m.y_edge(b) + rng.uniform(0, 1) * r};
        },
        [&] { return direction(rng.uniform(0, 2 * kPi)); }, m.width());
    if (HasFailure()) return;
  }
  EXPECT_GT(hits, 4000);
  // And against every pixel square, on maps small enough for the brute force.
  for (int map = 0; map < 10; ++map) {
    const auto m = shared(random_bitmap(rng, 60, 50, 0.1, {-10, -10}, 0.005));
    const PixelCaster caster(*m);
    for (int q = 0; q < 300; ++q) {
      const auto [i, b] = free_pixel(*m, rng);
      const Vec2 o{m->x_edge(i) + rng.uniform(0, 1) * 0.1, m->y_edge(b) + rng.uniform(0, 1) * 0.1};
      const Vec2 d = direction(rng.uniform(0, 2 * kPi));
      const std::optional<double> t = caster.cast(o, d, {1 / d.x, 1 / d.y}, 1e9);
      const double expected = brute_force_ray(*m, o, d);
      // A miss is the exit from the extent.
      ASSERT_NEAR(t.value_or(expected), expected, 1e-9) << "map " << map << " ray " << q;
    }
  }
}

/// Rays that meet the column walk's boundaries exactly: from pixel corners and from points on
/// pixel edges, along pixel edge lines, at 45° (where x and y are equally major) and at slopes 2
/// and 1/2 through lattice corners (a dyadic resolution and origin make every crossing time
/// exact, so the ties the pixel walk resolves at corners occur, in columns and in rows).
TEST(PixelCaster, RaysAlongEdgesAndThroughCornersEqualThePixelWalk) {
  Rng rng(17, Stream::sensor);
  const double s = std::sqrt(0.2);  // (2, 1)·s is a unit vector whose 1/x is exactly 1/(2y)
  const double h = std::sqrt(0.5);
  const std::vector<Vec2> dirs = {{1, 0},     {-1, 0},     {0, 1},      {0, -1},
                                  {h, h},     {-h, h},     {h, -h},     {-h, -h},
                                  {2 * s, s}, {-2 * s, s}, {2 * s, -s}, {-2 * s, -s},
                                  {s, 2 * s}, {-s, 2 * s}, {s, -2 * s}, {-s, -2 * s}};
  int hits = 0;
  for (int map = 0; map < 30; ++map) {
    const int w = 10 + static_cast<int>(rng.next_u32() % 120);
    const int hh = 10 + static_cast<int>(rng.next_u32() % 120);
    const ObstacleBitmap m =
        random_bitmap(rng, w, hh, 0.25, {-16, 8}, map % 3 == 0 ? 0.0 : rng.uniform(0.0, 0.02));
    std::size_t next_dir = 0;
    hits += expect_caster_equals_pixel_walk(
        m, rng, 800,
        [&] {
          // A free pixel's lower-left corner, a point on its bottom or left edge, or its centre.
          const auto [i, b] = free_pixel(m, rng);
          const int kind = static_cast<int>(rng.next_u32() % 4);
          return Vec2{m.x_edge(i) + (kind == 2   ? 0.125
                                     : kind == 3 ? 0.125
                                                 : 0.0),
                      m.y_edge(b) + (kind == 1   ? 0.0625
                                     : kind == 3 ? 0.125
                                                 : 0.0)};
        },
        [&] { return dirs[next_dir++ % dirs.size()]; }, m.width());
    if (HasFailure()) return;
  }
  EXPECT_GT(hits, 7000);
}

/// Pixels tiny against the coordinates: the summed position's drift bound grows to a tenth of a
/// pixel, and the column walk must still agree wherever it does not defer to the pixel walk.
TEST(PixelCaster, EqualsThePixelWalkWhenPixelsAreTinyAgainstTheCoordinates) {
  Rng rng(18, Stream::sensor);
  const ObstacleBitmap m = random_bitmap(rng, 80, 80, 1e-7, {1e6, -1e6}, 0.01);
  expect_caster_equals_pixel_walk(
      m, rng, 500,
      [&] {
        const auto [i, b] = free_pixel(m, rng);
        return Vec2{m.x_edge(i) + rng.uniform(0, 1) * 1e-7, m.y_edge(b) + rng.uniform(0, 1) * 1e-7};
      },
      [&] { return direction(rng.uniform(0, 2 * kPi)); });
}

/// One-pixel-wide maps, and maps longer than the walk's sums are summed over usually.
TEST(PixelCaster, EqualsThePixelWalkOnStripsAndLongMaps) {
  Rng rng(19, Stream::sensor);
  for (const auto [w, h] :
       {std::array<int, 2>{1, 300}, {300, 1}, {2, 3000}, {3000, 2}, {2000, 40}}) {
    const ObstacleBitmap m = random_bitmap(rng, w, h, 0.05, {-7.3, 2.1}, 0.002);
    expect_caster_equals_pixel_walk(
        m, rng, 2000,
        [&] {
          const auto [i, b] = free_pixel(m, rng);
          return Vec2{m.x_edge(i) + rng.uniform(0, 1) * 0.05,
                      m.y_edge(b) + rng.uniform(0, 1) * 0.05};
        },
        [&] { return direction(rng.uniform(0, 2 * kPi)); }, m.width());
    if (HasFailure()) return;
  }
}

TEST(MapEnvironment, CollisionsEqualBruteForceOverEveryPixel) {
  Rng rng(13, Stream::motion);
  int collisions = 0, free = 0;
  for (int map = 0; map < 12; ++map) {
    const int w = 5 + static_cast<int>(rng.next_u32() % 40);
    const int h = 5 + static_cast<int>(rng.next_u32() % 40);
    const double r = 0.05 + 0.2 * rng.uniform(0, 1);
    const auto m = shared(random_bitmap(rng, w, h, r, {rng.uniform(-20, 20), rng.uniform(-20, 20)},
                                        rng.uniform(0.01, 0.2)));
    const Environment env = map_environment(m);
    for (int q = 0; q < 1500; ++q) {
      const Pose pose{
          {m->origin.x + rng.uniform(0, m->width()), m->origin.y + rng.uniform(0, m->height())},
          rng.uniform(0, 2 * kPi)};
      const auto fp = footprint(pose, rng.uniform(0.1, 6) * r, rng.uniform(0.1, 4) * r);
      const Aabb fb = bounds_of(fp);
      bool expected = false;
      for (Vec2 p : fp) {
        expected |=
            p.x < m->x_edge(0) || p.x > m->x_edge(w) || p.y < m->y_edge(0) || p.y > m->y_edge(h);
      }
      for (int b = 0; b < h && !expected; ++b) {
        for (int i = 0; i < w && !expected; ++i) {
          if (!m->at(i, b)) continue;
          const std::vector<Vec2> square = {{m->x_edge(i), m->y_edge(b)},
                                            {m->x_edge(i + 1), m->y_edge(b)},
                                            {m->x_edge(i + 1), m->y_edge(b + 1)},
                                            {m->x_edge(i), m->y_edge(b + 1)}};
          expected = convex_overlaps(fp, fb, square, bounds_of(square));
        }
      }
      ASSERT_EQ(env.collides(fp), expected) << "map " << map << " query " << q;
      (expected ? collisions : free)++;
    }
  }
  EXPECT_GT(collisions, 2000);
  EXPECT_GT(free, 2000);
}

TEST(MapEnvironment, TheExtentStartsAtTheMapOrigin) {
  // 20 × 20 pixels of 1 unit at (−10, −10): one obstacle pixel in the top row's fourth column
  // covers [−7, −6] × [9, 10].
  std::vector<std::string> rows(20, std::string(20, '.'));
  rows[0][3] = '#';
  const auto m = shared(from_rows(rows, 1.0, {-10, -10}));
  const Environment env = map_environment(m);
  EXPECT_EQ(env.lower_left(), (Vec2{-10, -10}));
  EXPECT_EQ(env.upper_right(), (Vec2{10, 10}));
  // Straight up from (−6.5, −9.5): the pixel's bottom face at y = 9.
  const std::optional<RayHit> up = env.cast({-6.5, -9.5}, {0, 1});
  ASSERT_TRUE(up.has_value());
  EXPECT_EQ(up->distance, 18.5);
  EXPECT_EQ(up->obstacle, Environment::kMapObstacle);
  // Straight left from (5, 0): the wall at x = −10.
  const std::optional<RayHit> left = env.cast({5, 0}, {-1, 0});
  ASSERT_TRUE(left.has_value());
  EXPECT_EQ(left->distance, 15.0);
  // Origins outside the shifted extent are refused; inside, away from (0, 0), accepted.
  EXPECT_FALSE(env.cast({10.5, 0}, {1, 0}).has_value());
  EXPECT_TRUE(env.cast({-9.5, -9.5}, {1, 0}).has_value());
  const auto at = [](double x, double y) { return footprint(Pose{{x, y}, 0.0}, 0.5, 0.5); };
  EXPECT_TRUE(env.collides(at(-6.5, 9.5)));   // on the pixel
  EXPECT_FALSE(env.collides(at(-6.5, 8.7)));  // just below it
  EXPECT_TRUE(env.collides(at(-9.9, 0)));     // across the left border
  EXPECT_FALSE(env.collides(at(-9.7, -9.7)));
}

}  // namespace
}  // namespace scout
