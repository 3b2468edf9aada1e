#include "core/world/environment.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scout {

std::vector<Polygon> wall_polygons(double w, double h) {
  const double t = Environment::kWallThickness;
  auto box = [](double x0, double y0, double x1, double y1) {
    return Polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, false);
  };
  return {box(-t, -t, w + t, 0), box(-t, h, w + t, h + t), box(-t, 0, 0, h), box(w, 0, w + t, h)};
}

namespace {
std::vector<Polygon> with_walls(std::vector<Polygon> obstacles, double w, double h) {
  for (Polygon& wall : wall_polygons(w, h)) obstacles.push_back(std::move(wall));
  return obstacles;
}
}  // namespace

Environment::Environment(double width, double height, std::vector<Polygon> obstacles)
    : width_(width),
      height_(height),
      obstacles_(with_walls(std::move(obstacles), width, height)),
      edges_(std::span<const Polygon>(obstacles_).first(obstacles_.size() - 4),
             Aabb{{0, 0}, {width, height}}) {}

std::optional<RayHit> Environment::cast(Vec2 origin, Vec2 dir, double max_distance) const {
  if (!(origin.x >= 0.0 && origin.x <= width_ && origin.y >= 0.0 && origin.y <= height_)) {
    return std::nullopt;
  }
  // A unit direction has |x|, |y| ≤ 1 and x² + y² ≈ 1; this also rejects NaN, ±∞ and zero.
  if (!(std::abs(dir.x) <= 1.0 && std::abs(dir.y) <= 1.0 && dir.x * dir.x + dir.y * dir.y > 0.5)) {
    return std::nullopt;
  }
  // The exit from the rectangle: t = (border − origin)/dir on each moving axis, the nearer wins.
  // Selected arithmetically (no branch on the direction's signs, which a rotating or random beam
  // makes unpredictable); an axis the ray does not move along never exits.
  const double inf = std::numeric_limits<double>::infinity();
  const Vec2 inv{1.0 / dir.x, 1.0 / dir.y};
  const bool right = dir.x > 0.0, up = dir.y > 0.0;
  const double tx = dir.x != 0.0 ? (width_ * static_cast<double>(right) - origin.x) * inv.x : inf;
  const double ty = dir.y != 0.0 ? (height_ * static_cast<double>(up) - origin.y) * inv.y : inf;
  const double t_wall = std::min(tx, ty);
  // The grid's box starts at (0, 0) and covers the environment, so the origin is inside it.
  if (auto hit = edges_.walk(origin, dir, inv, 0.0, std::min(t_wall, max_distance))) return hit;
  if (t_wall > max_distance) return std::nullopt;
  // Walls are stored last: bottom, top, left, right.
  const std::size_t walls = obstacles_.size() - 4;
  const std::size_t wall =
      walls + (tx <= ty ? 2 + static_cast<std::size_t>(right) : static_cast<std::size_t>(up));
  return RayHit{t_wall, static_cast<std::uint32_t>(wall), false};
}

bool Environment::collides(std::span<const Vec2> footprint) const {
  // Leaving the border is exactly overlapping a wall (they abut it); testing the bounds first
  // makes the walls free and keeps the guarantee even for a move longer than a wall is thick.
  for (Vec2 p : footprint) {
    if (p.x < 0.0 || p.x > width_ || p.y < 0.0 || p.y > height_) return true;
  }
  const Aabb fb = bounds_of(footprint);
  const std::size_t n = configured_obstacles();
  for (std::size_t k = 0; k < n; ++k) {
    const Polygon& o = obstacles_[k];
    if (convex_overlaps(footprint, fb, o.vertices, o.bounds)) return true;
  }
  return false;
}

}  // namespace scout
