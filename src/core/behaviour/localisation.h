#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/robot/robot.h"

namespace scout {

/// A one-dimensional Gaussian estimate.
struct Estimate {
  double mean = 0.0;
  double var = 0.0;
};

/// Fuses two independent estimates of one quantity (thesis eqs. 3.3–3.6):
///   μ = σ₂²/(σ₁²+σ₂²)·μ₁ + σ₁²/(σ₁²+σ₂²)·μ₂,   1/σ² = 1/σ₁² + 1/σ₂²,
/// computed as σ² = σ₁²σ₂²/(σ₁²+σ₂²) so that a zero variance is exact (a certain input wins and
/// the result is certain). Two certain inputs give their midpoint with variance 0.
Estimate fuse(Estimate a, Estimate b);

/// What the robot believes at the end of one step (docs/overview.md#localisation), kept for
/// smoothing and mapping.
struct BeliefRecord {
  std::uint64_t step = 0;       ///< 0 for the start state.
  Vec2 position;                ///< Believed position; the fused one after smoothing.
  double heading = 0.0;         ///< Believed heading θ̂, radians in [0, 2π).
  double var_x = 0.0;           ///< σx², units².
  double var_y = 0.0;           ///< σy², units².
  Vec2 displacement;            ///< How far this step moved the belief (dead reckoning).
  double increment = 0.0;       ///< Variance this step added on each axis: η·r.
  std::optional<double> range;  ///< The range measured this step, if any.
  double beam_angle = 0.0;      ///< Believed absolute beam angle θ̂ + φ, radians.
  bool fix = false;             ///< A beacon fix happened this step.

  /// The measured point: position + range along the believed beam, when there is a range.
  std::optional<Vec2> measured_point() const;
};

/// Dead reckoning with beacon fixes and backward smoothing (docs/overview.md#localisation,
/// thesis 3.4.1). The robot does not know its noise: a translation of requested length r moves the
/// belief by r along θ̂ and adds η·r to both variances; a turn adds ±a to θ̂; a move that collided
/// (the bump is sensed) changes nothing. All state is here; the class has no other inputs.
class Localisation {
 public:
  /// Starts at the true start pose with zero variance; `eta` is the translation noise η.
  Localisation(const Pose& start, double eta);

  /// Records one step: dead reckoning for the executed command, then the measurement made from
  /// the new belief (`range` along the beam at angle `beam_phase` relative to the heading).
  void step(std::uint64_t step, const Command& command, const Motion& motion,
            std::optional<double> range, double beam_phase);

  /// A beacon fix on the latest step: the belief becomes `truth` with zero variance, and the
  /// records back to the previous zero-variance record are smoothed: each is fused with the
  /// backward path from the fix (undoing each recorded displacement, its variance growing from
  /// 0 by each step's increment). Returns the indices [first, last) of the records whose
  /// position and variance changed (the fixed record included).
  std::pair<std::size_t, std::size_t> fix(const Pose& truth);

  /// The most records kept (≈ 36 simulated minutes at 60 Hz): once there are a quarter more,
  /// trim() drops the oldest. Smoothing then reaches back at most this far (docs/model.md#memory).
  static constexpr std::size_t kMaxRecords = std::size_t{1} << 17;

  /// Drops the oldest records beyond kMaxRecords once there are kMaxRecords · 5/4 of them;
  /// returns how many were dropped (records() then starts that much later).
  std::size_t trim();
  /// The number of records dropped so far: records()[k] is record first_record() + k.
  std::uint64_t first_record() const { return dropped_; }

  /// Reserves room for `steps` more records (a run knows its length), so recording never moves
  /// the history.
  void reserve(std::size_t steps) { records_.reserve(records_.size() + steps); }

  const BeliefRecord& current() const { return records_.back(); }
  std::span<const BeliefRecord> records() const { return records_; }
  double eta() const { return eta_; }

 private:
  double eta_;
  std::vector<BeliefRecord> records_;
  std::uint64_t dropped_ = 0;
};

}  // namespace scout
