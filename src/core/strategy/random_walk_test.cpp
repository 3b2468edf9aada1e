#include "core/strategy/random_walk.h"

#include "core/behaviour/behaviour.h"

#include <gtest/gtest.h>

#include <memory>

namespace scout {
namespace {

TEST(Registry, FindsByNameAndRejectsUnknown) {
  ASSERT_NE(find_strategy("random-walk"), nullptr);
  EXPECT_EQ(find_strategy("random-walk")->name, "random-walk");
  EXPECT_EQ(find_strategy("no-such"), nullptr);
  EXPECT_EQ(find_strategy("0"), nullptr);  // random-walk has no numeric alias
  EXPECT_EQ(find_strategy(""), nullptr);
}

/// A random walk with default parameters, a robot moving 0.3 units or turning 6° per 0.1 s step.
class RandomWalk : public ::testing::Test {
 protected:
  RandomWalk() {
    robot.move_rate = 3;
    robot.turn_rate = degrees_to_radians(60);
  }
  const StrategyInfo* info = find_strategy("random-walk");
  std::unique_ptr<Strategy> walk = info->make(default_params(*info));
  RobotParams robot;
  Rng rng{8, Stream::strategy};
  Behaviour behaviour{robot, Pose{}, GridParams{}};
};

TEST_F(RandomWalk, DrivesForwardUntilABumpThenTurnsLeftWithinTheRange) {
  StrategyView view{robot, 0.1, 0, false, behaviour};
  for (int i = 0; i < 5; ++i) {
    const Command c = walk->decide(view, rng);
    EXPECT_EQ(c.kind, CommandKind::forward);
    EXPECT_DOUBLE_EQ(c.amount, 0.3);
  }
  for (int trial = 0; trial < 200; ++trial) {
    view.bumped = true;
    double turned = 0;
    Command c = walk->decide(view, rng);
    view.bumped = false;
    while (c.kind == CommandKind::left) {
      EXPECT_LE(c.amount, degrees_to_radians(6) + 1e-15);
      turned += c.amount;
      c = walk->decide(view, rng);
    }
    EXPECT_EQ(c.kind, CommandKind::forward);
    EXPECT_GE(turned, degrees_to_radians(90) - 1e-12);
    EXPECT_LE(turned, degrees_to_radians(270) + 1e-12);
  }
}

TEST_F(RandomWalk, ParameterCheckRejectsInvertedRange) {
  StrategyParams p = default_params(*info);
  EXPECT_FALSE(info->check(p));
  p["minTurn"] = 300;
  EXPECT_TRUE(info->check(p));
}

TEST_F(RandomWalk, BacksOffWhenATurnIsBlockedAndRetriesIt) {
  StrategyView view{robot, 0.1, 0, false, behaviour};
  EXPECT_EQ(walk->decide(view, rng).kind, CommandKind::forward);
  view.bumped = true;  // the forward move hit
  const Command t1 = walk->decide(view, rng);
  ASSERT_EQ(t1.kind, CommandKind::left);
  const Command back = walk->decide(view, rng);  // that turn was undone too
  EXPECT_EQ(back.kind, CommandKind::backward);
  EXPECT_DOUBLE_EQ(back.amount, 0.3);
  view.bumped = false;
  // The undone step is retried: the full escape turn is still made.
  double turned = 0;
  Command c = walk->decide(view, rng);
  while (c.kind == CommandKind::left) {
    turned += c.amount;
    c = walk->decide(view, rng);
  }
  EXPECT_EQ(c.kind, CommandKind::forward);
  EXPECT_GE(turned, degrees_to_radians(90) - 1e-12);
  EXPECT_LE(turned, degrees_to_radians(270) + 1e-12);
}

TEST_F(RandomWalk, CyclesThroughEscapeStepsWhileTheyAreUndone) {
  StrategyView view{robot, 0.1, 0, false, behaviour};
  EXPECT_EQ(walk->decide(view, rng).kind, CommandKind::forward);
  view.bumped = true;  // from here on every command is undone
  ASSERT_EQ(walk->decide(view, rng).kind, CommandKind::left);
  const CommandKind expected[] = {CommandKind::backward, CommandKind::forward, CommandKind::right,
                                  CommandKind::backward, CommandKind::forward};
  for (CommandKind k : expected) {
    const Command c = walk->decide(view, rng);
    EXPECT_EQ(c.kind, k);
    EXPECT_DOUBLE_EQ(c.amount, k == CommandKind::right ? degrees_to_radians(6) : 0.3);
  }
  view.bumped = false;  // the escape step worked: the left turn resumes
  EXPECT_EQ(walk->decide(view, rng).kind, CommandKind::left);
}

}  // namespace
}  // namespace scout
