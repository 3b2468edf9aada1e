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

/// pixel_ray, column by column: a ray at most 45° from the x axis (else row by row) is in one
/// or two pixels of each column it crosses, found from its y summed column by column (in fixed
/// point, 2⁻³² pixel a unit), so open space costs two lookups per column and no comparison of
/// crossing times; where the ray leaves a column close to a pixel corner (closer than the sum
/// can drift, bounded from the map's size and coordinates), and in the column of the hit, it
/// walks pixel by pixel as pixel_ray does. It
/// returns the number pixel_ray returns. `bitmap` must outlive it.
class PixelCaster {
 public:
  explicit PixelCaster(const ObstacleBitmap& bitmap);

  /// pixel_ray(bitmap, origin, dir, inv_dir, t_stop), faster (bench/map_bench.cpp).
  std::optional<double> cast(Vec2 origin, Vec2 dir, Vec2 inv_dir, double t_stop) const;

 private:
  static constexpr std::uint8_t kFree = 0;
  static constexpr std::uint8_t kObstacle = 1;
  static constexpr std::uint8_t kOutside = 2;

  const ObstacleBitmap* bitmap_;
  int columns_;
  int rows_;
  std::ptrdiff_t stride_;  ///< columns + 2.
  double inv_resolution_;  ///< 1/r, as pixel_ray computes it.
  /// How close to a pixel edge, in pixels, the line's position at a column's exit may be
  /// without the walk deciding there: the summed position's drift bound.
  double near_edge_;
  /// The loop's position is fixed point, 2⁻³² pixel a unit: near_edge_ in units plus the fixed
  /// point's own truncations; `fixed_ok_` false when that is not below half a pixel (the walk
  /// then decides every column).
  std::uint32_t near_fixed_ = 0;
  bool fixed_ok_ = false;
  /// The pixels in a frame of kOutside one pixel wide, row-major from the bottom row.
  std::vector<std::uint8_t> cells_;

  std::size_t index(int i, int b) const {
    return static_cast<std::size_t>((static_cast<std::ptrdiff_t>(b) + 1) * stride_ + i + 1);
  }
  /// When the ray enters column (row, when not x_major) k of the walk from column u0 in
  /// direction su: 0 for the first.
  double entry_time(Vec2 origin, Vec2 inv_dir, bool x_major, int k, int su, int u0) const;
  /// pixel_ray's walk from pixel (i, b), which the ray entered at time t.
  std::optional<double> walk(Vec2 origin, Vec2 dir, Vec2 inv_dir, double t_stop, int i, int b,
                             double t) const;
};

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
