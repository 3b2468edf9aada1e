#include "viewer/canvas.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/polygon.h"

namespace scout::viewer {
namespace {

std::uint8_t mix(double from, double to, double t) {
  return static_cast<std::uint8_t>(std::lround(from + (to - from) * t));
}

double cross(Vec2 o, Vec2 a, Vec2 b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// True when p lies inside or on the counter-clockwise triangle abc.
bool in_triangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

}  // namespace

Rgba probability_shade(double p) {
  if (!(p > 0)) return {0, 0, 0, 0};
  const double t = std::min(p, 1.0);
  return {mix(215, 70, t), mix(200, 20, t), mix(240, 130, t), mix(40, 220, t)};
}

std::vector<std::array<Vec2, 3>> triangulate(std::span<const Vec2> polygon) {
  std::vector<std::array<Vec2, 3>> out;
  std::vector<Vec2> v(polygon.begin(), polygon.end());
  if (v.size() < 3) return out;
  if (signed_area(v) < 0) std::reverse(v.begin(), v.end());
  out.reserve(v.size() - 2);
  // Ear clipping: repeatedly cut off a convex vertex whose triangle holds no other vertex. A
  // simple polygon always has one; the guard stops a degenerate input from looping forever.
  std::size_t guard = v.size() * v.size() + 8;
  std::size_t i = 0;
  while (v.size() > 3 && guard-- > 0) {
    const std::size_t n = v.size();
    const Vec2 a = v[(i + n - 1) % n], b = v[i % n], c = v[(i + 1) % n];
    bool ear = cross(a, b, c) > 0;
    for (std::size_t k = 0; ear && k < n; ++k) {
      const Vec2 p = v[k];
      if (p == a || p == b || p == c) continue;
      if (in_triangle(p, a, b, c)) ear = false;
    }
    if (ear) {
      out.push_back({a, b, c});
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(i % n));
      i = i % v.size();
    } else {
      i = (i + 1) % n;
    }
  }
  if (v.size() == 3) out.push_back({v[0], v[1], v[2]});
  return out;
}

}  // namespace scout::viewer
