#include "core/robot/robot.h"

#include <gtest/gtest.h>

#include <cmath>

namespace scout {
namespace {

RobotParams params(double noise) {
  RobotParams p;
  p.width = 2.0;
  p.height = 1.0;
  p.noise = noise;
  p.turn_noise = noise;
  return p;
}

TEST(Robot, FootprintSpansWidthAlongHeading) {
  const auto c = footprint({{5, 5}, 0.0}, 2.0, 1.0);
  EXPECT_EQ(c[0], (Vec2{6, 4.5}));  // front-right
  EXPECT_EQ(c[1], (Vec2{6, 5.5}));
  EXPECT_EQ(c[2], (Vec2{4, 5.5}));
  EXPECT_EQ(c[3], (Vec2{4, 4.5}));
  const auto up = footprint({{5, 5}, kPi / 2}, 2.0, 1.0);  // heading +y: width along y
  EXPECT_NEAR(up[0].x, 5.5, 1e-15);
  EXPECT_NEAR(up[0].y, 6.0, 1e-15);
  EXPECT_NEAR(up[2].x, 4.5, 1e-15);
  EXPECT_NEAR(up[2].y, 4.0, 1e-15);
}

TEST(Robot, NoiselessMovesAreExact) {
  const Environment env(20, 20, {});
  Rng rng(1, Stream::motion);
  Pose pose{{5, 5}, 0.0};
  const Motion m = execute(env, params(0.0), pose, Command::forward(1.5), rng);
  EXPECT_EQ(m.actual, 1.5);
  EXPECT_FALSE(m.collided);
  EXPECT_EQ(pose.position, (Vec2{6.5, 5}));
  execute(env, params(0.0), pose, Command::left(kPi / 2), rng);
  EXPECT_NEAR(pose.heading, kPi / 2, 1e-15);
  execute(env, params(0.0), pose, Command::backward(1.0), rng);
  EXPECT_NEAR(pose.position.x, 6.5, 1e-15);
  EXPECT_NEAR(pose.position.y, 4.0, 1e-15);
  execute(env, params(0.0), pose, Command::right(kPi), rng);
  EXPECT_NEAR(pose.heading, 3 * kPi / 2, 1e-15);
}

TEST(Robot, MoveIntoAnObstacleIsUndoneExactly) {
  // A wall-like block whose left face is at x = 7; the robot's front is at x = 6.
  const Environment env(20, 20, {Polygon({{7, 0}, {8, 0}, {8, 20}, {7, 20}}, false)});
  Rng rng(3, Stream::motion);
  const Pose start{{5.0000000001, 5.3}, 0.0};
  Pose pose = start;
  const Motion m = execute(env, params(0.0), pose, Command::forward(1.5), rng);
  EXPECT_TRUE(m.collided);
  EXPECT_EQ(m.actual, 1.5);
  EXPECT_EQ(pose, start);  // bit-for-bit
  // Up to touching is allowed.
  Pose touch{{5, 5}, 0.0};
  EXPECT_FALSE(execute(env, params(0.0), touch, Command::forward(1.0), rng).collided);
  EXPECT_EQ(touch.position.x, 6.0);
}

TEST(Robot, ThinObstacleCrossingTheRobotIsACollision) {
  // A sliver 0.02 wide crossing the robot's path completely, no vertex ever inside the robot.
  const Environment env(20, 20, {Polygon({{7.0, 2}, {7.02, 2}, {7.02, 8}, {7.0, 8}}, false)});
  Rng rng(3, Stream::motion);
  Pose pose{{5.5, 5}, 0.0};  // front at 6.5
  EXPECT_FALSE(execute(env, params(0.0), pose, Command::forward(0.4), rng).collided);
  const Pose before = pose;
  EXPECT_TRUE(execute(env, params(0.0), pose, Command::forward(0.2), rng).collided);
  EXPECT_EQ(pose, before);
}

TEST(Robot, TurnThatWouldHitIsUndone) {
  // In a corridor 1.2 wide the 2×1 robot fits heading along it but cannot turn across it.
  const Environment env(20, 20,
                        {Polygon({{0, 0}, {20, 0}, {20, 4.4}, {0, 4.4}}, false),
                         Polygon({{0, 5.6}, {20, 5.6}, {20, 20}, {0, 20}}, false)});
  Rng rng(3, Stream::motion);
  const Pose start{{10, 5}, 0.0};
  Pose pose = start;
  EXPECT_FALSE(execute(env, params(0.0), pose, Command::left(degrees_to_radians(5)), rng).collided);
  Pose p2 = start;
  const Motion m = execute(env, params(0.0), p2, Command::left(degrees_to_radians(40)), rng);
  EXPECT_TRUE(m.collided);
  EXPECT_EQ(p2, start);
  EXPECT_NEAR(m.actual, degrees_to_radians(40), 1e-15);
}

TEST(Robot, NeverLeavesTheEnvironment) {
  const Environment env(10, 10, {});
  Rng rng(3, Stream::motion);
  Pose pose{{8.5, 5}, 0.0};  // front at 9.5
  EXPECT_TRUE(execute(env, params(0.0), pose, Command::forward(0.6), rng).collided);
  EXPECT_FALSE(execute(env, params(0.0), pose, Command::forward(0.5), rng).collided);
  EXPECT_EQ(pose.position.x, 9.0);
}

// (actual − r)/√(η·r) is standard normal for every r. With n = 40000 the sample mean has sd
// 0.005 and the variance sd √(2/n) ≈ 0.0071: the 5-sd bounds below fail by chance < 1e-6.
TEST(Robot, NoiseHasVarianceProportionalToRequest) {
  const Environment env(1e6, 1e6, {});
  const double eta = 0.05;
  const RobotParams p = params(eta);
  Rng rng(2011, Stream::motion);
  const int n = 40000;
  double sum = 0, sum2 = 0, tsum = 0, tsum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double r = 0.01 + 0.1 * (i % 10);  // several magnitudes
    Pose pose{{5e5, 5e5}, 0.0};
    const Motion m = execute(env, p, pose, Command::forward(r), rng);
    const double z = (m.actual - r) / std::sqrt(eta * r);
    sum += z;
    sum2 += z * z;
    EXPECT_NEAR(pose.position.x - 5e5, m.actual, 1e-9);
    // Turns: the noise is defined on degrees.
    const double a = 1.5 + (i % 7);
    const Motion t = execute(env, p, pose, Command::left(degrees_to_radians(a)), rng);
    const double zt = (radians_to_degrees(t.actual) - a) / std::sqrt(eta * a);
    tsum += zt;
    tsum2 += zt * zt;
  }
  EXPECT_NEAR(sum / n, 0.0, 5 * 0.005);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0, 5 * 0.0071);
  EXPECT_NEAR(tsum / n, 0.0, 5 * 0.005);
  EXPECT_NEAR(tsum2 / n - (tsum / n) * (tsum / n), 1.0, 5 * 0.0071);
}

TEST(Robot, NoneDrawsNothing) {
  const Environment env(10, 10, {});
  Rng a(9, Stream::motion), b(9, Stream::motion);
  Pose pose{{5, 5}, 0.0};
  const Motion m = execute(env, params(0.05), pose, Command::none(), a);
  EXPECT_EQ(m.actual, 0.0);
  EXPECT_EQ(a.next_u32(), b.next_u32());
}

}  // namespace
}  // namespace scout
