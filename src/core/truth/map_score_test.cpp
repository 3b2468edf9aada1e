#include "core/truth/map_score.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/random/rng.h"

namespace scout {

namespace {

Environment one_square_world() {
  // A 4 × 3 world with the obstacle [1, 2] × [1, 2] on the lattice lines of a unit map.
  return Environment(4, 3, {Polygon({{1, 1}, {2, 1}, {2, 2}, {1, 2}}, false)});
}

/// truly_occupied by brute force: every cell against every obstacle with the exact polygon
/// overlap test.
std::vector<char> occupied_by_brute_force(const Environment& env, Vec2 origin, double cell,
                                          int columns, int rows) {
  std::vector<char> out(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows), 0);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      const Aabb box{{origin.x + i * cell, origin.y + j * cell},
                     {origin.x + (i + 1) * cell, origin.y + (j + 1) * cell}};
      const std::array<Vec2, 4> square{
          {box.min, {box.max.x, box.min.y}, box.max, {box.min.x, box.max.y}}};
      for (const Polygon& o : env.obstacles()) {
        if (convex_overlaps(square, box, o.vertices, o.bounds)) {
          out[static_cast<std::size_t>(j) * static_cast<std::size_t>(columns) +
              static_cast<std::size_t>(i)] = 1;
          break;
        }
      }
    }
  }
  return out;
}

TEST(TrulyOccupied, EqualsTheBruteForceOnConcavePolygonsAndAlignedLattices) {
  Rng rng(20261222, Stream::strategy);
  std::size_t occupied_cells = 0, cells = 0;
  for (int world = 0; world < 40; ++world) {
    // Star-shaped (mostly concave) obstacles in separate slots of a 20 × 20 world; every other
    // world snaps the vertices to a 0.25 lattice, so vertices, edges along cell lines and
    // vertices on row centre lines all occur for the lattices below.
    const bool snapped = world % 2 == 1;
    std::vector<Polygon> obstacles;
    for (int slot = 0; slot < 4; ++slot) {
      const Vec2 centre{5.0 + 10.0 * (slot % 2), 5.0 + 10.0 * (slot / 2)};
      const int n = 3 + static_cast<int>(rng.uniform(0, 9));
      std::vector<Vec2> vs;
      for (int k = 0; k < n; ++k) {
        const double angle = 2 * kPi * (k + rng.uniform(0.05, 0.95)) / n;
        const double r = rng.uniform(0.5, 4.0);
        Vec2 p{centre.x + r * std::cos(angle), centre.y + r * std::sin(angle)};
        if (snapped) p = {std::round(p.x * 4) / 4, std::round(p.y * 4) / 4};
        vs.push_back(p);
      }
      if (std::abs(signed_area(vs)) < 1e-6) continue;
      obstacles.emplace_back(vs, false);
    }
    const Environment env(20, 20, obstacles);
    for (const double cell : {0.25, 0.1, 0.37, 1.0}) {
      const Vec2 origin =
          snapped ? Vec2{-0.5, -0.25} : Vec2{rng.uniform(-1.0, 0.0), rng.uniform(-1.0, 0.0)};
      const int columns = static_cast<int>(std::ceil(21.0 / cell));
      const int rows = static_cast<int>(std::ceil(21.0 / cell)) - 3;
      const std::vector<char> got = truly_occupied(env, origin, cell, columns, rows);
      const std::vector<char> want = occupied_by_brute_force(env, origin, cell, columns, rows);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t k = 0; k < got.size(); ++k) {
        ASSERT_EQ(got[k], want[k]) << "world " << world << ", cell " << cell << ", column "
                                   << k % static_cast<std::size_t>(columns) << ", row "
                                   << k / static_cast<std::size_t>(columns);
        occupied_cells += got[k] != 0;
      }
      cells += got.size();
    }
  }
  // Both kinds of cell occur in quantity (the walls alone are a few per cent).
  EXPECT_GT(occupied_cells, cells / 10);
  EXPECT_LT(occupied_cells, cells / 2);
}

TEST(MapScore, AlignedObstacleTouchingCellsAreFree) {
  const Environment env = one_square_world();
  // Unit cells over the world: only (1, 1) overlaps the obstacle's interior; its neighbours
  // share an edge or a corner with it and are free.
  std::vector<double> p(12, 0.0);
  p[1 * 4 + 1] = 0.9;   // true positive
  p[1 * 4 + 2] = 0.5;   // claimed at the threshold, touches only: false positive
  p[0 * 4 + 0] = 0.49;  // below the threshold
  const MapScore s = score_map(env, {0, 0}, 4, 3, {{0, 0}, 1.0, 4, 3, p});
  EXPECT_EQ(s.cells, 12u);
  EXPECT_EQ(s.true_positive, 1u);
  EXPECT_EQ(s.false_positive, 1u);
  EXPECT_EQ(s.false_negative, 0u);
  EXPECT_DOUBLE_EQ(s.precision, 0.5);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.f1, 2.0 / 3.0);
}

TEST(MapScore, OffsetCellsAndBorderCells) {
  const Environment env = one_square_world();
  // Unit cells from (−0.5, −0.5), 5 × 4, covering [−0.5, 4.5] × [−0.5, 3.5]: all 20 overlap the
  // extent; the 14 of the outer ring straddle the border and overlap the walls, and the obstacle
  // [1, 2]² overlaps the 4 cells of [0.5, 2.5]². Nothing is claimed: 18 false negatives.
  std::vector<double> p(20, 0.0);
  const MapScore s = score_map(env, {0, 0}, 4, 3, {{-0.5, -0.5}, 1.0, 5, 4, p});
  EXPECT_EQ(s.cells, 20u);
  EXPECT_EQ(s.true_positive, 0u);
  EXPECT_EQ(s.false_positive, 0u);
  EXPECT_EQ(s.false_negative, 14u + 4u);
  EXPECT_DOUBLE_EQ(s.precision, 1.0);  // nothing claimed
  EXPECT_DOUBLE_EQ(s.recall, 0.0);
  EXPECT_DOUBLE_EQ(s.f1, 0.0);
}

TEST(MapScore, CellsOutsideTheExtentAreNotScoredAndEmptyIsPerfect) {
  const Environment env(4, 3, {});
  // A 2 × 1 map at [4, 6] × [0, 1]: wholly beyond the border, nothing scored.
  const std::vector<double> p{1.0, 1.0};
  const MapScore outside = score_map(env, {0, 0}, 4, 3, {{4, 0}, 1.0, 2, 1, p});
  EXPECT_EQ(outside.cells, 0u);
  EXPECT_DOUBLE_EQ(outside.f1, 1.0);
  // An empty world mapped empty: no positives, no negatives, F1 = 1 by convention.
  const std::vector<double> zeros(12, 0.0);
  const MapScore empty = score_map(env, {0, 0}, 4, 3, {{0, 0}, 1.0, 4, 3, zeros});
  EXPECT_EQ(empty.cells, 12u);
  EXPECT_DOUBLE_EQ(empty.precision, 1.0);
  EXPECT_DOUBLE_EQ(empty.recall, 1.0);
  EXPECT_DOUBLE_EQ(empty.f1, 1.0);
}

TEST(MapScore, ConcaveObstacleAndThreshold) {
  // An L: [0, 3] × [0, 1] ∪ [0, 1] × [0, 3] in a 3 × 3 world, unit cells: 5 occupied cells.
  const Environment env(3, 3, {Polygon({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}, false)});
  const std::vector<double> p{0.7, 0.7, 0.7,   // row 0: all occupied, claimed
                              0.7, 0.7, 0.0,   // row 1: (0,1) occupied, (1,1) claimed but free
                              0.0, 0.0, 0.0};  // row 2: (0,2) occupied, missed
  const MapScore s = score_map(env, {0, 0}, 3, 3, {{0, 0}, 1.0, 3, 3, p}, 0.6);
  EXPECT_EQ(s.true_positive, 4u);
  EXPECT_EQ(s.false_positive, 1u);
  EXPECT_EQ(s.false_negative, 1u);
  EXPECT_DOUBLE_EQ(s.precision, 0.8);
  EXPECT_DOUBLE_EQ(s.recall, 0.8);
  EXPECT_DOUBLE_EQ(s.f1, 0.8);
  const MapScore strict = score_map(env, {0, 0}, 3, 3, {{0, 0}, 1.0, 3, 3, p}, 0.75);
  EXPECT_EQ(strict.true_positive, 0u);
  EXPECT_EQ(strict.false_negative, 5u);
}

TEST(OccupancyScore, BothClassesByHand) {
  const Environment env = one_square_world();
  // Rows from the lowest: u unknown, f free, o occupied; only (1, 1) is truly occupied.
  const std::uint8_t u = 0, f = 1, o = 2;
  const std::vector<std::uint8_t> classes{f, f, u, o,  //
                                          f, o, o, u,  //
                                          u, u, f, f};
  const OccupancyScore s = score_occupancy(env, {0, 0}, 4, 3, {{0, 0}, 1.0, 4, 3, classes});
  // Occupied: claims (3, 0), (1, 1), (2, 1): one right, two wrong, none missed.
  EXPECT_EQ(s.occupied.cells, 12u);
  EXPECT_EQ(s.occupied.true_positive, 1u);
  EXPECT_EQ(s.occupied.false_positive, 2u);
  EXPECT_EQ(s.occupied.false_negative, 0u);
  EXPECT_DOUBLE_EQ(s.occupied.f1, 0.5);
  // Free: five claims, all right, of eleven free cells (unknown cells claim nothing).
  EXPECT_EQ(s.free.true_positive, 5u);
  EXPECT_EQ(s.free.false_positive, 0u);
  EXPECT_EQ(s.free.false_negative, 6u);
  EXPECT_DOUBLE_EQ(s.free.precision, 1.0);
  EXPECT_DOUBLE_EQ(s.free.recall, 5.0 / 11.0);
  EXPECT_DOUBLE_EQ(s.free.f1, 10.0 / 16.0);
}

TEST(OccupancyScore, AMapWorldsPixelsAreOccupied) {
  // A 4 × 4 map at resolution 1 with one obstacle pixel, (2, 3); every cell claimed free.
  auto map = std::make_shared<ObstacleBitmap>();
  map->columns = map->rows = 4;
  map->resolution = 1.0;
  map->obstacle.assign(16, 0);
  map->obstacle[3 * 4 + 2] = 1;
  const Environment env({0, 0}, 4, 4, {}, map);
  const std::vector<std::uint8_t> classes(16, 1);
  const OccupancyScore s = score_occupancy(env, {0, 0}, 4, 4, {{0, 0}, 1.0, 4, 4, classes});
  EXPECT_EQ(s.occupied.false_negative, 1u);
  EXPECT_EQ(s.occupied.true_positive, 0u);
  EXPECT_EQ(s.free.true_positive, 15u);
  EXPECT_EQ(s.free.false_positive, 1u);
  // The thesis grid's score sees the pixel too.
  const std::vector<double> p(16, 0.0);
  EXPECT_EQ(score_map(env, {0, 0}, 4, 4, {{0, 0}, 1.0, 4, 4, p}).false_negative, 1u);
}

}  // namespace
}  // namespace scout
