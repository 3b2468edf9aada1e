#include "core/detector/detector.h"

#include <algorithm>
#include <cmath>

namespace scout {

LidarReading measure(const Environment& env, const DetectorParams& params, Vec2 origin,
                     double absolute_angle, Rng& sensor) {
  LidarReading r;
  r.angle = absolute_angle;
  const auto hit = env.cast(origin, direction(absolute_angle), params.max_range);
  if (!hit) return r;
  double d = hit->distance;
  if (params.range_noise > 0.0)
    d = std::max(0.0, d + std::sqrt(params.range_noise) * sensor.gaussian());
  r.range = d;
  r.beacon = hit->beacon;
  return r;
}

}  // namespace scout
