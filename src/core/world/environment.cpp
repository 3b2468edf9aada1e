#include "core/world/environment.h"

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
      edges_(obstacles_) {}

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
