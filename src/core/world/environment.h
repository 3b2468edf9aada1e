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
  /// The ray index over the configured obstacles (not the walls), covering [0, W] × [0, H].
  const EdgeGrid& edges() const { return edges_; }

  /// The nearest obstacle or wall hit along origin + t·dir, t in [0, max_distance], `dir` a unit
  /// vector, for an origin inside [0, W] × [0, H] (nullopt for an origin outside, or when the
  /// nearest hit is beyond max_distance). The walls' inner faces are the environment's border, so
  /// their hit is the ray's exit from the rectangle, in closed form; the grid then only has to
  /// search up to that distance.
  std::optional<RayHit> cast(Vec2 origin, Vec2 dir,
                             double max_distance = std::numeric_limits<double>::infinity()) const;

  /// True when a convex footprint leaves [0, width] × [0, height] or its interior overlaps an
  /// obstacle's interior (SPEC 2.2; touching is not a collision). Only obstacles whose bounding
  /// boxes share a bin with the footprint's are tested (overlapping boxes are necessary).
  bool collides(std::span<const Vec2> footprint) const;

 private:
  double width_;
  double height_;
  std::vector<Polygon> obstacles_;
  EdgeGrid edges_;
  // Bins over [0, W] × [0, H], each listing (CSR) the configured obstacles whose bounding box
  // touches it.
  int bins_x_ = 1;
  int bins_y_ = 1;
  double bin_size_ = 1.0;
  std::vector<std::uint32_t> bin_start_;
  std::vector<std::uint32_t> bin_obstacles_;
  std::vector<std::array<int, 2>> first_bin_;  ///< Per obstacle, the lowest (i, j) bin it touches.

  void build_bins();
};

/// The four wall polygons around [0, width] × [0, height], each kWallThickness thick.
std::vector<Polygon> wall_polygons(double width, double height);

}  // namespace scout
