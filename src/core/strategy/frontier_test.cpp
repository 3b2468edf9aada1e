// The frontier explorer's goal choice, blacklisting and completion on hand-built occupancy maps,
// (whole runs: core/sim/frontier_run_test.cpp).
#include "core/strategy/frontier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/random/rng.h"

namespace scout {
namespace {

/// An occupied cell at the cell containing p (a beam of length zero: only a hit).
void wall_at(OccupancyGrid& map, Vec2 p) {
  map.insert_hit(p, p);
}

/// A room of free cells [0, 10) × [0, 5) (cells of 0.5) walled all round except an opening
/// in the east wall over y ∈ [1, 4): the six free cells there border the unknown beyond, the
/// map's only frontier.
OccupancyGrid room_with_opening() {
  OccupancyParams p;
  p.limit_min = {-20, -20};
  p.limit_max = {20, 20};
  OccupancyGrid map(p);
  for (double y = 0.25; y < 5.0; y += 0.5) map.insert_miss({0.25, y}, {9.75, y});
  for (double x = -0.25; x < 10.5; x += 0.5) {
    wall_at(map, {x, -0.25});
    wall_at(map, {x, 5.25});
  }
  for (double y = -0.25; y < 5.5; y += 0.5) {
    wall_at(map, {-0.25, y});
    if (y < 1.0 || y > 4.0) {
      wall_at(map, {10.25, y});
    } else {
      map.insert_miss({10.25, y}, {10.25, y});
    }
  }
  return map;
}

FrontierParams test_params() {
  FrontierParams f;
  f.inflation = 0.6;  // the cells beside a wall are inflated, the next ones are not
  f.reached = 0.5;
  return f;
}

TEST(FrontierExplorer, TheOnlyFrontierIsTheGoal) {
  const OccupancyGrid map = room_with_opening();
  FrontierExplorer e(test_params());
  e.plan(map, {2.0, 2.5}, 0.0);
  ASSERT_TRUE(e.goal());
  EXPECT_FALSE(e.complete());
  EXPECT_EQ(e.frontier_count(), 1u);
  EXPECT_EQ(e.frontier_cells().size(), 6u);  // x = 10.25, y = 1.25 … 3.75
  // The belief (2, 2.5) is a cell corner: its cell is [2, 2.5) × [2.5, 3), centre (2.25, 2.75).
  // A frontier is approached within inflation + cell = 1.1: from (9.25, 2.75), 1 from the
  // frontier cell (10.25, 2.75), straight east 14 cells; every other approach needs a diagonal.
  EXPECT_NEAR(e.goal_distance(), 7.0, 1e-12);
  EXPECT_EQ(*e.goal(), (Vec2{9.25, 2.75}));
  EXPECT_EQ(e.path().front(), (Vec2{2.25, 2.75}));
  EXPECT_EQ(e.path().back(), *e.goal());
}

TEST(FrontierExplorer, AGoalThatGetsNoNearerIsGivenUpAfterTheTimeout) {
  // The robot cannot get through (a wall the map does not show): its belief stays put.
  const OccupancyGrid map = room_with_opening();
  FrontierExplorer e(test_params());
  e.plan(map, {2.0, 2.5}, 0.0);
  ASSERT_TRUE(e.goal());
  const Vec2 first = *e.goal();
  e.plan(map, {2.0, 2.5}, 29.9);
  ASSERT_TRUE(e.goal());
  EXPECT_EQ(*e.goal(), first);
  EXPECT_TRUE(e.blacklist().empty());
  e.plan(map, {2.0, 2.5}, 30.0);
  ASSERT_EQ(e.blacklist().size(), 1u);
  EXPECT_EQ(e.blacklist().front(), first);
  // What is left of the frontier is another goal (more than the inflation from the first), each
  // given up in its turn; then nothing is left.
  // Only (10.25, 2.75) is within 1.1 of it; the rest of the frontier is approached next from
  // (9.25, 2.25) (13 + √2 cells; (9.25, 3.25) is as far but its frontier is smaller).
  ASSERT_TRUE(e.goal());
  EXPECT_EQ(*e.goal(), (Vec2{9.25, 2.25}));
  EXPECT_NEAR(e.goal_distance(), 0.5 * (13 + std::sqrt(2.0)), 1e-12);
  double t = 30.0;
  while (!e.complete() && t < 1000.0) e.plan(map, {2.0, 2.5}, t += 1.0);
  EXPECT_TRUE(e.complete());
  EXPECT_FALSE(e.goal());
  EXPECT_LE(t, 30.0 + 5 * 31.0);  // each goal given up removes a cell at least: six cells
  EXPECT_GE(e.blacklist().size(), 2u);
}

TEST(FrontierExplorer, GettingNearerRestartsTheClock) {
  const OccupancyGrid map = room_with_opening();
  FrontierExplorer e(test_params());
  e.plan(map, {2.0, 2.5}, 0.0);
  e.plan(map, {5.0, 2.5}, 20.0);  // 3 units nearer
  e.plan(map, {5.0, 2.5}, 49.0);
  EXPECT_TRUE(e.blacklist().empty());
  e.plan(map, {5.0, 2.5}, 50.0);
  EXPECT_EQ(e.blacklist().size(), 1u);
}

TEST(FrontierExplorer, AReachedGoalIsBlacklistedAndAnEmptyMapIsNotComplete) {
  const OccupancyGrid map = room_with_opening();
  FrontierExplorer e(test_params());
  e.plan(map, {10.1, 2.6}, 0.0);  // on a frontier cell: reached, yet still a frontier
  EXPECT_FALSE(e.blacklist().empty());
  OccupancyParams p;
  p.limit_min = {-5, -5};
  p.limit_max = {5, 5};
  FrontierExplorer empty(test_params());
  empty.plan(OccupancyGrid(p), {0, 0}, 0.0);
  EXPECT_FALSE(empty.complete());
  EXPECT_FALSE(empty.goal());
}

// A frontier is left but none is reachable (a wall across the room cuts the robot off from the
// opening, as a doorway the noisy map shows too narrow does): no goal, and not complete; only
// the strategy decides, after looking round, that nothing reachable is left.
TEST(FrontierExplorer, AFrontierLeftThatCannotBeReachedIsNotCompletion) {
  OccupancyGrid map = room_with_opening();
  for (double y = 0.25; y < 5.0; y += 0.5) wall_at(map, {5.25, y});
  FrontierExplorer e(test_params());
  e.plan(map, {2.0, 2.5}, 0.0);
  EXPECT_FALSE(e.goal());
  EXPECT_EQ(e.frontier_count(), 1u);
  EXPECT_FALSE(e.complete());
  // From the east half the same frontier is the goal.
  e.plan(map, {7.6, 2.6}, 1.0);
  EXPECT_TRUE(e.goal());
}

// Looking round, the strategy plans every step; an attempt that found no reachable frontier is
// not searched again until the map's classes, the bumps, the blacklist or the start's cell
// change, and then (after a flood, when the last plan had no goal) it finds what a new explorer
// finds.
TEST(FrontierExplorer, AnUnreachableOutcomeIsKeptOnlyWhileItsInputsAreTheSame) {
  OccupancyGrid map = room_with_opening();
  for (double y = 0.25; y < 5.0; y += 0.5) wall_at(map, {5.25, y});
  const Vec2 west{2.0, 2.5}, west_same_cell{2.2, 2.7}, east{7.6, 2.6};
  FrontierExplorer e(test_params());
  e.plan(map, west, 0.0);
  ASSERT_FALSE(e.goal());
  EXPECT_EQ(e.searches(), 1u);
  e.plan(map, west_same_cell, 1.0);  // the same cell, the same map
  EXPECT_FALSE(e.goal());
  EXPECT_FALSE(e.complete());
  EXPECT_EQ(e.frontier_count(), 1u);
  EXPECT_EQ(e.frontier_cells().size(), 6u);
  EXPECT_EQ(e.searches(), 1u);
  e.plan(map, east, 2.0);  // another cell: the flood reaches the frontier, so a search runs
  EXPECT_TRUE(e.goal());
  EXPECT_EQ(e.floods(), 1u);
  EXPECT_EQ(e.searches(), 2u);
  e.plan(map, west, 3.0);
  EXPECT_FALSE(e.goal());
  EXPECT_EQ(e.searches(), 3u);
  EXPECT_EQ(e.floods(), 1u);  // the plan before had a goal: searched at once
  // A bump anywhere is a new input: planned again, and after a plan without a goal a flood
  // finds nothing reachable first, so no search.
  e.add_obstacle({1.25, 4.25});
  e.plan(map, west, 4.0);
  EXPECT_FALSE(e.goal());
  EXPECT_FALSE(e.complete());
  EXPECT_EQ(e.frontier_count(), 1u);
  EXPECT_EQ(e.floods(), 2u);
  EXPECT_EQ(e.searches(), 3u);
  // The wall seen open: the map's classes changed, and the west now reaches the frontier.
  for (int pass = 0; pass < 20; ++pass) {
    for (double y = 0.25; y < 5.0; y += 0.5) map.insert_miss({4.75, y}, {5.75, y});
  }
  FrontierExplorer fresh(test_params());
  fresh.add_obstacle({1.25, 4.25});
  fresh.plan(map, west, 5.0);
  ASSERT_TRUE(fresh.goal());
  e.plan(map, west, 5.0);
  EXPECT_EQ(e.goal(), fresh.goal());
  EXPECT_EQ(e.path(), fresh.path());
  EXPECT_EQ(e.floods(), 3u);  // this flood reaches the frontier, so the search runs
  EXPECT_EQ(e.searches(), 4u);
}

TEST(FrontierExplorer, FrontierCellsNearAGoalGivenUpAreLeftOut) {
  // Scattered free cells (nearly every one a frontier cell) and goals given up at random points:
  // the frontier cells kept are those whose centre is farther than inflation + cell from every
  // such goal, checked against all of them, cell by cell.
  Rng rng(29, Stream::strategy);
  for (int trial = 0; trial < 12; ++trial) {
    OccupancyParams p;
    p.cell = trial % 3 == 0 ? 0.5 : (trial % 3 == 1 ? 0.25 : 0.1);
    p.limit_min = {-20, -20};
    p.limit_max = {20, 20};
    OccupancyGrid map(p);
    const double side = 40 * p.cell;  // a square of about 40 × 40 cells
    for (int k = 0; k < 900; ++k) {
      const Vec2 c{rng.uniform(0.0, side), rng.uniform(0.0, side)};
      map.insert_miss(c, c);
    }
    FrontierParams f = test_params();
    f.min_frontier_size = 0.0;
    FrontierExplorer e(f);
    e.plan(map, {0.5 * side, 0.5 * side}, 0.0);  // before: the layers' map, then more goals
    for (int g = 0; g < 15; ++g) {
      e.give_up({rng.uniform(-p.cell, side + p.cell), rng.uniform(-p.cell, side + p.cell)});
      if (g == 7) e.plan(map, {0.5 * side, 0.5 * side}, 1.0);  // some marked, some added after
    }
    e.plan(map, {0.5 * side, 0.5 * side}, 2.0);
    const CellMap m = cell_map_of(map);
    const std::vector<std::uint8_t> mask = frontier_mask(m);
    const double r = f.inflation + p.cell;
    std::vector<Vec2> expected;
    std::size_t left_out = 0;
    for (std::size_t k = 0; k < mask.size(); ++k) {
      if (mask[k] == 0) continue;
      const Vec2 c = m.centre(k);
      const bool near = std::any_of(e.blacklist().begin(), e.blacklist().end(),
                                    [&](Vec2 b) { return dot(c - b, c - b) <= r * r; });
      if (near) {
        ++left_out;
      } else {
        expected.push_back(c);
      }
    }
    std::vector<Vec2> got = e.frontier_cells();
    const auto order = [](Vec2 a, Vec2 b) { return a.y < b.y || (a.y == b.y && a.x < b.x); };
    std::sort(got.begin(), got.end(), order);
    std::sort(expected.begin(), expected.end(), order);
    ASSERT_EQ(got, expected) << "trial " << trial;
    EXPECT_GT(left_out, 30u) << trial;
  }
}

TEST(FrontierExplorer, CostWeighsDistanceAgainstSize) {
  // Two openings: a narrow one in the east wall (3 free cells, x = 10.25, y ∈ [1.5, 3)) near
  // the robot, and the whole west side (no west wall: 10 cells) far from it.
  OccupancyParams p;
  p.limit_min = {-20, -20};
  p.limit_max = {20, 20};
  OccupancyGrid map(p);
  for (double y = 0.25; y < 5.0; y += 0.5) map.insert_miss({0.25, y}, {9.75, y});
  for (double x = -0.25; x < 10.5; x += 0.5) {
    wall_at(map, {x, -0.25});
    wall_at(map, {x, 5.25});
  }
  for (double y = 0.25; y < 5.0; y += 0.5) {
    if (y > 1.5 && y < 3.0) {
      map.insert_miss({10.25, y}, {10.25, y});
    } else {
      wall_at(map, {10.25, y});
    }
  }
  FrontierParams f;
  f.inflation = 0.2;           // nothing but the walls blocked
  const Vec2 robot{8.1, 2.1};  // cell centre (8.25, 2.25)
  // Approached within 0.2 + 0.5 = 0.7, i.e. from the next cell on an axis. East frontier: 3
  // cells (size 1.5), approached from (9.75, 2.25), 3 cells (1.5 units) away. West frontier: the
  // 10 cells of x = 0.25 border the unknown at x = −0.25 (size 5), approached from (0.75, 2.25),
  // 15 cells (7.5 units) away. Costs: east 3·1.5 − 1.5 = 3, west 3·7.5 − 5 = 17.5: east. With
  // gainScale 5: east 4.5 − 7.5 = −3, west 22.5 − 25 = −2.5: still east. With gainScale 6 and
  // potential 1: east 1.5 − 9 = −7.5, west 7.5 − 30 = −22.5: west.
  FrontierExplorer a(f);
  a.plan(map, robot, 0.0);
  ASSERT_TRUE(a.goal());
  EXPECT_EQ(*a.goal(), (Vec2{9.75, 2.25}));
  EXPECT_EQ(a.frontier_count(), 2u);
  f.gain_scale = 5.0;
  FrontierExplorer b(f);
  b.plan(map, robot, 0.0);
  ASSERT_TRUE(b.goal());
  EXPECT_EQ(*b.goal(), (Vec2{9.75, 2.25}));
  f.gain_scale = 6.0;
  f.potential_scale = 1.0;
  FrontierExplorer c(f);
  c.plan(map, robot, 0.0);
  ASSERT_TRUE(c.goal());
  EXPECT_EQ(*c.goal(), (Vec2{0.75, 2.25}));
  EXPECT_NEAR(c.goal_distance(), 7.5, 1e-12);
}

/// Walls of a 12 × 8 world: its outline, a wall at x = 6 with a doorway over y ∈ [3, 4.5) and a
/// wall at y = 4 from x = 0 to 3.
bool test_wall(Vec2 p) {
  if (p.x < 0.2 || p.y < 0.2 || p.x > 11.8 || p.y > 7.8) return true;
  if (std::abs(p.x - 6.0) < 0.15 && !(p.y >= 3.0 && p.y < 4.5)) return true;
  return std::abs(p.y - 4.0) < 0.15 && p.x < 3.0;
}

/// One scan of `beams` beams from `o` (range 4): a hit at the first wall point along each beam
/// (marched in steps of 0.02), else a miss to the end.
void scan(OccupancyGrid& map, Vec2 o, int beams, double phase) {
  for (int b = 0; b < beams; ++b) {
    const double a = phase + 2 * kPi * b / beams;
    const Vec2 dir{std::cos(a), std::sin(a)};
    double r = 0.0;
    while (r < 4.0 && !test_wall(o + r * dir)) r += 0.02;
    if (r < 4.0) {
      map.insert_hit(o, o + r * dir);
    } else {
      map.insert_miss(o, o + 4.0 * dir);
    }
  }
}

TEST(FrontierExplorer, PlansOnTheLiveMapEqualPlansRebuiltFromScratch) {
  // An explorer planning on one map that scans update (its layers kept up to date from the
  // changes) decides exactly as one planning on a copy of the map each time (another object:
  // its layers rebuilt from scratch): goal, path, distance, frontiers, blacklist, completion.
  // Plans with goals given up (in the 0.1-unit cells), their frontier cells left out.
  int blacklisted = 0;
  for (int trial = 0; trial < 2; ++trial) {
    OccupancyParams p;
    p.cell = trial == 0 ? 0.25 : 0.1;
    p.limit_min = {-2, -2};
    p.limit_max = {14, 10};
    OccupancyGrid live(p);
    FrontierParams f;
    f.inflation = 0.3;
    f.reached = 0.2;
    f.progress_timeout = 6.0;
    FrontierExplorer incremental(f), rebuilt(f);
    Rng rng(5 + static_cast<std::uint64_t>(trial), Stream::strategy);
    Vec2 robot{1.5, 1.5};
    int goals = 0;
    for (int step = 0; step < 150 && !incremental.complete(); ++step) {
      scan(live, robot, 36, 0.1 * step);
      if (rng.uniform(0.0, 1.0) < 0.05) {
        const Vec2 bump = robot + Vec2{rng.uniform(-1, 1), rng.uniform(-1, 1)};
        incremental.add_obstacle(bump);
        rebuilt.add_obstacle(bump);
      }
      const double t = static_cast<double>(step);
      incremental.plan(live, robot, t);
      const OccupancyGrid copy = live;
      rebuilt.plan(copy, robot, t);
      ASSERT_EQ(incremental.goal(), rebuilt.goal()) << trial << " step " << step;
      ASSERT_EQ(incremental.path(), rebuilt.path()) << step;
      ASSERT_EQ(incremental.goal_distance(), rebuilt.goal_distance()) << step;
      ASSERT_EQ(incremental.blacklist(), rebuilt.blacklist()) << step;
      ASSERT_EQ(incremental.complete(), rebuilt.complete()) << step;
      ASSERT_EQ(incremental.frontier_cells(), rebuilt.frontier_cells()) << step;
      ASSERT_EQ(incremental.frontier_count(), rebuilt.frontier_count()) << step;
      // The frontier cells kept are the map's (bumped cells occupied) but those whose centre is
      // within inflation + cell of a blacklisted goal, in groups of at least minFrontierSize.
      CellMap m = cell_map_of(live);
      for (Vec2 b : incremental.obstacles()) {
        if (const std::ptrdiff_t k = m.index_of(b); k >= 0) {
          m.cells[static_cast<std::size_t>(k)] = CellClass::occupied;
        }
      }
      const std::vector<std::uint8_t> mask = frontier_mask(m);
      const double r = f.inflation + p.cell;
      std::vector<std::size_t> listed;
      for (std::size_t k = 0; k < mask.size(); ++k) {
        const bool near =
            std::any_of(incremental.blacklist().begin(), incremental.blacklist().end(),
                        [&](Vec2 b) { return dot(m.centre(k) - b, m.centre(k) - b) <= r * r; });
        if (mask[k] != 0 && !near) listed.push_back(k);
      }
      std::vector<std::int32_t> scratch;
      const auto min_cells =
          static_cast<std::size_t>(std::ceil(f.min_frontier_size / p.cell - 1e-9));
      std::vector<Vec2> expected;
      for (const Frontier& g : cluster_cells(m, listed, min_cells, scratch)) {
        for (std::size_t k : g.cells) expected.push_back(m.centre(k));
      }
      ASSERT_EQ(incremental.frontier_cells(), expected) << trial << " step " << step;
      blacklisted += incremental.blacklist().empty() ? 0 : 1;
      // Move a few cells along the path, but stand still now and then (so goals time out).
      if (const auto& path = incremental.path(); !path.empty() && step % 10 < 7) {
        ++goals;
        robot = path[std::min<std::size_t>(path.size() - 1, 6)];
      }
    }
    EXPECT_GT(goals, 20);
  }
  EXPECT_GT(blacklisted, 20);
}

}  // namespace
}  // namespace scout
