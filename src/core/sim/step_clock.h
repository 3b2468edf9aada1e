#pragma once

#include <algorithm>
#include <cstdint>

namespace scout {

/// Turns real frame time into a whole number of fixed simulation steps (the accumulator of
/// docs/overview.md#the-step-loop). The trajectory depends only on how many steps run, so any frame
/// pacing or speed multiplier gives the same states; only when they appear on screen changes.
class StepClock {
 public:
  explicit StepClock(double dt) : dt_(dt) {}

  /// Adds `frame_seconds` × `speed` of simulated time and returns how many steps are now due, at
  /// most `max_steps` (the surplus is dropped so a slow frame cannot snowball).
  std::int64_t advance(double frame_seconds, double speed, std::int64_t max_steps) {
    accumulator_ += std::max(0.0, frame_seconds) * speed;
    // The 1e-9 slack keeps sums like 0.1 + 0.15 from falling one rounding short of a step.
    auto due = static_cast<std::int64_t>(accumulator_ / dt_ + 1e-9);
    if (due > max_steps) {
      due = max_steps;
      accumulator_ = 0.0;
    } else {
      accumulator_ = std::max(0.0, accumulator_ - static_cast<double>(due) * dt_);
    }
    return due;
  }

  /// The fraction of a step accumulated but not yet run, in [0, 1), for interpolated drawing.
  double fraction() const { return accumulator_ / dt_; }

 private:
  double dt_;
  double accumulator_ = 0.0;
};

}  // namespace scout
