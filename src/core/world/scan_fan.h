#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/world/edge_grid.h"
#include "core/world/obstacle_bitmap.h"

namespace scout {

/// A monotone stand-in for a vector's angle: in [0, 4), increasing with atan2(y, x) taken in
/// [0, 2π) (0 along +x, 1 along +y, 2 along −x, 3 along −y); one division, no trigonometry.
/// `v` must not be zero.
inline double pseudo_angle(Vec2 v) {
  const double p = v.y / (std::abs(v.x) + std::abs(v.y));
  return v.x >= 0.0 ? (v.y >= 0.0 ? p : 4.0 + p) : 2.0 - p;
}

/// The rays of one fan (a scan) from a common origin, with what their casts share: each ray's
/// inverse direction and stop, and the rays sorted into buckets of pseudo-angle so that the rays
/// that may cross a segment are found from the segment's two ends.
struct FanRays {
  static constexpr int kBuckets = 256;

  std::vector<Vec2> dir;
  std::vector<Vec2> inv;            ///< (1/dir.x, 1/dir.y).
  std::vector<double> stop;         ///< Hits beyond are not reported.
  std::vector<std::uint8_t> alone;  ///< 1: not in the buckets, cast on its own.
  std::array<std::uint32_t, kBuckets + 1> bucket_start{};
  std::vector<std::uint32_t> order;         ///< The other rays' indices, bucket by bucket.
  std::vector<std::int16_t> bucket_of_ray;  ///< Scratch: each ray's bucket.

  /// Fills the buckets from dir and alone.
  void bucket();
  /// Calls visit(k) for every ray k in the buckets that may cross the segment from origin + a to
  /// origin + b (a superset: the rays whose pseudo-angle lies within the segment's, one bucket
  /// of slack on either side, or all of them when the segment passes near the origin or points
  /// at it). Each such ray once.
  template <class Visit>
  void towards(Vec2 a, Vec2 b, Visit&& visit) const;
  /// Whether some ray in the buckets that may pass through `box` (rays as towards() finds
  /// them for the box's outline seen from `origin`) has reach[k] beyond the box's distance
  /// from the origin: otherwise nothing in the box can come nearer on any of them.
  bool open(Vec2 origin, const Aabb& box, const std::vector<double>& reach) const;

 private:
  static int bucket_of(double pseudo) {
    const int b = static_cast<int>(pseudo * (kBuckets / 4.0));
    return b < 0 ? 0 : (b >= kBuckets ? kBuckets - 1 : b);
  }
};

template <class Visit>
void FanRays::towards(Vec2 a, Vec2 b, Visit&& visit) const {
  // visit may return bool: true stops.
  using Result = decltype(visit(std::uint32_t{}));
  const double na = std::abs(a.x) + std::abs(a.y), nb = std::abs(b.x) + std::abs(b.y);
  const double c = cross(a, b);
  int first = 0, count = kBuckets;
  // Far from the origin and not nearly in line with it, the segment spans less than 180° and
  // its ends' pseudo-angles bound it; the slack absorbs their rounding many times over.
  if (std::abs(c) > 1e-9 * na * nb && std::min(na, nb) > 1e-9) {
    const double pa = pseudo_angle(c > 0.0 ? a : b), pb = pseudo_angle(c > 0.0 ? b : a);
    first = bucket_of(pa) - 1;
    const int last = bucket_of(pb) + 1;
    count = ((last - first) % kBuckets + kBuckets) % kBuckets + 1;
    if (count > kBuckets) count = kBuckets;
    first = (first + kBuckets) % kBuckets;
  }
  // The rays of buckets first … first + count − 1 (mod kBuckets) are one run of `order`, or two
  // when the range wraps past the last bucket.
  const int end_bucket = first + count;
  const std::uint32_t j0 = bucket_start[first];
  const std::uint32_t j1 =
      end_bucket <= kBuckets ? bucket_start[end_bucket] : bucket_start[kBuckets];
  for (std::uint32_t j = j0; j < j1; ++j) {
    if constexpr (std::is_same_v<Result, bool>) {
      if (visit(order[j])) return;
    } else {
      visit(order[j]);
    }
  }
  if (end_bucket > kBuckets) {
    const std::uint32_t j2 = bucket_start[end_bucket - kBuckets];
    for (std::uint32_t j = 0; j < j2; ++j) {
      if constexpr (std::is_same_v<Result, bool>) {
        if (visit(order[j])) return;
      } else {
        visit(order[j]);
      }
    }
  }
}

/// Segments listed in the square tiles of a box that their bounding boxes meet, so that those
/// near a point are found without a scan of all of them.
class SegmentTiles {
 public:
  SegmentTiles() = default;
  /// Lists each of `count` segments, segment k's bounding box being boxes[k], in the tiles of
  /// side `tile` from box.min that the box (grown by a margin far above rounding) meets.
  SegmentTiles(std::span<const Aabb> boxes, const Aabb& box, double tile);

  /// Calls visit(box, ids) for each tile that meets the square [o − r, o + r] (its box, the
  /// segments listed in it; a segment in several tiles is listed in each), the tiles taken in
  /// rings of growing distance from o's tile, so that nearer segments come first.
  template <class Visit>
  void rings(Vec2 o, double r, Visit&& visit) const;
  /// How many tiles rings(o, r, ·) visits at most.
  double tiles_within(double r) const;
  std::size_t segments() const { return segments_; }

 private:
  Vec2 origin_;
  double tile_ = 1.0;
  double inv_tile_ = 1.0;
  int nx_ = 0;
  int ny_ = 0;
  std::size_t segments_ = 0;
  std::vector<std::uint32_t> start_;  ///< nx·ny + 1 offsets into ids_, row-major.
  std::vector<std::uint32_t> ids_;
};

/// Calls take(i, j) for every tile of [i_lo, i_hi] × [j_lo, j_hi] in rings of growing
/// Chebyshev distance from tile (ic, jc), which lies in that range.
template <class Take>
void for_each_ring(int ic, int jc, int i_lo, int i_hi, int j_lo, int j_hi, Take&& take) {
  const int rings = std::max({ic - i_lo, i_hi - ic, jc - j_lo, j_hi - jc});
  for (int ring = 0; ring <= rings; ++ring) {
    // The ring's bottom and top rows, then its two columns between them, clipped.
    const int i0 = std::max(ic - ring, i_lo), i1 = std::min(ic + ring, i_hi);
    for (const int j : {jc - ring, jc + ring}) {
      if (j >= j_lo && j <= j_hi) {
        for (int i = i0; i <= i1; ++i) take(i, j);
      }
      if (ring == 0) break;
    }
    if (ring == 0) continue;
    const int j0 = std::max(jc - ring + 1, j_lo), j1 = std::min(jc + ring - 1, j_hi);
    for (const int i : {ic - ring, ic + ring}) {
      if (i < i_lo || i > i_hi) continue;
      for (int j = j0; j <= j1; ++j) take(i, j);
    }
  }
}

template <class Visit>
void SegmentTiles::rings(Vec2 o, double r, Visit&& visit) const {
  const double margin = 1e-7 * tile_;
  const auto index = [&](double v, double corner, int n) {
    return static_cast<int>(std::clamp(std::floor((v - corner) * inv_tile_), 0.0, n - 1.0));
  };
  const int i_lo = index(o.x - r - margin, origin_.x, nx_);
  const int i_hi = index(o.x + r + margin, origin_.x, nx_);
  const int j_lo = index(o.y - r - margin, origin_.y, ny_);
  const int j_hi = index(o.y + r + margin, origin_.y, ny_);
  const int ic = index(o.x, origin_.x, nx_), jc = index(o.y, origin_.y, ny_);
  const auto take = [&](int i, int j) {
    const std::size_t c =
        static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i);
    if (start_[c] == start_[c + 1]) return;
    const Aabb box{{origin_.x + i * tile_ - margin, origin_.y + j * tile_ - margin},
                   {origin_.x + (i + 1) * tile_ + margin, origin_.y + (j + 1) * tile_ + margin}};
    visit(box, std::span<const std::uint32_t>(ids_.data() + start_[c], start_[c + 1] - start_[c]));
  };
  for_each_ring(ic, jc, i_lo, i_hi, j_lo, j_hi, take);
}

/// Marks which segments one fan has already crossed: a stamp per segment, per thread (the
/// indexes are shared by every run of a configuration).
class SeenSegments {
 public:
  /// A fresh set over `count` segments.
  static SeenSegments& fresh(std::size_t count);
  /// True the first time for each id.
  bool first(std::uint32_t id) {
    if (stamp_[id] == generation_) return false;
    stamp_[id] = generation_;
    return true;
  }

 private:
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
};

/// A fan of rays cast over a bitmap's pixels at once: for every ray, the number
/// PixelCaster::cast (and so pixel_ray) returns, bit for bit. The map's boundary
/// (pixel_outline) is cut into tiles of 8 × 8 pixels, each tile's pieces stored together; a fan
/// reads the tiles near its origin nearest first, skips a tile that no ray still open reaches,
/// and crosses each piece only with the rays whose angles it spans. A ray meets a piece where
/// pixel_ray's walk would cross it: the walk steps through the pixels in the order of its
/// crossing times (edge − origin)·inv_dir, so the pixel it is in when it crosses the piece's
/// edge line is found from those same times, counted, not from a geometric intersection, and a
/// crossing at a pixel corner (equal times) is the walk's diagonal step. The first such crossing
/// is the walk's hit. Measured slower than PixelCaster per ray (bench/results/cast.txt), so
/// Environment::cast_fan does not use it.
class PixelFan {
 public:
  /// `bitmap` must outlive it.
  explicit PixelFan(const ObstacleBitmap& bitmap);

  /// For every ray k of `rays` in its buckets: t[k] = PixelCaster::cast(origin, dir[k], inv[k],
  /// stop[k]) when that has a value, else +∞. The rays must have no zero and no subnormal
  /// component and stop[k] ≤ reach; `origin` must lie in the bitmap's extent.
  void cast(Vec2 origin, const FanRays& rays, double reach, std::vector<double>& t) const;
  /// How many tiles a fan of reach r reads at most.
  double tiles_within(double r) const;

 private:
  /// A piece of a boundary segment within one tile.
  struct Side {
    double line;  ///< The x (vertical) or y (horizontal) of its pixel edge line.
    int edge;     ///< That line's index: column edge or row edge.
    int lo;       ///< The rows (columns) [lo, hi) of the obstacle pixels it bounds.
    int hi;
    bool vertical;  ///< A column edge.
    bool positive;  ///< The obstacle lies on its +x (+y) side: met by rays going that way.
  };

  const ObstacleBitmap* bitmap_;
  double inv_resolution_;
  int tiles_x_ = 0;
  int tiles_y_ = 0;
  /// Per tile of 8 × 8 pixels (row-major), its pieces: tile_start_[c] … [c + 1].
  std::vector<std::uint32_t> tile_start_;
  std::vector<Side> sides_;
};

/// A fan of rays cast over polygon edges at once, as candidates for EdgeGrid's walk: every ray's
/// nearest and second-nearest edge (same intersection arithmetic as EdgeGrid::walk), from the
/// edges near the origin, each crossed only with the rays whose angles it spans.
class EdgeFan {
 public:
  EdgeFan() = default;
  /// Over the edges of `obstacles` within `box`.
  EdgeFan(std::span<const Polygon> obstacles, const Aabb& box);

  /// Per ray k in its buckets, among the edges' hits with t < limit[k]: best[k] the nearest
  /// (t, obstacle, beacon; t = +∞ when none), second[k] the next nearest t of another edge
  /// (limit[k] when none). reach bounds every limit.
  void cast(Vec2 origin, const FanRays& rays, std::span<const double> limit, double reach,
            std::vector<RayHit>& best, std::vector<double>& second) const;
  double tiles_within(double r) const { return tiles_.tiles_within(r); }
  std::size_t edges() const { return edges_.size(); }

 private:
  struct Edge {
    Vec2 a;
    Vec2 e;  ///< b − a.
    std::uint32_t obstacle;
    bool beacon;
  };
  std::vector<Edge> edges_;
  SegmentTiles tiles_;
};

}  // namespace scout
