#include "core/world/scan_fan.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "core/check.h"

namespace scout {

void FanRays::bucket() {
  bucket_start.fill(0);
  const std::size_t n = dir.size();
  bucket_of_ray.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (alone[k] != 0) continue;
    const int b = bucket_of(pseudo_angle(dir[k]));
    bucket_of_ray[k] = static_cast<std::int16_t>(b);
    ++bucket_start[b + 1];
  }
  for (int b = 0; b < kBuckets; ++b) bucket_start[b + 1] += bucket_start[b];
  order.resize(bucket_start[kBuckets]);
  std::array<std::uint32_t, kBuckets> fill{};
  std::copy(bucket_start.begin(), bucket_start.end() - 1, fill.begin());
  for (std::size_t k = 0; k < n; ++k) {
    if (alone[k] == 0) order[fill[bucket_of_ray[k]]++] = static_cast<std::uint32_t>(k);
  }
}

SegmentTiles::SegmentTiles(std::span<const Aabb> boxes, const Aabb& box, double tile)
    : origin_(box.min), segments_(boxes.size()) {
  SCOUT_CHECK(std::isfinite(tile) && tile > 0);
  const double w = std::max(box.max.x - box.min.x, 1e-9);
  const double h = std::max(box.max.y - box.min.y, 1e-9);
  nx_ = static_cast<int>(std::clamp(std::ceil(w / tile), 1.0, 4096.0));
  ny_ = static_cast<int>(std::clamp(std::ceil(h / tile), 1.0, 4096.0));
  tile_ = std::max({tile, w / nx_, h / ny_});
  inv_tile_ = 1.0 / tile_;
  const double margin = 1e-7 * tile_;
  const auto cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<std::uint32_t> counts(cells + 1, 0);
  const auto index = [&](double v, double o, int n) {
    return static_cast<int>(std::clamp(std::floor((v - o) * inv_tile_), 0.0, n - 1.0));
  };
  const auto for_each_tile = [&](const Aabb& b, auto&& visit) {
    const int i0 = index(b.min.x - margin, origin_.x, nx_),
              i1 = index(b.max.x + margin, origin_.x, nx_);
    const int j0 = index(b.min.y - margin, origin_.y, ny_),
              j1 = index(b.max.y + margin, origin_.y, ny_);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) visit(static_cast<std::size_t>(j) * nx_ + i);
    }
  };
  for (const Aabb& b : boxes) for_each_tile(b, [&](std::size_t c) { ++counts[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) counts[c + 1] += counts[c];
  start_ = counts;
  ids_.resize(start_.back());
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    for_each_tile(boxes[k],
                  [&](std::size_t c) { ids_[counts[c]++] = static_cast<std::uint32_t>(k); });
  }
}

double SegmentTiles::tiles_within(double r) const {
  const double side = std::min(2.0 * r * inv_tile_ + 2.0, static_cast<double>(std::max(nx_, ny_)));
  return side * side;
}

SeenSegments& SeenSegments::fresh(std::size_t count) {
  thread_local SeenSegments seen;
  if (seen.stamp_.size() < count) seen.stamp_.resize(count, 0);
  if (++seen.generation_ == 0) {
    std::fill(seen.stamp_.begin(), seen.stamp_.end(), 0);
    seen.generation_ = 1;
  }
  return seen;
}

bool FanRays::open(Vec2 o, const Aabb& box, const std::vector<double>& reach) const {
  // The nearest point of the box; the rays that may enter it lie between its two silhouette
  // corners as seen from o (the whole circle when o is in it).
  const double dx = std::max({box.min.x - o.x, 0.0, o.x - box.max.x});
  const double dy = std::max({box.min.y - o.y, 0.0, o.y - box.max.y});
  if (dx == 0.0 && dy == 0.0) return true;
  // Less a margin far above the rounding of any hit's time there, relative and absolute.
  const double dist = std::sqrt(dx * dx + dy * dy);
  const double near = dist - 1e-9 * (1.0 + dist + std::abs(o.x) + std::abs(o.y));
  const int rx = o.x < box.min.x ? 0 : (o.x > box.max.x ? 2 : 1);
  const int ry = o.y < box.min.y ? 0 : (o.y > box.max.y ? 2 : 1);
  // Per region (rx, ry), the silhouette corners as (x of max?, y of max?) pairs.
  static constexpr int kCorners[3][3][4] = {{{1, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 1, 1}},
                                            {{0, 0, 1, 0}, {0, 0, 0, 0}, {0, 1, 1, 1}},
                                            {{0, 0, 1, 1}, {1, 0, 1, 1}, {1, 0, 0, 1}}};
  const int* c = kCorners[rx][ry];
  const Vec2 a{c[0] ? box.max.x : box.min.x, c[1] ? box.max.y : box.min.y};
  const Vec2 b{c[2] ? box.max.x : box.min.x, c[3] ? box.max.y : box.min.y};
  bool any = false;
  towards(a - o, b - o, [&](std::uint32_t k) { return any = !(reach[k] < near); });
  return any;
}

namespace {
/// Tiles of this many pixels a side list a map's boundary.
constexpr int kPixelTile = 8;

}  // namespace

namespace {
/// The least double above x ≥ 0 (−0 included), or x when it is +∞: nextafter without the call.
double next_up(double x) {
  if (x == 0.0) return std::numeric_limits<double>::denorm_min();
  if (!(x < std::numeric_limits<double>::infinity())) return x;
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) + 1);
}
}  // namespace

PixelFan::PixelFan(const ObstacleBitmap& bitmap)
    : bitmap_(&bitmap), inv_resolution_(1.0 / bitmap.resolution) {
  SCOUT_CHECK(bitmap.columns > 0 && bitmap.rows > 0 && std::isfinite(bitmap.resolution) &&
              bitmap.resolution > 0);
  tiles_x_ = (bitmap.columns + kPixelTile - 1) / kPixelTile;
  tiles_y_ = (bitmap.rows + kPixelTile - 1) / kPixelTile;
  // pixel_outline's segments lie on pixel edge lines, their ends at pixel corners; the indices
  // are recovered from the coordinates (exact up to a fraction of a pixel). Each is cut where
  // it crosses into another tile; a piece on a tile boundary goes to the tile of its index.
  const auto col = [&](double x) {
    return static_cast<int>(std::lround((x - bitmap.origin.x) * inv_resolution_));
  };
  const auto row = [&](double y) {
    return static_cast<int>(std::lround((y - bitmap.origin.y) * inv_resolution_));
  };
  std::vector<std::pair<std::uint32_t, Side>> pieces;
  for (const Segment& s : pixel_outline(bitmap)) {
    Side side{};
    side.vertical = s.a.x == s.b.x;
    if (side.vertical) {
      side.edge = col(s.a.x);
      side.line = bitmap.x_edge(side.edge);
      side.lo = std::min(row(s.a.y), row(s.b.y));
      side.hi = std::max(row(s.a.y), row(s.b.y));
      // The obstacle is on the segment's left: east when it runs south.
      side.positive = s.b.y < s.a.y;
    } else {
      side.edge = row(s.a.y);
      side.line = bitmap.y_edge(side.edge);
      side.lo = std::min(col(s.a.x), col(s.b.x));
      side.hi = std::max(col(s.a.x), col(s.b.x));
      // North when it runs east.
      side.positive = s.b.x > s.a.x;
    }
    SCOUT_CHECK(side.line == (side.vertical ? s.a.x : s.a.y) && side.lo < side.hi);
    const int across = std::min(side.edge / kPixelTile, (side.vertical ? tiles_x_ : tiles_y_) - 1);
    for (int t = side.lo / kPixelTile; t * kPixelTile < side.hi; ++t) {
      Side piece = side;
      piece.lo = std::max(side.lo, t * kPixelTile);
      piece.hi = std::min(side.hi, (t + 1) * kPixelTile);
      const int i = side.vertical ? across : t, j = side.vertical ? t : across;
      pieces.emplace_back(static_cast<std::uint32_t>(j * tiles_x_ + i), piece);
    }
  }
  const auto tiles = static_cast<std::size_t>(tiles_x_) * static_cast<std::size_t>(tiles_y_);
  tile_start_.assign(tiles + 1, 0);
  for (const auto& p : pieces) ++tile_start_[p.first + 1];
  for (std::size_t c = 0; c < tiles; ++c) tile_start_[c + 1] += tile_start_[c];
  std::vector<std::uint32_t> fill(tile_start_.begin(), tile_start_.end() - 1);
  sides_.resize(pieces.size());
  for (const auto& p : pieces) sides_[fill[p.first]++] = p.second;
}

double PixelFan::tiles_within(double r) const {
  const double side = std::min(2.0 * r * inv_resolution_ / kPixelTile + 2.0,
                               static_cast<double>(std::max(tiles_x_, tiles_y_)));
  return side * side;
}

void PixelFan::cast(Vec2 o, const FanRays& rays, double reach, std::vector<double>& t_out) const {
  const ObstacleBitmap& m = *bitmap_;
  const std::size_t n = rays.dir.size();
  t_out.resize(n);
  // The best crossing so far: below the first double above the ray's stop, so that a crossing at
  // exactly stop counts (pixel_ray reports t ≤ t_stop).
  for (std::size_t k = 0; k < n; ++k) t_out[k] = next_up(rays.stop[k]);
  // pixel_ray's start pixel.
  const int i0 =
      std::clamp(static_cast<int>((o.x - m.origin.x) * inv_resolution_), 0, m.columns - 1);
  const int b0 = std::clamp(static_cast<int>((o.y - m.origin.y) * inv_resolution_), 0, m.rows - 1);
  if (m.at(i0, b0)) {
    // The walk's first test: every ray measures 0 there.
    for (std::size_t k = 0; k < n; ++k) t_out[k] = 0.0;
  } else {
    // The tiles of the pixels within reach of the origin.
    const double margin = 1e-7 * m.resolution;
    const auto tile_of = [&](double v, double corner, int pixels) {
      const double p = std::clamp(std::floor((v - corner) * inv_resolution_), 0.0,
                                  static_cast<double>(pixels - 1));
      return static_cast<int>(p) / kPixelTile;
    };
    const int i_lo = tile_of(o.x - reach, m.origin.x, m.columns);
    const int i_hi = tile_of(o.x + reach, m.origin.x, m.columns);
    const int j_lo = tile_of(o.y - reach, m.origin.y, m.rows);
    const int j_hi = tile_of(o.y + reach, m.origin.y, m.rows);
    for_each_ring(i0 / kPixelTile, b0 / kPixelTile, i_lo, i_hi, j_lo, j_hi, [&](int ti, int tj) {
      const std::size_t c = static_cast<std::size_t>(tj) * static_cast<std::size_t>(tiles_x_) +
                            static_cast<std::size_t>(ti);
      const std::uint32_t first = tile_start_[c], last = tile_start_[c + 1];
      if (first == last) return;
      const Aabb box{{m.x_edge(ti * kPixelTile) - margin, m.y_edge(tj * kPixelTile) - margin},
                     {m.x_edge(std::min((ti + 1) * kPixelTile, m.columns)) + margin,
                      m.y_edge(std::min((tj + 1) * kPixelTile, m.rows)) + margin}};
      // The origin's tile and its neighbours are always worth reading.
      if (std::max(std::abs(ti - i0 / kPixelTile), std::abs(tj - b0 / kPixelTile)) > 1 &&
          !rays.open(o, box, t_out)) {
        return;
      }
      for (std::uint32_t id = first; id < last; ++id) {
        const Side& s = sides_[id];
        // Only rays moving towards the obstacle side cross into it, and only an edge line ahead
        // of the start pixel is crossed at all: going +x, column edges i0 + 1, i0 + 2, …; going
        // −x, edges i0, i0 − 1, … (likewise rows).
        const int start = s.vertical ? i0 : b0;
        if (s.positive ? s.edge <= start : s.edge > start) continue;
        // The axis the segment's line crosses (u) and the other one (v), along which the walk's
        // pixel at the crossing is counted: its v-edge crossings before time t.
        const double ou = s.vertical ? o.x : o.y, ov = s.vertical ? o.y : o.x;
        const double v_origin = s.vertical ? m.origin.y : m.origin.x;
        const int v0 = s.vertical ? b0 : i0;
        const auto v_edge = [&](int l) { return s.vertical ? m.y_edge(l) : m.x_edge(l); };
        const double n_v = static_cast<double>(s.vertical ? m.rows : m.columns);
        // The piece's ends, for its angular span.
        const Vec2 a = s.vertical ? Vec2{s.line, m.y_edge(s.lo)} : Vec2{m.x_edge(s.lo), s.line};
        const Vec2 b = s.vertical ? Vec2{s.line, m.y_edge(s.hi)} : Vec2{m.x_edge(s.hi), s.line};
        rays.towards(a - o, b - o, [&](std::uint32_t k) {
          const Vec2 d = rays.dir[k], inv = rays.inv[k];
          const double du = s.vertical ? d.x : d.y;
          if ((du > 0.0) != s.positive) return;
          const double t = (s.line - ou) * (s.vertical ? inv.x : inv.y);
          if (!(t < t_out[k])) return;
          const double dv = s.vertical ? d.y : d.x, iv = s.vertical ? inv.y : inv.x;
          // The v-edge crossing times T(l) = (v_edge(l) − ov)·iv, as the walk computes them.
          const auto time = [&](int l) { return (v_edge(l) - ov) * iv; };
          // A start near the pixel the line of the ray is in at t, then the exact one.
          int l = static_cast<int>(
              std::clamp(std::floor((ov + t * dv - v_origin) * inv_resolution_), -2.0, n_v + 2.0));
          int before;          // the walk's pixel (along v) just before the crossing
          double corner_time;  // the walk's next v-edge crossing
          if (dv > 0.0) {
            // T increases with l: the largest l with T(l) < t, at least v0.
            while (time(l + 1) < t) ++l;
            while (time(l) >= t) --l;
            before = std::max(v0, l);
            corner_time = time(before + 1);
          } else {
            // T decreases with l: the smallest l with T(l) < t; the walk has crossed edges
            // v0, v0 − 1, …, l, so it is in l − 1, at most v0.
            while (time(l) >= t) ++l;
            while (time(l - 1) < t) --l;
            before = std::min(v0, l - 1);
            corner_time = time(before);
          }
          // Both crossings at once: the walk steps diagonally through the pixel corner.
          const bool corner = corner_time == t;
          const int next = before + (dv > 0.0 ? 1 : -1);
          // Straight across into an obstacle pixel of the segment; at a corner the walk also
          // tests the pixel beside it across this line and enters the diagonal one, and reports
          // its x crossing's time (equal, but −0 where the y one is +0).
          if ((before >= s.lo && before < s.hi) || (corner && next >= s.lo && next < s.hi)) {
            t_out[k] = corner && !s.vertical ? corner_time : t;
          }
        });
      }
    });
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!(t_out[k] <= rays.stop[k])) t_out[k] = std::numeric_limits<double>::infinity();
  }
}

EdgeFan::EdgeFan(std::span<const Polygon> obstacles, const Aabb& box) {
  std::vector<Aabb> boxes;
  for (std::uint32_t o = 0; o < obstacles.size(); ++o) {
    const auto& v = obstacles[o].vertices;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec2 a = v[k], b = v[(k + 1) % v.size()];
      edges_.push_back({a, b - a, o, obstacles[o].beacon});
      boxes.push_back(
          {{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}});
    }
  }
  // About one tile per edge over the box, at least 1/64 of its larger side.
  const double w = std::max(box.max.x - box.min.x, 1e-9), h = std::max(box.max.y - box.min.y, 1e-9);
  const double tile = std::max(std::sqrt(w * h / std::max(1.0, static_cast<double>(edges_.size()))),
                               std::max(w, h) / 1024.0);
  tiles_ = SegmentTiles(boxes, box, tile);
}

void EdgeFan::cast(Vec2 o, const FanRays& rays, std::span<const double> limit, double reach,
                   std::vector<RayHit>& best, std::vector<double>& second) const {
  const std::size_t n = rays.dir.size();
  const double inf = std::numeric_limits<double>::infinity();
  best.assign(n, RayHit{inf, 0, false});
  second.assign(limit.begin(), limit.begin() + static_cast<std::ptrdiff_t>(n));
  SeenSegments& seen = SeenSegments::fresh(edges_.size());
  tiles_.rings(o, reach, [&](const Aabb& box, std::span<const std::uint32_t> ids) {
    if (!rays.open(o, box, second)) return;
    for (const std::uint32_t id : ids) {
      if (!seen.first(id)) continue;
      const Edge& edge = edges_[id];
      const Vec2 ao = edge.a - o;
      rays.towards(ao, ao + edge.e, [&](std::uint32_t k) {
        const Vec2 dir = rays.dir[k];
        // The single cast's own hit time (edge_hit); nothing at or beyond the second nearest
        // can come first or second.
        const std::optional<double> hit = edge_hit(ao, dir, edge.e, second[k]);
        if (!hit) return;
        const double t = *hit;
        // Nothing at or beyond the second nearest (never beyond the limit) changes either.
        if (!(t < second[k])) return;
        if (t < best[k].distance) {
          second[k] = std::min(second[k], best[k].distance);
          best[k] = RayHit{t, edge.obstacle, edge.beacon};
        } else {
          second[k] = t;
        }
      });
    }
  });
}

}  // namespace scout
