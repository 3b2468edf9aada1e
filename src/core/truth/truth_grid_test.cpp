#include "core/truth/truth_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <set>
#include <utility>
#include <vector>

#include "core/check.h"
#include "core/geometry/polygon.h"
#include "core/random/rng.h"

namespace scout {
namespace {

using Cell = std::pair<int, int>;

/// Brute force in integers: every coordinate is a multiple of 1/64, so scaled by 64 the lattice
/// edges and the segment's end points are integers and the test is exact. The closed segment
/// [a, b] misses the open square when a separating axis exists: x, y or the segment's normal
/// with the square's corners all on one closed side of the line.
bool segment_meets_open_square(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by,
                               std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1) {
  if (std::max(ax, bx) <= x0 || std::min(ax, bx) >= x1) return false;
  if (std::max(ay, by) <= y0 || std::min(ay, by) >= y1) return false;
  if (ax == bx && ay == by) return true;  // a point strictly inside on both axes
  int above = 0, below = 0;
  for (auto [cx, cy] : {std::pair{x0, y0}, {x1, y0}, {x0, y1}, {x1, y1}}) {
    const std::int64_t o = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    above += o > 0;
    below += o < 0;
  }
  return above > 0 && below > 0;
}

std::int64_t sixty_fourths(double v) {
  const double s = v * 64.0;
  EXPECT_EQ(s, std::round(s));
  return static_cast<std::int64_t>(s);
}

std::set<Cell> brute_cells(const Lattice& l, Vec2 a, Vec2 b) {
  std::set<Cell> out;
  const std::int64_t ax = sixty_fourths(a.x), ay = sixty_fourths(a.y);
  const std::int64_t bx = sixty_fourths(b.x), by = sixty_fourths(b.y);
  for (int i = 0; i < l.columns; ++i) {
    for (int j = 0; j < l.rows; ++j) {
      if (segment_meets_open_square(ax, ay, bx, by, sixty_fourths(l.edge_x(i)),
                                    sixty_fourths(l.edge_y(j)), sixty_fourths(l.edge_x(i + 1)),
                                    sixty_fourths(l.edge_y(j + 1)))) {
        out.insert({i, j});
      }
    }
  }
  return out;
}

std::set<Cell> walked_cells(const Lattice& l, Vec2 a, Vec2 b) {
  std::set<Cell> out;
  int calls = 0;
  for_each_interior_cell(l, a, b, [&](int i, int j) {
    ++calls;
    EXPECT_TRUE(i >= 0 && i < l.columns && j >= 0 && j < l.rows);
    out.insert({i, j});
  });
  EXPECT_EQ(calls, static_cast<int>(out.size())) << "a cell visited twice";
  return out;
}

const Lattice kDyadic{{-0.75, 0.25}, 0.25, 24, 20};  // [-0.75, 5.25] × [0.25, 5.25]

TEST(SegmentCells, HandPickedBoundaryCases) {
  const Lattice l{{0, 0}, 1, 4, 4};
  // Along the edge x = 1 from y = 0.5 to 2.5: no interior on either side.
  EXPECT_TRUE(walked_cells(l, {1, 0.5}, {1, 2.5}).empty());
  // Along the row edge y = 2.
  EXPECT_TRUE(walked_cells(l, {0.2, 2}, {3.7, 2}).empty());
  // The diagonal through lattice points (1, 1), (2, 2): only the diagonal cells.
  EXPECT_EQ(walked_cells(l, {0.5, 0.5}, {2.5, 2.5}), (std::set<Cell>{{0, 0}, {1, 1}, {2, 2}}));
  // Ending on an edge does not enter the cell beyond; starting on one does not either.
  EXPECT_EQ(walked_cells(l, {0.5, 0.5}, {1, 0.5}), (std::set<Cell>{{0, 0}}));
  EXPECT_EQ(walked_cells(l, {1, 0.5}, {1.5, 0.5}), (std::set<Cell>{{1, 0}}));
  // Ending exactly on a lattice vertex.
  EXPECT_EQ(walked_cells(l, {0.5, 0.25}, {1, 1}), (std::set<Cell>{{0, 0}}));
  // A point inside a cell, and a point on an edge.
  EXPECT_EQ(walked_cells(l, {2.5, 3.5}, {2.5, 3.5}), (std::set<Cell>{{2, 3}}));
  EXPECT_TRUE(walked_cells(l, {2, 3.5}, {2, 3.5}).empty());
  // Outside the lattice, and crossing it from far away.
  EXPECT_TRUE(walked_cells(l, {-3, -1}, {-1, 5}).empty());
  EXPECT_EQ(walked_cells(l, {-10, 0.5}, {10, 0.5}),
            (std::set<Cell>{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
}

TEST(SegmentCells, MatchesExactBruteForceOnRandomAndDegenerateSegments) {
  Rng rng(3, Stream::motion);
  // End points on three lattices of coordinates: any 1/64 (general position, mostly), the cell
  // corners and edge midpoints (along edges, through vertices, axis-parallel), outside included.
  const auto coordinate = [&](int kind, double lo, double hi) {
    const double step = kind == 0 ? 1.0 / 64 : (kind == 1 ? 0.25 : 0.125);
    const auto n = static_cast<std::uint32_t>((hi - lo) / step);
    return lo + step * static_cast<double>(rng.next_u32() % (n + 1));
  };
  int mismatches = 0, nonempty = 0, degenerate = 0;
  for (int k = 0; k < 6000; ++k) {
    const int kind = k % 3;
    Vec2 a{coordinate(kind, -1.5, 6), coordinate(kind, -0.5, 6)};
    Vec2 b{coordinate(kind, -1.5, 6), coordinate(kind, -0.5, 6)};
    if (k % 7 == 0) b.x = a.x;   // vertical
    if (k % 11 == 0) b.y = a.y;  // horizontal
    if (k % 13 == 0) b = a + Vec2{0.25 * (rng.next_u32() % 5), 0.25 * (rng.next_u32() % 5)};
    degenerate += kind != 0;
    const std::set<Cell> expected = brute_cells(kDyadic, a, b);
    nonempty += !expected.empty();
    if (walked_cells(kDyadic, a, b) != expected) {
      ++mismatches;
      ADD_FAILURE() << "segment (" << a.x << ", " << a.y << ") – (" << b.x << ", " << b.y << ")";
      if (mismatches > 5) break;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(nonempty, 4000);
  EXPECT_EQ(degenerate, 4000);
}

/// brute_cells for any dyadic lattice and segment: every coordinate times `scale` (a power of
/// two) must be an integer below 2³⁰ in magnitude, so that the orientation products are exact.
std::set<Cell> brute_cells_scaled(const Lattice& l, Vec2 a, Vec2 b, double scale) {
  const auto exact = [&](double v) {
    const double s = v * scale;
    EXPECT_EQ(s, std::round(s));
    EXPECT_LT(std::abs(s), 1073741824.0);
    return static_cast<std::int64_t>(s);
  };
  std::set<Cell> out;
  const std::int64_t ax = exact(a.x), ay = exact(a.y), bx = exact(b.x), by = exact(b.y);
  for (int i = 0; i < l.columns; ++i) {
    const std::int64_t x0 = exact(l.edge_x(i)), x1 = exact(l.edge_x(i + 1));
    if (std::max(ax, bx) <= x0 || std::min(ax, bx) >= x1) continue;
    for (int j = 0; j < l.rows; ++j) {
      if (std::max(ay, by) <= exact(l.edge_y(j)) || std::min(ay, by) >= exact(l.edge_y(j + 1))) {
        continue;
      }
      if (segment_meets_open_square(ax, ay, bx, by, x0, exact(l.edge_y(j)), x1,
                                    exact(l.edge_y(j + 1)))) {
        out.insert({i, j});
      }
    }
  }
  return out;
}

/// The cells of walk_columns itself (a.x ≤ b.x, the segment at least as steep as 45°) with the
/// fixed point's near-edge band scaled by `band_scale`.
std::set<Cell> column_walk_cells(const Lattice& l, Vec2 a, Vec2 b, double band_scale) {
  std::set<Cell> out;
  auto run = [&](int i, int j_first, int j_past) {
    for (int j = j_first; j < j_past; ++j) out.insert({i, j});
  };
  segment_cells_detail::NoSkip skip;
  segment_cells_detail::walk_columns(l, a, b, run, skip, 0, band_scale);
  return out;
}

// The column walk sums the line's row in fixed point and decides a row without the exact test
// only where the sum lies farther than its error band from a row edge. Steep segments between
// lattice points, cell-edge midpoints and points on edges, many of them crossing row edges
// exactly at column edges (lattice vertices): with the band the walk matches the brute force;
// with the band set to 0 the fixed point decides rows at those vertices and the walk goes wrong,
// so the tests above and below can see the band's absence.
TEST(SegmentCells, FixedPointBandIsNeeded) {
  const Lattice l{{-1, -2}, 0.25, 40, 64};  // [-1, 9] × [-2, 14]
  Rng rng(11, Stream::motion);
  const auto on = [&](double step, double lo, double hi) {
    const auto n = static_cast<std::uint32_t>((hi - lo) / step);
    return lo + step * static_cast<double>(rng.next_u32() % (n + 1));
  };
  int with_band = 0, without_band = 0, segments = 0;
  for (int k = 0; k < 3000; ++k) {
    const double step = k % 3 == 0 ? 0.25 : (k % 3 == 1 ? 0.125 : 1.0 / 64);
    Vec2 a{on(step, -1.5, 9.5), on(step, -2.5, 14.5)};
    Vec2 b{on(step, -1.5, 9.5), on(step, -2.5, 14.5)};
    if (b.x < a.x) std::swap(a, b);
    if (std::abs(b.x - a.x) > std::abs(b.y - a.y) || a.x == b.x) continue;
    ++segments;
    const std::set<Cell> expected = brute_cells_scaled(l, a, b, 64);
    with_band += column_walk_cells(l, a, b, 1.0) != expected;
    without_band += column_walk_cells(l, a, b, 0.0) != expected;
  }
  EXPECT_GT(segments, 1000);
  EXPECT_EQ(with_band, 0);
  EXPECT_GT(without_band, 20);
}

// Far from the origin and with small cells (the fixed point's band grows with the coordinates'
// magnitude in cells), through lattice vertices and along edges: exact against the brute force.
TEST(SegmentCells, MatchesBruteForceFarOutAndWithSmallCells) {
  struct Case {
    Lattice lattice;
    double scale;  // 1 / (a coordinate's step)
  };
  const double far = 262144;  // 2¹⁸
  for (const Case& c : {Case{{{far, -far}, 1.0 / 64, 48, 40}, 1024},
                        Case{{{-far / 4, far / 4}, 1.0 / 1024, 40, 48}, 4096},
                        Case{{{far * 64, 1}, 1.0 / 2, 36, 40}, 4}}) {
    const Lattice& l = c.lattice;
    Rng rng(13, Stream::motion);
    const double w = l.cell * l.columns, h = l.cell * l.rows;
    const auto coordinate = [&](double origin, double extent, int k) {
      const double step = k % 2 == 0 ? l.cell : (k % 4 == 1 ? l.cell / 2 : 1.0 / c.scale);
      const auto n = static_cast<std::uint32_t>(extent * 1.25 / step);
      return origin - extent / 8 + step * static_cast<double>(rng.next_u32() % (n + 1));
    };
    int mismatches = 0;
    std::size_t cells = 0;
    for (int k = 0; k < 400; ++k) {
      const Vec2 a{coordinate(l.origin.x, w, k), coordinate(l.origin.y, h, k)};
      Vec2 b{coordinate(l.origin.x, w, k + 1), coordinate(l.origin.y, h, k + 1)};
      if (k % 5 == 0) b.y = a.y + (b.x - a.x);  // through lattice vertices when a is on one
      const std::set<Cell> expected = brute_cells_scaled(l, a, b, c.scale);
      cells += expected.size();
      mismatches += walked_cells(l, a, b) != expected;
    }
    EXPECT_EQ(mismatches, 0) << "cell " << l.cell;
    EXPECT_GT(cells, 2000u) << "cell " << l.cell;
  }
}

// Long segments, across two thousand columns and rows (the fixed point's sum drifts by up to a
// unit a column), and segments from 2²⁸ rows or more away (beyond which the walk decides every
// edge by the rounded double instead of the fixed point): exact against the brute force.
TEST(SegmentCells, MatchesBruteForceOnLongAndFarReachingSegments) {
  const Lattice l{{-0.5, 0.25}, 1.0 / 64, 2048, 2048};  // [-0.5, 31.5] × [0.25, 32.25]
  Rng rng(17, Stream::motion);
  const auto on = [&](double step) {
    return -1.0 +
           step * static_cast<double>(rng.next_u32() % static_cast<std::uint32_t>(34 / step));
  };
  int mismatches = 0;
  std::size_t cells = 0;
  for (int k = 0; k < 12; ++k) {
    const double step = k % 3 == 0 ? 1.0 / 64 : (k % 3 == 1 ? 1.0 / 128 : 1.0 / 1024);
    Vec2 a{on(step), on(step)};
    Vec2 b{on(step), on(step)};
    if (k % 4 == 0) b.y = a.y + (k % 8 == 0 ? 1.0 : 2.0) * (b.x - a.x);  // slope 1 or 2
    const std::set<Cell> expected = brute_cells_scaled(l, a, b, 1024);
    cells += expected.size();
    mismatches += walked_cells(l, a, b) != expected;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(cells, 10000u);
  // From far below the lattice (2²⁸ rows and more) into it, steep and shallow-ish.
  const Lattice unit{{0, 0}, 1, 30, 30};
  mismatches = 0;
  cells = 0;
  for (int k = 0; k < 60; ++k) {
    const double below = -268435456.0 - static_cast<double>(rng.next_u32() % 64);  // -2²⁸ - …
    const Vec2 a{k % 2 == 0 ? -0.5 * 268435456.0 : static_cast<double>(rng.next_u32() % 30), below};
    const Vec2 b{static_cast<double>(rng.next_u32() % 64) / 2.0,
                 static_cast<double>(rng.next_u32() % 64) / 2.0};
    const std::set<Cell> expected = brute_cells_scaled(unit, a, b, 2);
    cells += expected.size();
    mismatches += walked_cells(unit, a, b) != expected;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(cells, 300u);
}

/// A floating brute force for a lattice whose edges are not dyadic (c = 0.1): Liang–Barsky
/// clipping of the segment to the open square in long double, kept when the clipped parameter
/// interval is non-empty and its midpoint lies strictly inside.
bool clip_meets(Vec2 a, Vec2 b, double x0, double y0, double x1, double y1) {
  long double lo = 0, hi = 1;
  const auto clip = [&](long double p, long double d, long double e0, long double e1) {
    if (d == 0) {
      if (!(p > e0 && p < e1)) lo = 2;
      return;
    }
    long double t0 = (e0 - p) / d, t1 = (e1 - p) / d;
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  };
  clip(a.x, static_cast<long double>(b.x) - a.x, x0, x1);
  clip(a.y, static_cast<long double>(b.y) - a.y, y0, y1);
  if (lo > hi) return false;
  const long double t = (lo + hi) / 2;
  const long double mx = a.x + t * (static_cast<long double>(b.x) - a.x);
  const long double my = a.y + t * (static_cast<long double>(b.y) - a.y);
  return mx > x0 && mx < x1 && my > y0 && my < y1;
}

TEST(SegmentCells, MatchesClippingOnARandomDecimalLattice) {
  const Lattice l{{0, 0}, 0.1, 120, 100};
  Rng rng(5, Stream::motion);
  int mismatches = 0;
  std::size_t cells = 0;
  for (int k = 0; k < 400; ++k) {
    const Vec2 a{rng.uniform(-1, 13), rng.uniform(-1, 11)};
    const Vec2 b = k % 2 == 0 ? Vec2{rng.uniform(-1, 13), rng.uniform(-1, 11)}
                              : a + rng.uniform(0, 3) * direction(rng.uniform(0, 2 * kPi));
    std::set<Cell> expected;
    for (int i = 0; i < l.columns; ++i) {
      for (int j = 0; j < l.rows; ++j) {
        if (clip_meets(a, b, l.edge_x(i), l.edge_y(j), l.edge_x(i + 1), l.edge_y(j + 1))) {
          expected.insert({i, j});
        }
      }
    }
    cells += expected.size();
    mismatches += walked_cells(l, a, b) != expected;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(cells, 10000u);
}

Polygon polygon(std::vector<Vec2> v) {
  return Polygon(std::move(v), false);
}

/// A 12 × 10 world: a concave U, a ring (a square with a square hole, closed but for a slit
/// narrower than a cell) holding a small obstacle (nested), a thin diagonal sliver and a
/// triangle whose edges pass through cell centres.
Environment test_world() {
  std::vector<Polygon> obstacles;
  obstacles.push_back(polygon({{1, 1}, {4, 1}, {4, 4}, {3, 4}, {3, 2}, {2, 2}, {2, 4}, {1, 4}}));
  // Ring around [7, 11] × [5, 9] with hole [7.5, 10.5] × [5.5, 8.5] and a slit at x ∈ [9, 9.1].
  obstacles.push_back(polygon({{7, 5},
                               {9, 5},
                               {9, 5.5},
                               {7.5, 5.5},
                               {7.5, 8.5},
                               {10.5, 8.5},
                               {10.5, 5.5},
                               {9.1, 5.5},
                               {9.1, 5},
                               {11, 5},
                               {11, 9},
                               {7, 9}}));
  obstacles.push_back(polygon({{8.5, 6.5}, {9.5, 6.5}, {9.5, 7.5}, {8.5, 7.5}}));
  obstacles.push_back(polygon({{5, 0.5}, {6.1, 3.9}, {5.9, 4}}));
  obstacles.push_back(polygon({{1.125, 6.125}, {4.125, 6.125}, {1.125, 9.125}}));
  for (const Polygon& o : obstacles) EXPECT_FALSE(polygon_defect(o.vertices).has_value());
  return Environment(12, 10, std::move(obstacles));
}

/// Reachable cells by union–find over the free cells (computed cell by cell from the
/// definition), the start's component.
std::vector<char> reachable_by_union_find(const Environment& env, const Lattice& l, double width,
                                          double height, Vec2 start) {
  const int nx = l.columns, ny = l.rows;
  std::vector<char> free(static_cast<std::size_t>(nx * ny), 0);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Vec2 c{l.origin.x + (i + 0.5) * l.cell, l.origin.y + (j + 0.5) * l.cell};
      bool f = c.x <= l.origin.x + width && c.y <= l.origin.y + height;
      for (const Polygon& o : env.obstacles()) f = f && !strictly_inside(o.vertices, c);
      free[static_cast<std::size_t>(j * nx + i)] = f;
    }
  }
  std::vector<int> parent(static_cast<std::size_t>(nx * ny));
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      x = parent[static_cast<std::size_t>(x)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    }
    return x;
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int k = j * nx + i;
      if (!free[static_cast<std::size_t>(k)]) continue;
      if (i + 1 < nx && free[static_cast<std::size_t>(k + 1)])
        parent[static_cast<std::size_t>(find(k))] = find(k + 1);
      if (j + 1 < ny && free[static_cast<std::size_t>(k + nx)])
        parent[static_cast<std::size_t>(find(k))] = find(k + nx);
    }
  }
  const int si = static_cast<int>(std::floor((start.x - l.origin.x) / l.cell));
  const int sj = static_cast<int>(std::floor((start.y - l.origin.y) / l.cell));
  const int root = find(sj * nx + si);
  std::vector<char> out(free.size(), 0);
  if (!free[static_cast<std::size_t>(sj * nx + si)]) return out;
  for (int k = 0; k < nx * ny; ++k) out[static_cast<std::size_t>(k)] = find(k) == root;
  return out;
}

struct GridCase {
  Vec2 origin;
  double width, height, cell;
  Vec2 start;
  bool hole_reachable;  ///< Whether the ring's hole is reachable (its slit holds free centres).
};

TEST(TruthGrid, ReachableMatchesUnionFind) {
  const Environment env = test_world();
  for (const GridCase& g : {GridCase{{0, 0}, 12, 10, 0.25, {0.5, 0.5}, false},
                            GridCase{{0, 0}, 12, 10, 0.1, {6.05, 9.5}, true},
                            GridCase{{0, 0}, 12, 10, 0.3, {11.9, 0.1}, false},  // 0.3 ∤ 10
                            GridCase{{2, 1.5}, 8.5, 7.25, 0.125, {6.5, 5}, true},
                            GridCase{{0, 0}, 12, 10, 0.25, {8, 6}, true}}) {  // in the hole
    const TruthGrid grid(env, g.origin, g.width, g.height, g.cell, g.start);
    const std::vector<char> expected =
        reachable_by_union_find(env, grid.lattice(), g.width, g.height, g.start);
    std::size_t count = 0, mismatches = 0;
    for (int j = 0; j < grid.rows(); ++j) {
      for (int i = 0; i < grid.columns(); ++i) {
        const bool e = expected[static_cast<std::size_t>(j * grid.columns() + i)];
        count += e;
        mismatches += grid.reachable(i, j) != e;
      }
    }
    EXPECT_EQ(mismatches, 0u) << "cell " << g.cell;
    EXPECT_EQ(grid.reachable_count(), count);
    EXPECT_GT(count, 100u);
    const auto hole = [&](double v, double o) {
      return static_cast<int>(std::floor((v - o) / g.cell));
    };
    EXPECT_EQ(grid.reachable(hole(8, g.origin.x), hole(6, g.origin.y)), g.hole_reachable);
    if (!g.hole_reachable) {
      EXPECT_LT(count, grid.free_count());
    }
  }
}

TEST(TruthGrid, SizesAndCap) {
  EXPECT_EQ(TruthGrid::cell_count(50, 50, 0.1), 250000u);
  EXPECT_EQ(TruthGrid::cell_count(10, 10, 0.3), 34u * 34u);
  EXPECT_EQ(TruthGrid::cell_count(4096, 4096, 1), std::size_t{1} << 24);
  EXPECT_FALSE(TruthGrid::cell_count(4096, 4097, 1).has_value());
  EXPECT_FALSE(TruthGrid::cell_count(1e300, 1, 1e-300).has_value());
  EXPECT_FALSE(TruthGrid::cell_count(10, 10, 0).has_value());
  EXPECT_FALSE(TruthGrid::cell_count(10, std::nan(""), 1).has_value());
  const Environment env = test_world();
  EXPECT_THROW(TruthGrid(env, {0, 0}, 12, 10, 1e-4, {1, 1}), InvariantError);
}

/// A beam of test_world() from a random point (x in [0, 12], y in [0, 10]) in a random direction
/// to its hit (or the point itself when it hits nothing), both ends rounded to multiples of
/// 1/snap.
std::pair<Vec2, Vec2> snapped_beam(const Environment& env, Rng& rng, double snap) {
  const Vec2 a{rng.uniform(0, 12), rng.uniform(0, 10)};
  const Vec2 d = direction(rng.uniform(0, 2 * kPi));
  const auto hit = env.cast(a, d);
  const Vec2 b = hit ? a + hit->distance * d : a;
  const auto round = [&](Vec2 p) {
    return Vec2{std::round(p.x * snap) / snap, std::round(p.y * snap) / snap};
  };
  return {round(a), round(b)};
}

class ObserveTest : public ::testing::TestWithParam<GridCase> {};

TEST_P(ObserveTest, MatchesBruteForceOverBeams) {
  const Environment env = test_world();
  const GridCase g = GetParam();
  TruthGrid grid(env, g.origin, g.width, g.height, g.cell, g.start);
  std::set<Cell> expected;
  Rng rng(9, Stream::motion);
  std::size_t newly = 0;
  for (int k = 0; k < 3000; ++k) {
    // Beams from free points to their hit, rounded to 1/64 so the brute force is exact; every
    // fourth one snapped to cell corners to run along edges and through vertices.
    const auto [a, b] = snapped_beam(env, rng, k % 4 == 0 ? 4.0 : 64.0);
    newly += grid.observe(a, b);
    for (const Cell& c : brute_cells(grid.lattice(), a, b)) {
      if (grid.reachable(c.first, c.second)) expected.insert(c);
    }
    if (k == 20 || k == 2999) {
      std::set<Cell> got;
      for (int j = 0; j < grid.rows(); ++j) {
        for (int i = 0; i < grid.columns(); ++i) {
          if (grid.observed(i, j)) got.insert({i, j});
        }
      }
      EXPECT_EQ(got, expected) << "after beam " << k;
      if (k == 20) {
        EXPECT_LT(grid.coverage(), 0.5);
      }
    }
  }
  EXPECT_EQ(grid.observed_count(), expected.size());
  EXPECT_EQ(newly, expected.size());
  EXPECT_DOUBLE_EQ(grid.coverage(), static_cast<double>(expected.size()) /
                                        static_cast<double>(grid.reachable_count()));
  EXPECT_GT(grid.coverage(), 0.5);
  grid.clear_observed();
  EXPECT_EQ(grid.observed_count(), 0u);
  EXPECT_EQ(grid.coverage(), 0.0);
}

// The whole world, and a part of it from another origin (beams leave and enter its lattice).
INSTANTIATE_TEST_SUITE_P(TruthGrid, ObserveTest,
                         ::testing::Values(GridCase{{0, 0}, 12, 10, 0.25, {0.5, 0.5}, false},
                                           GridCase{{2, 1.5}, 8.5, 7.25, 0.125, {6.5, 5}, true}));

// Beam by beam, not only in the end: each observe returns exactly the reachable cells of its
// beam that no earlier beam met (brute force), so a chunk skipped wrongly cannot hide behind a
// later beam that observes the same cells. Long beams from the world's corners and edges sweep
// over explored and unexplored space alike, many through lattice vertices.
TEST(TruthGrid, EachBeamAddsExactlyItsNewCells) {
  const Environment env = test_world();
  for (const GridCase& g : {GridCase{{0, 0}, 12, 10, 0.125, {0.5, 0.5}, false},
                            GridCase{{0.5, 0.25}, 11, 9.5, 0.0625, {6.05, 9.5}, true}}) {
    TruthGrid grid(env, g.origin, g.width, g.height, g.cell, g.start);
    std::set<Cell> seen;
    Rng rng(21, Stream::motion);
    int mismatches = 0;
    std::size_t total = 0;
    for (int k = 0; k < 1500; ++k) {
      // From a free point snapped to 1/64 (every third to a cell corner) to its hit.
      const auto [a, b] = snapped_beam(env, rng, k % 3 == 0 ? 1.0 / g.cell : 64.0);
      std::size_t fresh = 0;
      for (const Cell& c : brute_cells(grid.lattice(), a, b)) {
        if (grid.reachable(c.first, c.second) && seen.insert(c).second) ++fresh;
      }
      total += fresh;
      mismatches += grid.observe(a, b) != fresh;
    }
    EXPECT_EQ(mismatches, 0) << "cell " << g.cell;
    EXPECT_EQ(grid.observed_count(), seen.size());
    EXPECT_GT(total, grid.reachable_count() / 2) << "cell " << g.cell;
  }
}

// The chunk skip against its worst case: every reachable cell observed but one of the beam's
// own, for each of its cells in turn (the others by segments along the rows' centres, the cell's
// row in two pieces ending on its edges), so that the beam must report exactly that cell
// however little of its chunk's band is left. Steep and shallow beams, many through vertices.
TEST(TruthGrid, ABeamFindsItsOnlyCellLeft) {
  const Environment env = test_world();
  for (const GridCase& g : {GridCase{{0, 0}, 12, 10, 0.25, {0.5, 0.5}, false},
                            GridCase{{2, 1.5}, 8.5, 7.25, 0.125, {6.5, 5}, true}}) {
    TruthGrid grid(env, g.origin, g.width, g.height, g.cell, g.start);
    const Lattice& l = grid.lattice();
    Rng rng(23, Stream::motion);
    int mismatches = 0, cells = 0;
    for (int k = 0; k < 120; ++k) {
      const double snap = k % 2 == 0 ? 1.0 / g.cell : 64.0;
      const auto at = [&](double lo, double hi) {
        return std::round(rng.uniform(lo, hi) * snap) / snap;
      };
      const Vec2 a{at(0, 12), at(0, 10)}, b{at(0, 12), at(0, 10)};
      for (const Cell& c : brute_cells(l, a, b)) {
        if (!grid.reachable(c.first, c.second)) continue;
        grid.clear_observed();
        const double left = l.origin.x - 1, right = l.edge_x(l.columns) + 1;
        for (int j = 0; j < l.rows; ++j) {
          const double y = (l.edge_y(j) + l.edge_y(j + 1)) / 2;
          if (j != c.second) {
            grid.observe({left, y}, {right, y});
          } else {
            grid.observe({left, y}, {l.edge_x(c.first), y});
            grid.observe({l.edge_x(c.first + 1), y}, {right, y});
          }
        }
        ++cells;
        if (grid.observed_count() + 1 != grid.reachable_count() || grid.observe(a, b) != 1) {
          ++mismatches;
        }
      }
    }
    EXPECT_EQ(mismatches, 0) << "cell " << g.cell;
    EXPECT_GT(cells, 2000) << "cell " << g.cell;
  }
}

TEST(TruthGrid, StartCellNotFreeReachesNothing) {
  const Environment env = test_world();
  const TruthGrid grid(env, {0, 0}, 12, 10, 0.25, {1.5, 1.5});  // inside the U's left arm
  EXPECT_EQ(grid.reachable_count(), 0u);
  EXPECT_EQ(grid.coverage(), 0.0);
}

}  // namespace
}  // namespace scout
