#include "oracle.h"

#include <algorithm>
#include <cmath>

namespace scout::oracle {

std::optional<long double> brute_ray(const std::vector<Ring>& rings, Vec2 o, Vec2 d) {
  std::optional<long double> best;
  for (const Ring& r : rings) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      const Vec2 a = r[k], b = r[(k + 1) % r.size()];
      const long double ex = (long double)b.x - a.x, ey = (long double)b.y - a.y;
      const long double rx = (long double)a.x - o.x, ry = (long double)a.y - o.y;
      const long double det = (long double)d.y * ex - (long double)d.x * ey;
      long double t;
      if (det == 0) {
        if (rx * d.y - ry * d.x != 0) continue;
        const long double ta = rx * d.x + ry * d.y;
        const long double tb = ((long double)b.x - o.x) * d.x + ((long double)b.y - o.y) * d.y;
        if (std::max(ta, tb) < 0) continue;
        t = std::max(0.0L, std::min(ta, tb));
      } else {
        t = (ry * ex - rx * ey) / det;
        const long double u = ((long double)d.x * ry - (long double)d.y * rx) / det;
        if (t < 0 || u < 0 || u > 1) continue;
      }
      if (!best || t < *best) best = t;
    }
  }
  return best;
}

namespace {
long double orient_l(Vec2 a, Vec2 b, Vec2 c) {
  return ((long double)b.x - a.x) * ((long double)c.y - a.y) -
         ((long double)b.y - a.y) * ((long double)c.x - a.x);
}
bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
}  // namespace

bool closed_segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const long double d1 = orient_l(c, d, a), d2 = orient_l(c, d, b);
  const long double d3 = orient_l(a, b, c), d4 = orient_l(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
         (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
}

int winding_number(const Ring& ring, Vec2 p) {
  int w = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
    if (a.y <= p.y) {
      if (b.y > p.y && orient_l(a, b, p) > 0) ++w;
    } else if (b.y <= p.y && orient_l(a, b, p) < 0) {
      --w;
    }
  }
  return w;
}

bool closed_regions_meet(const Ring& convex, const Ring& ring) {
  for (std::size_t i = 0; i < convex.size(); ++i) {
    for (std::size_t j = 0; j < ring.size(); ++j) {
      if (closed_segments_meet(convex[i], convex[(i + 1) % convex.size()], ring[j],
                               ring[(j + 1) % ring.size()])) {
        return true;
      }
    }
  }
  if (winding_number(ring, convex[0]) != 0) return true;
  return winding_number(convex, ring[0]) != 0;
}

Ring rectangle(Vec2 c, double heading, double along, double across) {
  const long double ca = std::cos((long double)heading), sa = std::sin((long double)heading);
  Ring r;
  for (auto [u, v] : {std::pair{1, -1}, {1, 1}, {-1, 1}, {-1, -1}}) {
    const long double x = u * along / 2.0L, y = v * across / 2.0L;
    r.push_back(
        {static_cast<double>(c.x + x * ca - y * sa), static_cast<double>(c.y + x * sa + y * ca)});
  }
  return r;
}

}  // namespace scout::oracle
