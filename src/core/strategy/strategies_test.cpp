// Decision rules of the four thesis strategies on hand-built maps (thesis chapter 4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "core/behaviour/behaviour.h"
#include "core/draw/recording_draw.h"
#include "core/strategy/quadrants.h"
#include "core/strategy/random_avoidance.h"
#include "core/strategy/wall_following.h"

namespace scout {
namespace {

TEST(Registry, TheSeedsStrategiesByNameAndNumber) {
  const char* names[] = {"wall-following", "random-avoidance", "direct-quadrants",
                         "implied-quadrants"};
  for (int n = 1; n <= 4; ++n) {
    const StrategyInfo* by_number = find_strategy(std::to_string(n));
    ASSERT_NE(by_number, nullptr);
    EXPECT_EQ(by_number->name, names[n - 1]);
    EXPECT_EQ(find_strategy(names[n - 1]), by_number);
    EXPECT_FALSE(by_number->check(default_params(*by_number)));  // defaults are consistent
  }
  EXPECT_EQ(find_strategy("5"), nullptr);
}

/// A behaviour whose belief sits still at `pose` with zero variance and whose grid holds exactly
/// `points` (σ = 0: each raises only the cell containing it, to p = 1).
std::unique_ptr<Behaviour> map_with(const RobotParams& robot, const Pose& pose,
                                    const std::vector<Vec2>& points, double cell = 0.5) {
  auto b = std::make_unique<Behaviour>(robot, pose, GridParams{cell, cell, 1.0});
  std::uint64_t step = 1;
  for (Vec2 p : points) {
    const Vec2 d = p - pose.position;
    const double absolute = std::atan2(d.y, d.x);
    LidarReading lidar;
    lidar.angle = wrap_two_pi(absolute);
    lidar.range = length(d);
    b->update(step++, Command::none(), Motion{}, lidar, wrap_two_pi(absolute - pose.heading), pose);
  }
  return b;
}

TEST(WallSensor, DistanceIsTheNearestNonZeroCellCentreOnTheDdaRay) {
  RobotParams robot;  // 2 × 1.5
  const Pose pose{{10, 10}, 0};
  // Front-right corner (11, 9.25); the ray heads at −45°: through (11.5, 8.75), (12, 8.25)…
  const auto b = map_with(robot, pose, {{12.1, 8.1}, {13.2, 7.1}, {20, 20}});
  WallSensor s;
  std::vector<CellVisit> scratch;
  sense_wall(b->grid(), pose, robot.width, robot.height, 10.0, scratch, s);
  ASSERT_TRUE(s.distance);
  // Cell (24, 16) holds (12.1, 8.1): centre (12.25, 8.25). Brute force over the walked cells
  // (checked against a brute-force walk in cell_walk_test) gives the same.
  EXPECT_DOUBLE_EQ(*s.distance, length(Vec2{12.25, 8.25} - pose.position));
  double brute = 1e300;
  for (const CellVisit& v : scratch) {
    if (b->grid().value(v.cell.i, v.cell.j) > 0) {
      brute = std::min(
          brute, length(Vec2{(v.cell.i + 0.5) * 0.5, (v.cell.j + 0.5) * 0.5} - pose.position));
    }
  }
  EXPECT_DOUBLE_EQ(*s.distance, brute);
  // The tracker: the walked cells up to that one, ending in it.
  ASSERT_FALSE(s.tracker.empty());
  EXPECT_EQ(s.tracker.back(), (CellIndex{24, 16}));
  EXPECT_EQ(s.tracker.front(), (CellIndex{22, 18}));  // the corner's cell
  // (20, 20) is off the ray and does not count; with nothing on the ray there is no distance.
  const auto far = map_with(robot, pose, {{20, 20}});
  sense_wall(far->grid(), pose, robot.width, robot.height, 10.0, scratch, s);
  EXPECT_FALSE(s.distance);
  EXPECT_EQ(s.tracker.size(), scratch.size());
}

/// The first command wall following gives with the map holding one wall point on its ray at
/// distance `along` from the front-right corner (pose (10, 10) heading 0).
Command wall_following_first(double along, bool in_band_first = false) {
  RobotParams robot;
  const Pose pose{{10, 10}, 0};
  const Vec2 corner{11, 9.25};
  const Vec2 dir = direction(-kPi / 4);
  const auto b = map_with(robot, pose, {corner + along * dir});
  const StrategyInfo* info = find_strategy("wall-following");
  auto s = info->make(default_params(*info));
  Rng rng(1, Stream::strategy);
  StrategyView view{robot, 1.0 / 60, 0, false, *b};
  if (in_band_first) {  // first see a wall in the band so that a far one is "lost", not absent
    const auto band = map_with(robot, pose, {corner + 2.0 * dir});
    StrategyView v{robot, 1.0 / 60, 0, false, *band};
    EXPECT_EQ(s->decide(v, rng).kind, CommandKind::forward);
  }
  return s->decide(view, rng);
}

TEST(WallFollowing, TheDistanceBandTurnsAwayGoesOnOrTurnsTowards) {
  // d is measured from the centre: the corner is 1.25 from it, so 0.3 along the ray is
  // d ≈ 1.6 < 2 (one width): away, i.e. left with the wall on the right.
  EXPECT_EQ(wall_following_first(0.3).kind, CommandKind::left);
  EXPECT_EQ(wall_following_first(2.0).kind, CommandKind::forward);  // d ≈ 3.1: in [2, 4]
  // d ≈ 5.2 > 4: towards the wall (right), once a wall has been followed ...
  EXPECT_EQ(wall_following_first(4.0, true).kind, CommandKind::right);
  // ... while a robot that has never seen a wall drives straight to find one.
  EXPECT_EQ(wall_following_first(4.0).kind, CommandKind::forward);
}

TEST(WallFollowing, TurnsAlternateWithForwardMovesAndNeverUndoTheLastMove) {
  RobotParams robot;
  const Pose pose{{10, 10}, 0};
  // 0.5 along the ray: cell (22, 17), whose centre is 1.77 from the robot's (too close), and
  // below the footprint's side, so the look-ahead query is clear.
  const auto b = map_with(robot, pose, {Vec2{11, 9.25} + 0.5 * direction(-kPi / 4)});
  ASSERT_EQ(b->collision(Command::forward(0.5)), 0.0);
  const StrategyInfo* info = find_strategy("wall-following");
  auto s = info->make(default_params(*info));
  Rng rng(1, Stream::strategy);
  StrategyView view{robot, 1.0 / 60, 0, false, *b};
  // Too close and staying so (the belief does not move here): left, forward, left, forward …
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(s->decide(view, rng).kind, k % 2 == 0 ? CommandKind::left : CommandKind::forward);
  }
  // Eq. 4.4: after a left turn, a wall now too far (turn right) gives forward, not right.
  auto s2 = info->make(default_params(*info));
  const auto band = map_with(robot, pose, {Vec2{11, 9.25} + 2.0 * direction(-kPi / 4)});
  const auto far = map_with(robot, pose, {Vec2{11, 9.25} + 4.0 * direction(-kPi / 4)});
  StrategyView vb{robot, 1.0 / 60, 0, false, *band};
  StrategyView vc{robot, 1.0 / 60, 0, false, *b};
  StrategyView vf{robot, 1.0 / 60, 0, false, *far};
  EXPECT_EQ(s2->decide(vb, rng).kind, CommandKind::forward);
  EXPECT_EQ(s2->decide(vc, rng).kind, CommandKind::left);
  EXPECT_EQ(s2->decide(vf, rng).kind, CommandKind::forward);  // not right: that undoes left
  EXPECT_EQ(s2->decide(vf, rng).kind, CommandKind::right);    // now it may
}

TEST(WallFollowing, ForwardIsSkippedWhenTheQuerySaysBlocked) {
  RobotParams robot;
  const Pose pose{{10, 10}, 0};
  // A wall in the band on the ray, and a point straight ahead 1.2 from the centre: the
  // footprint's front edge is at x = 11, so a 0.5 look-ahead newly covers the cell at x ≥ 11.
  const Vec2 corner{11, 9.25};
  const auto b = map_with(robot, pose, {corner + 2.0 * direction(-kPi / 4), {11.2, 10.1}});
  ASSERT_GT(b->collision(Command::forward(0.5)), 0.0);
  const StrategyInfo* info = find_strategy("wall-following");
  auto s = info->make(default_params(*info));
  Rng rng(1, Stream::strategy);
  StrategyView view{robot, 1.0 / 60, 0, false, *b};
  EXPECT_EQ(s->decide(view, rng).kind, CommandKind::left);
}

TEST(Quadrants, IndexOfEq45AtBoundariesAndAfterTheGridGrows) {
  GridModel grid(GridParams{2, 2, 1});
  grid.map_point({0.5, 0.5}, 0, 0);
  grid.map_point({19.5, 5.5}, 0, 0);  // extent: columns 0…9 (Gw = 10), rows 0…2 (Gh = 3)
  ASSERT_EQ(grid.columns(), 10);
  ASSERT_EQ(grid.rows(), 3);
  QuadrantCounts q(3, 3);
  // qx = ⌊i·3/10⌋: cells 0–3 → 0, 4–6 → 1, 7–9 → 2 (cell i spans [2i, 2i + 2)).
  const auto qx = [&](double x) { return *q.index_of(grid, {x, 0.1}) % 3; };
  EXPECT_EQ(qx(0.0), 0);
  EXPECT_EQ(qx(7.999), 0);
  EXPECT_EQ(qx(8.0), 1);
  EXPECT_EQ(qx(13.999), 1);
  EXPECT_EQ(qx(14.0), 2);
  EXPECT_EQ(qx(19.999), 2);
  EXPECT_EQ(qx(-5.0), 0);  // outside: clamped to the edge quadrants
  EXPECT_EQ(qx(50.0), 2);
  // qy = ⌊j·3/3⌋ = j.
  EXPECT_EQ(*q.index_of(grid, {0.1, 2.0}) / 3, 1);
  EXPECT_EQ(*q.index_of(grid, {0.1, 4.0}) / 3, 2);
  // Centres, eq. 4.7: x = (0 + (m + 0.5)·10/3)·2.
  EXPECT_DOUBLE_EQ(q.centre(grid, 1).x, 1.5 * 10.0 / 3.0 * 2.0);
  EXPECT_DOUBLE_EQ(q.centre(grid, 3).y, 1.5 * 3.0 / 3.0 * 2.0);
  // The grid grows to columns 0…14 (Gw = 15): x = 8 is now cell 4 → ⌊12/15⌋ = 0.
  grid.map_point({29.5, 0.5}, 0, 0);
  ASSERT_EQ(grid.columns(), 15);
  EXPECT_EQ(qx(8.0), 0);
  EXPECT_EQ(qx(10.0), 1);  // cell 5: ⌊15/15⌋ = 1
  // An empty grid has no quadrants yet.
  EXPECT_FALSE(q.index_of(GridModel(GridParams{}), {1, 1}));
}

TEST(Quadrants, NeighboursAreFewerAtTheBoundary) {
  QuadrantCounts q(3, 3);
  std::vector<int> n;
  q.neighbours(4, true, n);
  EXPECT_EQ(n, (std::vector<int>{0, 1, 2, 3, 5, 6, 7, 8}));
  q.neighbours(4, false, n);
  EXPECT_EQ(n, (std::vector<int>{1, 3, 5, 7}));
  q.neighbours(0, true, n);
  EXPECT_EQ(n, (std::vector<int>{1, 3, 4}));
  q.neighbours(8, false, n);
  EXPECT_EQ(n, (std::vector<int>{5, 7}));
}

/// A 3 × 3 structure over [0, 30]²: quadrants 10 units wide, centres at 5, 15, 25.
struct ThreeByThree {
  GridModel grid{GridParams{2, 2, 1}};
  QuadrantCounts q{3, 3};
  ThreeByThree() {
    grid.map_point({0.5, 0.5}, 0, 0);
    grid.map_point({29.5, 29.5}, 0, 0);
  }
  int choose(const Pose& belief, bool diagonal, SecondOrdering ordering) {
    std::vector<int> n;
    q.neighbours(*q.index_of(grid, belief.position), diagonal, n);
    return choose_quadrant(q, grid, belief, n, ordering);
  }
};

TEST(Quadrants, SecondOrderingsPickLeastTurningOrNearest) {
  ThreeByThree t;
  ASSERT_EQ(t.grid.columns(), 15);
  const Pose belief{{15, 19}, 0};  // centre quadrant, facing east, near its north edge
  // East (25, 15): 21.8° off, 10.8 away. North (15, 25): 90° off, 6 away.
  EXPECT_EQ(t.choose(belief, true, SecondOrdering::angular_offset), 5);
  EXPECT_EQ(t.choose(belief, true, SecondOrdering::distance), 7);
  // Fewest turns first: with east visited, north-east (31° off) is the least turning.
  t.q.count(5);
  EXPECT_EQ(t.choose(belief, true, SecondOrdering::angular_offset), 8);
  EXPECT_EQ(t.choose(belief, true, SecondOrdering::distance), 7);
}

TEST(Quadrants, ExactTiesFallToTheOtherOrderingThenTheLowestIndex) {
  ThreeByThree t;
  const Pose centre{{15, 15}, 0};
  // N, S, E, W are all 10 away: the distance ordering ties and the angle picks east.
  EXPECT_EQ(t.choose(centre, false, SecondOrdering::distance), 5);
  // East visited: north and south tie in distance and in |offset| (90°): the lower index, south.
  t.q.count(5);
  EXPECT_EQ(t.choose(centre, false, SecondOrdering::distance), 1);
  EXPECT_EQ(t.choose(centre, false, SecondOrdering::angular_offset), 1);
}

TEST(Quadrants, TheStrategySteersTowardsTheChosenQuadrant) {
  RobotParams robot;
  const Pose pose{{15, 19}, 0};
  const auto b = map_with(robot, pose, {{0.5, 0.5}, {29.5, 29.5}}, 2.0);
  for (const char* name : {"direct-quadrants", "implied-quadrants"}) {
    const StrategyInfo* info = find_strategy(name);
    StrategyParams p = default_params(*info);
    p["columns"] = 3;
    p["rows"] = 3;
    auto s = info->make(p);
    Rng rng(1, Stream::strategy);
    StrategyView view{robot, 1.0 / 60, 0, false, *b};
    const Command c = s->decide(view, rng);
    // What the strategy shows of its decision: the chosen quadrant in its status line, the seek
    // vector, the counts and the neighbours considered in its layers.
    const std::string status = s->status();
    const auto at = status.find("heading for quadrant (");
    ASSERT_NE(at, std::string::npos) << status;
    int qx = -1, qy = -1;
    ASSERT_EQ(std::sscanf(status.c_str() + at, "heading for quadrant (%d, %d)", &qx, &qy), 2);
    const int chosen = qx + 3 * qy;
    LayerSet all;
    all.set(0, true);
    all.set(1, true);
    RecordingDraw map, top;
    s->draw(map, *b, all, DrawStage::map);
    s->draw(top, *b, all, DrawStage::top);
    if (std::string(name) == "direct-quadrants") {
      // East is 21.8° to the right, beyond the 15° tolerance: turn right on the spot.
      EXPECT_EQ(chosen, 5);
      EXPECT_EQ(c.kind, CommandKind::right);
    } else {
      EXPECT_EQ(chosen, 7);  // north, 90° to the left
      EXPECT_EQ(c.kind, CommandKind::left);
    }
    // The seek vector runs from the belief to the chosen quadrant's centre (eq. 4.7).
    const double cx[] = {5, 15, 25};
    const auto seek = top.of(kSeekColour);
    ASSERT_EQ(seek.size(), 2u);  // the line and its tip
    ASSERT_EQ(seek[0].points.size(), 2u);
    EXPECT_DOUBLE_EQ(seek[0].points[0].x, 15);
    EXPECT_DOUBLE_EQ(seek[0].points[0].y, 19);
    EXPECT_NEAR(seek[0].points[1].x, cx[chosen % 3], 1e-12);
    EXPECT_NEAR(seek[0].points[1].y, cx[chosen / 3], 1e-12);
    const auto counts = top.of(kQuadrantCountColour);
    ASSERT_EQ(counts.size(), 9u);
    EXPECT_EQ(counts[4].text, "1");  // eq. 4.6: the step was counted where the robot is
    EXPECT_EQ(map.of(kQuadrantNeighbourColour).size(), 8u);
    // Implied quadrants alternates a steering turn with a forward move (the belief has not
    // turned here, so the turn flag is still up); direct quadrants keeps turning.
    const bool implied = std::string(name) == "implied-quadrants";
    EXPECT_EQ(s->decide(view, rng).kind, implied ? CommandKind::forward : c.kind);
    EXPECT_EQ(s->decide(view, rng).kind, c.kind);
  }
}

/// Random avoidance on an empty map (never blocked), driven by hand-fed bumps.
struct AvoidanceDriver {
  RobotParams robot;
  Behaviour behaviour{robot, Pose{{10, 10}, 0}, GridParams{}};
  const StrategyInfo* info = find_strategy("random-avoidance");
  std::unique_ptr<Strategy> s = info->make(params());
  Rng rng;
  explicit AvoidanceDriver(std::uint64_t seed) : rng(seed, Stream::strategy) {}
  /// The belief never moves here, so the turns would add up to a spin: no spin detection.
  StrategyParams params() const {
    StrategyParams p = default_params(*info);
    p["spinLimit"] = 1e6;
    return p;
  }
  Command next(bool bumped) {
    StrategyView view{robot, 1.0 / 60, 0, bumped, behaviour};
    return s->decide(view, rng);
  }
  /// Bumps a forward move and returns the direction of the turn that follows, finishing it.
  CommandKind bump_and_turn() {
    Command c = next(true);
    const CommandKind dir = c.kind;
    EXPECT_TRUE(dir == CommandKind::left || dir == CommandKind::right);
    while (c.kind == dir) c = next(false);
    EXPECT_EQ(c.kind, CommandKind::forward);
    return dir;
  }
  /// Drives forward `steps` unbumped steps.
  void drive(int steps) {
    for (int k = 0; k < steps; ++k) EXPECT_EQ(next(false).kind, CommandKind::forward);
  }
};

TEST(RandomAvoidance, TheRemainingRuleKeepsTheTurningDirectionForTwoRobotLengths) {
  int lefts = 0;
  const int trials = 400;
  for (int t = 0; t < trials; ++t) {
    AvoidanceDriver d(100 + t);
    d.drive(3);
    const CommandKind first = d.bump_and_turn();
    d.drive(90);  // 3 units of the 4 (two widths) the direction is kept for
    EXPECT_EQ(d.bump_and_turn(), first) << "trial " << t;
    d.drive(121);  // 4.03 more: the stretch has run out, so the next direction is new
    lefts += d.bump_and_turn() == CommandKind::left;
  }
  // A fair coin: 200 ± 5σ (σ = 10).
  EXPECT_GT(lefts, 150);
  EXPECT_LT(lefts, 250);
}

TEST(RandomAvoidance, AfterABackwardEscapeItDoesNotDriveForwards) {
  int backward_escapes = 0;
  for (int t = 0; t < 200; ++t) {
    AvoidanceDriver d(500 + t);
    d.drive(2);
    Command c = d.next(true);  // the forward move hit: a turn begins
    // Every move is undone until the escape rule tries backwards; each is a kind not yet tried.
    std::vector<CommandKind> tried;
    for (int k = 0; k < 8 && c.kind != CommandKind::backward; ++k) {
      tried.push_back(c.kind);
      c = d.next(true);
      if (c.kind != CommandKind::backward && tried.size() < 4) {
        for (std::size_t i = 1; i < tried.size(); ++i) EXPECT_NE(c.kind, tried[i]);
      }
    }
    if (c.kind != CommandKind::backward) continue;
    ++backward_escapes;
    EXPECT_NE(d.next(false).kind, CommandKind::forward) << "trial " << t;  // the backwards flag
  }
  EXPECT_GT(backward_escapes, 50);
}

}  // namespace
}  // namespace scout
