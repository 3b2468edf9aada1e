#include "viewer/controls.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <set>

#include "core/random/rng.h"
#include "io/config.h"

namespace scout::viewer {
namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

bool same_pose(const Pose& a, const Pose& b) {
  return same_bits(a.position.x, b.position.x) && same_bits(a.position.y, b.position.y) &&
         same_bits(a.heading, b.heading);
}

class Controller : public ::testing::Test {
 protected:
  Controller() : config_(io::load_config(std::string(SCOUT_SOURCE_DIR) + "/configs/example.xml")) {
    spec_ = std::make_shared<const ScenarioSpec>(config_.scenario);
    env_ = build_environment(spec_->environment);
  }

  std::uint64_t seed(std::uint64_t test) const {
    return test_seed(spec_->base_seed, spec_->environment.name, spec_->strategy, test);
  }

  /// Drives a controller of test 0 to `steps` steps with frames of `pacing(k)` seconds at
  /// `speed`, checking after every frame that its state is a headless run's after as many
  /// steps. Returns the frames taken.
  int drive(Speed speed, const std::function<double(int)>& pacing, std::uint64_t steps,
            SimController::Clock clock = {}) {
    SimController c(spec_, env_, 0, std::move(clock));
    c.set_speed(speed);
    c.stop_at(steps);
    Simulation reference(spec_, env_, seed(0));
    int k = 0;
    while (!c.paused() && !c.sim().finished()) {
      c.frame(pacing(k++));
      const std::uint64_t n = c.sim().metrics().steps;
      EXPECT_LE(n, steps);
      while (reference.metrics().steps < n) reference.step();
      EXPECT_TRUE(same_pose(c.sim().pose(), reference.pose())) << "frame " << k << " step " << n;
      EXPECT_TRUE(same_pose(c.sim().behaviour().belief(), reference.behaviour().belief()));
      EXPECT_EQ(c.true_path().size(), n + 1);
      if (k > 1000000) break;
    }
    EXPECT_EQ(c.sim().metrics().steps, steps);
    final_ = c.sim().pose();
    final_completeness_ = c.sim().metrics().completeness;
    return k;
  }

  io::Config config_;
  std::shared_ptr<const ScenarioSpec> spec_;
  std::shared_ptr<const Environment> env_;
  Pose final_;
  double final_completeness_ = 0;
};

TEST_F(Controller, SameTrajectoryAtAnyFramePacingAndSpeedAsHeadless) {
  const std::uint64_t steps = static_cast<std::uint64_t>(10 * spec_->step_rate);
  Simulation headless(spec_, env_, seed(0));
  while (headless.metrics().steps < steps) headless.step();

  // 60 Hz frames at 1×: one step per frame at the default 60 Hz step rate.
  const int frames = drive(
      Speed::x1, [](int) { return 1.0 / 60; }, steps);
  EXPECT_NEAR(frames, static_cast<double>(steps), 2);
  EXPECT_TRUE(same_pose(final_, headless.pose()));
  EXPECT_EQ(final_completeness_, headless.metrics().completeness);

  // Irregular frames of 4–34 ms at 5×.
  drive(
      Speed::x5, [](int k) { return 0.004 + 0.03 * ((k * 37) % 11) / 11.0; }, steps);
  EXPECT_TRUE(same_pose(final_, headless.pose()));

  // 144 Hz at 10×, with a half-second hitch every 50 frames (capped catch-up).
  drive(
      Speed::x10, [](int k) { return k % 50 == 49 ? 0.5 : 1.0 / 144; }, steps);
  EXPECT_TRUE(same_pose(final_, headless.pose()));

  // 2× at 30 Hz.
  drive(
      Speed::x2, [](int) { return 1.0 / 30; }, steps);
  EXPECT_TRUE(same_pose(final_, headless.pose()));

  // As fast as possible, with a fake clock that advances 1 ms per reading.
  double t = 0;
  drive(
      Speed::max, [](int) { return 1.0 / 60; }, steps, [&t] { return t += 0.001; });
  EXPECT_TRUE(same_pose(final_, headless.pose()));
}

TEST_F(Controller, StepsPerFrameFollowTheSpeed) {
  SimController c(spec_, env_, 0);
  const double dt = 1.0 / spec_->step_rate;
  c.set_speed(Speed::x1);
  EXPECT_EQ(c.frame(10 * dt), 10);
  c.set_speed(Speed::x5);
  EXPECT_EQ(c.frame(2 * dt), 10);
  c.set_speed(Speed::x10);
  EXPECT_EQ(c.frame(3 * dt), 30);
  // A 10 s hitch at 2× runs at most kMaxCatchUp × 2 seconds of steps.
  c.set_speed(Speed::x2);
  EXPECT_EQ(c.frame(10.0), std::llround(SimController::kMaxCatchUp * 2 / dt));
  // Max with a clock that jumps past the budget at once runs one batch of 32.
  double t = 0;
  SimController m(spec_, env_, 0, [&t] { return t += 1.0; });
  m.set_speed(Speed::max);
  EXPECT_EQ(m.frame(0.0), 32);
}

TEST_F(Controller, PauseSingleStepRestartAndNextTest) {
  SimController c(spec_, env_, 0);
  Simulation reference(spec_, env_, seed(0));
  c.frame(5.0 / 60);
  for (int i = 0; i < 5; ++i) reference.step();
  c.toggle_pause();
  EXPECT_EQ(c.frame(1.0), 0);
  c.single_step();
  c.single_step();
  reference.step();
  reference.step();
  EXPECT_EQ(c.sim().metrics().steps, 7u);
  EXPECT_TRUE(same_pose(c.sim().pose(), reference.pose()));
  c.toggle_pause();
  c.single_step();  // ignored while running
  EXPECT_EQ(c.sim().metrics().steps, 7u);
  c.frame(3.0 / 60);
  reference.step();
  reference.step();
  reference.step();
  EXPECT_TRUE(same_pose(c.sim().pose(), reference.pose()));

  c.restart();
  EXPECT_EQ(c.sim().metrics().steps, 0u);
  EXPECT_EQ(c.true_path().size(), 1u);
  EXPECT_EQ(c.sim().seed(), seed(0));
  c.frame(10.0 / 60);
  EXPECT_TRUE(same_pose(c.sim().pose(), reference.pose()));

  c.next_test();
  EXPECT_EQ(c.test_index(), 1u);
  EXPECT_EQ(c.sim().seed(), seed(1));
  EXPECT_NE(seed(1), seed(0));
  EXPECT_EQ(c.sim().metrics().steps, 0u);
}

TEST_F(Controller, StopAtPausesOnTheExactStep) {
  SimController c(spec_, env_, 0);
  c.set_speed(Speed::x10);
  c.stop_at(25);
  c.frame(1.0);
  EXPECT_EQ(c.sim().metrics().steps, 25u);
  EXPECT_TRUE(c.paused());
  EXPECT_EQ(c.frame(1.0), 0);
}

TEST(RateMeter, ReportsOverHalfSecondWindows) {
  RateMeter m;
  // Frames of 1/64 s sum exactly: the 32nd completes the half second.
  EXPECT_EQ(m.text(), "real time and fps not measured yet");
  for (int i = 0; i < 31; ++i) m.add(1.0 / 64, 5.0 / 64);
  EXPECT_EQ(m.real_time_factor(), 0.0);  // not yet half a second
  EXPECT_FALSE(m.measured());
  EXPECT_EQ(m.text(), "real time and fps not measured yet");
  m.add(1.0 / 64, 5.0 / 64);
  EXPECT_TRUE(m.measured());
  EXPECT_NEAR(m.real_time_factor(), 5.0, 1e-9);
  EXPECT_NEAR(m.frame_rate(), 64.0, 1e-9);
  EXPECT_EQ(m.text(), "5.0× real time  64 fps");
  m.add(0.25, 0.0);
  m.add(0.25, 0.0);
  EXPECT_NEAR(m.real_time_factor(), 0.0, 1e-12);
  EXPECT_NEAR(m.frame_rate(), 4.0, 1e-9);
  EXPECT_EQ(m.text(), "0.0× real time  4 fps");  // measured: a stalled simulation shows 0
}

TEST(Speed, MultipliersLabelsAndNames) {
  EXPECT_EQ(multiplier(Speed::x1), 1.0);
  EXPECT_EQ(multiplier(Speed::x2), 2.0);
  EXPECT_EQ(multiplier(Speed::x5), 5.0);
  EXPECT_EQ(multiplier(Speed::x10), 10.0);
  EXPECT_EQ(parse_speed("10"), Speed::x10);
  EXPECT_EQ(parse_speed("max"), Speed::max);
  EXPECT_FALSE(parse_speed("3"));
  EXPECT_EQ(label(Speed::x5), "5×");
}

TEST(KeyMap, EveryShortcutLabelIsTheKeyBoundToItsAction) {
  const std::vector<std::pair<int, std::string_view>> named = {
      {kKeySpace, "Space"}, {kKeyF5, "F5"},       {kKeyF12, "F12"}, {kKeyEscape, "Esc"},
      {kKeyLeft, "Left"},   {kKeyRight, "Right"}, {kKeyUp, "Up"},   {kKeyDown, "Down"}};
  auto key_of = [&](std::string_view label) {
    for (const auto& [k, l] : named) {
      if (l == label) return k;
    }
    return label.size() == 1 ? static_cast<int>(label[0]) : -1;
  };
  const Action actions[] = {Action::toggle_pause, Action::single_step, Action::restart,
                            Action::next_test,    Action::screenshot,  Action::export_map,
                            Action::zoom_in,      Action::zoom_out,    Action::pan_left,
                            Action::pan_right,    Action::pan_up,      Action::pan_down,
                            Action::reset_view,   Action::quit};
  std::set<int> used;
  for (Action a : actions) {
    const int key = key_of(shortcut_label(a));
    const auto b = binding_for_key(key);
    ASSERT_TRUE(b) << shortcut_label(a);
    EXPECT_EQ(b->action, a);
    EXPECT_TRUE(used.insert(key).second);
  }
  for (Speed s : {Speed::x1, Speed::x2, Speed::x5, Speed::x10, Speed::max}) {
    const auto b = binding_for_key(key_of(shortcut_label(Action::set_speed, s)));
    ASSERT_TRUE(b);
    EXPECT_EQ(b->action, Action::set_speed);
    EXPECT_EQ(b->speed, s);
  }
  EXPECT_FALSE(binding_for_key('7'));  // no overlay or control uses 7 (every letter is taken)
  EXPECT_FALSE(binding_for_key(kKeyEnter));
}

}  // namespace
}  // namespace scout::viewer
