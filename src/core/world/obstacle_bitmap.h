#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/world/edge_grid.h"

namespace scout {

/// The obstacles of a map world (docs/config.md, "Map environments"): `columns` × `rows` square
/// pixels of side `resolution`, pixel (i, b) — b counted from the bottom row — covering
/// [origin.x + i·r, origin.x + (i+1)·r] × [origin.y + b·r, origin.y + (b+1)·r]. The obstacles
/// are exactly the union of the obstacle pixels' closed squares.
struct ObstacleBitmap {
  int columns = 0;
  int rows = 0;
  double resolution = 1.0;  ///< Units per pixel, > 0.
  Vec2 origin;              ///< The lower-left corner of pixel (0, 0).
  /// rows · columns flags, row-major from the bottom row: 1 for an obstacle pixel, else 0.
  std::vector<std::uint8_t> obstacle;

  /// Whether pixel (i, b) is an obstacle; false outside the bitmap.
  bool at(int i, int b) const {
    if (i < 0 || b < 0 || i >= columns || b >= rows) return false;
    return obstacle[static_cast<std::size_t>(b) * static_cast<std::size_t>(columns) +
                    static_cast<std::size_t>(i)] != 0;
  }
  /// The x of the pixel column edge i (0 ≤ i ≤ columns), computed the same way everywhere.
  double x_edge(int i) const { return origin.x + static_cast<double>(i) * resolution; }
  /// The y of the pixel row edge b (0 ≤ b ≤ rows).
  double y_edge(int b) const { return origin.y + static_cast<double>(b) * resolution; }
  /// The extent's width, columns · r.
  double width() const { return static_cast<double>(columns) * resolution; }
  /// The extent's height, rows · r.
  double height() const { return static_cast<double>(rows) * resolution; }
  /// Number of obstacle pixels.
  std::size_t obstacle_pixels() const;
};

/// The boundary of the union of the obstacle pixels (outside the bitmap counts as free), on
/// pixel edges, as maximal horizontal and vertical segments, each directed with the obstacle on
/// its left: a
/// counter-clockwise walk around each obstacle component and clockwise around each hole. Two
/// obstacle pixels that touch only at a corner are separate there (the boundary turns at that
/// point on both sides), so every segment ends at a corner of the boundary and the segment count
/// equals the number of boundary corners. O(columns · rows).
std::vector<Segment> pixel_outline(const ObstacleBitmap& bitmap);

/// The nearest t in [0, t_stop] at which origin + t·dir enters an obstacle pixel's closed square,
/// or nullopt: a walk over the pixels the ray crosses (Amanatides–Woo), each crossing time
/// computed from the pixel edge's coordinate as (edge − origin)·inv_dir, so the result is the
/// same number an exact edge intersection gives. `origin` must lie in the bitmap's extent and
/// inv_dir = (1/dir.x, 1/dir.y). O(pixels crossed).
std::optional<double> pixel_ray(const ObstacleBitmap& bitmap, Vec2 origin, Vec2 dir, Vec2 inv_dir,
                                double t_stop);

/// An exact collision query against a bitmap's obstacle union: per row, a prefix count of
/// obstacle pixels, so a footprint costs one lookup per pixel row it spans.
class PixelCollider {
 public:
  explicit PixelCollider(const ObstacleBitmap& bitmap);

  /// True when the interior of the convex polygon `convex` (bounds `bounds`, counter-clockwise
  /// or clockwise) overlaps the interior of an obstacle pixel; touching is not an overlap.
  /// Per row of pixels, the polygon's interior within the row's open band projects onto x as
  /// an open interval, and a pixel of that row overlaps exactly when its open x-range meets it.
  bool overlaps(std::span<const Vec2> convex, const Aabb& bounds) const;

 private:
  int columns_;
  int rows_;
  double resolution_;
  Vec2 origin_;
  double inv_resolution_;
  /// Per row, columns + 1 counts: obstacle pixels of that row left of column i.
  std::vector<std::uint32_t> prefix_;

  double x_edge(int i) const { return origin_.x + static_cast<double>(i) * resolution_; }
  double y_edge(int b) const { return origin_.y + static_cast<double>(b) * resolution_; }
};

}  // namespace scout
