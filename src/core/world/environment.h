#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/world/edge_grid.h"
#include "core/world/obstacle_bitmap.h"
#include "core/world/scan_fan.h"

namespace scout {

/// The world: the environment's extent [x0, x0 + W] × [y0, y0 + H] (its lower-left corner
/// (x0, y0) is (0, 0) for a polygon world, a map's origin for a map world), its obstacles (the
/// configured polygons, then four walls just outside the border), in a map world the map's
/// obstacle pixels, and the ray-cast index over all their edges. Immutable once built, so one
/// instance is shared by every run of a configuration.
class Environment {
 public:
  /// Thickness of the four wall polygons added around the extent.
  static constexpr double kWallThickness = 1.0;
  /// RayHit::obstacle of a hit on the map's obstacle pixels.
  static constexpr std::uint32_t kMapObstacle = 0xFFFFFFFFu;

  /// Builds [0, width] × [0, height] from obstacles that are already valid (see polygon_defect).
  Environment(double width, double height, std::vector<Polygon> obstacles);
  /// Builds [lower_left, lower_left + (width, height)] from valid obstacles and, in a map world,
  /// the map's obstacle pixels (`map` may be null).
  Environment(Vec2 lower_left, double width, double height, std::vector<Polygon> obstacles,
              std::shared_ptr<const ObstacleBitmap> map);

  double width() const { return width_; }
  double height() const { return height_; }
  /// The lower-left corner of the extent.
  Vec2 lower_left() const { return lower_left_; }
  /// The upper-right corner of the extent.
  Vec2 upper_right() const { return upper_right_; }
  /// All obstacle polygons, the configured ones first and the four walls last.
  std::span<const Polygon> obstacles() const { return obstacles_; }
  std::size_t configured_obstacles() const { return obstacles_.size() - 4; }
  /// The map's obstacle pixels, or null in a polygon world.
  const ObstacleBitmap* map() const { return map_.get(); }
  /// The ray index over the configured obstacles (not the walls, not the map's pixels, which
  /// cast() walks directly), covering the extent.
  const EdgeGrid& edges() const { return edges_; }

  /// The nearest obstacle or wall hit along origin + t·dir, t in [0, max_distance], `dir` a unit
  /// vector, for an origin inside the extent (nullopt for an origin outside, or when the nearest
  /// hit is beyond max_distance). The walls' inner faces are the environment's border, so their
  /// hit is the ray's exit from the rectangle, in closed form; the grid then only has to search
  /// up to that distance. In a map world, a walk over the bitmap's pixels (pixel_ray) finds the
  /// map's nearest hit, reported as kMapObstacle; exact against the pixels' union.
  std::optional<RayHit> cast(Vec2 origin, Vec2 dir,
                             double max_distance = std::numeric_limits<double>::infinity()) const;

  /// cast() of every ray of a fan from one origin (a lidar scan): hits[k] = cast(origin, dirs[k],
  /// max_distance) bit for bit. `hits` holds at least dirs.size(). In a polygon world the rays
  /// share the work (docs/sensors.md#casting): the edges near the origin are read once, nearest
  /// tiles first, and each is crossed only with the rays whose angles it spans (EdgeFan); a ray
  /// along an axis, or whose nearest edge lies within 10⁻⁹ of another edge's hit or of its stop,
  /// is cast alone. A map world's rays are single pixel walks, the configured polygons'
  /// distance from the origin checked once for the fan; a fan of fewer than 8 rays, and one
  /// whose reach covers more than 8 index tiles per ray, are N single casts.
  void cast_fan(Vec2 origin, std::span<const Vec2> dirs, double max_distance,
                std::span<std::optional<RayHit>> hits) const;
  /// How many rays of the calling thread's last cast_fan were cast alone (for the tests).
  static std::size_t fan_alone_count();

  /// True when a convex footprint leaves the extent or its interior overlaps an obstacle's
  /// interior (docs/overview.md#robot-and-noise; touching is not a collision). Only obstacles whose
  /// bounding boxes share a bin with the footprint's are tested (overlapping boxes are necessary);
  /// the map's pixels through PixelCollider, exactly.
  bool collides(std::span<const Vec2> footprint) const;
  /// True when a convex footprint's interior overlaps one of the map's obstacle pixels (false
  /// in a polygon world).
  bool overlaps_map(std::span<const Vec2> footprint) const;

 private:
  Vec2 lower_left_;
  Vec2 upper_right_;
  double width_;
  double height_;
  std::vector<Polygon> obstacles_;
  std::shared_ptr<const ObstacleBitmap> map_;
  std::optional<PixelCollider> map_collider_;
  std::optional<PixelCaster> map_caster_;
  /// In a map world with a few configured obstacles, their bounding boxes grown by a margin:
  /// a ray none of them meets before the map's hit skips the edge grid.
  std::vector<Aabb> grown_bounds_;
  EdgeGrid edges_;
  /// The fan over the configured polygons, in a polygon world.
  EdgeFan edge_fan_;
  // Bins over the extent, each listing (CSR) the configured obstacles whose bounding box
  // touches it.
  int bins_x_ = 1;
  int bins_y_ = 1;
  double bin_size_ = 1.0;
  std::vector<std::uint32_t> bin_start_;
  std::vector<std::uint32_t> bin_obstacles_;
  std::vector<std::array<int, 2>> first_bin_;  ///< Per obstacle, the lowest (i, j) bin it touches.

  void build_bins();
  /// Whether p lies in the closed extent (false for NaN).
  bool inside(Vec2 p) const;
  /// Where a ray leaves the extent: t = (border − origin)/dir on each moving axis.
  struct Exit {
    Vec2 inv;       ///< (1/dir.x, 1/dir.y).
    double tx;      ///< Through the left or right border (∞ when dir.x = 0).
    double ty;      ///< Through the bottom or top border.
    double t_wall;  ///< min(tx, ty).
    double t_stop;  ///< min(t_wall, max_distance).
    bool right;
    bool up;
  };
  static bool unit(Vec2 dir);
  Exit exit_of(Vec2 origin, Vec2 dir, double max_distance) const;
  /// cast() for an origin known to lie in the extent.
  std::optional<RayHit> cast_inside(Vec2 origin, Vec2 dir, double max_distance) const;
  /// cast_inside's rest once the map's hit (nullopt in a polygon world) is known.
  std::optional<RayHit> after_map(Vec2 origin, Vec2 dir, const Exit& x, double max_distance,
                                  std::optional<double> map_t) const;
  /// The wall hit, when the polygons have none: nullopt beyond max_distance.
  std::optional<RayHit> wall_hit(const Exit& x, double max_distance) const;
};

/// The four wall polygons around [0, width] × [0, height], each kWallThickness thick.
std::vector<Polygon> wall_polygons(double width, double height);
/// The four wall polygons around [lower_left, upper_right], each kWallThickness thick.
std::vector<Polygon> wall_polygons(Vec2 lower_left, Vec2 upper_right);

}  // namespace scout
