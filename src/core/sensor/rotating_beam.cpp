#include "core/sensor/rotating_beam.h"

#include <algorithm>
#include <cmath>

namespace scout {

LidarReading measure(const Environment& env, const DetectorParams& params, Vec2 origin,
                     double absolute_angle, Rng& sensor) {
  LidarReading r;
  r.angle = absolute_angle;
  r.direction = direction(absolute_angle);
  const auto hit = env.cast(origin, r.direction, params.max_range);
  if (!hit) {
    r.reach = params.max_range;
    return r;
  }
  r.reach = hit->distance;
  double d = hit->distance;
  if (params.range_noise > 0.0)
    d = std::max(0.0, d + std::sqrt(params.range_noise) * sensor.gaussian());
  r.range = d;
  r.beacon = hit->beacon;
  return r;
}

namespace {
/// The beam's phase φ relative to the heading, radians in [0, 2π).
struct BeamPhase final : SensorState {
  double phase = 0.0;
};
}  // namespace

std::unique_ptr<SensorState> RotatingBeam::start() const {
  return std::make_unique<BeamPhase>();
}

void RotatingBeam::sense(const Environment& env, const Pose& truth, double dt, SensorState& state,
                         Rng& random, std::vector<Beam>& out) const {
  double& phase = static_cast<BeamPhase&>(state).phase;
  phase = wrap_two_pi(phase + params_.lidar_rate * dt);
  const LidarReading r =
      measure(env, params_, truth.position, wrap_two_pi(truth.heading + phase), random);
  out.push_back({truth.position, r.angle, phase, r.range, r.beacon, r.reach, r.direction});
}

LidarReading reading_of(const Beam& beam) {
  return {beam.angle, beam.range, beam.beacon, beam.reach, beam.direction};
}

}  // namespace scout
