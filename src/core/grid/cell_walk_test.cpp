#include "core/grid/cell_walk.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/random/rng.h"

namespace scout {
namespace {

/// Brute force: every cell of the segment's bounding box, clipped by the slab method; kept when
/// the clipped interval has positive length and its midpoint lies in the half-open cell. Sorted
/// by entry parameter.
std::vector<CellVisit> brute_cells(Vec2 o, Vec2 d, double g, double max_t) {
  const Vec2 e = o + max_t * d;
  const int i0 = static_cast<int>(std::floor(std::min(o.x, e.x) / g)) - 1;
  const int i1 = static_cast<int>(std::floor(std::max(o.x, e.x) / g)) + 1;
  const int j0 = static_cast<int>(std::floor(std::min(o.y, e.y) / g)) - 1;
  const int j1 = static_cast<int>(std::floor(std::max(o.y, e.y) / g)) + 1;
  std::vector<CellVisit> cells;
  for (int i = i0; i <= i1; ++i) {
    for (int j = j0; j <= j1; ++j) {
      double lo = 0.0, hi = max_t;
      const auto clip = [&](double p, double v, double a, double b) {
        if (v == 0.0) {
          if (p < a || p > b) lo = hi + 1;
          return;
        }
        double t0 = (a - p) / v, t1 = (b - p) / v;
        if (t0 > t1) std::swap(t0, t1);
        lo = std::max(lo, t0);
        hi = std::min(hi, t1);
      };
      clip(o.x, d.x, static_cast<double>(i) * g, static_cast<double>(i + 1) * g);
      clip(o.y, d.y, static_cast<double>(j) * g, static_cast<double>(j + 1) * g);
      if (!(hi > lo)) continue;
      const Vec2 mid = o + (0.5 * (lo + hi)) * d;
      if (std::floor(mid.x / g) != i || std::floor(mid.y / g) != j) continue;
      cells.push_back({{i, j}, lo});
    }
  }
  std::sort(cells.begin(), cells.end(),
            [](const CellVisit& a, const CellVisit& b) { return a.t < b.t; });
  return cells;
}

void expect_same(const std::vector<CellVisit>& got, const std::vector<CellVisit>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].cell, want[k].cell) << "cell " << k;
    EXPECT_NEAR(got[k].t, want[k].t, 1e-9) << "cell " << k;
  }
}

TEST(CellWalk, MatchesABruteForceCellWalkOnRandomRays) {
  Rng rng(4, Stream::strategy);
  std::vector<CellVisit> got;
  for (int trial = 0; trial < 3000; ++trial) {
    const double g = trial % 3 == 0 ? 0.5 : trial % 3 == 1 ? 2.0 : 0.37;
    const Vec2 o{rng.uniform(-20, 20), rng.uniform(-20, 20)};
    const double a = rng.uniform(0, 2 * kPi);
    const Vec2 d = direction(a);
    const double len = rng.uniform(0.01, 15);
    walk_cells(o, d, g, len, got);
    SCOPED_TRACE(trial);
    expect_same(got, brute_cells(o, d, g, len));
  }
}

TEST(CellWalk, AxisAlignedAndDiagonalRaysOnTheLattice) {
  std::vector<CellVisit> got;
  // Along the boundary y = 1 (cells are half-open: the row above), both ways.
  walk_cells({0.25, 1.0}, {1, 0}, 0.5, 1.2, got);
  expect_same(got, brute_cells({0.25, 1.0}, {1, 0}, 0.5, 1.2));
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].cell, (CellIndex{0, 2}));
  EXPECT_EQ(got[2].cell, (CellIndex{2, 2}));
  walk_cells({1.0, 1.0}, {-1, 0}, 0.5, 0.9, got);  // starts on a vertex heading −x
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].cell, (CellIndex{1, 2}));
  EXPECT_EQ(got[1].cell, (CellIndex{0, 2}));
  // Through lattice vertices exactly: diagonal steps, no side cells.
  const double s = std::sqrt(0.5);
  walk_cells({0.25, 0.25}, {s, s}, 0.5, 2.0, got);
  expect_same(got, brute_cells({0.25, 0.25}, {s, s}, 0.5, 2.0));
  ASSERT_EQ(got.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(got[k].cell, (CellIndex{k, k}));
  walk_cells({0.0, 0.0}, {-s, -s}, 0.5, 1.0, got);  // from a vertex, heading down-left
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].cell, (CellIndex{-1, -1}));
  EXPECT_EQ(got[1].cell, (CellIndex{-2, -2}));
}

TEST(CellWalk, StopsAtTheLengthAndStartsInTheOriginsCell) {
  std::vector<CellVisit> got;
  walk_cells({3.1, 7.9}, direction(0.3), 2.0, 1e-6, got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].cell, (CellIndex{1, 3}));
  walk_cells({3.1, 7.9}, direction(0.3), 2.0, 0.0, got);
  EXPECT_TRUE(got.empty());
  // A long ray: 1000 units at g = 0.5 crosses 2000 columns; no drift in the last entry.
  walk_cells({0.1, 0.2}, {1, 0}, 0.5, 1000.0, got);
  ASSERT_EQ(got.size(), 2001u);
  EXPECT_EQ(got.back().cell, (CellIndex{2000, 0}));
  EXPECT_DOUBLE_EQ(got.back().t, 1000.0 - 0.1);
}

}  // namespace
}  // namespace scout
