#include "core/grid/grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <utility>
#include <vector>

#include "core/check.h"
#include "core/geometry/polygon.h"
#include "core/random/rng.h"
#include "core/sim/scenario.h"

namespace scout {

/// Reaches into GridModel to check what its results depend on but do not show: every counter
/// equals a recount of the cells (the per-tile counts gate the collision query's early exit),
/// and every non-zero cell's owner is a point whose mass there is exactly the cell's value
/// (update_points relies on it).
class GridModelProbe {
 public:
  static void expect_consistent(const GridModel& g) {
    std::size_t total = 0;
    GridModel::FixedSum sum;
    int bad_owners = 0;
    std::vector<std::vector<double>> masses(g.points_.size());  // per owner, computed once
    for (std::size_t b = 0; b < g.blocks_; ++b) {
      const GridModel::Block& blk = g.block(b);
      const GridModel::TileInfo& info = g.tiles_[b];
      std::uint32_t nonzero = 0;
      for (int local = 0; local < GridModel::kTileCells; ++local) {
        const double p = blk.p[static_cast<std::size_t>(local)];
        const std::uint32_t owner = blk.owner[static_cast<std::size_t>(local)];
        if (p == 0.0) {
          bad_owners += owner != GridModel::kNoOwner;
          continue;
        }
        ++nonzero;
        sum.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(p * 0x1p62)));
        const int i = info.ti * GridModel::kTile + local % GridModel::kTile;
        const int j = info.tj * GridModel::kTile + local / GridModel::kTile;
        if (owner >= g.points_.size()) {
          ++bad_owners;
          continue;
        }
        const GridModel::Box& box = g.boxes_[owner];
        if (i < box.i0 || i > box.i1 || j < box.j0 || j > box.j1) {
          ++bad_owners;
          continue;
        }
        std::vector<double>& m = masses[owner];
        if (m.empty()) {
          m.resize(g.mass_count(owner));
          g.masses_of(owner, m.data());
        }
        const double mass = m[static_cast<std::size_t>(i - box.i0)] *
                            m[static_cast<std::size_t>(box.i1 - box.i0 + 1 + j - box.j0)];
        bad_owners += mass != p;
      }
      EXPECT_EQ(info.nonzero, nonzero) << "tile " << info.ti << ", " << info.tj;
      total += nonzero;
    }
    EXPECT_EQ(bad_owners, 0);
    // The index: each tile lists, ascending, exactly the points whose box meets it.
    std::vector<std::vector<std::uint32_t>> expected(g.blocks_);
    std::size_t refs = 0;
    for (std::uint32_t id = 0; id < g.points_.size(); ++id) {
      const GridModel::Box& box = g.boxes_[id];
      for (int tj = box.j0 >> 3; tj <= box.j1 >> 3; ++tj) {
        for (int ti = box.i0 >> 3; ti <= box.i1 >> 3; ++ti) {
          const std::int32_t k = g.block_at(ti, tj);
          ASSERT_GE(k, 0) << "point " << id << " has no block at tile " << ti << ", " << tj;
          expected[static_cast<std::size_t>(k)].push_back(id);
          ++refs;
        }
      }
    }
    for (std::size_t b = 0; b < g.blocks_; ++b) {
      EXPECT_EQ(g.tiles_[b].ids, expected[b])
          << "tile " << g.tiles_[b].ti << ", " << g.tiles_[b].tj;
    }
    EXPECT_EQ(g.tile_refs_, refs);
    EXPECT_EQ(g.nonzero_, total);
    EXPECT_EQ(g.sum_.hi, sum.hi);
    EXPECT_EQ(g.sum_.lo, sum.lo);
  }
};

namespace {

// ---------------------------------------------------------------------------------------------
// The reference: docs/overview.md#grid written out per cell, independently of GridModel. Each
// point's cells are found by scanning candidate indices with the closed-box rule (cell [i·g,
// (i+1)·g) meets [lo, hi] iff i·g ≤ hi and (i+1)·g > lo), each cell's mass is evaluated on its own
// with two std::erfc calls per axis, Φ((b − μ)/σ) = ½·erfc((μ − b)/√(2σ²)), and the cell keeps the
// maximum over points. GridModel evaluates ½·erfc with its own polynomials (within 2.5e-16), so
// the values agree within kTolerance; the extent and the set of non-zero cells agree exactly.
// Exactness of the incremental machinery is checked against a fresh GridModel instead: bit for
// bit.

constexpr double kTolerance = 2e-15;

struct Ref {
  double g = 1.0;
  int i0 = 0, i1 = -1, j0 = 0, j1 = -1;  // the extent (empty when i1 < i0)
  std::vector<double> p;                 // dense over the extent, row-major

  bool empty() const { return i1 < i0; }
  double at(int i, int j) const {
    if (i < i0 || i > i1 || j < j0 || j > j1) return 0.0;
    return p[static_cast<std::size_t>((j - j0) * (i1 - i0 + 1) + (i - i0))];
  }
  double completeness() const {
    if (empty()) return 0.0;
    std::size_t nz = 0;
    for (double v : p) nz += v > 0.0;
    return static_cast<double>(nz) / static_cast<double>(p.size());
  }
  double accuracy() const {
    std::size_t nz = 0;
    double sum = 0.0;
    for (double v : p) {
      if (v > 0.0) {
        ++nz;
        sum += v;
      }
    }
    return nz == 0 ? 0.0 : sum / static_cast<double>(nz);
  }
};

std::vector<int> ref_cells(double mean, double var, double g) {
  std::vector<int> cells;
  const double r = 3.0 * std::sqrt(var);
  const double lo = mean - r, hi = mean + r;
  const int first = static_cast<int>(std::floor(lo / g)) - 2;
  const int last = static_cast<int>(std::floor(hi / g)) + 2;
  for (int i = first; i <= last; ++i) {
    const double a = i * g, b = (i + 1) * g;
    if (var == 0.0 ? (a <= mean && mean < b) : (a <= hi && b > lo)) cells.push_back(i);
  }
  return cells;
}

double ref_mass(double mean, double var, double g, int i) {
  if (var == 0.0) return 1.0;  // only ever asked for the cell containing the mean
  const double s = std::sqrt(2.0 * var);
  return 0.5 * std::erfc((mean - (i + 1) * g) / s) - 0.5 * std::erfc((mean - i * g) / s);
}

Ref reference(std::span<const MappedPoint> points, double g) {
  Ref ref;
  ref.g = g;
  std::vector<std::pair<std::vector<int>, std::vector<int>>> cells;
  for (const MappedPoint& pt : points) {
    cells.emplace_back(ref_cells(pt.mean.x, pt.var_x, g), ref_cells(pt.mean.y, pt.var_y, g));
    const auto& [xs, ys] = cells.back();
    if (ref.empty())
      ref.i0 = xs.front(), ref.i1 = xs.back(), ref.j0 = ys.front(), ref.j1 = ys.back();
    ref.i0 = std::min(ref.i0, xs.front());
    ref.i1 = std::max(ref.i1, xs.back());
    ref.j0 = std::min(ref.j0, ys.front());
    ref.j1 = std::max(ref.j1, ys.back());
  }
  if (ref.empty()) return ref;
  const int w = ref.i1 - ref.i0 + 1;
  ref.p.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(ref.j1 - ref.j0 + 1), 0.0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const MappedPoint& pt = points[k];
    for (int j : cells[k].second) {
      for (int i : cells[k].first) {
        const double v = ref_mass(pt.mean.x, pt.var_x, g, i) * ref_mass(pt.mean.y, pt.var_y, g, j);
        double& cell = ref.p[static_cast<std::size_t>((j - ref.j0) * w + (i - ref.i0))];
        cell = std::max(cell, v);
      }
    }
  }
  return ref;
}

/// The grid equals the reference: the extent exactly, every value in and around it and the
/// row-major export within kTolerance (zero exactly where the reference is zero), completeness
/// exactly (a ratio of counts), accuracy within 1e-12.
void expect_matches(const GridModel& grid, const Ref& ref) {
  ASSERT_EQ(grid.cell_size(), ref.g);
  if (ref.empty()) {
    EXPECT_EQ(grid.columns(), 0);
    EXPECT_EQ(grid.rows(), 0);
  } else {
    ASSERT_EQ(grid.i0(), ref.i0);
    ASSERT_EQ(grid.j0(), ref.j0);
    ASSERT_EQ(grid.columns(), ref.i1 - ref.i0 + 1);
    ASSERT_EQ(grid.rows(), ref.j1 - ref.j0 + 1);
  }
  int mismatches = 0;
  for (int j = ref.j0 - 2; j <= ref.j1 + 2; ++j) {
    for (int i = ref.i0 - 2; i <= ref.i1 + 2; ++i) {
      const double v = grid.value(i, j), r = ref.at(i, j);
      if ((std::abs(v - r) > kTolerance || (v == 0.0) != (r == 0.0)) && ++mismatches <= 5) {
        ADD_FAILURE() << "cell (" << i << ", " << j << "): grid " << grid.value(i, j)
                      << ", reference " << ref.at(i, j);
      }
    }
  }
  ASSERT_EQ(mismatches, 0);
  std::vector<double> out;
  grid.copy_values(out);
  ASSERT_EQ(out.size(), static_cast<std::size_t>(grid.columns()) * grid.rows());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const int i = ref.i0 + static_cast<int>(k % static_cast<std::size_t>(grid.columns()));
    const int j = ref.j0 + static_cast<int>(k / static_cast<std::size_t>(grid.columns()));
    ASSERT_EQ(out[k], grid.value(i, j)) << "export index " << k;
  }
  EXPECT_EQ(grid.completeness(), ref.completeness());
  EXPECT_NEAR(grid.accuracy(), ref.accuracy(), 1e-12);
}

/// Two grids hold the same bits: cell size, extent, every value, completeness and accuracy.
void expect_identical(const GridModel& a, const GridModel& b) {
  ASSERT_EQ(a.cell_size(), b.cell_size());
  ASSERT_EQ(a.i0(), b.i0());
  ASSERT_EQ(a.j0(), b.j0());
  ASSERT_EQ(a.columns(), b.columns());
  ASSERT_EQ(a.rows(), b.rows());
  std::vector<double> va, vb;
  a.copy_values(va);
  b.copy_values(vb);
  ASSERT_EQ(va, vb);
  EXPECT_EQ(a.completeness(), b.completeness());
  EXPECT_EQ(a.accuracy(), b.accuracy());
}

/// A grid built from scratch, at `grid`'s cell size, from its current points.
GridModel fresh_copy(const GridModel& grid) {
  GridModel fresh(grid.cell_size(), grid.cell_size(), 1.0);
  for (const MappedPoint& p : grid.points()) fresh.map_point(p.mean, p.var_x, p.var_y);
  return fresh;
}

/// The probability mass of N(mean, var) in [lo, hi), in long double through erf (not erfc).
long double mass_ld(double mean, double var, double lo, double hi) {
  const long double s = std::sqrt(2.0L * var);
  return 0.5L * (std::erf((hi - static_cast<long double>(mean)) / s) -
                 std::erf((lo - static_cast<long double>(mean)) / s));
}

// ---------------------------------------------------------------------------------------------

TEST(Grid, RejectsBadParametersAndInputs) {
  EXPECT_THROW(GridModel(0.5, 1.0, 0.5), InvariantError);  // min_gran > start_gran
  EXPECT_THROW(GridModel(1.0, 0.0, 0.5), InvariantError);
  EXPECT_THROW(GridModel(1.0, 0.5, 0.0), InvariantError);
  EXPECT_THROW(GridModel(1.0, 0.5, 1.5), InvariantError);
  GridModel grid(1.0, 0.5, 0.5);
  EXPECT_THROW(grid.map_point({std::nan(""), 0.0}, 0.1, 0.1), InvariantError);
  EXPECT_THROW(grid.map_point({0.0, 0.0}, -0.1, 0.1), InvariantError);
  EXPECT_THROW(grid.map_point({0.0, 0.0}, 0.1, INFINITY), InvariantError);
  EXPECT_TRUE(grid.points().empty());
  grid.map_point({0.0, 0.0}, 0.1, 0.1);
  const std::vector<PointUpdate> out_of_range{{1, {0.0, 0.0}, 0.1, 0.1}};
  EXPECT_THROW(grid.update_points(out_of_range), InvariantError);
  const std::vector<PointUpdate> twice{{0, {1.0, 0.0}, 0.1, 0.1}, {0, {2.0, 0.0}, 0.1, 0.1}};
  EXPECT_THROW(grid.update_points(twice), InvariantError);
  EXPECT_EQ(grid.points()[0].mean, (Vec2{0.0, 0.0}));  // nothing changed
  expect_matches(grid, reference(grid.points(), 1.0));
}

TEST(Grid, TakesItsParametersFromGridParams) {
  GridParams params;
  params.start_gran = 1.5;
  params.min_gran = 0.25;
  params.split = 0.7;
  const GridModel grid(params);
  EXPECT_EQ(grid.cell_size(), 1.5);
}

TEST(Grid, EmptyGrid) {
  const GridModel grid(1.0, 0.5, 0.5);
  EXPECT_EQ(grid.columns(), 0);
  EXPECT_EQ(grid.rows(), 0);
  EXPECT_EQ(grid.completeness(), 0.0);
  EXPECT_EQ(grid.accuracy(), 0.0);
  EXPECT_EQ(grid.value(0, 0), 0.0);
  std::vector<double> out{1.0};
  grid.copy_values(out);
  EXPECT_TRUE(out.empty());
}

TEST(Grid, CellContainingUsesHalfOpenCells) {
  const GridModel grid(0.5, 0.5, 0.5);
  EXPECT_EQ(grid.cell_containing({0.0, 0.0}), (CellIndex{0, 0}));
  EXPECT_EQ(grid.cell_containing({0.5, 0.4999}), (CellIndex{1, 0}));
  EXPECT_EQ(grid.cell_containing({-0.5, -0.0001}), (CellIndex{-1, -1}));
  EXPECT_EQ(grid.cell_containing({-3.3, 7.25}), (CellIndex{-7, 14}));
  const GridModel tenth(0.1, 0.1, 0.5);  // 0.3/0.1 rounds to 2.9999999999999996
  EXPECT_EQ(tenth.cell_containing({0.3, 0.7}).i, 0.3 < 3 * 0.1 ? 2 : 3);
}

TEST(Grid, KnownMassesOfOneSigmaCells) {
  // A cell of half-width σ centred on μ holds erf(1/√2) of each axis (the 68 % rule); the next
  // cell holds Φ(3) − Φ(1), and the cell that only touches μ + 3σ holds Φ(5) − Φ(3).
  GridModel grid(0.5, 0.5, 1.0);
  grid.map_point({0.25, 0.25}, 0.0625, 0.0625);
  const double centre = 0.6826894921370859, next = 0.15730535589982697;
  const double tail = 0.0013496113800582;  // Φ(5) − Φ(3)
  EXPECT_NEAR(grid.value(0, 0), centre * centre, 1e-15);
  EXPECT_NEAR(grid.value(1, 0), next * centre, 1e-15);
  EXPECT_NEAR(grid.value(1, 1), next * next, 1e-15);
  // The box [−0.5, 1.0] meets cells −1..2 (cell 2 = [1.0, 1.5) touches it at 1.0).
  EXPECT_EQ(grid.i0(), -1);
  EXPECT_EQ(grid.j0(), -1);
  EXPECT_EQ(grid.columns(), 4);
  EXPECT_EQ(grid.rows(), 4);
  EXPECT_NEAR(grid.value(2, 0), tail * centre, 1e-15);
  EXPECT_NEAR(grid.value(-1, 0), next * centre, 1e-15);  // Φ(−1) − Φ(−3)
  EXPECT_NEAR(grid.value(2, 2), tail * tail, 1e-15);
  EXPECT_EQ(grid.value(3, 0), 0.0);
  EXPECT_EQ(grid.value(0, -2), 0.0);
}

struct ValueCase {
  const char* name;
  double g;
  Vec2 mean;
  double var_x, var_y;
};

TEST(Grid, MapPointMatchesAnIndependentPerCellEvaluation) {
  const ValueCase cases[] = {
      {"typical", 0.5, {3.1, 2.7}, 0.05, 0.3},
      {"both sigma zero", 0.5, {1.2, -0.7}, 0.0, 0.0},
      {"x sigma zero", 0.5, {0.3, 0.7}, 0.0, 0.2},
      {"y sigma zero", 0.25, {-0.3, 0.7}, 0.4, 0.0},
      {"mean on cell edges", 0.5, {1.0, -1.5}, 0.1, 0.1},
      {"sigma zero on a cell edge", 0.5, {1.0, -1.5}, 0.0, 0.0},
      {"negative coordinates", 0.5, {-3.3, -7.9}, 0.3, 0.05},
      {"tiny sigma", 0.5, {0.3, 0.2}, 1e-14, 1e-20},
      {"tiny sigma across an edge", 0.5, {0.5 + 1e-8, 0.2}, 1e-16, 1e-3},
      {"large sigma", 0.5, {2.0, -1.0}, 25.0, 5.0},
      {"coarse cells", 2.0, {-0.1, 0.1}, 0.5, 0.5},
      {"non-dyadic cells", 0.3, {0.9, -0.6}, 0.07, 0.02},
  };
  for (const ValueCase& c : cases) {
    SCOPED_TRACE(c.name);
    GridModel grid(c.g, c.g, 1.0);
    grid.map_point(c.mean, c.var_x, c.var_y);
    // In-box cells from the closed-box rule, masses from mass_ld; every other cell is 0.
    auto axis = [&](double mean, double var, int i) -> long double {
      const double a = i * c.g, b = (i + 1) * c.g;
      if (var == 0.0) return a <= mean && mean < b ? 1.0L : 0.0L;
      const double r = 3.0 * std::sqrt(var);
      if (!(a <= mean + r && b > mean - r)) return -1.0L;  // outside the box
      return mass_ld(mean, var, a, b);
    };
    int in_box = 0;
    const int ci = static_cast<int>(std::floor(c.mean.x / c.g));
    const int cj = static_cast<int>(std::floor(c.mean.y / c.g));
    const int rx = static_cast<int>(3.0 * std::sqrt(c.var_x) / c.g) + 4;
    const int ry = static_cast<int>(3.0 * std::sqrt(c.var_y) / c.g) + 4;
    for (int j = cj - ry; j <= cj + ry; ++j) {
      for (int i = ci - rx; i <= ci + rx; ++i) {
        const long double px = axis(c.mean.x, c.var_x, i), py = axis(c.mean.y, c.var_y, j);
        const bool inside = px >= 0 && py >= 0;
        const double expected = inside ? static_cast<double>(px * py) : 0.0;
        in_box += inside && px > 0 && py > 0;
        if (c.var_x == 0.0 && c.var_y == 0.0) {
          EXPECT_EQ(grid.value(i, j), expected) << i << ", " << j;
        } else {
          EXPECT_NEAR(grid.value(i, j), expected, 2e-15) << i << ", " << j;
        }
      }
    }
    EXPECT_GE(in_box, 1);
  }
}

TEST(Grid, SigmaZeroMarksExactlyTheCellContainingTheMean) {
  GridModel grid(0.5, 0.5, 1.0);
  grid.map_point({1.0, -1.5}, 0.0, 0.0);  // on the lower-left corner of cell (2, −3)
  EXPECT_EQ(grid.i0(), 2);
  EXPECT_EQ(grid.j0(), -3);
  EXPECT_EQ(grid.columns(), 1);
  EXPECT_EQ(grid.rows(), 1);
  EXPECT_EQ(grid.value(2, -3), 1.0);
  EXPECT_EQ(grid.completeness(), 1.0);
  EXPECT_EQ(grid.accuracy(), 1.0);
}

TEST(Grid, CompletenessAndAccuracyOfHandBuiltGrids) {
  GridModel grid(1.0, 1.0, 0.5);
  grid.map_point({0.5, 0.5}, 0.0, 0.0);
  EXPECT_EQ(grid.completeness(), 1.0);
  EXPECT_EQ(grid.accuracy(), 1.0);
  grid.map_point({2.5, 0.5}, 0.0, 0.0);  // extent 3 × 1, the middle cell empty
  EXPECT_EQ(grid.columns(), 3);
  EXPECT_EQ(grid.completeness(), 2.0 / 3.0);
  EXPECT_EQ(grid.accuracy(), 1.0);
  // A row of cells with known masses: σx = 0, σy² = 1/9 so 3σ = 1 and the box meets rows
  // −1..1 of cell (0, ·) centred at y = 0.5: masses Φ(1.5) − Φ(−1.5) and twice Φ(−1.5) − Φ(−4.5).
  GridModel row(1.0, 1.0, 1.0);
  row.map_point({0.5, 0.5}, 0.0, 1.0 / 9.0);
  EXPECT_EQ(row.rows(), 3);
  EXPECT_EQ(row.columns(), 1);
  const double mid = 0.8663855974622838, side = 0.06680380359573335;
  EXPECT_NEAR(row.value(0, 0), mid, 1e-15);
  EXPECT_NEAR(row.value(0, 1), side, 1e-15);
  EXPECT_NEAR(row.value(0, -1), side, 1e-15);
  EXPECT_EQ(row.completeness(), 1.0);
  EXPECT_NEAR(row.accuracy(), (mid + 2 * side) / 3, 1e-15);
  expect_matches(row, reference(row.points(), 1.0));
}

TEST(Grid, StorageMarginDoesNotChangeCompleteness) {
  // Far-apart points make the storage grow with margins on every side; the extent stays the
  // tight box of the boxes.
  GridModel grid(1.0, 1.0, 1.0);
  grid.map_point({0.5, 0.5}, 0.0, 0.0);
  grid.map_point({-40.5, 30.5}, 0.0, 0.0);
  grid.map_point({60.5, -20.5}, 0.0, 0.0);
  EXPECT_EQ(grid.i0(), -41);
  EXPECT_EQ(grid.j0(), -21);
  EXPECT_EQ(grid.columns(), 102);
  EXPECT_EQ(grid.rows(), 52);
  EXPECT_EQ(grid.completeness(), 3.0 / (102.0 * 52.0));
  EXPECT_EQ(grid.value(0, 0), 1.0);
  EXPECT_EQ(grid.value(-41, 30), 1.0);
  EXPECT_EQ(grid.value(60, -21), 1.0);
  expect_matches(grid, reference(grid.points(), 1.0));
}

TEST(Grid, MappingOrderDoesNotMatter) {
  Rng rng(11, Stream::motion);
  std::vector<MappedPoint> pts;
  for (int k = 0; k < 200; ++k) {
    pts.push_back(
        {{rng.uniform(-6, 6), rng.uniform(-6, 6)}, rng.uniform(0, 0.6), rng.uniform(0, 0.6)});
  }
  GridModel forward(0.5, 0.5, 0.5), backward(0.5, 0.5, 0.5);
  for (const MappedPoint& p : pts) forward.map_point(p.mean, p.var_x, p.var_y);
  for (auto it = pts.rbegin(); it != pts.rend(); ++it) {
    backward.map_point(it->mean, it->var_x, it->var_y);
  }
  std::vector<double> a, b;
  forward.copy_values(a);
  backward.copy_values(b);
  EXPECT_EQ(a, b);
  EXPECT_EQ(forward.i0(), backward.i0());
  EXPECT_EQ(forward.j0(), backward.j0());
  EXPECT_EQ(forward.completeness(), backward.completeness());
  EXPECT_EQ(forward.accuracy(), backward.accuracy());  // the fixed-point sum is order-free
  expect_matches(forward, reference(pts, 0.5));
}

TEST(Grid, RescalesWhenACellAndANeighbourExceedSplit) {
  GridModel grid(1.0, 0.25, 0.5);
  grid.map_point({0.9, 0.5}, 0.0, 0.0);
  EXPECT_EQ(grid.cell_size(), 1.0);
  // Cell (1, 0) and its neighbour (0, 0) both hold 1 > 0.5: halve once (to 0.5, although cells
  // (1, 1) and (2, 1) are adjacent again at the new size: at most one halving per point).
  grid.map_point({1.1, 0.5}, 0.0, 0.0);
  EXPECT_EQ(grid.cell_size(), 0.5);
  EXPECT_EQ(grid.value(1, 1), 1.0);
  EXPECT_EQ(grid.value(2, 1), 1.0);
  EXPECT_EQ(grid.columns(), 2);
  expect_matches(grid, reference(grid.points(), 0.5));
  grid.map_point({1.2, 0.6}, 0.0, 0.0);  // again: down to 0.25, the minimum
  EXPECT_EQ(grid.cell_size(), 0.25);
  grid.map_point({1.3, 0.6}, 0.0, 0.0);  // g/2 < min_gran: stays
  EXPECT_EQ(grid.cell_size(), 0.25);
  expect_matches(grid, reference(grid.points(), 0.25));
}

TEST(Grid, MinGranStopsRescaling) {
  GridModel grid(1.0, 0.75, 0.5);  // 0.5 < 0.75
  grid.map_point({0.5, 0.5}, 0.0, 0.0);
  grid.map_point({1.5, 0.5}, 0.0, 0.0);
  EXPECT_EQ(grid.cell_size(), 1.0);
  expect_matches(grid, reference(grid.points(), 1.0));
}

TEST(Grid, NoRescaleUnlessTheMeansCellExceedsSplit) {
  GridModel grid(1.0, 0.25, 0.5);
  grid.map_point({0.5, 0.5}, 0.0, 0.0);
  grid.map_point({1.5, 0.5}, 0.0, 1.0);  // its own cell holds ≈ 0.38: no split
  EXPECT_LT(grid.value(1, 0), 0.5);
  EXPECT_EQ(grid.cell_size(), 1.0);
  // Exactly at split is not above it.
  GridModel edge(1.0, 0.25, 0.5);
  edge.map_point({0.5, 0.5}, 0.0, 0.0);
  edge.map_point({2.0, 0.5}, 0.0001, 0.0);  // mean on the edge between cells 1 and 2: 0.5 each
  EXPECT_EQ(edge.value(1, 0), 0.5);
  EXPECT_EQ(edge.cell_size(), 1.0);
}

TEST(Grid, UpdateShrinksTheExtent) {
  GridModel grid(1.0, 1.0, 1.0);
  grid.map_point({0.5, 0.5}, 0.0, 0.0);
  grid.map_point({30.5, 0.5}, 0.2, 0.2);
  EXPECT_EQ(grid.columns(), 32);  // cells 0..31: the box of the second is x ∈ [29.16, 31.84]
  const std::vector<PointUpdate> back{{1, {1.5, 0.5}, 0.0, 0.0}};
  grid.update_points(back);
  EXPECT_EQ(grid.columns(), 2);
  EXPECT_EQ(grid.completeness(), 1.0);
  EXPECT_EQ(grid.value(30, 0), 0.0);
  expect_matches(grid, reference(grid.points(), 1.0));
}

TEST(Grid, UpdateRestoresCellsTheChangedPointOwned) {
  // Two overlapping points; moving the stronger away must bring back the weaker one's masses
  // (max is not invertible) and grow the storage for the new box.
  GridModel grid(0.5, 0.5, 1.0);
  grid.map_point({1.0, 1.0}, 0.5, 0.5);
  grid.map_point({1.1, 1.0}, 0.01, 0.01);
  const std::vector<PointUpdate> away{{1, {-25.0, 40.0}, 0.01, 0.0}};
  grid.update_points(away);
  expect_matches(grid, reference(grid.points(), 0.5));
  const std::vector<PointUpdate> both{{0, {1.1, 1.0}, 0.0, 0.0}, {1, {1.0, 1.0}, 0.5, 0.5}};
  grid.update_points(both);
  expect_matches(grid, reference(grid.points(), 0.5));
}

/// Maps a point uniform on [lo, hi]² with variances uniform on [0, var_max], drawn in that order
/// (braced initialisation sequences the draws; function arguments would not, and compilers
/// differ).
void map_random_point(GridModel& grid, Rng& rng, double lo, double hi, double var_max) {
  const MappedPoint p{
      {rng.uniform(lo, hi), rng.uniform(lo, hi)}, rng.uniform(0, var_max), rng.uniform(0, var_max)};
  grid.map_point(p.mean, p.var_x, p.var_y);
}

/// The variance of a random point: zero, tiny, typical, large, or zero on one axis.
std::pair<double, double> random_variance(Rng& rng) {
  const double u = rng.uniform();
  if (u < 0.1) return {0.0, 0.0};
  if (u < 0.15) return {1e-12, rng.uniform(0, 1e-6)};
  if (u < 0.25) return {rng.uniform(2, 6), rng.uniform(0.5, 6)};
  if (u < 0.32) return {0.0, rng.uniform(0.01, 0.5)};
  if (u < 0.39) return {rng.uniform(0.01, 0.5), 0.0};
  return {rng.uniform(0.01, 0.5), rng.uniform(0.01, 0.5)};
}

TEST(Grid, RaisingAfterAnUpdateLoweredCellsOfFullTiles) {
  // A dense cluster fills whole tiles (their lower bounds rise), an update moves the cluster
  // away (the cells fall back), then a wide point over the old place must raise those cells
  // again. Both ways of updating: replay (points since the last update) and recompute (older
  // points). Each grid is checked against a fresh build and the per-cell reference.
  for (const bool replay : {true, false}) {
    GridModel grid(0.25, 0.25, 1.0);
    Rng rng(7, Stream::sensor);
    if (!replay) {
      grid.map_point({20.0, 20.0}, 0.01, 0.01);
      grid.update_points(std::vector<PointUpdate>{{0, {20.0, 20.0}, 0.01, 0.01}});
    }
    const std::size_t first = grid.points().size();
    for (int k = 0; k < 300; ++k) {
      grid.map_point({rng.uniform(0, 4), rng.uniform(0, 4)}, 0.02, 0.02);
    }
    if (!replay) grid.update_points(std::vector<PointUpdate>{{0, {20.5, 20.0}, 0.01, 0.01}});
    std::vector<PointUpdate> moves;
    for (std::size_t id = first; id < grid.points().size(); ++id) {
      const MappedPoint& p = grid.points()[id];
      moves.push_back({id, {p.mean.x + 10.0, p.mean.y}, p.var_x, p.var_y});
    }
    if (!replay) moves.push_back({0, {20.0, 20.5}, 0.01, 0.01});
    grid.update_points(moves);
    grid.map_point({2.0, 2.0}, 1.0, 1.0);  // masses of about 0.005 over the emptied cells
    EXPECT_GT(grid.value(8, 8), 0.0);
    GridModelProbe::expect_consistent(grid);
    expect_identical(grid, fresh_copy(grid));
    expect_matches(grid, reference(grid.points(), grid.cell_size()));
  }
}

TEST(Grid, MapPointsEqualsOnePointAtATime) {
  // Scans of random size share a random variance; one grid takes each scan in one map_points
  // call, the other point by point through can_map and map_point. After every scan the two hold
  // the same bits and ids, and the per-cell reference agrees. Splits must happen inside scans
  // (not only at a scan's last point) for the test to mean something: they are counted.
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    Rng rng(seed, Stream::sensor);
    GridModel batched(2.0, 0.125, 0.5), single(2.0, 0.125, 0.5);
    std::vector<Vec2> means;
    std::vector<std::uint8_t> mapped;
    int splits_inside = 0;
    for (int scan = 0; scan < 60; ++scan) {
      const auto [vx, vy] = random_variance(rng);
      const Vec2 centre{rng.uniform(-6, 6), rng.uniform(-6, 6)};
      means.clear();
      const int n = 1 + static_cast<int>(rng.uniform(0, 40));
      for (int k = 0; k < n; ++k) {
        means.push_back({centre.x + rng.uniform(-1.5, 1.5), centre.y + rng.uniform(-1.5, 1.5)});
      }
      const double g_before = single.cell_size();
      std::size_t expected = 0;
      for (int k = 0; k < n; ++k) {
        const Vec2 m = means[static_cast<std::size_t>(k)];
        ASSERT_TRUE(single.can_map(m, vx, vy));
        single.map_point(m, vx, vy);
        ++expected;
        if (single.cell_size() != g_before && k + 1 < n) ++splits_inside;
      }
      ASSERT_EQ(batched.map_points(means, vx, vy, mapped), expected);
      ASSERT_EQ(mapped, std::vector<std::uint8_t>(means.size(), 1));
      expect_identical(batched, single);
      ASSERT_EQ(batched.points().size(), single.points().size());
      for (std::size_t id = 0; id < single.points().size(); ++id) {
        ASSERT_EQ(batched.points()[id].mean, single.points()[id].mean);
        ASSERT_EQ(batched.points()[id].var_x, single.points()[id].var_x);
      }
      if (scan % 20 == 19) {
        GridModelProbe::expect_consistent(batched);
        expect_matches(batched, reference(batched.points(), batched.cell_size()));
      }
    }
    EXPECT_GT(splits_inside, 0) << "seed " << seed;
  }
}

TEST(Grid, InvariantUnderRandomSequencesOfMapsGrowthRescalesAndUpdates) {
  // After every few operations the grid must equal the per-cell reference of its current points
  // at its current cell size (see expect_matches), and a fresh GridModel built from the same
  // points at that size bit for bit. Updates are smoothing runs (every point mapped since the
  // previous update, as docs/overview.md#localisation produces them, sometimes without the first
  // few), contiguous runs of recent ids reaching further back, and random subsets of all ids.
  constexpr int kSeeds = 16;
  int rescaled = 0, grew_far = 0, smoothings = 0, others = 0, shuffled = 0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    Rng rng(seed, Stream::motion);
    const double start = seed % 3 == 0 ? 2.0 : 1.0;
    GridModel grid(start, start / 4, seed % 2 == 0 ? 0.6 : 0.9);
    Vec2 walker{rng.uniform(-5, 5), rng.uniform(-5, 5)};
    std::size_t since = 0;  // points before this id were mapped before the last update
    for (int op = 0; op < 160; ++op) {
      const double u = rng.uniform();
      const std::size_t n = grid.points().size();
      if (n < 3 || u < 0.6) {
        walker = walker + Vec2{rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)};
        Vec2 mean = walker + Vec2{rng.uniform(-1, 1), rng.uniform(-1, 1)};
        if (rng.uniform() < 0.04) {
          mean = {rng.uniform(-25, 25), rng.uniform(-25, 25)};
          ++grew_far;
        }
        const auto [vx, vy] = random_variance(rng);
        const double before = grid.cell_size();
        grid.map_point(mean, vx, vy);
        rescaled += grid.cell_size() != before;
      } else {
        std::vector<PointUpdate> ups;
        if (u < 0.78 && since < n) {
          const std::size_t skip = rng.uniform() < 0.3 ? rng.next_u32() % (n - since) : 0;
          for (std::size_t id = since + skip; id < n; ++id) ups.push_back({id, {}, 0, 0});
          ++smoothings;
        } else if (u < 0.88) {
          const std::size_t len = 1 + rng.next_u32() % std::min<std::size_t>(n, 60);
          for (std::size_t id = n - len; id < n; ++id) ups.push_back({id, {}, 0, 0});
          ++others;
        } else {
          std::set<std::size_t> ids;
          const std::size_t k = 1 + rng.next_u32() % std::min<std::size_t>(n, 20);
          while (ids.size() < k) ids.insert(rng.next_u32() % n);
          for (std::size_t id : ids) ups.push_back({id, {}, 0, 0});
          ++others;
        }
        for (PointUpdate& up : ups) {
          const MappedPoint& old = grid.points()[up.id];
          const double jump = rng.uniform() < 0.05 ? 15.0 : 0.3;
          up.mean = old.mean + Vec2{rng.uniform(-jump, jump), rng.uniform(-jump, jump)};
          if (rng.uniform() < 0.7) {
            up.var_x = old.var_x * rng.uniform();
            up.var_y = old.var_y * rng.uniform();
            if (rng.uniform() < 0.2) up.var_x = up.var_y = 0.0;  // a beacon fix
          } else {
            std::tie(up.var_x, up.var_y) = random_variance(rng);
          }
        }
        if (rng.uniform() < 0.3) {
          // Any order of distinct ids: shuffled (Fisher–Yates).
          for (std::size_t a = ups.size(); a > 1; --a) {
            std::swap(ups[a - 1], ups[rng.next_u32() % a]);
          }
          ++shuffled;
        }
        grid.update_points(ups);
        since = n;
      }
      if (op % 4 == 3 || op == 159) {
        ASSERT_NO_FATAL_FAILURE(expect_matches(grid, reference(grid.points(), grid.cell_size())))
            << "after op " << op;
        ASSERT_NO_FATAL_FAILURE(expect_identical(grid, fresh_copy(grid))) << "after op " << op;
        GridModelProbe::expect_consistent(grid);
      }
    }
  }
  EXPECT_GT(rescaled, kSeeds / 2);
  EXPECT_GT(grew_far, kSeeds);
  EXPECT_GT(smoothings, kSeeds * 15);
  EXPECT_GT(others, kSeeds * 15);
  EXPECT_GT(shuffled, kSeeds * 5);
}

TEST(Grid, SmoothingAfterThousandsOfPointsWithoutAnUpdate) {
  // More than 4096 points since the last update: the grid stops keeping their masses for a
  // replay, and a smoothing of them still restores the invariant.
  GridModel grid(0.5, 0.5, 1.0);
  Rng rng(17, Stream::motion);
  for (int k = 0; k < 4200; ++k) {
    map_random_point(grid, rng, 0, 30, 0.1);
  }
  for (const std::size_t first : {std::size_t{4150}, std::size_t{4000}, std::size_t{100}}) {
    std::vector<PointUpdate> ups;
    for (std::size_t id = first; id < grid.points().size(); ++id) {
      const MappedPoint& p = grid.points()[id];
      ups.push_back({id, p.mean + Vec2{0.05, -0.05}, p.var_x / 2, p.var_y / 2});
    }
    grid.update_points(ups);
    expect_identical(grid, fresh_copy(grid));
    GridModelProbe::expect_consistent(grid);
  }
  expect_matches(grid, reference(grid.points(), 0.5));
}

TEST(Grid, ManyUpdatesOfOnePointKeepTheCountersExact) {
  // Thousands of updates: the counters are integers, so they cannot drift from a recount.
  GridModel grid(0.5, 0.5, 1.0);
  Rng rng(5, Stream::motion);
  for (int k = 0; k < 50; ++k) grid.map_point({rng.uniform(0, 5), rng.uniform(0, 5)}, 0.2, 0.2);
  for (int k = 0; k < 4000; ++k) {
    const std::vector<PointUpdate> up{{static_cast<std::size_t>(k % 50),
                                       {rng.uniform(0, 5), rng.uniform(0, 5)},
                                       rng.uniform(0, 0.4),
                                       rng.uniform(0, 0.4)}};
    grid.update_points(up);
  }
  expect_identical(grid, fresh_copy(grid));
  GridModelProbe::expect_consistent(grid);
  expect_matches(grid, reference(grid.points(), 0.5));
}

TEST(Grid, GoldenHashOfAFixedSequence) {
  // Locks the exact bits of a grid: Debug and Release must agree (-ffp-contract=off), and so must
  // any platform, since the masses use no libm function (half_erfc is Scout's own, sqrt is
  // correctly rounded).
  GridModel grid(2.0, 0.25, 0.6);
  Rng rng(99, Stream::motion);
  for (int k = 0; k < 300; ++k) {
    map_random_point(grid, rng, 0, 10, 0.3);
  }
  std::vector<PointUpdate> ups;
  for (std::size_t id = 250; id < 300; ++id) {
    ups.push_back({id, grid.points()[id].mean + Vec2{0.1, -0.1}, 0.01, 0.02});
  }
  grid.update_points(ups);
  std::vector<double> values;
  grid.copy_values(values);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (double v : values) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 0x100000001b3ULL;
  }
  EXPECT_EQ(grid.cell_size(), 0.5);
  EXPECT_EQ(h, 0x6948f8c407a036a4ULL) << std::hex << h;
}

// ---------------------------------------------------------------------------------------------
// Overlay and collision, against a brute force over the candidate cells with the area of their
// intersection with the footprint (Sutherland–Hodgman, scout::intersection_area).

std::array<Vec2, 4> rect(Vec2 centre, double heading, double w, double h) {
  const Vec2 f = direction(heading), l{-f.y, f.x};
  const Vec2 a = 0.5 * w * f, b = 0.5 * h * l;
  return {centre + a - b, centre + a + b, centre - a + b, centre - a - b};
}

struct Brute {
  std::set<std::pair<int, int>> sure;   ///< Overlap area above 1e-9 of a cell.
  std::set<std::pair<int, int>> maybe;  ///< Area within rounding of 0 but not exactly 0.
};

Brute brute_overlay(const std::array<Vec2, 4>& fp, double g) {
  Brute out;
  double x0 = fp[0].x, x1 = fp[0].x, y0 = fp[0].y, y1 = fp[0].y;
  for (Vec2 v : fp) {
    x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
  }
  for (int j = static_cast<int>(std::floor(y0 / g)) - 2; j <= static_cast<int>(y1 / g) + 2; ++j) {
    for (int i = static_cast<int>(std::floor(x0 / g)) - 2; i <= static_cast<int>(x1 / g) + 2; ++i) {
      const std::array<Vec2, 4> cell{Vec2{i * g, j * g}, Vec2{(i + 1) * g, j * g},
                                     Vec2{(i + 1) * g, (j + 1) * g}, Vec2{i * g, (j + 1) * g}};
      const double area = intersection_area(cell, fp);
      if (area > 1e-9 * g * g) {
        out.sure.insert({i, j});
      } else if (area > 0.0) {
        out.maybe.insert({i, j});
      }
    }
  }
  return out;
}

std::set<std::pair<int, int>> as_set(const std::vector<CellIndex>& cells) {
  std::set<std::pair<int, int>> s;
  for (CellIndex c : cells) s.insert({c.i, c.j});
  return s;
}

TEST(Overlay, AxisAlignedFootprintOnCellBoundariesExcludesTouchingCells) {
  const GridModel grid(0.5, 0.5, 0.5);
  std::vector<CellIndex> cells;
  grid.overlay({Vec2{0, 0}, Vec2{1, 0}, Vec2{1, 1}, Vec2{0, 1}}, cells);
  const std::vector<CellIndex> expected{{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  EXPECT_EQ(cells, expected);
  // Clockwise order, same cells.
  grid.overlay({Vec2{0, 0}, Vec2{0, 1}, Vec2{1, 1}, Vec2{1, 0}}, cells);
  EXPECT_EQ(cells, expected);
  // Shifted off the boundaries: 3 × 3.
  grid.overlay({Vec2{0.1, -0.4}, Vec2{1.1, -0.4}, Vec2{1.1, 0.6}, Vec2{0.1, 0.6}}, cells);
  const std::vector<CellIndex> shifted{{0, -1}, {1, -1}, {2, -1}, {0, 0}, {1, 0},
                                       {2, 0},  {0, 1},  {1, 1},  {2, 1}};
  EXPECT_EQ(cells, shifted);
}

TEST(Overlay, FortyFiveDegreeDiamondLeavesOutCornerTouchedCells) {
  // The diamond with vertices at the midpoints of [0, 2]²'s sides: of the 4 × 4 cells of size
  // 0.5 inside its bounding box, the four corner cells meet it only at a corner point; cells
  // beyond its vertices (e.g. (1, −1), touching the vertex (1, 0)) are out too.
  const GridModel grid(0.5, 0.5, 0.5);
  const std::array<Vec2, 4> diamond{Vec2{1, 0}, Vec2{2, 1}, Vec2{1, 2}, Vec2{0, 1}};
  std::vector<CellIndex> cells;
  grid.overlay(diamond, cells);
  std::set<std::pair<int, int>> expected;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      if ((i == 0 || i == 3) && (j == 0 || j == 3)) continue;
      expected.insert({i, j});
    }
  }
  EXPECT_EQ(as_set(cells), expected);
  EXPECT_EQ(cells.size(), 12u);
  const Brute brute = brute_overlay(diamond, 0.5);
  EXPECT_EQ(brute.sure, expected);
  // A rotated robot footprint through the library's own rotation.
  const std::array<Vec2, 4> rotated = rect({3.3, -1.7}, kPi / 4, 2.0, 1.5);
  grid.overlay(rotated, cells);
  EXPECT_EQ(as_set(cells), brute_overlay(rotated, 0.5).sure);
}

TEST(Overlay, MatchesBruteForceOnRandomFootprints) {
  Rng rng(3, Stream::motion);
  int ambiguous = 0;
  for (double g : {0.5, 0.3, 1.0, 0.125}) {
    const GridModel grid(g, g, 0.5);
    std::vector<CellIndex> cells;
    for (int k = 0; k < 300; ++k) {
      const Vec2 centre{rng.uniform(-6, 6), rng.uniform(-6, 6)};
      const double heading = rng.uniform(0, 2 * kPi);
      const double w = rng.uniform(0.2, 3);
      const auto fp = rect(centre, heading, w, rng.uniform(0.2, 3));
      grid.overlay(fp, cells);
      const auto got = as_set(cells);
      ASSERT_EQ(got.size(), cells.size()) << "duplicates";
      ASSERT_TRUE(std::is_sorted(cells.begin(), cells.end(), [](CellIndex a, CellIndex b) {
        return a.j < b.j || (a.j == b.j && a.i < b.i);
      }));
      const Brute brute = brute_overlay(fp, g);
      for (const auto& c : brute.sure) EXPECT_TRUE(got.count(c)) << c.first << ", " << c.second;
      for (const auto& c : got) {
        EXPECT_TRUE(brute.sure.count(c) || brute.maybe.count(c)) << c.first << ", " << c.second;
      }
      ambiguous += static_cast<int>(brute.maybe.size());
    }
  }
  EXPECT_LT(ambiguous, 5);
}

TEST(Collision, OpenSpaceIsZero) {
  GridModel grid(0.5, 0.5, 1.0);
  const auto before = rect({0, 0}, 0, 2, 1.5), after = rect({0.5, 0}, 0, 2, 1.5);
  EXPECT_EQ(grid.collision(before, after), 0.0);  // empty grid
  grid.map_point({20, 20}, 0.1, 0.1);
  EXPECT_EQ(grid.collision(before, after), 0.0);
}

/// min(1, Σ over brute overlay(after) \ brute overlay(before) of the reference values).
double brute_collision(const Ref& ref, const std::array<Vec2, 4>& before,
                       const std::array<Vec2, 4>& after) {
  const Brute a = brute_overlay(after, ref.g), b = brute_overlay(before, ref.g);
  double sum = 0.0;
  for (const auto& c : a.sure) {
    if (!b.sure.count(c)) sum += ref.at(c.first, c.second);
  }
  return std::min(1.0, sum);
}

TEST(Collision, MovingIntoAMappedWall) {
  // One point just beyond x = 5, uncertain enough that the wall cells sum to less than 1.
  GridModel grid(0.5, 0.5, 1.0);
  grid.map_point({5.3, 1.0}, 0.02, 0.02);
  const Ref ref = reference(grid.points(), 0.5);
  const auto before = rect({4.0, 1.0}, 0, 2, 1.5);  // x ∈ [3, 5]: touches column 10 only
  const auto after = rect({4.1, 1.0}, 0, 2, 1.5);   // x ∈ [3.1, 5.1]: enters it
  EXPECT_EQ(grid.collision(before, before), 0.0);
  const double c = grid.collision(before, after);
  double column = 0.0;
  for (int j = 0; j <= 3; ++j) column += ref.at(10, j);  // rows of y ∈ [0.25, 1.75]
  EXPECT_GT(c, 0.5);
  EXPECT_LT(c, 1.0);
  EXPECT_NEAR(c, column, 1e-15);
  EXPECT_NEAR(c, brute_collision(ref, before, after), 1e-15);
  EXPECT_EQ(grid.collision(after, before), 0.0);  // backing off enters no new cell
}

TEST(Collision, ClampsAtOne) {
  GridModel grid(0.5, 0.5, 1.0);
  for (int k = 0; k < 30; ++k) grid.map_point({5.2, 0.1 * k}, 0.0, 0.0);
  const auto before = rect({4.0, 1.0}, 0, 2, 1.5), after = rect({4.3, 1.0}, 0, 2, 1.5);
  EXPECT_EQ(grid.collision(before, after), 1.0);
}

TEST(Collision, ZeroWhenTheMoveEntersNoNewCell) {
  GridModel grid(0.5, 0.5, 1.0);
  grid.map_point({0.5, 0.5}, 0.3, 0.3);  // mass over all the cells the robot covers
  const std::array<Vec2, 4> before{Vec2{0.1, 0.1}, Vec2{0.9, 0.1}, Vec2{0.9, 0.9}, Vec2{0.1, 0.9}};
  const std::array<Vec2, 4> after{Vec2{0.2, 0.1}, Vec2{0.95, 0.1}, Vec2{0.95, 0.9}, Vec2{0.2, 0.9}};
  EXPECT_GT(grid.value(0, 0), 0.0);
  EXPECT_EQ(grid.collision(before, after), 0.0);
  EXPECT_GT(grid.collision(rect({-3, -3}, 0, 1, 1), after), 0.0);
}

TEST(Collision, MatchesBruteForceOnRandomMoves) {
  Rng rng(8, Stream::motion);
  GridModel grid(0.5, 0.5, 1.0);
  for (int k = 0; k < 40; ++k) {
    map_random_point(grid, rng, -5, 5, 0.05);
  }
  const Ref ref = reference(grid.points(), 0.5);
  int positive = 0, clamped = 0;
  for (int k = 0; k < 400; ++k) {
    const Vec2 c{rng.uniform(-5, 5), rng.uniform(-5, 5)};
    const double heading = rng.uniform(0, 2 * kPi);
    const auto before = rect(c, heading, 2, 1.5);
    const double length = rng.uniform(0, 0.6);
    const Vec2 step = length * direction(heading + (rng.uniform() < 0.2 ? kPi : 0));
    const auto after = rect(c + step, heading + rng.uniform(-0.2, 0.2), 2, 1.5);
    if (!brute_overlay(before, 0.5).maybe.empty() || !brute_overlay(after, 0.5).maybe.empty()) {
      continue;  // a cell within rounding of touching: either answer is right
    }
    const double expected = brute_collision(ref, before, after);
    EXPECT_NEAR(grid.collision(before, after), expected, 1e-12);
    positive += expected > 0.0;
    clamped += expected == 1.0;
  }
  EXPECT_GT(positive, 20);
  EXPECT_GT(clamped, 5);
}

}  // namespace
}  // namespace scout

namespace scout {
namespace {

TEST(GridMemory, AHugeVariancePointReachesAtMostTheCappedBoxWithExactMasses) {
  // σ = 1000 cells: 3σ would meet 6001 × 6001 cells; the box stops 64 cells from the mean.
  const double g = 0.5, var = 250000.0;
  GridModel grid(g, g, 1.0);
  grid.map_point({0.25, 0.25}, var, var);
  EXPECT_EQ(grid.i0(), -64);
  EXPECT_EQ(grid.j0(), -64);
  EXPECT_EQ(grid.columns(), 129);
  EXPECT_EQ(grid.rows(), 129);
  for (const int i : {-64, -1, 0, 17, 64}) {
    for (const int j : {-64, 0, 40, 64}) {
      const long double px = mass_ld(0.25, var, i * g, (i + 1) * g);
      const long double py = mass_ld(0.25, var, j * g, (j + 1) * g);
      EXPECT_NEAR(grid.value(i, j), static_cast<double>(px * py), 1e-15) << i << ", " << j;
      EXPECT_LT(grid.value(i, j), 4e-4);
    }
  }
  EXPECT_EQ(grid.value(65, 0), 0.0);
  EXPECT_EQ(grid.value(0, -65), 0.0);
}

TEST(GridMemory, StorageStaysWithinItsCapAndLaterPointsAreRefused) {
  // Points of capped boxes on a lattice 200 cells apart: each claims fresh blocks.
  GridModel grid(0.5, 0.5, 1.0);
  int mapped = 0;
  bool refused = false;
  for (int k = 0; k < 100000 && !refused; ++k) {
    const Vec2 mean{100.0 * (k % 100), 100.0 * (k / 100)};
    if (!grid.can_map(mean, 1e4, 1e4)) {
      refused = true;
      break;
    }
    grid.map_point(mean, 1e4, 1e4);
    ++mapped;
    ASSERT_LE(grid.bytes(), GridModel::kMaxBytes) << k;
  }
  EXPECT_TRUE(refused);
  // 130 × 130 cells is 17 × 17 tiles (or 18 × 18 across tile edges) of about 1.1 KB: a few
  // hundred such points fill 160 MiB.
  EXPECT_GT(mapped, 300);
  EXPECT_LT(mapped, 600);
  // A point that needs no new block still fits.
  EXPECT_TRUE(grid.can_map({0.0, 0.0}, 0.01, 0.01));

  // map_points refuses the same points: the lattice (200 points past the first refusal) in
  // scans of 37. Every lattice box needs the same 17 × 17 fresh tiles, so after the first
  // refusal every later lattice point is refused too.
  GridModel batched(0.5, 0.5, 1.0);
  std::vector<Vec2> means;
  std::vector<std::uint8_t> flags;
  std::size_t lattice_mapped = 0, refusals = 0;
  for (int k = 0; k < mapped + 200;) {
    means.clear();
    for (int n = 0; n < 37; ++n, ++k) means.push_back({100.0 * (k % 100), 100.0 * (k / 100)});
    const std::size_t count = batched.map_points(means, 1e4, 1e4, flags);
    for (const std::uint8_t f : flags) {
      lattice_mapped += f;
      refusals += f == 0;
    }
    EXPECT_EQ(count, static_cast<std::size_t>(std::count(flags.begin(), flags.end(), 1)));
    ASSERT_LE(batched.bytes(), GridModel::kMaxBytes);
  }
  EXPECT_EQ(lattice_mapped, static_cast<std::size_t>(mapped));
  EXPECT_GT(refusals, 0u);
  ASSERT_EQ(batched.points().size(), grid.points().size());
  for (std::size_t id = 0; id < batched.points().size(); ++id) {
    ASSERT_EQ(batched.points()[id].mean, grid.points()[id].mean);
  }
}

}  // namespace
}  // namespace scout
