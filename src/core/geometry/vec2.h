#pragma once

#include <cmath>

namespace scout {

/// A point or displacement in the world frame (environment units).
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr bool operator==(Vec2 a, Vec2 b) = default;
};

/// z component of the 3D cross product: positive when b is counter-clockwise of a.
constexpr double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
constexpr double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
inline double length(Vec2 a) {
  return std::hypot(a.x, a.y);
}

/// Twice the signed area of triangle abc: > 0 counter-clockwise, < 0 clockwise, 0 collinear.
constexpr double orient(Vec2 a, Vec2 b, Vec2 c) {
  return cross(b - a, c - a);
}

/// Unit vector at `radians` counter-clockwise from +x.
inline Vec2 direction(double radians) {
  return {std::cos(radians), std::sin(radians)};
}

/// A rigid pose: position and heading in radians, counter-clockwise from +x.
struct Pose {
  Vec2 position;
  double heading = 0.0;
  friend constexpr bool operator==(const Pose&, const Pose&) = default;
};

/// An axis-aligned box [min, max].
struct Aabb {
  Vec2 min;
  Vec2 max;

  /// True when the open interiors of the two boxes intersect (touching boxes do not).
  constexpr bool interiors_overlap(const Aabb& o) const {
    return min.x < o.max.x && o.min.x < max.x && min.y < o.max.y && o.min.y < max.y;
  }
};

inline constexpr double kPi = 3.14159265358979323846;
constexpr double degrees_to_radians(double deg) {
  return deg * (kPi / 180.0);
}
constexpr double radians_to_degrees(double rad) {
  return rad * (180.0 / kPi);
}

/// Wraps an angle into [0, 2π). Angles within one turn of the range (every per-step update) take
/// a single exact subtraction or addition — exactly what fmod would return there, since r − 2π is
/// exact for r in [2π, 4π] (Sterbenz) — and only others pay for fmod.
inline double wrap_two_pi(double radians) {
  constexpr double kTwoPi = 2.0 * kPi;
  if (radians >= 0.0 && radians < kTwoPi) return radians;
  if (radians >= kTwoPi && radians < 2.0 * kTwoPi) return radians - kTwoPi;
  double r = std::fmod(radians, 2.0 * kPi);
  if (r < 0.0) r += 2.0 * kPi;
  if (r >= 2.0 * kPi) r = 0.0;  // fmod of a value just below -0 can round up to 2π
  return r;
}

}  // namespace scout
