#include "core/world/obstacle_bitmap.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"

namespace scout {

std::size_t ObstacleBitmap::obstacle_pixels() const {
  return static_cast<std::size_t>(std::count(obstacle.begin(), obstacle.end(), std::uint8_t{1}));
}

std::vector<Segment> pixel_outline(const ObstacleBitmap& bitmap) {
  std::vector<Segment> out;
  // Along each pixel edge line, a unit edge is on the boundary when the pixels on its two sides
  // differ; its direction keeps the obstacle on the left. A run of unit edges of the same
  // direction is one segment. Where the direction flips without a gap (two pixels touching at a
  // corner) the run ends, so that corner ends two segments on this line, as it must.
  for (int b = 0; b <= bitmap.rows; ++b) {
    const double y = bitmap.y_edge(b);
    int run_start = 0, run_kind = 0;  // kind: +1 obstacle above (east), −1 below (west)
    for (int i = 0; i <= bitmap.columns; ++i) {
      int kind = 0;
      if (i < bitmap.columns) {
        const bool below = bitmap.at(i, b - 1), above = bitmap.at(i, b);
        kind = below == above ? 0 : (above ? 1 : -1);
      }
      if (kind == run_kind) continue;
      if (run_kind > 0) out.push_back({{bitmap.x_edge(run_start), y}, {bitmap.x_edge(i), y}});
      if (run_kind < 0) out.push_back({{bitmap.x_edge(i), y}, {bitmap.x_edge(run_start), y}});
      run_start = i;
      run_kind = kind;
    }
  }
  for (int i = 0; i <= bitmap.columns; ++i) {
    const double x = bitmap.x_edge(i);
    int run_start = 0, run_kind = 0;  // kind: +1 obstacle on the left (north), −1 right (south)
    for (int b = 0; b <= bitmap.rows; ++b) {
      int kind = 0;
      if (b < bitmap.rows) {
        const bool left = bitmap.at(i - 1, b), right = bitmap.at(i, b);
        kind = left == right ? 0 : (left ? 1 : -1);
      }
      if (kind == run_kind) continue;
      if (run_kind > 0) out.push_back({{x, bitmap.y_edge(run_start)}, {x, bitmap.y_edge(b)}});
      if (run_kind < 0) out.push_back({{x, bitmap.y_edge(b)}, {x, bitmap.y_edge(run_start)}});
      run_start = b;
      run_kind = kind;
    }
  }
  return out;
}

std::optional<double> pixel_ray(const ObstacleBitmap& m, Vec2 o, Vec2 d, Vec2 inv, double t_stop) {
  const double inf = std::numeric_limits<double>::infinity();
  const double inv_r = 1.0 / m.resolution;
  // Truncation is floor for the non-negative offsets of an origin in the extent.
  int i = std::clamp(static_cast<int>((o.x - m.origin.x) * inv_r), 0, m.columns - 1);
  int b = std::clamp(static_cast<int>((o.y - m.origin.y) * inv_r), 0, m.rows - 1);
  const int si = d.x > 0.0 ? 1 : -1, sb = d.y > 0.0 ? 1 : -1;
  const int next_i = d.x > 0.0 ? 1 : 0, next_b = d.y > 0.0 ? 1 : 0;
  // A ray along a pixel edge line grazes the closed squares on both sides of it: the row below
  // (column left of) the one it walks in is checked too.
  const int graze_b = d.y == 0.0 && b > 0 && o.y == m.y_edge(b) ? -1 : 0;
  const int graze_i = d.x == 0.0 && i > 0 && o.x == m.x_edge(i) ? -1 : 0;
  const auto stride = static_cast<std::ptrdiff_t>(m.columns);
  const std::uint8_t* cell = m.obstacle.data() + b * stride + i;
  const std::ptrdiff_t graze = graze_b * stride + graze_i;
  double t = 0.0;
  for (;;) {
    if (*cell != 0 || (graze != 0 && cell[graze] != 0)) return t;
    const double tx = d.x != 0.0 ? (m.x_edge(i + next_i) - o.x) * inv.x : inf;
    const double ty = d.y != 0.0 ? (m.y_edge(b + next_b) - o.y) * inv.y : inf;
    if (tx < ty) {
      t = tx;
      i += si;
      cell += si;
    } else if (ty < tx) {
      t = ty;
      b += sb;
      cell += sb * stride;
    } else {
      // Through a pixel corner: the two pixels beside the diagonal one are touched there too.
      t = tx;
      if (t > t_stop) return std::nullopt;
      if ((m.at(i + si, b) || m.at(i, b + sb))) return t;
      i += si;
      b += sb;
      cell += si + sb * stride;
    }
    if (t > t_stop || static_cast<unsigned>(i) >= static_cast<unsigned>(m.columns) ||
        static_cast<unsigned>(b) >= static_cast<unsigned>(m.rows)) {
      return std::nullopt;
    }
  }
}

PixelCollider::PixelCollider(const ObstacleBitmap& bitmap)
    : columns_(bitmap.columns),
      rows_(bitmap.rows),
      resolution_(bitmap.resolution),
      origin_(bitmap.origin),
      inv_resolution_(1.0 / bitmap.resolution) {
  SCOUT_CHECK(columns_ > 0 && rows_ > 0 && std::isfinite(resolution_) && resolution_ > 0);
  SCOUT_CHECK(bitmap.obstacle.size() ==
              static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_));
  const auto stride = static_cast<std::size_t>(columns_) + 1;
  prefix_.assign(stride * static_cast<std::size_t>(rows_), 0);
  for (int b = 0; b < rows_; ++b) {
    std::uint32_t* row = prefix_.data() + static_cast<std::size_t>(b) * stride;
    const std::uint8_t* pixels =
        bitmap.obstacle.data() + static_cast<std::size_t>(b) * static_cast<std::size_t>(columns_);
    for (int i = 0; i < columns_; ++i) row[i + 1] = row[i] + pixels[i];
  }
}

bool PixelCollider::overlaps(std::span<const Vec2> convex, const Aabb& bounds) const {
  const auto clamp_index = [](double v, int n) {
    return static_cast<int>(std::clamp(v, -1.0, static_cast<double>(n)));
  };
  const int b0 =
      std::max(0, clamp_index(std::floor((bounds.min.y - origin_.y) * inv_resolution_), rows_) - 1);
  const int b1 = std::min(
      rows_ - 1, clamp_index(std::floor((bounds.max.y - origin_.y) * inv_resolution_), rows_) + 1);
  const auto stride = static_cast<std::size_t>(columns_) + 1;
  const std::size_t n = convex.size();
  for (int b = b0; b <= b1; ++b) {
    // The polygon's interior meets the row's open band exactly when their open y-ranges do.
    const double y0 = std::max(y_edge(b), bounds.min.y), y1 = std::min(y_edge(b + 1), bounds.max.y);
    if (!(y0 < y1)) continue;
    // x-range of the polygon clipped to y0 ≤ y ≤ y1: its vertices within, and its edges'
    // crossings of the two lines.
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 p = convex[k], q = convex[(k + 1) % n];
      if (p.y >= y0 && p.y <= y1) {
        lo = std::min(lo, p.x);
        hi = std::max(hi, p.x);
      }
      for (const double y : {y0, y1}) {
        if ((p.y - y) * (q.y - y) < 0.0) {
          const double x = p.x + (q.x - p.x) * ((y - p.y) / (q.y - p.y));
          lo = std::min(lo, x);
          hi = std::max(hi, x);
        }
      }
    }
    if (!(lo < hi)) continue;
    // The pixels with x_edge(i) < hi and x_edge(i + 1) > lo.
    int i0 = clamp_index(std::floor((lo - origin_.x) * inv_resolution_), columns_) - 1;
    while (i0 < columns_ && x_edge(i0 + 1) <= lo) ++i0;
    int i1 = clamp_index(std::floor((hi - origin_.x) * inv_resolution_), columns_) + 1;
    while (i1 >= 0 && x_edge(i1) >= hi) --i1;
    i0 = std::max(i0, 0);
    i1 = std::min(i1, columns_ - 1);
    if (i0 > i1) continue;
    const std::uint32_t* row = prefix_.data() + static_cast<std::size_t>(b) * stride;
    if (row[i1 + 1] != row[i0]) return true;
  }
  return false;
}

PixelCaster::PixelCaster(const ObstacleBitmap& bitmap)
    : bitmap_(&bitmap),
      columns_(bitmap.columns),
      rows_(bitmap.rows),
      stride_(static_cast<std::ptrdiff_t>(bitmap.columns) + 2),
      inv_resolution_(1.0 / bitmap.resolution) {
  SCOUT_CHECK(columns_ > 0 && rows_ > 0 && std::isfinite(bitmap.resolution) &&
              bitmap.resolution > 0);
  SCOUT_CHECK(bitmap.obstacle.size() ==
              static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_));
  cells_.assign(static_cast<std::size_t>(stride_) * (static_cast<std::size_t>(rows_) + 2),
                kOutside);
  for (int b = 0; b < rows_; ++b) {
    for (int i = 0; i < columns_; ++i) cells_[index(i, b)] = bitmap.at(i, b) ? kObstacle : kFree;
  }
  // How far the summed row (column) position may be from the true line's, in pixels, plus how
  // far pixel_ray's crossing times may be from the true ones, as a distance across the line:
  // each coordinate origin + k·r, its difference to the ray's origin and the times round by a
  // few units u = 2⁻⁵³ of the largest coordinate M, at most 20·u·M/r in all; the position
  // starts within a few u·M/r and each of at most (columns + 4) sums adds u·(rows + 4) (or the
  // other way round). Doubled, with room to spare.
  const double largest =
      std::max({std::abs(bitmap.origin.x), std::abs(bitmap.origin.y),
                std::abs(bitmap.x_edge(columns_)), std::abs(bitmap.y_edge(rows_))});
  const double u = std::ldexp(1.0, -53);
  near_edge_ =
      2.0 * u *
      (40.0 * (largest + 1.0) * inv_resolution_ +
       2.0 * (static_cast<double>(columns_) + 4.0) * (static_cast<double>(rows_) + 4.0) + 16.0);
  // The fixed-point loop truncates its start and its slope once each, below a unit, and sums
  // the slope at most (columns or rows) + 8 times: each sum drifts below a unit more.
  const double units =
      std::ceil(std::ldexp(near_edge_, 32)) + static_cast<double>(std::max(columns_, rows_)) + 12.0;
  fixed_ok_ = units < std::ldexp(1.0, 30);
  near_fixed_ = fixed_ok_ ? static_cast<std::uint32_t>(units) : 0;
}

std::optional<double> PixelCaster::cast(Vec2 o, Vec2 d, Vec2 inv, double t_stop) const {
  // Along a row or column there is nothing to choose: pixel_ray as it is.
  if (d.x == 0.0 || d.y == 0.0) return pixel_ray(*bitmap_, o, d, inv, t_stop);
  const ObstacleBitmap& m = *bitmap_;
  // pixel_ray's start.
  const int i0 =
      std::clamp(static_cast<int>((o.x - m.origin.x) * inv_resolution_), 0, columns_ - 1);
  const int b0 = std::clamp(static_cast<int>((o.y - m.origin.y) * inv_resolution_), 0, rows_ - 1);
  // Column by column along the major axis u (row by row when the ray is steeper than 45°), the
  // other axis v: with |dv/du| ≤ 1 the ray is in one or two pixels of each column, the rows it
  // is in when it enters and leaves. v is summed in pixels (plus 2, so truncation is floor down
  // to row −1, the frame). Where it leaves a column farther from a row edge than the sum can
  // drift (near_fixed_ units: near_edge_ and the fixed point's truncations), the
  // pixel walk leaves it in the same row (its exact times order the crossings as the line
  // does), so both pixels are its pixels, and whole columns pass with no comparison of times.
  // At the first column with an obstacle or the frame in it, near a pixel corner, or near
  // t_stop, the walk goes on pixel by pixel from that column's first pixel, which it is in.
  const bool x_major = std::abs(d.x) >= std::abs(d.y);
  const double du = x_major ? d.x : d.y, dv = x_major ? d.y : d.x;
  const double pu =
      x_major ? (o.x - m.origin.x) * inv_resolution_ : (o.y - m.origin.y) * inv_resolution_;
  const double pv =
      x_major ? (o.y - m.origin.y) * inv_resolution_ : (o.x - m.origin.x) * inv_resolution_;
  const int su = du > 0.0 ? 1 : -1, sv = dv > 0.0 ? 1 : -1;
  const int u0 = x_major ? i0 : b0, v0 = x_major ? b0 : i0;
  const std::ptrdiff_t step_u = x_major ? su : su * stride_;
  const std::ptrdiff_t per_v = x_major ? stride_ : 1;
  const double slope = dv / std::abs(du);
  const double exit_u = static_cast<double>(u0 + (su > 0 ? 1 : 0));
  double v = pv + 2.0 + std::abs(exit_u - pu) * slope;
  // Columns whose exit lies half a pixel or more before t_stop (t_stop may be infinite).
  const int n_u = x_major ? columns_ : rows_;
  const double u_stop =
      std::clamp(pu + static_cast<double>(su) * t_stop * std::abs(du) * inv_resolution_, -4.0,
                 static_cast<double>(n_u) + 4.0);
  // Going up: the last k with k + 1 ≤ u_stop − 0.5, floor(u_stop − 1.5); going down, the last
  // k ≥ u_stop + 0.5: floor(u_stop + 0.5) + 1, one fewer when u_stop + 0.5 is a whole number.
  // Truncation is floor for the values shifted by 8, all positive.
  const int last =
      su > 0 ? static_cast<int>(u_stop - 1.5 + 8.0) - 8 : static_cast<int>(u_stop + 0.5 + 8.0) - 7;
  int columns_left = su > 0 ? last - u0 + 1 : u0 - last + 1;
  int k = u0, row = v0;
  const std::uint8_t* cell = cells_.data() + index(i0, b0);
  // The first column's exit row is one step from the start's at most; otherwise (rounding at a
  // row edge) the pixel walk decides from the start.
  const int first_dv = static_cast<int>(v) - 2 - v0;
  if (first_dv != 0 && first_dv != sv) columns_left = 0;
  if (!fixed_ok_) columns_left = 0;
  // v in fixed point (v ≥ 1 while the loop runs: below, row −1 is the frame): the summed
  // position's integer part is the row (shifted by 2), its fraction within near_fixed_ units of
  // 0 or 1 is near a row edge.
  constexpr double kUnit = 4294967296.0;  // 2³²
  std::int64_t v_fixed = static_cast<std::int64_t>(v * kUnit);
  const auto slope_fixed = static_cast<std::int64_t>(slope * kUnit);
  const std::uint32_t near_band = 2 * near_fixed_;
  for (; columns_left > 0; --columns_left) {
    const int out_shifted = static_cast<int>(v_fixed >> 32);
    const std::uint8_t* out = cell + (out_shifted - 2 - row) * per_v;
    const bool near =
        static_cast<std::uint32_t>(static_cast<std::uint32_t>(v_fixed) + near_fixed_) < near_band;
    if ((*cell | *out) != 0 || near) {
      if (near) break;
      // The obstacle or the frame is in this column, which the ray enters at its first pixel
      // and leaves in its last: the pixel walk's first nonzero pixel is the one.
      if (*cell == kOutside) return std::nullopt;
      if (*cell == kObstacle) return entry_time(o, inv, x_major, k, su, u0);
      if (*out == kOutside) return std::nullopt;
      const int edge = row + (sv > 0 ? 1 : 0);
      return x_major ? (m.y_edge(edge) - o.y) * inv.y : (m.x_edge(edge) - o.x) * inv.x;
    }
    row = out_shifted - 2;
    cell = out + step_u;
    k += su;
    v_fixed += slope_fixed;
  }
  const int i = x_major ? k : row, b = x_major ? row : k;
  return walk(o, d, inv, t_stop, i, b, entry_time(o, inv, x_major, k, su, u0));
}

double PixelCaster::entry_time(Vec2 o, Vec2 inv, bool x_major, int k, int su, int u0) const {
  if (k == u0) return 0.0;
  const int edge = k + (su > 0 ? 0 : 1);
  return x_major ? (bitmap_->x_edge(edge) - o.x) * inv.x : (bitmap_->y_edge(edge) - o.y) * inv.y;
}

std::optional<double> PixelCaster::walk(Vec2 o, Vec2 d, Vec2 inv, double t_stop, int i, int b,
                                        double t) const {
  // pixel_ray's steps on the framed pixels, from pixel (i, b) entered at time t.
  const ObstacleBitmap& m = *bitmap_;
  const int si = d.x > 0.0 ? 1 : -1, sb = d.y > 0.0 ? 1 : -1;
  const int next_i = d.x > 0.0 ? 1 : 0, next_b = d.y > 0.0 ? 1 : 0;
  const std::ptrdiff_t step_b = sb * stride_;
  const std::uint8_t* cell = cells_.data() + index(i, b);
  for (;;) {
    if (*cell == kOutside) return std::nullopt;
    if (*cell == kObstacle) return t;
    const double tx = (m.x_edge(i + next_i) - o.x) * inv.x;
    const double ty = (m.y_edge(b + next_b) - o.y) * inv.y;
    if (tx < ty) {
      t = tx;
      i += si;
      cell += si;
    } else if (ty < tx) {
      t = ty;
      b += sb;
      cell += step_b;
    } else {
      t = tx;
      if (t > t_stop) return std::nullopt;
      if (cell[si] == kObstacle || cell[step_b] == kObstacle) return t;
      i += si;
      b += sb;
      cell += si + step_b;
    }
    if (t > t_stop) return std::nullopt;
  }
}

}  // namespace scout
