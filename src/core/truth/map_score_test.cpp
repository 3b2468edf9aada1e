#include "core/truth/map_score.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace scout {

namespace {

Environment one_square_world() {
  // A 4 × 3 world with the obstacle [1, 2] × [1, 2] on the lattice lines of a unit map.
  return Environment(4, 3, {Polygon({{1, 1}, {2, 1}, {2, 2}, {1, 2}}, false)});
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
