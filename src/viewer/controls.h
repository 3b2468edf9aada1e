#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/sim/simulation.h"
#include "core/sim/step_clock.h"
#include "viewer/overlays.h"

namespace scout::viewer {

/// The speed multipliers of the viewer: simulated seconds per real second, or as fast as the
/// machine goes.
enum class Speed { x1, x2, x5, x10, max };

/// The multiplier (1, 2, 5, 10; 0 for max, which has none).
double multiplier(Speed s);
/// "1×", "2×", "5×", "10×", "max".
std::string_view label(Speed s);
/// The speed named "1", "2", "5", "10" or "max", or nullopt.
std::optional<Speed> parse_speed(std::string_view name);

/// A key, independent of the windowing library: printable keys are their upper-case ASCII code;
/// the others are the named values below.
enum Key : int {
  kKeySpace = ' ',
  kKeyEscape = 256,
  kKeyEnter,
  kKeyBackspace,
  kKeyLeft,
  kKeyRight,
  kKeyUp,
  kKeyDown,
  kKeyF5,
  kKeyF12,
};

/// What the user can ask for from the keyboard or the context menu.
enum class Action {
  toggle_pause,
  single_step,
  restart,
  next_test,
  set_speed,
  toggle_overlay,
  screenshot,
  export_map,
  zoom_in,
  zoom_out,
  pan_left,
  pan_right,
  pan_up,
  pan_down,
  reset_view,
  quit,
};

/// An action and its argument.
struct KeyBinding {
  Action action;
  Speed speed = Speed::x1;           ///< For set_speed.
  Overlay overlay = Overlay::robot;  ///< For toggle_overlay.
};

/// What a key does, or nullopt for an unbound key.
std::optional<KeyBinding> binding_for_key(int key);
/// The text shown beside a menu item for an action's key ("Space", "F5", "1", …).
std::string_view shortcut_label(Action action, Speed speed = Speed::x1);

/// Simulated and real time over the last half second or more, for the real-time factor and the
/// frame rate shown on screen.
class RateMeter {
 public:
  /// One frame took `real_seconds` and advanced `sim_seconds`.
  void add(double real_seconds, double sim_seconds);
  /// Whether a window has passed, so that the two rates below are measured.
  bool measured() const { return measured_; }
  /// Simulated seconds per real second over the last window (0 until one has passed).
  double real_time_factor() const { return rtf_; }
  /// Frames per real second over the last window.
  double frame_rate() const { return fps_; }
  /// "12.5× real time  30 fps", or "real time and fps not measured yet" before the first window
  /// (a run that reaches its end sooner, as a --screenshot one may, never shows a made-up 0).
  std::string text() const;

 private:
  double real_ = 0.0, sim_ = 0.0;
  int frames_ = 0;
  double rtf_ = 0.0, fps_ = 0.0;
  bool measured_ = false;
};

/// The viewer's control of one test (docs/overview.md#the-step-loop, thesis requirement 17): the
/// Simulation, the step accumulator, pause, single step, speed, restart and next test. It never
/// draws and never changes the simulation other than by stepping it, so a seed gives the trajectory
/// of a headless run whatever the frame pacing or speed.
class SimController {
 public:
  /// Clock used by Speed::max to bound a frame's work, seconds on any monotonic scale.
  using Clock = std::function<double()>;

  /// Test `test_index` of `spec` in `env`, paused or not.
  SimController(std::shared_ptr<const ScenarioSpec> spec, std::shared_ptr<const Environment> env,
                std::uint64_t test_index, Clock clock = {});

  /// One frame that took `real_seconds`: runs the steps now due at the current speed (none while
  /// paused, finished or at the stop step) and returns how many ran.
  std::int64_t frame(double real_seconds);

  void toggle_pause() { paused_ = !paused_; }
  void set_paused(bool p) { paused_ = p; }
  bool paused() const { return paused_; }
  /// One step, when paused and not finished.
  void single_step();
  /// The same test from its start (same seed); keeps pause, speed and the stop step.
  void restart();
  /// The next test: test index + 1, its own seed (docs/overview.md#seeds-and-determinism).
  void next_test();
  void set_speed(Speed s) { speed_ = s; }
  Speed speed() const { return speed_; }
  /// Stop stepping (and pause) once this many steps have run; nullopt: run to the end.
  void stop_at(std::optional<std::uint64_t> step) { stop_at_ = step; }

  const Simulation& sim() const { return *sim_; }
  std::uint64_t test_index() const { return test_; }
  /// The true position before the first step and after each step.
  const std::vector<Vec2>& true_path() const { return path_; }
  const RateMeter& rates() const { return rates_; }

  /// Speed::max runs steps in batches until this much of its clock has passed in a frame.
  static constexpr double kMaxFrameBudget = 0.012;
  /// At most this much simulated time (× the multiplier) is caught up in one frame.
  static constexpr double kMaxCatchUp = 0.25;

 private:
  std::shared_ptr<const ScenarioSpec> spec_;
  std::shared_ptr<const Environment> env_;
  Clock clock_;
  std::uint64_t test_;
  std::unique_ptr<Simulation> sim_;
  StepClock step_clock_;
  Speed speed_ = Speed::x1;
  bool paused_ = false;
  std::optional<std::uint64_t> stop_at_;
  std::vector<Vec2> path_;
  RateMeter rates_;

  void start();
  bool can_step() const;
  void step_once();
};

}  // namespace scout::viewer
