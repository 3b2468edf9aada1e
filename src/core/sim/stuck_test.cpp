#include "core/sim/stuck.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "core/random/rng.h"

namespace scout {
namespace {

/// The first step at which `path` (positions after steps 1, 2, …) is declared stuck.
std::optional<std::uint64_t> first_stuck(Vec2 start, double distance, std::uint64_t window,
                                         const std::vector<Vec2>& path) {
  StuckDetector d(start, distance, window);
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (d.observe(k + 1, path[k])) return k + 1;
  }
  return std::nullopt;
}

TEST(StuckDetector, AStillRobotIsStuckAfterExactlyTheWindow) {
  const std::vector<Vec2> still(1000, Vec2{3, 4});
  EXPECT_EQ(first_stuck({3, 4}, 2.0, 600, still), 600u);
  EXPECT_EQ(first_stuck({3, 4}, 2.0, 1, still), 1u);
}

TEST(StuckDetector, SteadyMotionFasterThanDistancePerWindowIsNeverStuck) {
  // 0.01 units per step: the anchor moves every 200 steps (201 where 0.01·k rounds down), so
  // a window of 210 steps is never reached ...
  std::vector<Vec2> line;
  for (int k = 1; k <= 5000; ++k) line.push_back({0.01 * k, 0});
  EXPECT_EQ(first_stuck({0, 0}, 2.0, 210, line), std::nullopt);
  // ... and a window of 199 is reached at step 199, before the first anchor move.
  EXPECT_EQ(first_stuck({0, 0}, 2.0, 199, line), 199u);
}

TEST(StuckDetector, OscillationIsStuckUnlessItReachesTheDistanceFromTheAnchor) {
  // Back and forth along x with amplitude A: positions A·sin(2πk/120).
  const auto swing = [](double amplitude) {
    std::vector<Vec2> p;
    for (int k = 1; k <= 3000; ++k) p.push_back({amplitude * std::sin(2 * kPi * k / 120.0), 0});
    return p;
  };
  EXPECT_EQ(first_stuck({0, 0}, 2.0, 600, swing(2.5)), std::nullopt);  // reaches 2 from 0
  // ±1.5 spans 3 units but never gets 2 from its centre, where it started: immobilised.
  EXPECT_EQ(first_stuck({0, 0}, 2.0, 600, swing(1.5)), 600u);
  EXPECT_EQ(first_stuck({0, 0}, 2.0, 600, swing(0.9)), 600u);
}

TEST(StuckDetector, WhenDeclaredEveryRecentPositionIsWithinTheDistanceOfTheAnchor) {
  // A random walk with tiny steps, checked against the definition by brute force.
  Rng rng(11, Stream::strategy);
  std::vector<Vec2> path;
  Vec2 p{0, 0};
  for (int k = 0; k < 20000; ++k) {
    const double dx = rng.gaussian() * 0.02;  // two statements: a fixed draw order
    p = p + Vec2{dx, rng.gaussian() * 0.02};
    path.push_back(p);
  }
  const double distance = 1.0;
  const std::uint64_t window = 300;
  StuckDetector d({0, 0}, distance, window);
  int declared = 0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const std::uint64_t step = k + 1;
    const bool stuck = d.observe(step, path[k]);
    // Brute force: the anchor is the position at anchor_step (or the start), and every position
    // from then to now is strictly within `distance` of it.
    const std::uint64_t a = d.anchor_step();
    const Vec2 anchor = a == 0 ? Vec2{0, 0} : path[a - 1];
    ASSERT_EQ(anchor, d.anchor());
    for (std::uint64_t s = a + 1; s <= step; ++s) {
      ASSERT_LT(length(path[s - 1] - anchor), distance) << "step " << step;
    }
    ASSERT_EQ(stuck, step - a >= window);
    declared += stuck;
  }
  EXPECT_GT(declared, 0);  // the walk does linger somewhere: the check above was exercised
}

}  // namespace
}  // namespace scout
