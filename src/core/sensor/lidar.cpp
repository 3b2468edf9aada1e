#include "core/sensor/lidar.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/check.h"

namespace scout {

namespace {
/// A lidar's run state: the steps seen, the scans made, and scratch for the fan.
struct LidarState final : SensorState {
  std::uint64_t steps = 0;
  std::uint64_t scans = 0;
  std::vector<Vec2> directions;
  std::vector<std::optional<RayHit>> hits;
};
}  // namespace

bool scan_due(std::uint64_t steps, double dt, double rate, std::uint64_t scans) {
  return static_cast<double>(steps - 1) * dt * rate + 1e-9 >= static_cast<double>(scans);
}

Lidar::Lidar(const LidarParams& params) : params_(params) {
  SCOUT_CHECK(params.beams >= 1 && params.fov > 0.0 && params.fov <= 2.0 * kPi &&
              params.rate > 0.0 && params.max_range > 0.0 && params.range_noise >= 0.0);
  geometry_.angle_min = -0.5 * params.fov;
  geometry_.angle_increment = params.fov / static_cast<double>(params.beams);
  bearings_.resize(static_cast<std::size_t>(params.beams));
  bearing_directions_.resize(bearings_.size());
  for (std::size_t k = 0; k < bearings_.size(); ++k) {
    bearings_[k] =
        wrap_two_pi(geometry_.angle_min + static_cast<double>(k) * geometry_.angle_increment);
    bearing_directions_[k] = direction(bearings_[k]);
  }
}

void Lidar::directions(double heading, std::span<Vec2> out) const {
  SCOUT_CHECK(out.size() == bearing_directions_.size());
  const Vec2 h = direction(heading);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Vec2 u = bearing_directions_[k];
    out[k] = {u.x * h.x - u.y * h.y, u.y * h.x + u.x * h.y};
  }
}

std::unique_ptr<SensorState> Lidar::start() const {
  auto s = std::make_unique<LidarState>();
  s->directions.resize(bearings_.size());
  s->hits.resize(bearings_.size());
  return s;
}

void Lidar::sense(const Environment& env, const Pose& truth, double dt, SensorState& state,
                  Rng& random, std::vector<Beam>& out) const {
  auto& s = static_cast<LidarState&>(state);
  ++s.steps;
  if (!scan_due(s.steps, dt, params_.rate, s.scans)) return;
  ++s.scans;
  const std::size_t n = bearings_.size();
  const std::size_t first = out.size();
  out.resize(first + n);
  directions(truth.heading, s.directions);
  for (std::size_t k = 0; k < n; ++k) {
    Beam& b = out[first + k];
    b.origin = truth.position;
    b.bearing = bearings_[k];
    b.angle = wrap_two_pi(truth.heading + bearings_[k]);
    b.direction = s.directions[k];
  }
  env.cast_fan(truth.position, s.directions, params_.max_range, s.hits);
  const double sigma = std::sqrt(params_.range_noise);
  for (std::size_t k = 0; k < n; ++k) {
    const std::optional<RayHit>& hit = s.hits[k];
    Beam& b = out[first + k];
    if (!hit) {
      b.reach = params_.max_range;
      continue;
    }
    b.reach = hit->distance;
    double d = hit->distance;
    if (params_.range_noise > 0.0) d = std::max(0.0, d + sigma * random.gaussian());
    b.range = d;
    b.beacon = hit->beacon;
  }
}

}  // namespace scout
