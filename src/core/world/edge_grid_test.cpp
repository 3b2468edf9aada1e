#include "core/world/edge_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/random/rng.h"
#include "core/world/environment.h"

namespace scout {
namespace {

/// The oracle: every edge of every polygon, intersected in long double by Cramer's rule on the
/// 2×2 system o + t·d = a + u·(b − a), written independently of EdgeGrid::cast. A hit whose u
/// lies within 1e-9 of an edge's end grazes a vertex: whether it counts depends on the last bit of
/// the ray's direction, so the cast may take it or skip it.
struct Candidate {
  long double t;
  bool beacon;
  bool grazing;
};

std::vector<Candidate> brute_candidates(std::span<const Polygon> polys, Vec2 o, Vec2 d) {
  const long double eps = 1e-9L;
  std::vector<Candidate> hits;
  for (const Polygon& p : polys) {
    for (size_t k = 0; k < p.vertices.size(); ++k) {
      const Vec2 a = p.vertices[k], b = p.vertices[(k + 1) % p.vertices.size()];
      const long double ex = (long double)b.x - a.x, ey = (long double)b.y - a.y;
      const long double rx = (long double)a.x - o.x, ry = (long double)a.y - o.y;
      // [dx  -ex] [t]   [rx]
      // [dy  -ey] [u] = [ry]
      const long double det = (long double)d.x * -ey - (-ex) * (long double)d.y;
      if (det == 0) {
        const long double side = rx * d.y - ry * d.x;
        if (side != 0) continue;
        const long double ta = rx * d.x + ry * d.y;
        const long double tb = ((long double)b.x - o.x) * d.x + ((long double)b.y - o.y) * d.y;
        if (std::max(ta, tb) < 0) continue;
        hits.push_back({std::max(0.0L, std::min(ta, tb)), p.beacon, false});
        continue;
      }
      const long double t = (rx * -ey - (-ex) * ry) / det;
      const long double u = ((long double)d.x * ry - (long double)d.y * rx) / det;
      if (t < 0 || u < -eps || u > 1 + eps) continue;
      hits.push_back({t, p.beacon, u < eps || u > 1 - eps});
    }
  }
  std::sort(hits.begin(), hits.end(), [](const Candidate& x, const Candidate& y) {
    return x.t < y.t || (x.t == y.t && x.beacon > y.beacon);
  });
  return hits;
}

Polygon random_polygon(Rng& rng, double world) {
  // Star-shaped around a centre with random radii: convex or concave, always simple.
  const Vec2 c{rng.uniform(-5, world + 5), rng.uniform(-5, world + 5)};
  const int n = 3 + static_cast<int>(rng.next_u32() % 9);
  const double r0 = rng.uniform(0.3, 6.0);
  std::vector<Vec2> v;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * (i + rng.uniform(0.05, 0.95)) / n;
    const double r = r0 * rng.uniform(0.2, 1.0);
    v.push_back(c + r * direction(a));
  }
  return Polygon(v, rng.uniform() < 0.2);
}

/// The cast must return one of the candidates that may come first: the nearest non-grazing hit
/// or a grazing one before it, at that distance to 1e-9 relative. Its beacon flag must match
/// unless another candidate of the other kind lies within that tolerance.
void expect_matches_brute(const EdgeGrid& grid, std::span<const Polygon> polys, Vec2 o, Vec2 d) {
  const auto got = grid.cast(o, d);
  const auto hits = brute_candidates(polys, o, d);
  const bool may_miss = std::all_of(hits.begin(), hits.end(), [](auto& h) { return h.grazing; });
  if (!got) {
    EXPECT_TRUE(may_miss) << o.x << "," << o.y << " dir " << d.x << "," << d.y;
    return;
  }
  ASSERT_FALSE(hits.empty()) << o.x << "," << o.y << " dir " << d.x << "," << d.y;
  const double tol = 1e-9 * std::max(1.0, got->distance);
  bool matched = false;
  for (size_t i = 0; i < hits.size() && !matched; ++i) {
    if (std::abs(static_cast<double>(hits[i].t) - got->distance) <= tol) {
      matched = true;
      bool mixed = false;
      for (const Candidate& h : hits) {
        if (std::abs(static_cast<double>(h.t) - got->distance) <= tol &&
            h.beacon != hits[i].beacon) {
          mixed = true;
        }
      }
      if (!mixed) {
        EXPECT_EQ(got->beacon, hits[i].beacon);
      }
    }
    if (!hits[i].grazing) break;
  }
  EXPECT_TRUE(matched) << o.x << "," << o.y << " dir " << d.x << "," << d.y << " got "
                       << got->distance << " nearest " << static_cast<double>(hits.front().t);
}

TEST(EdgeGrid, MatchesBruteForceOnRandomWorlds) {
  Rng rng(12345, Stream::motion);
  for (int world = 0; world < 40; ++world) {
    const double size = rng.uniform(10, 80);
    std::vector<Polygon> polys;
    const int count = 1 + static_cast<int>(rng.next_u32() % 40);
    for (int k = 0; k < count; ++k) polys.push_back(random_polygon(rng, size));
    for (Polygon& w : wall_polygons(size, size)) polys.push_back(w);
    const EdgeGrid grid(polys);
    for (int r = 0; r < 500; ++r) {
      const Vec2 o{rng.uniform(0, size), rng.uniform(0, size)};
      expect_matches_brute(grid, polys, o, direction(rng.uniform(0, 2 * kPi)));
    }
  }
}

TEST(EdgeGrid, MatchesBruteForceFromOutsideAndWithoutWalls) {
  Rng rng(777, Stream::motion);
  std::vector<Polygon> polys;
  for (int k = 0; k < 30; ++k) polys.push_back(random_polygon(rng, 30));
  const EdgeGrid grid(polys);
  for (int r = 0; r < 3000; ++r) {
    const Vec2 o{rng.uniform(-60, 90), rng.uniform(-60, 90)};
    expect_matches_brute(grid, polys, o, direction(rng.uniform(0, 2 * kPi)));
  }
}

TEST(EdgeGrid, RaysAimedAtVerticesAndAxisAligned) {
  Rng rng(4242, Stream::motion);
  std::vector<Polygon> polys;
  for (int k = 0; k < 25; ++k) polys.push_back(random_polygon(rng, 40));
  for (Polygon& w : wall_polygons(40, 40)) polys.push_back(w);
  const EdgeGrid grid(polys);
  for (int r = 0; r < 3000; ++r) {
    const Vec2 o{rng.uniform(0, 40), rng.uniform(0, 40)};
    const Polygon& p = polys[rng.next_u32() % polys.size()];
    const Vec2 v = p.vertices[rng.next_u32() % p.vertices.size()];
    const Vec2 to = v - o;
    if (length(to) == 0) continue;
    expect_matches_brute(grid, polys, o, (1.0 / length(to)) * to);
  }
  const Vec2 axes[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (int r = 0; r < 1000; ++r) {
    // Integer origins put rays exactly along grid lines and through integer vertices.
    const Vec2 o{std::floor(rng.uniform(0, 40)), std::floor(rng.uniform(0, 40))};
    expect_matches_brute(grid, polys, o, axes[r % 4]);
  }
}

TEST(EdgeGrid, RayAlongAnEdgeHitsItsNearEnd) {
  // Square [10,20]×[10,12]; a ray along the line y = 10 from x = 5 runs along the bottom edge.
  const std::vector<Polygon> polys{Polygon({{10, 10}, {20, 10}, {20, 12}, {10, 12}}, false)};
  const EdgeGrid grid(polys);
  const auto hit = grid.cast({5, 10}, {1, 0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->distance, 5.0);
  const auto back = grid.cast({25, 12}, {-1, 0});  // along the top edge, from the right
  ASSERT_TRUE(back);
  EXPECT_EQ(back->distance, 5.0);
  EXPECT_FALSE(grid.cast({5, 9}, {1, 0}));  // parallel, below: misses
}

TEST(EdgeGrid, RayThroughAVertexHitsAtTheVertex) {
  const std::vector<Polygon> polys{Polygon({{10, 10}, {12, 12}, {10, 14}, {8, 12}}, false)};
  const EdgeGrid grid(polys);
  const auto hit = grid.cast({10, 0}, {0, 1});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->distance, 10.0);
}

TEST(EdgeGrid, FromInsideAConcavePocket) {
  // A U open at the top: [0,9]×[0,9] minus the pocket [3,6]×[3,9]. From (4.5, 4) every ray
  // except those leaving through the opening hits the pocket's walls.
  const std::vector<Polygon> polys{
      Polygon({{0, 0}, {9, 0}, {9, 9}, {6, 9}, {6, 3}, {3, 3}, {3, 9}, {0, 9}}, false)};
  const EdgeGrid grid(polys);
  auto d = [&](Vec2 dir) { return grid.cast({4.5, 4}, (1.0 / length(dir)) * dir); };
  EXPECT_DOUBLE_EQ(d({1, 0})->distance, 1.5);
  EXPECT_DOUBLE_EQ(d({-1, 0})->distance, 1.5);
  EXPECT_DOUBLE_EQ(d({0, -1})->distance, 1.0);
  EXPECT_FALSE(d({0, 1}));  // out through the opening
  // Towards the upper-left: leaves the pocket's wall x = 3 at y = 4 + 1.5·tan(60°).
  EXPECT_NEAR(d(direction(degrees_to_radians(120)))->distance, 1.5 / std::cos(kPi / 3), 1e-12);
  for (int a = 0; a < 360; ++a) {
    const Vec2 dir = direction(degrees_to_radians(a));
    expect_matches_brute(grid, polys, {4.5, 4}, dir);
  }
}

TEST(EdgeGrid, BeaconWinsAnExactTie) {
  // Two squares sharing the edge x = 10; the ray hits both at distance 5.
  const std::vector<Polygon> a{Polygon({{10, 0}, {12, 0}, {12, 4}, {10, 4}}, true),
                               Polygon({{8, 0}, {10, 0}, {10, 4}, {8, 4}}, false)};
  const std::vector<Polygon> b{a[1], a[0]};
  for (const auto& polys : {a, b}) {
    const EdgeGrid grid(polys);
    const auto hit = grid.cast({5, 2}, {1, 0});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->distance, 3.0);  // the nearer square's left edge x = 8
    const auto from_right = grid.cast({15, 2}, {-1, 0});
    ASSERT_TRUE(from_right);
    EXPECT_EQ(from_right->distance, 3.0);
    EXPECT_TRUE(from_right->beacon);
  }
  // An exact tie at the shared edge: from inside the gap between two slivers.
  const std::vector<Polygon> c{Polygon({{10, 0}, {11, 0}, {11, 4}, {10, 4}}, false),
                               Polygon({{10, 1}, {10.5, 1}, {10.5, 3}, {10, 3}}, true)};
  const EdgeGrid grid(c);
  const auto hit = grid.cast({5, 2}, {1, 0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->distance, 5.0);
  EXPECT_TRUE(hit->beacon);
}

TEST(EdgeGrid, MaxDistanceLimitsHits) {
  const std::vector<Polygon> polys{Polygon({{10, 0}, {12, 0}, {12, 4}, {10, 4}}, false)};
  const EdgeGrid grid(polys);
  EXPECT_FALSE(grid.cast({5, 2}, {1, 0}, 4.9));
  EXPECT_EQ(grid.cast({5, 2}, {1, 0}, 5.0)->distance, 5.0);
}

TEST(EdgeGrid, NonFiniteInputsMiss) {
  const std::vector<Polygon> polys{Polygon({{10, 0}, {12, 0}, {12, 4}, {10, 4}}, false)};
  const EdgeGrid grid(polys);
  EXPECT_FALSE(grid.cast({5, 2}, {NAN, 0}));
  EXPECT_FALSE(grid.cast({NAN, 2}, {1, 0}));
  EXPECT_FALSE(grid.cast({5, 2}, {0, 0}));
}

}  // namespace
}  // namespace scout

namespace scout {
namespace {

/// Environment::cast: walls in closed form, the grid for the rest; checked against brute force
/// over every polygon including the walls, from origins inside the environment.
TEST(EnvironmentCast, MatchesBruteForceIncludingWalls) {
  Rng rng(31337, Stream::motion);
  for (int world = 0; world < 30; ++world) {
    const double w = rng.uniform(10, 80), h = rng.uniform(10, 80);
    std::vector<Polygon> polys;
    const int count = static_cast<int>(rng.next_u32() % 30);
    for (int k = 0; k < count; ++k) polys.push_back(random_polygon(rng, std::max(w, h)));
    const Environment env(w, h, polys);
    for (int r = 0; r < 500; ++r) {
      const Vec2 o{rng.uniform(0, w), rng.uniform(0, h)};
      const Vec2 d = direction(rng.uniform(0, 2 * kPi));
      const auto got = env.cast(o, d);
      ASSERT_TRUE(got.has_value());  // walls guarantee a hit
      const auto hits = brute_candidates(env.obstacles(), o, d);
      ASSERT_FALSE(hits.empty());
      bool matched = false;
      for (const Candidate& c : hits) {
        matched |= std::abs(static_cast<double>(c.t) - got->distance) <= 1e-9 * got->distance;
        if (!c.grazing) break;
      }
      EXPECT_TRUE(matched) << got->distance << " vs " << static_cast<double>(hits.front().t);
    }
  }
}

TEST(EnvironmentCast, WallHitsAreTheBorder) {
  const Environment env(50, 30, {});
  EXPECT_EQ(env.cast({10, 10}, {1, 0})->distance, 40.0);
  EXPECT_EQ(env.cast({10, 10}, {-1, 0})->distance, 10.0);
  EXPECT_EQ(env.cast({10, 10}, {0, 1})->distance, 20.0);
  EXPECT_EQ(env.cast({10, 10}, {0, -1})->distance, 10.0);
  EXPECT_EQ(env.cast({10, 10}, {0, -1})->obstacle, 0u);  // the bottom wall
  EXPECT_NEAR(env.cast({0, 0}, direction(kPi / 4))->distance, 30 * std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(env.cast({-1, 10}, {1, 0}));  // origin outside
  EXPECT_FALSE(env.cast({10, 10}, {1, 0}, 39.0));
  EXPECT_FALSE(env.cast({10, 10}, {0, 0}));
}

TEST(EnvironmentCast, ABeaconOnTheBorderWinsTheTieWithTheWall) {
  const Environment env(50, 30, {Polygon({{50, 10}, {55, 10}, {55, 20}, {50, 20}}, true)});
  const auto hit = env.cast({10, 15}, {1, 0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->distance, 40.0);
  EXPECT_TRUE(hit->beacon);
}

}  // namespace
}  // namespace scout
