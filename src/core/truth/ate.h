#pragma once

#include <cstddef>
#include <span>

#include "core/geometry/vec2.h"

namespace scout {

/// The absolute trajectory error of docs/truth.md, accumulated step by step: the RMS of the
/// distance between the belief after each step and the true position after it.
class AteAccumulator {
 public:
  /// Adds one step's belief and true position.
  void add(Vec2 belief, Vec2 truth) {
    const Vec2 d = belief - truth;
    sum_squares_ += dot(d, d);
    ++steps_;
  }
  std::size_t steps() const { return steps_; }
  /// √(Σ |belief − truth|² / steps), units; 0 before any step.
  double rms() const;

 private:
  double sum_squares_ = 0.0;
  std::size_t steps_ = 0;
};

/// The RMS distance between paired positions (ate_smoothed: the final, smoothed beliefs against
/// the true positions), units; 0 for empty spans. The spans must have equal lengths.
double rms_distance(std::span<const Vec2> beliefs, std::span<const Vec2> truths);

}  // namespace scout
