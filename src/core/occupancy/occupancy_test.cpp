// The occupancy map (docs/sensors.md): log-odds sequences and clamping computed by hand, unknown
// cells, growth, and each beam's cells against a brute-force segment–square test (segments
// along cell edges and through lattice points included), each cell updated once per beam.

#include "core/occupancy/occupancy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "core/random/rng.h"

namespace scout {
namespace {

OccupancyParams unit_params(double cell = 1.0, double size = 16.0) {
  OccupancyParams p;
  p.cell = cell;
  p.limit_min = {0, 0};
  p.limit_max = {size, size};
  return p;
}

TEST(Occupancy, ConstantsAreOctoMapsDefaults) {
  const auto logit = [](double p) { return std::log(p / (1 - p)); };
  EXPECT_NEAR(log_odds::kHit, logit(0.7), 1e-7);
  EXPECT_NEAR(log_odds::kMiss, logit(0.4), 1e-7);
  EXPECT_NEAR(log_odds::kMin, logit(0.12), 1e-7);
  EXPECT_NEAR(log_odds::kMax, logit(0.97), 1e-7);
}

TEST(Occupancy, HitsAndMissesFollowTheHandComputedSequenceAndClamp) {
  OccupancyGrid g(unit_params());
  // A beam inside cell (3, 3): the end's cell is the only cell, so it gets a hit only.
  const Vec2 a{3.2, 3.4}, b{3.7, 3.6};
  // logit(0.7) = ln(7/3) = 0.847298; four hits 3.389191, the fifth clamps at ln(97/3) = 3.476099.
  const double hits[] = {0.847298, 1.694596, 2.541894, 3.389191, 3.476099, 3.476099};
  for (double want : hits) {
    g.insert_hit(a, b);
    EXPECT_NEAR(g.log_odds(3, 3), want, 5e-6);
  }
  EXPECT_NEAR(g.probability(3, 3), 0.97, 1e-6);
  EXPECT_EQ(g.classify(3, 3), CellClass::occupied);
  // Misses from the clamp: ln(2/3) = −0.405465 each.
  const double misses[] = {3.070634, 2.665168, 2.259703, 1.854238, 1.448773,
                           1.043308, 0.637843, 0.232378, -0.173087};
  for (double want : misses) {
    g.insert_miss(a, b);
    EXPECT_NEAR(g.log_odds(3, 3), want, 5e-6);
  }
  EXPECT_EQ(g.classify(3, 3), CellClass::free);
  // Down to the lower clamp ln(12/88) = −1.992430, then one hit: −1.145132.
  for (int k = 0; k < 10; ++k) g.insert_miss(a, b);
  EXPECT_NEAR(g.log_odds(3, 3), -1.992430, 5e-6);
  EXPECT_NEAR(g.probability(3, 3), 0.12, 1e-6);
  g.insert_hit(a, b);
  EXPECT_NEAR(g.log_odds(3, 3), -1.145132, 5e-6);
  EXPECT_EQ(g.known_cells(), 1u);
}

TEST(Occupancy, ABeamMissesItsCellsAndHitsItsEndOnlyAndTheRestStaysUnknown) {
  OccupancyGrid g(unit_params());
  g.insert_hit({1.5, 1.5}, {5.5, 1.5});  // along row 1: cells 1 … 4 missed, 5 hit
  for (int i = 1; i <= 4; ++i) {
    EXPECT_NEAR(g.log_odds(i, 1), log_odds::kMiss, 1e-7) << i;
    EXPECT_EQ(g.classify(i, 1), CellClass::free);
  }
  EXPECT_NEAR(g.log_odds(5, 1), log_odds::kHit, 1e-7);
  EXPECT_EQ(g.known_cells(), 5u);
  EXPECT_EQ(g.updates(), 5u);
  for (int j = 0; j < 16; ++j) {
    for (int i = 0; i < 16; ++i) {
      if (j == 1 && i >= 1 && i <= 5) continue;
      EXPECT_EQ(g.classify(i, j), CellClass::unknown) << i << "," << j;
      EXPECT_FALSE(g.known(i, j));
      EXPECT_EQ(g.probability(i, j), 0.5);
    }
  }
  // A beam along the lattice line y = 3 passes between rows 2 and 3: only its end's cell.
  g.insert_hit({6, 3}, {9.5, 3});
  EXPECT_EQ(g.known_cells(), 6u);
  EXPECT_NEAR(g.log_odds(9, 3), log_odds::kHit, 1e-7);
  // No range and an infinite free range: nothing.
  g.insert({2, 8}, {1, 0}, nullptr);
  EXPECT_EQ(g.known_cells(), 6u);
}

TEST(Occupancy, AHitOnACellEdgeGoesToTheCellTheBeamEnters) {
  // An obstacle face on the lattice line x = 2 (cells of 0.5): a beam from the right ends on it
  // going −x; the hit is cell [1.5, 2) beyond the face, and [2, 2.5), which the beam crossed,
  // is a miss (the half-open cell of the end would have put the hit on the free side).
  OccupancyParams p = unit_params(0.5, 10);
  OccupancyGrid g(p);
  g.insert_hit({3.25, 1.25}, {2.0, 1.25});
  EXPECT_EQ(g.log_odds(3, 2), log_odds::kHit);
  EXPECT_EQ(g.log_odds(4, 2), log_odds::kMiss);
  EXPECT_EQ(g.log_odds(5, 2), log_odds::kMiss);
  EXPECT_EQ(g.log_odds(6, 2), log_odds::kMiss);
  EXPECT_EQ(g.known_cells(), 4u);
  // Going +x onto the face x = 2 from the left: the cell beyond is [2, 2.5), the half-open one.
  OccupancyGrid up(p);
  up.insert_hit({0.75, 1.25}, {2.0, 1.25});
  EXPECT_EQ(up.log_odds(4, 2), log_odds::kHit);
  for (int i = 1; i <= 3; ++i) EXPECT_EQ(up.log_odds(i, 2), log_odds::kMiss) << i;
  EXPECT_EQ(up.known_cells(), 4u);
  // Going down both axes onto the lattice point (2, 1): the cell below and left of it.
  OccupancyGrid corner(p);
  corner.insert_hit({3.0, 2.0}, {2.0, 1.0});
  EXPECT_EQ(corner.log_odds(3, 1), log_odds::kHit);
  EXPECT_EQ(corner.log_odds(4, 2), log_odds::kMiss);
  EXPECT_EQ(corner.log_odds(5, 3), log_odds::kMiss);
  EXPECT_FALSE(corner.known(4, 3));  // the segment meets only the corners of these squares
  EXPECT_FALSE(corner.known(5, 2));
  EXPECT_EQ(corner.known_cells(), 3u);
}

TEST(Occupancy, AFreeRangeClearsWithoutAHit) {
  OccupancyParams p = unit_params();
  p.free_range = 3.0;
  OccupancyGrid g(p);
  g.insert({2.5, 8.5}, {0, 1}, nullptr);  // cells (2, 8) … (2, 11), 11.5 in cell 11
  for (int j = 8; j <= 11; ++j) EXPECT_NEAR(g.log_odds(2, j), log_odds::kMiss, 1e-7) << j;
  EXPECT_EQ(g.known_cells(), 4u);
}

TEST(Occupancy, GrowsWithWhatIsSeenKeepingValuesAndStopsAtTheLimit) {
  OccupancyGrid g(unit_params(0.5, 100));
  EXPECT_EQ(g.columns(), 0);
  g.insert_hit({50.25, 50.25}, {50.75, 50.25});
  const int first_columns = g.columns();
  EXPECT_GT(first_columns, 0);
  EXPECT_LE(first_columns, 6);
  g.insert_hit({50.25, 50.25}, {90.25, 10.25});
  EXPECT_NEAR(g.log_odds(101, 100), log_odds::kHit, 1e-7);  // the first beam's end kept
  // Missed by both beams (the diagonal passes through the corner (50.5, 50), not cell (101, 100)).
  EXPECT_NEAR(g.log_odds(100, 100), 2 * log_odds::kMiss, 1e-6);
  EXPECT_NEAR(g.log_odds(180, 20), log_odds::kHit, 1e-7);
  // Beyond the limit: the beam's part inside it counts, its end there does not.
  g.insert_hit({99.75, 5.25}, {130.0, 5.25});
  EXPECT_NEAR(g.log_odds(199, 10), log_odds::kMiss, 1e-7);
  EXPECT_LE(g.i0() + g.columns(), 200);
  EXPECT_GE(g.i0(), 0);
}

/// Whether the closed segment [a, b] meets the open square (x0, x1) × (y0, y1), by clipping its
/// parameter to the open slabs with cross-multiplied comparisons (no division).
bool brute_meets(Vec2 a, Vec2 b, long double x0, long double x1, long double y0, long double y1) {
  // t in [0, 1] with lo < a + t·d < hi on each axis: keep bounds as fractions n/m, m > 0.
  struct Bound {
    long double n, m;
    bool open;
  };
  Bound low{0, 1, false}, high{1, 1, false};
  const auto tighten_low = [&](Bound c) {
    const long double l = c.n * low.m, r = low.n * c.m;
    if (l > r || (l == r && c.open)) low = c;
  };
  const auto tighten_high = [&](Bound c) {
    const long double l = c.n * high.m, r = high.n * c.m;
    if (l < r || (l == r && c.open)) high = c;
  };
  const auto axis = [&](long double p, long double d, long double lo, long double hi) {
    if (d == 0) return lo < p && p < hi;
    if (d > 0) {
      tighten_low({lo - p, d, true});
      tighten_high({hi - p, d, true});
    } else {
      tighten_low({p - hi, -d, true});
      tighten_high({p - lo, -d, true});
    }
    return true;
  };
  if (!axis(a.x, static_cast<long double>(b.x) - a.x, x0, x1)) return false;
  if (!axis(a.y, static_cast<long double>(b.y) - a.y, y0, y1)) return false;
  const long double l = low.n * high.m, r = high.n * low.m;
  return l < r || (l == r && !low.open && !high.open);
}

TEST(Occupancy, EachBeamsCellsEqualABruteForceSegmentSquareTest) {
  const double cell = 0.25;
  const int n = 40;  // a 10 × 10 lattice of 40 × 40 cells
  Rng rng(13, Stream::motion);
  int along_edges = 0, through_vertices = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    Vec2 a, b;
    const int kind = trial % 5;
    const auto snap = [&](double v) { return std::round(v * 64.0) / 64.0; };  // dyadic
    if (kind == 0) {
      // Along a lattice line (horizontal or vertical).
      const double line = cell * static_cast<double>(rng.next_u32() % 41);
      const double s = snap(rng.uniform(0, 10)), t = snap(rng.uniform(0, 10));
      if (trial % 2) {
        a = {s, line}, b = {t, line};
      } else {
        a = {line, s}, b = {line, t};
      }
      ++along_edges;
    } else if (kind == 1) {
      // Through lattice points: from one vertex along a rational slope.
      const Vec2 v{cell * (rng.next_u32() % 30), cell * (rng.next_u32() % 30)};
      const int p = 1 + static_cast<int>(rng.next_u32() % 3),
                q = static_cast<int>(rng.next_u32() % 4);
      const double k = 1 + rng.next_u32() % 3;
      a = v;
      b = v + Vec2{cell * p * k, cell * q * k};
      if (trial % 2) std::swap(a, b);
      ++through_vertices;
    } else if (kind == 2) {
      a = {snap(rng.uniform(0, 10)), snap(rng.uniform(0, 10))};
      b = {snap(rng.uniform(0, 10)), snap(rng.uniform(0, 10))};
    } else if (kind == 3) {
      a = {rng.uniform(0, 10), rng.uniform(0, 10)};
      b = a;  // a point
      if (trial % 2) b = {snap(a.x * 4) / 4, snap(a.y * 4) / 4};
    } else {
      a = {rng.uniform(0, 10), rng.uniform(0, 10)};
      b = {rng.uniform(0, 10), rng.uniform(0, 10)};
    }
    OccupancyGrid g(unit_params(cell, 10));
    g.insert_hit(a, b);
    // The cell the beam enters at its end: on an edge reached going down an axis, the one below.
    const double ex = b.x / cell, ey = b.y / cell;  // exact: dyadic over a power of two
    const int hit_i = static_cast<int>(std::floor(ex)) - (ex == std::floor(ex) && a.x > b.x),
              hit_j = static_cast<int>(std::floor(ey)) - (ey == std::floor(ey) && a.y > b.y);
    std::size_t want_known = 0;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const bool end = i == hit_i && j == hit_j;
        const bool met = brute_meets(a, b, cell * i, cell * (i + 1), cell * j, cell * (j + 1));
        want_known += end || met;
        ASSERT_EQ(g.known(i, j), end || met) << trial << " cell " << i << "," << j << " a=(" << a.x
                                             << "," << a.y << ") b=(" << b.x << "," << b.y << ")";
        if (end) {
          ASSERT_EQ(g.log_odds(i, j), log_odds::kHit);
        } else if (met) {
          ASSERT_EQ(g.log_odds(i, j), log_odds::kMiss);  // one update, not two
        }
      }
    }
    ASSERT_EQ(g.known_cells(), want_known);
    ASSERT_EQ(g.updates(), want_known);
  }
  EXPECT_GT(along_edges, 100);
  EXPECT_GT(through_vertices, 100);
}

TEST(Occupancy, CopyClassesMarksOutsideTheStorageUnknown) {
  OccupancyGrid g(unit_params());
  g.insert_hit({1.5, 1.5}, {3.5, 1.5});
  std::vector<CellClass> out;
  g.copy_classes(0, 0, 5, 3, out);
  ASSERT_EQ(out.size(), 15u);
  const CellClass u = CellClass::unknown, f = CellClass::free, o = CellClass::occupied;
  EXPECT_EQ(out, (std::vector<CellClass>{u, u, u, u, u, u, f, f, o, u, u, u, u, u, u}));
}

/// The whole lattice's classes (unknown outside the storage).
std::vector<CellClass> all_classes(const OccupancyGrid& g) {
  std::vector<CellClass> out;
  g.copy_classes(0, 0, g.lattice_columns(), g.lattice_rows(), out);
  return out;
}

TEST(Occupancy, ChangedTilesHoldEveryCellThatChangedClass) {
  // Random beams (short ones mostly, so the map grows in steps) on a 64 × 64 lattice: after each
  // batch, every cell whose class differs from before lies in a tile reported since the last
  // generation, the tiles are disjoint, within the storage and of at most kTile × kTile cells;
  // with no change nothing is reported.
  Rng rng(31, Stream::strategy);
  OccupancyGrid g(unit_params(0.5, 32.0));
  ASSERT_EQ(g.class_generation(), 0u);
  std::vector<OccupancyGrid::CellRect> tiles;
  g.changed_since(0, tiles);
  EXPECT_TRUE(tiles.empty());
  std::vector<std::pair<int, int>> none;
  ASSERT_TRUE(g.changed_cells_since(0, none));  // a reader asks: the journal starts
  std::vector<CellClass> before = all_classes(g);
  std::uint64_t seen = g.class_generation();
  int changed_cells = 0, growths = 0, batches_without_change = 0;
  for (int batch = 0; batch < 300; ++batch) {
    const int columns = g.columns(), rows = g.rows();
    const int beams = static_cast<int>(rng.uniform(0.0, 6.0));
    for (int b = 0; b < beams; ++b) {
      const Vec2 o{rng.uniform(8.0, 24.0), rng.uniform(8.0, 16.0)};
      const double reach = batch < 150 ? 3.0 : 20.0;
      const Vec2 e = o + Vec2{rng.uniform(-reach, reach), rng.uniform(-reach, reach)};
      if (rng.uniform(0.0, 1.0) < 0.5) {
        g.insert_hit(o, e);
      } else {
        g.insert_miss(o, e);
      }
    }
    const bool grew = g.columns() != columns || g.rows() != rows;
    growths += grew;
    const std::vector<CellClass> after = all_classes(g);
    tiles.clear();
    g.changed_since(seen, tiles);
    std::vector<int> covered(after.size(), 0);
    for (const auto& t : tiles) {
      ASSERT_TRUE(t.i0 >= g.i0() && t.j0 >= g.j0() && t.i1 <= g.i0() + g.columns() &&
                  t.j1 <= g.j0() + g.rows() && t.i0 < t.i1 && t.j0 < t.j1);
      ASSERT_LE(t.i1 - t.i0, OccupancyGrid::kTile);
      ASSERT_LE(t.j1 - t.j0, OccupancyGrid::kTile);
      for (int j = t.j0; j < t.j1; ++j) {
        for (int i = t.i0; i < t.i1; ++i) {
          ASSERT_EQ(++covered[static_cast<std::size_t>(j * g.lattice_columns() + i)], 1);
        }
      }
    }
    // The journal, when it reaches back (it does unless the map grew), lists every changed
    // cell, and only cells inside the changed tiles.
    std::vector<std::pair<int, int>> journal;
    const bool reaches = g.changed_cells_since(seen, journal);
    if (!grew) {
      ASSERT_TRUE(reaches) << batch;
    } else {
      EXPECT_TRUE(journal.empty());
    }
    std::vector<int> listed(after.size(), 0);
    for (const auto& [i, j] : journal) {
      const auto k = static_cast<std::size_t>(j * g.lattice_columns() + i);
      ASSERT_EQ(covered[k], 1) << batch;
      listed[k] = 1;
    }
    bool any = false;
    for (std::size_t k = 0; k < after.size(); ++k) {
      if (after[k] == before[k]) continue;
      any = true;
      ++changed_cells;
      ASSERT_EQ(covered[k], 1) << "batch " << batch << " cell " << k;
      if (reaches) {
        ASSERT_EQ(listed[k], 1) << "batch " << batch << " cell " << k;
      }
    }
    if (!any && !grew) {
      ++batches_without_change;
      EXPECT_EQ(g.class_generation(), seen);
      EXPECT_TRUE(tiles.empty());
    }
    before = after;
    seen = g.class_generation();
  }
  EXPECT_GT(changed_cells, 1000);
  EXPECT_GE(growths, 2);
  EXPECT_GT(batches_without_change, 10);
}

TEST(Occupancy, AClassChangeIsCountedAndAConfirmationIsNot) {
  OccupancyGrid g(unit_params());
  g.insert_hit({3.5, 3.5}, {3.5, 3.5});  // grows (1) and makes the cell occupied (2)
  EXPECT_EQ(g.class_generation(), 2u);
  g.insert_hit({3.5, 3.5}, {3.5, 3.5});  // still occupied
  EXPECT_EQ(g.class_generation(), 2u);
  g.insert_miss({3.5, 3.5}, {3.5, 3.5});  // 1.69 − 0.41: still occupied
  g.insert_miss({3.5, 3.5}, {3.5, 3.5});
  EXPECT_EQ(g.class_generation(), 2u);
  g.insert_miss({3.5, 3.5}, {3.5, 3.5});
  g.insert_miss({3.5, 3.5}, {3.5, 3.5});  // 1.69 − 1.62 > 0, then below
  g.insert_miss({3.5, 3.5}, {3.5, 3.5});
  EXPECT_EQ(g.classify(3, 3), CellClass::free);
  EXPECT_EQ(g.class_generation(), 3u);
  std::vector<OccupancyGrid::CellRect> tiles;
  g.changed_since(2, tiles);
  ASSERT_EQ(tiles.size(), 1u);
  EXPECT_TRUE(tiles[0].i0 <= 3 && tiles[0].i1 > 3 && tiles[0].j0 <= 3 && tiles[0].j1 > 3);
}

TEST(Occupancy, TheJournalListsEachChangeAndRestartsAtTheStoredCells) {
  OccupancyGrid g(unit_params());
  std::vector<std::pair<int, int>> cells;
  ASSERT_TRUE(g.changed_cells_since(0, cells));  // a reader asks before any change
  g.insert_hit({3.5, 3.5}, {3.5, 3.5});  // grows to 3 × 3 cells (9 stored), cell (3, 3) occupied
  ASSERT_EQ(g.columns() * g.rows(), 9);
  ASSERT_TRUE(g.changed_cells_since(1, cells));  // after the growth: the one change
  EXPECT_EQ(cells, (std::vector<std::pair<int, int>>{{3, 3}}));
  cells.clear();
  EXPECT_FALSE(g.changed_cells_since(0, cells));  // the growth itself is not journalled
  EXPECT_TRUE(cells.empty());
  // Flip (3, 3) between occupied and free: three misses take 0.847 to −0.369 (free); then hit,
  // miss, miss go 0.479 (occupied), 0.073, −0.332 (free), each such cycle 0.036 higher, so nine
  // of them flip it twice each.
  for (int k = 0; k < 3; ++k) g.insert_miss({3.5, 3.5}, {3.5, 3.5});
  for (int k = 0; k < 9; ++k) {
    g.insert_hit({3.5, 3.5}, {3.5, 3.5});
    g.insert_miss({3.5, 3.5}, {3.5, 3.5});
    g.insert_miss({3.5, 3.5}, {3.5, 3.5});
  }
  EXPECT_EQ(g.classify(3, 3), CellClass::free);
  ASSERT_EQ(g.class_generation(), 2u + 1u + 18u);
  // Changes of generations 2 … 21: the journal holds 9 (the stored cells) when change 11 comes
  // and again when change 20 comes, so it restarts at each; a reader of generation 19 is told of
  // 20 and 21, one of 18 is not.
  cells.clear();
  ASSERT_TRUE(g.changed_cells_since(19, cells));
  EXPECT_EQ(cells, (std::vector<std::pair<int, int>>(2, {3, 3})));
  cells.clear();
  EXPECT_FALSE(g.changed_cells_since(18, cells));
  EXPECT_TRUE(g.changed_cells_since(21, cells));
  EXPECT_TRUE(cells.empty());
  EXPECT_EQ(g.journal_entries(), 2u);
}

TEST(Occupancy, NoJournalIsKeptUntilAReaderAsks) {
  // A run whose strategy never reads the journal (every thesis strategy) keeps none; the first
  // question starts it, reaching back to that question only, and it never holds more entries
  // than stored cells, however many changes come.
  Rng rng(7, Stream::strategy);
  OccupancyGrid g(unit_params(0.5, 32.0));
  for (int b = 0; b < 2000; ++b) {
    const Vec2 o{rng.uniform(8.0, 24.0), rng.uniform(8.0, 24.0)};
    const Vec2 e = o + Vec2{rng.uniform(-6.0, 6.0), rng.uniform(-6.0, 6.0)};
    if (rng.uniform(0.0, 1.0) < 0.5) {
      g.insert_hit(o, e);
    } else {
      g.insert_miss(o, e);
    }
  }
  ASSERT_GT(g.class_generation(), 1000u);
  EXPECT_EQ(g.journal_entries(), 0u);
  const std::uint64_t asked = g.class_generation();
  std::vector<std::pair<int, int>> cells;
  EXPECT_FALSE(g.changed_cells_since(asked - 1, cells));  // the change before the question
  EXPECT_TRUE(cells.empty());
  EXPECT_TRUE(g.changed_cells_since(asked, cells));  // none since
  EXPECT_TRUE(cells.empty());
  // Flip a 5 × 5 block of cells between occupied and free until the changes pass twice the
  // stored cells.
  const std::size_t stored =
      static_cast<std::size_t>(g.columns()) * static_cast<std::size_t>(g.rows());
  std::size_t most = 0;
  while (g.class_generation() - asked <= 2 * stored) {
    for (int j = 30; j < 35; ++j) {
      for (int i = 30; i < 35; ++i) {
        const Vec2 p{0.5 * i + 0.25, 0.5 * j + 0.25};
        while (g.classify(i, j) != CellClass::occupied) g.insert_hit(p, p);
        while (g.classify(i, j) != CellClass::free) g.insert_miss(p, p);
        most = std::max(most, g.journal_entries());
      }
    }
  }
  ASSERT_EQ(static_cast<std::size_t>(g.columns()) * static_cast<std::size_t>(g.rows()), stored);
  EXPECT_EQ(most, stored);  // it filled to the stored cells and restarted there
  EXPECT_FALSE(g.changed_cells_since(asked, cells));  // so the first question's era is gone
  const std::uint64_t now = g.class_generation();
  const Vec2 p{0.5 * 30 + 0.25, 0.5 * 30 + 0.25};
  while (g.classify(30, 30) != CellClass::occupied) g.insert_hit(p, p);
  ASSERT_TRUE(g.changed_cells_since(now, cells));
  EXPECT_EQ(cells, (std::vector<std::pair<int, int>>{{30, 30}}));
}

TEST(Occupancy, ACopyHasItsOwnIdentityAndAMoveKeepsIt) {
  OccupancyGrid a(unit_params());
  a.insert_hit({1.5, 1.5}, {3.5, 1.5});
  const std::uint64_t id = a.identity();
  OccupancyGrid b = a;
  EXPECT_NE(b.identity(), id);
  EXPECT_EQ(all_classes(b), all_classes(a));
  OccupancyGrid c = std::move(a);
  EXPECT_EQ(c.identity(), id);
  EXPECT_NE(a.identity(), id);  // NOLINT(bugprone-use-after-move): the source's identity is new
  b = c;
  EXPECT_NE(b.identity(), id);
  EXPECT_NE(b.identity(), c.identity());
}

}  // namespace
}  // namespace scout
