#include "viewer/canvas.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/polygon.h"
#include "core/random/rng.h"

namespace scout::viewer {
namespace {

double triangle_area(const std::array<Vec2, 3>& t) {
  return signed_area(t);
}

/// Checks that the triangles tile the polygon: each is counter-clockwise with positive area,
/// its centroid lies inside the polygon, and the areas add up to the polygon's.
void expect_tiles(const std::vector<Vec2>& polygon) {
  const auto tris = triangulate(polygon);
  EXPECT_EQ(tris.size(), polygon.size() - 2);
  double sum = 0;
  for (const auto& t : tris) {
    const double a = triangle_area(t);
    EXPECT_GT(a, 0);
    sum += a;
    const Vec2 c{(t[0].x + t[1].x + t[2].x) / 3, (t[0].y + t[1].y + t[2].y) / 3};
    EXPECT_TRUE(strictly_inside(polygon, c)) << c.x << ", " << c.y;
  }
  EXPECT_NEAR(sum, std::abs(signed_area(polygon)), 1e-9 * std::abs(signed_area(polygon)));
}

TEST(Triangulate, ConvexAndConcaveEitherOrientation) {
  expect_tiles({{0, 0}, {4, 0}, {4, 3}, {0, 3}});
  expect_tiles({{0, 3}, {4, 3}, {4, 0}, {0, 0}});                              // clockwise
  expect_tiles({{20, 12}, {26, 12}, {26, 13}, {21, 13}, {21, 17}, {20, 17}});  // an L
  expect_tiles({{0, 0}, {10, 0}, {10, 10}, {5, 2}, {0, 10}});                  // a deep notch
  // A comb: teeth whose ears hide vertices of their neighbours.
  expect_tiles({{0, 0},
                {9, 0},
                {9, 5},
                {8, 5},
                {7, 1},
                {6, 5},
                {5, 5},
                {4, 1},
                {3, 5},
                {2, 5},
                {1, 1},
                {0, 5}});
}

TEST(Triangulate, RandomStarShapedPolygons) {
  Rng rng(99, Stream::sensor);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 3 + static_cast<int>(rng.uniform() * 20);
    std::vector<Vec2> poly;
    for (int k = 0; k < n; ++k) {
      // Vertices at increasing angles and random radii form a simple, star-shaped polygon.
      const double a = 2 * kPi * (k + 0.2 + 0.6 * rng.uniform()) / n;
      const double r = 1 + 9 * rng.uniform();
      poly.push_back({r * std::cos(a), r * std::sin(a)});
    }
    expect_tiles(poly);
  }
}

TEST(ProbabilityShade, TransparentAtZeroMonotoneAndClamped) {
  EXPECT_EQ(probability_shade(0).a, 0);
  EXPECT_EQ(probability_shade(-1).a, 0);
  EXPECT_EQ(probability_shade(std::nan("")).a, 0);
  EXPECT_EQ(probability_shade(1), (Rgba{70, 20, 130, 220}));
  EXPECT_EQ(probability_shade(7), probability_shade(1));
  Rgba prev = probability_shade(1e-9);
  EXPECT_EQ(prev, (Rgba{215, 200, 240, 40}));
  for (int k = 1; k <= 100; ++k) {
    const Rgba c = probability_shade(k / 100.0);
    // Darker and more opaque as p grows.
    EXPECT_LE(c.r, prev.r);
    EXPECT_LE(c.g, prev.g);
    EXPECT_LE(c.b, prev.b);
    EXPECT_GE(c.a, prev.a);
    prev = c;
  }
  EXPECT_EQ(probability_shade(0.5), (Rgba{143, 110, 185, 130}));
}

}  // namespace
}  // namespace scout::viewer
