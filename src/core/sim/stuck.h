#pragma once

#include <cstdint>

#include "core/geometry/vec2.h"

namespace scout {

/// Stuck detection (docs/overview.md#stuck-detection-and-early-exit): the robot is stuck once its
/// true position has stayed within `distance` of an anchor for `window` steps. The anchor is the
/// start position, moved to the current position whenever the robot gets `distance` or more away
/// from it. O(1) per step.
///
/// Equivalently: stuck at step k when every position since the anchor's step k − window lies
/// strictly inside the disc of radius `distance` around the anchor. A robot that keeps leaving
/// that disc (exploring, or oscillating wider than `distance`) is never stuck; one that creeps
/// slower than `distance` per window is. docs/model.md explains the choice.
class StuckDetector {
 public:
  /// `distance` > 0 units; `window` ≥ 1 steps.
  StuckDetector(Vec2 start, double distance, std::uint64_t window)
      : anchor_(start), distance_squared_(distance * distance), window_(window) {}

  /// Feeds the position after step `step` (1, 2, …); returns whether the robot is now stuck.
  bool observe(std::uint64_t step, Vec2 position) {
    const Vec2 d = position - anchor_;
    if (dot(d, d) >= distance_squared_) {
      anchor_ = position;
      anchor_step_ = step;
    }
    return step - anchor_step_ >= window_;
  }

  Vec2 anchor() const { return anchor_; }
  std::uint64_t anchor_step() const { return anchor_step_; }

 private:
  Vec2 anchor_;
  double distance_squared_;
  std::uint64_t window_;
  std::uint64_t anchor_step_ = 0;
};

}  // namespace scout
