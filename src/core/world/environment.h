#pragma once

#include <array>
#include <span>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/world/edge_grid.h"

namespace scout {

/// The world: the environment's extent, its obstacles (the configured ones, then four walls just
/// outside the border) and the ray-cast index over all their edges. Immutable once built, so one
/// instance is shared by every run of a configuration.
class Environment {
 public:
  /// Thickness of the four wall polygons added around [0, width] × [0, height].
  static constexpr double kWallThickness = 1.0;

  /// Builds from obstacles that are already valid (see polygon_defect).
  Environment(double width, double height, std::vector<Polygon> obstacles);

  double width() const { return width_; }
  double height() const { return height_; }
  /// All obstacles, the configured ones first and the four walls last.
  std::span<const Polygon> obstacles() const { return obstacles_; }
  std::size_t configured_obstacles() const { return obstacles_.size() - 4; }
  const EdgeGrid& edges() const { return edges_; }

  /// True when a convex footprint leaves [0, width] × [0, height] or its interior overlaps an
  /// obstacle's interior (SPEC 2.2; touching is not a collision).
  bool collides(std::span<const Vec2> footprint) const;

 private:
  double width_;
  double height_;
  std::vector<Polygon> obstacles_;
  EdgeGrid edges_;
};

/// The four wall polygons around [0, width] × [0, height], each kWallThickness thick.
std::vector<Polygon> wall_polygons(double width, double height);

}  // namespace scout
