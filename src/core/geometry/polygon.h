#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/geometry/vec2.h"

namespace scout {

/// Signed area (shoelace formula): positive for counter-clockwise vertex order.
double signed_area(std::span<const Vec2> vertices);

/// Bounding box of a non-empty vertex list.
Aabb bounds_of(std::span<const Vec2> vertices);

/// Why `vertices` is not a valid obstacle (fewer than 3 vertices, a non-finite coordinate, zero
/// area, or not simple), or nullopt when it is valid. O(n²) in the vertex count.
std::optional<std::string> polygon_defect(std::span<const Vec2> vertices);

/// True when p lies strictly inside the simple polygon (points on its boundary are outside).
bool strictly_inside(std::span<const Vec2> polygon, Vec2 p);

/// Area of the intersection of a simple polygon with a convex polygon (Sutherland–Hodgman clip of
/// `subject` by each edge of `convex`; exact in real arithmetic even for a concave subject).
double intersection_area(std::span<const Vec2> subject, std::span<const Vec2> convex);

/// True when the interiors of a convex polygon and a simple polygon intersect; touching
/// boundaries are not an overlap. Decided exactly in general position by proper edge crossings
/// and strict vertex containment; only degenerate contacts (shared edges, vertices on edges) fall
/// back to the intersection area, counted as overlap above 1e-9 of the convex polygon's area.
bool convex_overlaps(std::span<const Vec2> convex, const Aabb& convex_bounds,
                     std::span<const Vec2> polygon, const Aabb& polygon_bounds);

/// An obstacle: a valid simple polygon, with its bounds cached.
struct Polygon {
  std::vector<Vec2> vertices;
  Aabb bounds;
  bool beacon = false;

  Polygon() = default;
  Polygon(std::vector<Vec2> vs, bool is_beacon);
};

}  // namespace scout
