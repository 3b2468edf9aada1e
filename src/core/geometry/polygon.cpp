#include "core/geometry/polygon.h"

#include <algorithm>
#include <cmath>

namespace scout {

double signed_area(std::span<const Vec2> v) {
  double twice = 0.0;
  for (size_t i = 0, n = v.size(); i < n; ++i) twice += cross(v[i], v[(i + 1) % n]);
  return 0.5 * twice;
}

Aabb bounds_of(std::span<const Vec2> v) {
  Aabb b{v.front(), v.front()};
  for (Vec2 p : v) {
    b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y)};
    b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y)};
  }
  return b;
}

namespace {

/// True when c lies on the closed segment ab, given that a, b, c are collinear.
bool within_segment_box(Vec2 a, Vec2 b, Vec2 c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

int sign(double v) {
  return (v > 0.0) - (v < 0.0);
}

/// True when closed segments ab and cd share at least one point.
bool segments_touch(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const int o1 = sign(orient(a, b, c)), o2 = sign(orient(a, b, d));
  const int o3 = sign(orient(c, d, a)), o4 = sign(orient(c, d, b));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && within_segment_box(a, b, c)) return true;
  if (o2 == 0 && within_segment_box(a, b, d)) return true;
  if (o3 == 0 && within_segment_box(c, d, a)) return true;
  if (o4 == 0 && within_segment_box(c, d, b)) return true;
  return false;
}

}  // namespace

std::optional<std::string> polygon_defect(std::span<const Vec2> v) {
  const size_t n = v.size();
  if (n < 3) return "a polygon needs at least 3 vertices, found " + std::to_string(n);
  for (Vec2 p : v) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return "vertex coordinates must be finite";
  }
  for (size_t i = 0; i < n; ++i) {
    if (v[i] == v[(i + 1) % n]) {
      return "vertices " + std::to_string(i + 1) + " and " + std::to_string((i + 1) % n + 1) +
             " coincide";
    }
  }
  if (signed_area(v) == 0.0) return "the polygon has zero area";
  // Simple: non-adjacent edges share no point; adjacent edges share only their common vertex
  // (they must not fold back over each other).
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % n];
    for (size_t j = i + 1; j < n; ++j) {
      const Vec2 c = v[j], d = v[(j + 1) % n];
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      bool bad = false;
      if (!adjacent) {
        bad = segments_touch(a, b, c, d);
      } else {
        // Shared vertex s; the other two endpoints p (of edge i) and q (of edge j).
        const Vec2 s = (j == i + 1) ? b : a;
        const Vec2 p = (j == i + 1) ? a : b;
        const Vec2 q = (j == i + 1) ? d : c;
        bad = orient(s, p, q) == 0.0 && dot(p - s, q - s) > 0.0;  // collinear, same direction
      }
      if (bad) {
        return "edges " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
               " intersect: the polygon is not simple";
      }
    }
  }
  return std::nullopt;
}

bool strictly_inside(std::span<const Vec2> poly, Vec2 p) {
  bool inside = false;
  for (size_t i = 0, n = poly.size(), j = n - 1; i < n; j = i++) {
    const Vec2 a = poly[j], b = poly[i];
    if (orient(a, b, p) == 0.0 && within_segment_box(a, b, p)) return false;  // on the boundary
    // Crossing number with the half-open rule on y, so a vertex is counted once.
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x_at = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x_at) inside = !inside;
    }
  }
  return inside;
}

double intersection_area(std::span<const Vec2> subject, std::span<const Vec2> convex) {
  std::vector<Vec2> current(subject.begin(), subject.end());
  std::vector<Vec2> next;
  const double orientation = signed_area(convex) > 0.0 ? 1.0 : -1.0;
  for (size_t i = 0, n = convex.size(); i < n && !current.empty(); ++i) {
    const Vec2 a = convex[i], b = convex[(i + 1) % n];
    // Keep the side of the clip edge where the convex polygon lies.
    auto side = [&](Vec2 p) { return orientation * orient(a, b, p); };
    next.clear();
    for (size_t k = 0, m = current.size(); k < m; ++k) {
      const Vec2 p = current[k], q = current[(k + 1) % m];
      const double sp = side(p), sq = side(q);
      if (sp >= 0.0) next.push_back(p);
      if ((sp > 0.0 && sq < 0.0) || (sp < 0.0 && sq > 0.0)) {
        next.push_back(p + (sp / (sp - sq)) * (q - p));
      }
    }
    current.swap(next);
  }
  return current.size() < 3 ? 0.0 : std::abs(signed_area(current));
}

bool convex_overlaps(std::span<const Vec2> convex, const Aabb& convex_bounds,
                     std::span<const Vec2> polygon, const Aabb& polygon_bounds) {
  if (!convex_bounds.interiors_overlap(polygon_bounds)) return false;
  const size_t n = convex.size(), m = polygon.size();
  // A degenerate contact (a vertex on the other's edge, collinear edges) needs some orientation
  // to be exactly zero; without one, every boundary intersection is a proper crossing.
  bool degenerate = false;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = convex[i], b = convex[(i + 1) % n];
    for (size_t j = 0; j < m; ++j) {
      const Vec2 c = polygon[j], d = polygon[(j + 1) % m];
      const double o1 = orient(a, b, c), o2 = orient(a, b, d);
      const double o3 = orient(c, d, a), o4 = orient(c, d, b);
      if (((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0)) &&
          ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0))) {
        return true;
      }
      degenerate |= (o1 == 0.0) | (o2 == 0.0) | (o3 == 0.0) | (o4 == 0.0);
    }
  }
  for (Vec2 p : polygon) {
    if (strictly_inside(convex, p)) return true;
  }
  for (Vec2 p : convex) {
    if (strictly_inside(polygon, p)) return true;
  }
  // No crossing and no vertex strictly inside: in general position the interiors are disjoint.
  // Degenerate contacts (coincident edges, a diagonal along an edge) are decided by area.
  if (!degenerate) return false;
  return intersection_area(polygon, convex) > 1e-9 * std::abs(signed_area(convex));
}

Polygon::Polygon(std::vector<Vec2> vs, bool is_beacon)
    : vertices(std::move(vs)), bounds(bounds_of(vertices)), beacon(is_beacon) {}

}  // namespace scout
