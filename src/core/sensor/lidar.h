#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/random/rng.h"
#include "core/sensor/sensor.h"
#include "core/world/environment.h"

namespace scout {

/// A scanning lidar's configuration (docs/sensors.md): `beams` beams over `fov`, one scan every
/// 1/rate s.
struct LidarParams {
  int beams = 0;           ///< Beams per scan, ≥ 1 when used.
  double fov = 2.0 * kPi;  ///< Field of view, radians in (0, 2π].
  double rate = 10.0;      ///< Scans per simulated second.
  double max_range = std::numeric_limits<double>::infinity();  ///< No return beyond, units.
  double range_noise = 0.0;  ///< Variance (units²) of Gaussian noise added to each range.
};

/// A scan's geometry as ROS's LaserScan states it: beam k at angle_min + k·angle_increment
/// relative to the heading.
struct ScanGeometry {
  double angle_min = 0.0;        ///< −fov/2, radians.
  double angle_increment = 0.0;  ///< fov/N, radians.
};

/// The scanning lidar (docs/sensors.md): on the first step and then on the first step at or after
/// each further 1/rate s (scan_due), one scan of N beams from the true centre at the headings
/// θ − fov/2 + k·fov/N, k = 0 … N − 1 (fov 2π: the last beam stops one increment short of the
/// first, no duplicate). The fan is cast coherently (Environment::cast_fan), ranges are exact,
/// and each range gets one Gaussian of variance rangeNoise from the sensor stream, in beam order,
/// clamped at 0. At most one scan a step: a rate above the step rate scans every step.
class Lidar final : public Sensor {
 public:
  /// Requires beams ≥ 1, 0 < fov ≤ 2π, rate > 0, max_range > 0, range_noise ≥ 0.
  explicit Lidar(const LidarParams& params);

  /// No scan yet.
  std::unique_ptr<SensorState> start() const override;
  /// N beams on a step with a scan, none otherwise.
  void sense(const Environment& env, const Pose& truth, double dt, SensorState& state, Rng& random,
             std::vector<Beam>& out) const override;

  const LidarParams& params() const { return params_; }
  /// The scan's angles (the trace's angle_min and angle_increment).
  ScanGeometry geometry() const { return geometry_; }
  /// Beam k's angle relative to the heading, radians in [0, 2π) (Beam::bearing).
  double bearing(int k) const { return bearings_[static_cast<std::size_t>(k)]; }
  /// The beams' directions at `heading`: each bearing's unit vector turned by the heading's, so
  /// one sine and cosine a scan instead of one a beam; within a few units in the last place of
  /// direction(wrap_two_pi(heading + bearing(k))). `out` holds one per beam.
  void directions(double heading, std::span<Vec2> out) const;

 private:
  LidarParams params_;
  ScanGeometry geometry_;
  std::vector<double> bearings_;
  std::vector<Vec2> bearing_directions_;  ///< direction(bearings_[k]).
};

/// Whether a lidar owes scan number `scans` (0-based) on step number `steps` (1-based) of `dt`
/// seconds: scan n is due once (steps − 1)·dt ≥ n/rate (within 10⁻⁹ of a period), so the first
/// scan is on the first step and the others follow every 1/rate s of simulated time after it.
bool scan_due(std::uint64_t steps, double dt, double rate, std::uint64_t scans);

}  // namespace scout
