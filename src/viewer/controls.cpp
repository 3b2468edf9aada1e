#include "viewer/controls.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/random/rng.h"

namespace scout::viewer {

double multiplier(Speed s) {
  switch (s) {
    case Speed::x1:
      return 1.0;
    case Speed::x2:
      return 2.0;
    case Speed::x5:
      return 5.0;
    case Speed::x10:
      return 10.0;
    case Speed::max:
      return 0.0;
  }
  return 1.0;
}

std::string_view label(Speed s) {
  switch (s) {
    case Speed::x1:
      return "1×";
    case Speed::x2:
      return "2×";
    case Speed::x5:
      return "5×";
    case Speed::x10:
      return "10×";
    case Speed::max:
      return "max";
  }
  return "?";
}

std::optional<Speed> parse_speed(std::string_view name) {
  if (name == "1") return Speed::x1;
  if (name == "2") return Speed::x2;
  if (name == "5") return Speed::x5;
  if (name == "10") return Speed::x10;
  if (name == "max") return Speed::max;
  return std::nullopt;
}

std::optional<KeyBinding> binding_for_key(int key) {
  switch (key) {
    case kKeySpace:
      return KeyBinding{Action::toggle_pause};
    case 'S':
      return KeyBinding{Action::single_step};
    case kKeyF5:
      return KeyBinding{Action::restart};
    case 'N':
      return KeyBinding{Action::next_test};
    case '1':
      return KeyBinding{Action::set_speed, Speed::x1};
    case '2':
      return KeyBinding{Action::set_speed, Speed::x2};
    case '3':
      return KeyBinding{Action::set_speed, Speed::x5};
    case '4':
      return KeyBinding{Action::set_speed, Speed::x10};
    case '5':
      return KeyBinding{Action::set_speed, Speed::max};
    case kKeyF12:
      return KeyBinding{Action::screenshot};
    case 'X':
      return KeyBinding{Action::export_map};
    case '=':
      return KeyBinding{Action::zoom_in};
    case '-':
      return KeyBinding{Action::zoom_out};
    case kKeyLeft:
      return KeyBinding{Action::pan_left};
    case kKeyRight:
      return KeyBinding{Action::pan_right};
    case kKeyUp:
      return KeyBinding{Action::pan_up};
    case kKeyDown:
      return KeyBinding{Action::pan_down};
    case '0':
      return KeyBinding{Action::reset_view};
    case kKeyEscape:
      return KeyBinding{Action::quit};
    default:
      break;
  }
  if (key >= 'A' && key <= 'Z') {
    if (const auto o = overlay_for_key(static_cast<char>(key)))
      return KeyBinding{Action::toggle_overlay, Speed::x1, *o};
  }
  return std::nullopt;
}

std::string_view shortcut_label(Action action, Speed speed) {
  switch (action) {
    case Action::toggle_pause:
      return "Space";
    case Action::single_step:
      return "S";
    case Action::restart:
      return "F5";
    case Action::next_test:
      return "N";
    case Action::set_speed: {
      static constexpr std::string_view kDigits[] = {"1", "2", "3", "4", "5"};
      return kDigits[static_cast<int>(speed)];
    }
    case Action::screenshot:
      return "F12";
    case Action::export_map:
      return "X";
    case Action::zoom_in:
      return "=";
    case Action::zoom_out:
      return "-";
    case Action::pan_left:
      return "Left";
    case Action::pan_right:
      return "Right";
    case Action::pan_up:
      return "Up";
    case Action::pan_down:
      return "Down";
    case Action::reset_view:
      return "0";
    case Action::quit:
      return "Esc";
    case Action::toggle_overlay:
      return "";
  }
  return "";
}

void RateMeter::add(double real_seconds, double sim_seconds) {
  real_ += real_seconds;
  sim_ += sim_seconds;
  ++frames_;
  if (real_ >= 0.5) {
    rtf_ = sim_ / real_;
    fps_ = frames_ / real_;
    real_ = sim_ = 0.0;
    frames_ = 0;
    measured_ = true;
  }
}

std::string RateMeter::text() const {
  if (!measured_) return "real time and fps not measured yet";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f× real time  %.0f fps", rtf_, fps_);
  return buf;
}

SimController::SimController(std::shared_ptr<const ScenarioSpec> spec,
                             std::shared_ptr<const Environment> env, std::uint64_t test_index,
                             Clock clock)
    : spec_(std::move(spec)),
      env_(std::move(env)),
      clock_(clock ? std::move(clock) : Clock([] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
      })),
      test_(test_index),
      step_clock_(1.0 / spec_->step_rate) {
  start();
}

void SimController::start() {
  const std::uint64_t seed =
      test_seed(spec_->base_seed, spec_->environment.name, spec_->strategy, test_);
  sim_ = std::make_unique<Simulation>(spec_, env_, seed);
  step_clock_ = StepClock(sim_->dt());
  path_.clear();
  path_.reserve(static_cast<std::size_t>(sim_->total_steps()) + 1);
  path_.push_back(sim_->pose().position);
}

bool SimController::can_step() const {
  return !sim_->finished() && !(stop_at_ && sim_->metrics().steps >= *stop_at_);
}

void SimController::step_once() {
  sim_->step();
  path_.push_back(sim_->pose().position);
}

std::int64_t SimController::frame(double real_seconds) {
  std::int64_t ran = 0;
  const double before = sim_->metrics().sim_time;
  if (!paused_ && can_step()) {
    if (speed_ == Speed::max) {
      // As fast as possible: batches of steps until the frame's budget of real time is spent.
      const double start = clock_();
      do {
        for (int i = 0; i < 32 && can_step(); ++i, ++ran) step_once();
      } while (can_step() && clock_() - start < kMaxFrameBudget);
    } else {
      const double m = multiplier(speed_);
      const auto cap = static_cast<std::int64_t>(std::ceil(m * spec_->step_rate * kMaxCatchUp));
      const std::int64_t due = step_clock_.advance(real_seconds, m, std::max<std::int64_t>(cap, 1));
      for (; ran < due && can_step(); ++ran) step_once();
    }
    if (stop_at_ && sim_->metrics().steps >= *stop_at_) paused_ = true;
  }
  rates_.add(real_seconds, paused_ && ran == 0 ? 0.0 : sim_->metrics().sim_time - before);
  return ran;
}

void SimController::single_step() {
  if (paused_ && !sim_->finished()) step_once();
}

void SimController::restart() {
  start();
}

void SimController::next_test() {
  ++test_;
  start();
}

}  // namespace scout::viewer
