#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/random/rng.h"
#include "core/sensor/sensor.h"
#include "core/world/environment.h"

namespace scout {

/// The rotating single-beam range sensor (docs/model.md, "The detector").
struct DetectorParams {
  double lidar_rate = 6.283185307179586;  ///< Beam rotation relative to the heading, rad/s.
  /// No measurement beyond this distance (units); infinite by default, as in the seed.
  double max_range = std::numeric_limits<double>::infinity();
  /// Variance (units²) of Gaussian noise added to each range; 0 by default, as in the seed.
  double range_noise = 0.0;
};

/// One reading of the beam (a step's record and the trace's "lidar" object).
struct LidarReading {
  double angle = 0.0;           ///< True absolute beam angle θ + φ, radians in [0, 2π).
  std::optional<double> range;  ///< Measured distance; nullopt beyond max_range.
  bool beacon = false;          ///< The nearest hit belongs to a beacon.
  /// The exact distance to the hit, or max_range when nothing was in range (Beam::reach).
  double reach = 0.0;
  Vec2 direction;  ///< The direction cast along: direction(angle).
};

/// Measures along `absolute_angle` from `origin`. Walls guarantee a hit for an origin inside the
/// environment. Range noise, when configured, is drawn from `sensor` (one Gaussian per hit) and
/// the result clamped at 0.
LidarReading measure(const Environment& env, const DetectorParams& params, Vec2 origin,
                     double absolute_angle, Rng& sensor);

/// The thesis's sensor: one beam a step, its phase φ relative to the heading advancing by
/// lidar_rate · dt before it measures from the true centre along θ + φ.
class RotatingBeam final : public Sensor {
 public:
  explicit RotatingBeam(const DetectorParams& params) : params_(params) {}

  /// φ = 0 at the start.
  std::unique_ptr<SensorState> start() const override;
  /// Exactly one beam.
  void sense(const Environment& env, const Pose& truth, double dt, SensorState& state, Rng& random,
             std::vector<Beam>& out) const override;

  const DetectorParams& params() const { return params_; }

 private:
  DetectorParams params_;
};

/// The reading of a beam, as the step's record holds it.
LidarReading reading_of(const Beam& beam);

}  // namespace scout
