// Frontier detection, clustering, inflation and the planner against brute force on hand-made and
// random grids.
#include "core/strategy/frontier_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <string>

#include "core/occupancy/occupancy.h"
#include "core/random/rng.h"

namespace scout {
namespace {

/// A map from rows of text, the top row first: '.' free, '#' occupied, '?' unknown.
CellMap map_of(const std::vector<std::string>& text, double cell = 1.0) {
  CellMap m;
  m.rows = static_cast<int>(text.size());
  m.columns = static_cast<int>(text.front().size());
  m.cell = cell;
  m.cells.resize(static_cast<std::size_t>(m.rows * m.columns));
  for (int j = 0; j < m.rows; ++j) {
    const std::string& row = text[static_cast<std::size_t>(m.rows - 1 - j)];
    for (int i = 0; i < m.columns; ++i) {
      const char c = row[static_cast<std::size_t>(i)];
      m.cells[static_cast<std::size_t>(j * m.columns + i)] =
          c == '.' ? CellClass::free : (c == '#' ? CellClass::occupied : CellClass::unknown);
    }
  }
  return m;
}

CellMap random_map(Rng& rng, int columns, int rows, double p_free, double p_occupied) {
  CellMap m;
  m.columns = columns;
  m.rows = rows;
  m.cell = 0.5;
  for (int k = 0; k < columns * rows; ++k) {
    const double u = rng.uniform(0.0, 1.0);
    m.cells.push_back(u < p_free                ? CellClass::free
                      : u < p_free + p_occupied ? CellClass::occupied
                                                : CellClass::unknown);
  }
  return m;
}

/// `m` with a margin of one unknown cell all round (as cell_map_of() gives): no free cell on
/// the edge, so the planner's search takes its loop without bounds checks.
CellMap with_margin(const CellMap& m) {
  CellMap out;
  out.columns = m.columns + 2;
  out.rows = m.rows + 2;
  out.cell = m.cell;
  out.origin = m.origin - Vec2{m.cell, m.cell};
  out.cells.assign(static_cast<std::size_t>(out.columns * out.rows), CellClass::unknown);
  for (int j = 0; j < m.rows; ++j) {
    for (int i = 0; i < m.columns; ++i) {
      out.cells[static_cast<std::size_t>((j + 1) * out.columns + i + 1)] =
          m.cells[static_cast<std::size_t>(j * m.columns + i)];
    }
  }
  return out;
}

int col(const CellMap& m, std::size_t k) {
  return static_cast<int>(k % static_cast<std::size_t>(m.columns));
}
int row(const CellMap& m, std::size_t k) {
  return static_cast<int>(k / static_cast<std::size_t>(m.columns));
}

/// Frontier cells by the definition, neighbour by neighbour through coordinates.
std::set<std::size_t> brute_frontier(const CellMap& m) {
  std::set<std::size_t> out;
  for (std::size_t k = 0; k < m.cells.size(); ++k) {
    if (m.cells[k] != CellClass::free) continue;
    const int offsets[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& o : offsets) {
      const int i = col(m, k) + o[0], j = row(m, k) + o[1];
      if (i < 0 || j < 0 || i >= m.columns || j >= m.rows) continue;
      if (m.cells[static_cast<std::size_t>(j * m.columns + i)] == CellClass::unknown) {
        out.insert(k);
      }
    }
  }
  return out;
}

/// Groups by repeated merging of labels over every pair of cells (Chebyshev distance 1).
std::set<std::set<std::size_t>> brute_groups(const CellMap& m, const std::set<std::size_t>& cells,
                                             std::size_t min_cells) {
  std::vector<std::size_t> v(cells.begin(), cells.end());
  std::vector<std::size_t> label(v.size());
  for (std::size_t a = 0; a < v.size(); ++a) label[a] = a;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t a = 0; a < v.size(); ++a) {
      for (std::size_t b = 0; b < v.size(); ++b) {
        const bool touch = std::abs(col(m, v[a]) - col(m, v[b])) <= 1 &&
                           std::abs(row(m, v[a]) - row(m, v[b])) <= 1;
        if (touch && label[b] < label[a]) {
          label[a] = label[b];
          changed = true;
        }
      }
    }
  }
  std::map<std::size_t, std::set<std::size_t>> by_label;
  for (std::size_t a = 0; a < v.size(); ++a) by_label[label[a]].insert(v[a]);
  std::set<std::set<std::size_t>> out;
  for (const auto& [l, g] : by_label) {
    if (g.size() >= min_cells) out.insert(g);
  }
  return out;
}

std::set<std::set<std::size_t>> groups_of(const std::vector<Frontier>& fs) {
  std::set<std::set<std::size_t>> out;
  for (const Frontier& f : fs) out.insert(std::set<std::size_t>(f.cells.begin(), f.cells.end()));
  return out;
}

TEST(FrontierMap, HandMadeFrontiersAndClusters) {
  // Two groups: the left column's free cells beside the unknown, and four cells on the right
  // joined only through diagonals.
  const CellMap m = map_of({
      "?..#..?",
      "?..#..?",
      "?..#...",
      "###...?",
  });
  const auto mask = frontier_mask(m);
  std::set<std::size_t> marked;
  for (std::size_t k = 0; k < mask.size(); ++k) {
    if (mask[k] != 0) marked.insert(k);
  }
  // Rows from the bottom: row 3 is the top text row. Left group: (1, 1), (1, 2), (1, 3).
  const std::set<std::size_t> left = {1 * 7 + 1, 2 * 7 + 1, 3 * 7 + 1};
  // Right group: (5, 0) beside (6, 0); (5, 2), (5, 3) beside the unknown at (6, 2), (6, 3).
  const std::set<std::size_t> right = {0 * 7 + 5, 2 * 7 + 5, 3 * 7 + 5, 1 * 7 + 6};
  std::set<std::size_t> both = left;
  both.insert(right.begin(), right.end());
  EXPECT_EQ(marked, both);
  EXPECT_EQ(groups_of(cluster_frontiers(m, mask, 1)),
            (std::set<std::set<std::size_t>>{left, right}));
  EXPECT_EQ(groups_of(cluster_frontiers(m, mask, 4)), (std::set<std::set<std::size_t>>{right}));
  EXPECT_TRUE(cluster_frontiers(m, mask, 5).empty());
}

TEST(FrontierMap, RandomGridsMatchBruteForceLabelling) {
  Rng rng(7, Stream::strategy);
  for (int trial = 0; trial < 60; ++trial) {
    const int w = 3 + trial % 17, h = 2 + (trial * 7) % 13;
    const CellMap m = random_map(rng, w, h, 0.3 + 0.01 * (trial % 40), 0.15);
    const auto mask = frontier_mask(m);
    const std::set<std::size_t> expected = brute_frontier(m);
    std::set<std::size_t> marked;
    for (std::size_t k = 0; k < mask.size(); ++k) {
      if (mask[k] != 0) marked.insert(k);
    }
    ASSERT_EQ(marked, expected) << "trial " << trial;
    const std::size_t min_cells = static_cast<std::size_t>(1 + trial % 4);
    const auto clusters = cluster_frontiers(m, mask, min_cells);
    EXPECT_EQ(groups_of(clusters), brute_groups(m, expected, min_cells)) << "trial " << trial;
    for (std::size_t c = 1; c < clusters.size(); ++c) {
      EXPECT_LT(clusters[c - 1].cells.front(), clusters[c].cells.front());
    }
  }
}

TEST(FrontierMap, InflationMatchesBruteForce) {
  Rng rng(11, Stream::strategy);
  for (int trial = 0; trial < 30; ++trial) {
    const CellMap m = random_map(rng, 15, 12, 0.6, 0.05);
    const double radius = 0.2 + 0.13 * trial;  // units; cells are 0.5
    const auto blocked = inflate(m, radius);
    for (std::size_t k = 0; k < m.cells.size(); ++k) {
      // The distance from k's centre to the nearest point of each occupied square, directly.
      bool near = false;
      const Vec2 c = m.centre(k);
      for (std::size_t o = 0; o < m.cells.size(); ++o) {
        if (m.cells[o] != CellClass::occupied) continue;
        const Vec2 lo = m.centre(o) - Vec2{0.25, 0.25}, hi = m.centre(o) + Vec2{0.25, 0.25};
        const Vec2 nearest{std::clamp(c.x, lo.x, hi.x), std::clamp(c.y, lo.y, hi.y)};
        if (length(c - nearest) <= radius + 1e-12) near = true;
      }
      ASSERT_EQ(blocked[k] != 0, near) << "trial " << trial << " cell " << k;
    }
  }
}

/// Each cell's distance to the nearest occupied square, directly over every pair of cells (units;
/// infinity when none is within `radius`).
std::vector<double> brute_clearance(const CellMap& m, double radius) {
  std::vector<double> out(m.cells.size(), std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < m.cells.size(); ++k) {
    const Vec2 c = m.centre(k);
    for (std::size_t o = 0; o < m.cells.size(); ++o) {
      if (m.cells[o] != CellClass::occupied) continue;
      const double h = 0.5 * m.cell;
      const Vec2 lo = m.centre(o) - Vec2{h, h}, hi = m.centre(o) + Vec2{h, h};
      const Vec2 nearest{std::clamp(c.x, lo.x, hi.x), std::clamp(c.y, lo.y, hi.y)};
      const double d = length(c - nearest);
      if (d <= radius + 1e-12) out[k] = std::min(out[k], d);
    }
  }
  return out;
}

TEST(FrontierMap, ClearanceMatchesBruteForce) {
  Rng rng(12, Stream::strategy);
  for (int trial = 0; trial < 20; ++trial) {
    const CellMap m = random_map(rng, 14, 11, 0.6, 0.06);
    const double radius = 0.3 + 0.11 * trial;
    const auto c = clearance(m, radius);
    const auto expected = brute_clearance(m, radius);
    for (std::size_t k = 0; k < m.cells.size(); ++k) {
      if (std::isinf(expected[k])) {
        ASSERT_TRUE(std::isinf(c[k])) << "trial " << trial << " cell " << k;
      } else {
        ASSERT_NEAR(c[k], expected[k], 1e-9) << "trial " << trial << " cell " << k;
      }
    }
  }
}

/// Bellman–Ford over the same move rules, written from the rules (not from the planner):
/// distances in units.
std::vector<double> reference_distances(const CellMap& m, const std::vector<double>& clear,
                                        std::size_t start) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(m.cells.size(), inf);
  d[start] = 0.0;
  const auto at = [&](int i, int j) { return static_cast<std::size_t>(j * m.columns + i); };
  const auto passable = [&](std::size_t k) {
    return m.cells[k] == CellClass::free && std::isinf(clear[k]);
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t u = 0; u < m.cells.size(); ++u) {
      if (d[u] == inf) continue;
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int i = col(m, u) + di, j = row(m, u) + dj;
          if ((di == 0 && dj == 0) || i < 0 || j < 0 || i >= m.columns || j >= m.rows) continue;
          // From a passable cell only passable ones; from any other cell a passable one or a
          // free one no nearer to an occupied cell.
          const auto ok = [&](std::size_t k) {
            if (passable(k)) return true;
            return !passable(u) && m.cells[k] == CellClass::free && clear[k] >= clear[u];
          };
          if (!ok(at(i, j))) continue;
          if (di != 0 && dj != 0 && (!ok(at(i, row(m, u))) || !ok(at(col(m, u), j)))) continue;
          const double step = (di != 0 && dj != 0 ? std::numbers::sqrt2 : 1.0) * m.cell;
          if (d[u] + step < d[at(i, j)] - 1e-12) {
            d[at(i, j)] = d[u] + step;
            changed = true;
          }
        }
      }
    }
  }
  return d;
}

TEST(GridPlanner, DistancesMatchBellmanFordAndPathsAvoidTheInflation) {
  Rng rng(3, Stream::strategy);
  GridPlanner planner;
  int checked_paths = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // Odd trials with an unknown margin (the unchecked loop, as in a run), even ones with free
    // cells on the edge (the checked loop).
    const CellMap drawn = random_map(rng, 10 + trial % 15, 8 + trial % 11, 0.8, 0.04);
    const CellMap m = trial % 2 == 1 ? with_margin(drawn) : drawn;
    const double radius = trial % 3 == 0 ? 0.0 : 0.6;
    const auto clear = brute_clearance(m, radius);
    const auto start = static_cast<std::size_t>(
        std::min<double>(rng.uniform(0.0, static_cast<double>(m.cells.size())),
                         static_cast<double>(m.cells.size() - 1)));
    planner.search(m, clearance(m, radius), start, [](std::size_t, double) { return true; });
    const auto expected = reference_distances(m, clear, start);
    for (std::size_t k = 0; k < m.cells.size(); ++k) {
      if (std::isinf(expected[k])) {
        ASSERT_TRUE(std::isinf(planner.distance(k))) << "trial " << trial << " cell " << k;
        continue;
      }
      ASSERT_NEAR(planner.distance(k), expected[k], 1e-9) << "trial " << trial << " cell " << k;
      const auto path = planner.path_to(k);
      ASSERT_EQ(path.front(), start);
      ASSERT_EQ(path.back(), k);
      double length_sum = 0.0;
      bool left_band = false;
      for (std::size_t s = 0; s < path.size(); ++s) {
        const bool passable = m.cells[path[s]] == CellClass::free && std::isinf(clear[path[s]]);
        if (left_band) {
          ASSERT_TRUE(passable) << "the path re-enters an inflated cell";
        } else if (s > 0 && !passable) {
          ASSERT_GE(clear[path[s]], clear[path[s - 1]]) << "the path goes nearer an obstacle";
        }
        left_band = left_band || passable;
        if (s == 0) continue;
        const int di = std::abs(col(m, path[s]) - col(m, path[s - 1]));
        const int dj = std::abs(row(m, path[s]) - row(m, path[s - 1]));
        ASSERT_TRUE(di <= 1 && dj <= 1 && di + dj > 0);
        length_sum += (di + dj == 2 ? std::numbers::sqrt2 : 1.0) * m.cell;
      }
      EXPECT_NEAR(length_sum, expected[k], 1e-9);
      ++checked_paths;
    }
  }
  EXPECT_GT(checked_paths, 1000);  // the random grids are mostly connected
}

// A robot just backed off a bump: its cell lies in the band round the bumped cell, and the
// goal is past it. The path climbs out of the band and goes round; it never goes nearer the
// obstacle to pass it at less than the inflation radius (which it did when a path from inside
// the band could enter any free inflated cell).
TEST(GridPlanner, FromInsideTheBandThePathNeverGoesNearerAnObstacle) {
  const CellMap m = map_of({
      "...........",
      "...........",
      "...........",
      "...........",
      "....#......",
      "...........",
      "...........",
      "...........",
      "...........",
  });
  // Row 4 from the bottom holds the bump at column 4; the robot at column 6 of that row
  // (clearance 1.5 cells), radius 2 cells; the goal at column 0 of the same row.
  const double radius = 2.0;
  const auto clear = clearance(m, radius);
  GridPlanner planner;
  const std::size_t start = 4 * 11 + 6, goal = 4 * 11 + 0;
  planner.search(m, clear, start, [](std::size_t, double) { return true; });
  ASSERT_FALSE(std::isinf(planner.distance(goal)));
  const std::vector<std::size_t> path = planner.path_to(goal);
  for (std::size_t s = 1; s < path.size(); ++s) {
    const double c = clear[path[s]];
    if (!std::isinf(c)) {
      EXPECT_GE(c, clear[path[s - 1]]) << "step " << s << " goes nearer the bump";
    }
  }
  // Before, the path went (5, 4) → (4, 3) … straight past the bump one cell from it.
  for (std::size_t k : path) EXPECT_GE(std::abs(col(m, k) - 4) + std::abs(row(m, k) - 4), 2);
  EXPECT_NEAR(reference_distances(m, clear, start)[goal], planner.distance(goal), 1e-9);
}

TEST(GridPlanner, HandMadeCorridorAndEarlyStop) {
  // A wall the path must go round.
  const CellMap m = map_of({
      ".....",
      ".###.",
      ".....",
  });
  const std::vector<double> none(m.cells.size(), std::numeric_limits<double>::infinity());
  GridPlanner planner;
  // From (0, 1) to (4, 1): round the wall, up one diagonal, three straight, one diagonal down
  // (no corner cutting past the wall's ends: (0,1)→(1,2) would pass (1,1), a wall cell).
  planner.search(m, none, 1 * 5 + 0, [](std::size_t, double) { return true; });
  EXPECT_NEAR(planner.distance(1 * 5 + 4), 6.0, 1e-12);  // up, 4 across, down
  std::vector<std::size_t> order;
  planner.search(m, none, 1 * 5 + 0, [&](std::size_t k, double) {
    order.push_back(k);
    return order.size() < 3;
  });
  EXPECT_EQ(order.size(), 3u);
  EXPECT_TRUE(std::isinf(planner.distance(1 * 5 + 4)));
}

/// The layers from scratch: cell_map_of() with the bumped cells occupied.
CellMap scratch_map(const OccupancyGrid& g, const std::vector<Vec2>& bumps) {
  CellMap m = cell_map_of(g);
  for (Vec2 b : bumps) {
    if (const std::ptrdiff_t k = m.index_of(b); k >= 0) {
      m.cells[static_cast<std::size_t>(k)] = CellClass::occupied;
    }
  }
  return m;
}

/// The approach radius the layer tests use with inflation radius `radius` (the explorer's is
/// the radius plus a cell).
double approach_of(double radius) {
  return radius + 0.4;
}

/// Checks every layer against its from-scratch computation, bit for bit.
void expect_layers_match(const FrontierLayers& layers, const OccupancyGrid& g,
                         const std::vector<Vec2>& bumps, double radius, double approach, int step) {
  const CellMap m = scratch_map(g, bumps);
  ASSERT_EQ(layers.map().columns, m.columns) << step;
  ASSERT_EQ(layers.map().rows, m.rows) << step;
  ASSERT_EQ(layers.map().origin, m.origin) << step;
  ASSERT_EQ(layers.map().cells, m.cells) << step;
  const auto mask = frontier_mask(m);
  ASSERT_EQ(layers.mask(), mask) << step;
  std::vector<std::size_t> listed = layers.frontier_cells(), marked;
  std::sort(listed.begin(), listed.end());
  for (std::size_t k = 0; k < mask.size(); ++k) {
    if (mask[k] != 0) marked.push_back(k);
  }
  ASSERT_EQ(listed, marked) << step;
  const auto c = clearance(m, radius);
  ASSERT_EQ(layers.clearance().size(), c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    // == on doubles: the same minimum of the same stamp distances, infinity included.
    ASSERT_EQ(layers.clearance()[k], c[k]) << step << " cell " << k;
  }
  ASSERT_EQ(layers.passable(), passability(m, c)) << step;
  // The approach counts, cell by cell from coordinates: the frontier cells whose centre is
  // within `approach` of the cell's.
  const int reach = static_cast<int>(std::ceil(approach / m.cell)) + 1;
  ASSERT_EQ(layers.approaching().size(), m.cells.size());
  for (int j = 0; j < m.rows; ++j) {
    for (int i = 0; i < m.columns; ++i) {
      std::uint32_t count = 0;
      for (int fj = std::max(0, j - reach); fj <= std::min(m.rows - 1, j + reach); ++fj) {
        for (int fi = std::max(0, i - reach); fi <= std::min(m.columns - 1, i + reach); ++fi) {
          const Vec2 d = m.centre(static_cast<std::size_t>(fj * m.columns + fi)) -
                         m.centre(static_cast<std::size_t>(j * m.columns + i));
          if (mask[static_cast<std::size_t>(fj * m.columns + fi)] != 0 &&
              dot(d, d) <= approach * approach * (1 + 1e-12)) {
            ++count;
          }
        }
      }
      ASSERT_EQ(layers.approaching()[static_cast<std::size_t>(j * m.columns + i)], count)
          << step << " cell " << i << ", " << j;
    }
  }
  ASSERT_EQ(layers.free_cells(),
            static_cast<std::size_t>(std::count(m.cells.begin(), m.cells.end(), CellClass::free)))
      << step;
}

TEST(FrontierLayers, IncrementalLayersEqualTheFromScratchOnesAfterRandomUpdates) {
  // Random beams (hits and misses, short then long so the map grows several times) and bumps,
  // several radii; the layers synced after each batch equal the from-scratch computation.
  for (int trial = 0; trial < 6; ++trial) {
    Rng rng(40 + static_cast<std::uint64_t>(trial), Stream::strategy);
    OccupancyParams p;
    p.cell = trial % 2 == 0 ? 0.25 : 0.5;
    p.limit_min = {-10, -8};
    p.limit_max = {14, 12};
    OccupancyGrid g(p);
    const double radius = 0.3 + 0.35 * trial;
    FrontierLayers layers;
    std::vector<Vec2> bumps;
    int changed = 0;
    for (int step = 0; step < 120; ++step) {
      const int beams = static_cast<int>(rng.uniform(0.0, 8.0));
      const double reach = step < 40 ? 2.0 : (step < 80 ? 6.0 : 15.0);
      for (int b = 0; b < beams; ++b) {
        const Vec2 o{rng.uniform(-1.0, 3.0), rng.uniform(-1.0, 3.0)};
        const Vec2 e = o + Vec2{rng.uniform(-reach, reach), rng.uniform(-reach, reach)};
        // Hits three times in four: cells flip between free and occupied often.
        if (rng.uniform(0.0, 1.0) < 0.75) {
          g.insert_hit(o, e);
        } else {
          g.insert_miss(o, e);
        }
      }
      if (rng.uniform(0.0, 1.0) < 0.1) bumps.push_back({rng.uniform(-4, 6), rng.uniform(-4, 6)});
      if (g.known_cells() == 0) continue;
      const std::size_t before = layers.rebuilds();
      layers.sync(g, bumps, radius, approach_of(radius));
      changed += layers.rebuilds() == before;
      expect_layers_match(layers, g, bumps, radius, approach_of(radius), step);
      if (HasFatalFailure()) return;
    }
    EXPECT_GT(changed, 60) << "the incremental path was exercised";
    EXPECT_GE(layers.rebuilds(), 3u) << "the map grew";
  }
}

TEST(FrontierLayers, ChangesPastTheJournalAreReadFromTheTiles) {
  // Between two syncs a block of cells is hit and missed over and over (each flips between free
  // and occupied: from −0.405, hit, miss, miss go 0.442, 0.037, −0.368, ten times) until the
  // map's journal restarts: the sync reads the changed tiles instead.
  OccupancyParams p;
  p.cell = 0.5;
  p.limit_min = {-10, -10};
  p.limit_max = {10, 10};
  OccupancyGrid g(p);
  for (double y = -4.75; y < 5.0; y += 0.5) g.insert_miss({-4.75, y}, {4.75, y});
  FrontierLayers layers;
  layers.sync(g, {}, 0.6, approach_of(0.6));
  EXPECT_EQ(layers.tile_syncs(), 0u);
  const std::uint64_t before = g.class_generation();
  for (int cycle = 0; cycle < 10; ++cycle) {
    for (double y = -2.25; y < 2.5; y += 0.5) {
      for (double x = -2.25; x < 2.5; x += 0.5) {
        g.insert_hit({x, y}, {x, y});
        g.insert_miss({x, y}, {x, y});
        g.insert_miss({x, y}, {x, y});
      }
    }
  }
  ASSERT_GT(g.class_generation() - before, static_cast<std::uint64_t>(g.columns() * g.rows()));
  layers.sync(g, {}, 0.6, approach_of(0.6));
  EXPECT_EQ(layers.rebuilds(), 1u);
  EXPECT_EQ(layers.tile_syncs(), 1u);
  expect_layers_match(layers, g, {}, 0.6, approach_of(0.6), 0);
  g.insert_hit({2.25, 0.25}, {-3.25, 0.25});
  layers.sync(g, {}, 0.6, approach_of(0.6));
  EXPECT_EQ(layers.tile_syncs(), 1u);
  expect_layers_match(layers, g, {}, 0.6, approach_of(0.6), 1);
}

TEST(FrontierLayers, AnotherMapOrRadiusRebuilds) {
  OccupancyParams p;
  p.limit_min = {-10, -10};
  p.limit_max = {10, 10};
  OccupancyGrid g(p);
  g.insert_hit({0.25, 0.25}, {3.25, 0.25});
  FrontierLayers layers;
  layers.sync(g, {}, 0.6, approach_of(0.6));
  EXPECT_EQ(layers.rebuilds(), 1u);
  layers.sync(g, {}, 0.6, approach_of(0.6));
  EXPECT_EQ(layers.rebuilds(), 1u);
  OccupancyGrid copy = g;  // the same classes, another object
  copy.insert_hit({0.25, 0.25}, {0.25, 1.25});
  layers.sync(copy, {}, 0.6, approach_of(0.6));
  EXPECT_EQ(layers.rebuilds(), 2u);
  expect_layers_match(layers, copy, {}, 0.6, approach_of(0.6), 0);
  layers.sync(copy, {}, 0.9, approach_of(0.9));
  EXPECT_EQ(layers.rebuilds(), 3u);
  expect_layers_match(layers, copy, {}, 0.9, approach_of(0.9), 1);
  layers.sync(g, {}, 0.9, approach_of(0.9));  // back to the first map: its state is not the copy's
  expect_layers_match(layers, g, {}, 0.9, approach_of(0.9), 2);
  const std::size_t before = layers.rebuilds();
  layers.sync(g, {}, 0.9, 2.0);  // another approach radius alone
  EXPECT_EQ(layers.rebuilds(), before + 1);
  expect_layers_match(layers, g, {}, 0.9, 2.0, 3);
}

TEST(FrontierMap, ClusteringListedCellsMatchesBruteForceLabellingOfThem) {
  Rng rng(17, Stream::strategy);
  std::vector<std::int32_t> scratch;
  for (int trial = 0; trial < 65; ++trial) {
    // The last five larger, with most cells listed: long winding groups, deep unions.
    const bool large = trial >= 60;
    const CellMap m = large ? random_map(rng, 48, 36, 0.6, 0.05)
                            : random_map(rng, 4 + trial % 19, 3 + (trial * 5) % 14, 0.35, 0.15);
    const std::vector<std::uint8_t> mask = frontier_mask(m);
    std::vector<std::size_t> listed;  // a fifth of the frontier cells left out, as blacklisted
    for (std::size_t k = 0; k < mask.size(); ++k) {
      if (mask[k] != 0 && rng.uniform(0.0, 1.0) >= (large ? 0.02 : 0.2)) listed.push_back(k);
    }
    const std::size_t min_cells = static_cast<std::size_t>(1 + trial % 3);
    const auto got = cluster_cells(m, listed, min_cells, scratch);
    ASSERT_EQ(groups_of(got),
              brute_groups(m, std::set<std::size_t>(listed.begin(), listed.end()), min_cells))
        << trial;
    for (std::size_t c = 0; c < got.size(); ++c) {
      ASSERT_TRUE(std::is_sorted(got[c].cells.begin(), got[c].cells.end())) << trial;
      if (c > 0) {
        ASSERT_LT(got[c - 1].cells.front(), got[c].cells.front()) << trial;
      }
    }
    ASSERT_EQ(std::count(scratch.begin(), scratch.end(), 0),
              static_cast<std::ptrdiff_t>(scratch.size()));
  }
}

TEST(GridPlanner, AFloodReachesExactlyWhatAFullSearchSettles) {
  // The flood's moves are the search's: from a random start on random maps (with and without an
  // unknown margin, with and without inflation, starts in the band too), it reaches a cell iff a
  // full search settles it, and it leaves that search's distances as they were.
  Rng rng(31, Stream::strategy);
  GridPlanner planner;
  int reached = 0, unreached = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const CellMap drawn = random_map(rng, 8 + trial % 13, 7 + trial % 9, 0.75, 0.08);
    const CellMap m = trial % 2 == 1 ? with_margin(drawn) : drawn;
    const auto clear = clearance(m, trial % 3 == 0 ? 0.0 : 0.6);
    const auto start = static_cast<std::size_t>(rng.next_u32() % m.cells.size());
    planner.search(m, clear, start, [](std::size_t, double) { return true; });
    std::vector<double> before(m.cells.size());
    for (std::size_t k = 0; k < m.cells.size(); ++k) before[k] = planner.distance(k);
    const auto kinds = passability(m, clear);
    for (std::size_t target = 0; target < m.cells.size(); ++target) {
      const bool flood =
          planner.reaches(m, clear, kinds, start, [&](std::size_t k) { return k == target; });
      ASSERT_EQ(flood, !std::isinf(before[target])) << "trial " << trial << " cell " << target;
      (flood ? reached : unreached) += 1;
    }
    for (std::size_t k = 0; k < m.cells.size(); ++k) ASSERT_EQ(planner.distance(k), before[k]);
  }
  EXPECT_GT(reached, 1000);
  EXPECT_GT(unreached, 1000);
}

TEST(GridPlanner, AReusedPlannerSearchesAsANewOne) {
  // The planner resets only the cells its last search touched: searches on maps of one size
  // from one planner equal those of a new planner each time (distances, paths, what is settled).
  Rng rng(23, Stream::strategy);
  GridPlanner reused;
  for (int trial = 0; trial < 30; ++trial) {
    const CellMap m = random_map(rng, 16, 12, 0.75, 0.06);
    const auto clear = clearance(m, trial % 2 == 0 ? 0.0 : 0.6);
    const auto start = static_cast<std::size_t>(rng.uniform(0.0, 1.0) * 191.0);
    const std::size_t stop_after = trial % 3 == 0 ? 20 : m.cells.size();
    std::size_t a_count = 0, b_count = 0;
    reused.search(m, clear, start, [&](std::size_t, double) { return ++a_count < stop_after; });
    GridPlanner fresh;
    fresh.search(m, clear, start, [&](std::size_t, double) { return ++b_count < stop_after; });
    ASSERT_EQ(a_count, b_count);
    for (std::size_t k = 0; k < m.cells.size(); ++k) {
      const double d = fresh.distance(k);
      ASSERT_EQ(reused.distance(k), d) << trial << " cell " << k;
      if (!std::isinf(d)) {
        ASSERT_EQ(reused.path_to(k), fresh.path_to(k));
      }
    }
  }
}

}  // namespace
}  // namespace scout
