#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "core/geometry/polygon.h"

namespace scout {

/// The nearest intersection of a ray with the obstacle edges.
struct RayHit {
  double distance = 0.0;       ///< Along the ray, in environment units (the ray direction is unit).
  std::uint32_t obstacle = 0;  ///< Index of the obstacle the hit edge belongs to.
  bool beacon = false;         ///< Whether that obstacle is a beacon.
};

/// A straight edge from a to b that is not part of a polygon (a map's boundary, for instance).
struct Segment {
  Vec2 a;
  Vec2 b;
};

/// Where the ray o + t·dir meets the segment o + ao + u·e (u in [0, 1]), ao the segment's first
/// end point less the origin, at t in [0, bound]: t = (ao × e) / (dir × e), with the bounds
/// tested on numerators normalised to a positive denominator and t divided out only for a hit
/// that can count. A collinear segment gives its nearest point at or ahead of the origin (bound
/// not applied). nullopt otherwise. Every cast computes a hit time with this, so two casts of
/// one ray give the same double.
inline std::optional<double> edge_hit(Vec2 ao, Vec2 dir, Vec2 e, double bound) {
  const double denom = cross(dir, e);
  const double sign = std::copysign(1.0, denom);
  const double ad = std::abs(denom);
  const double un = cross(ao, dir) * sign;
  const double tn = cross(ao, e) * sign;
  if ((un >= 0.0) & (un <= ad) & (tn >= 0.0) & (tn <= bound * ad) & (ad > 0.0)) return tn / ad;
  if (denom == 0.0 && un == 0.0) {
    const double ta = dot(ao, dir), tb = dot(ao + e, dir);
    if (std::max(ta, tb) < 0.0) return std::nullopt;
    return std::max(0.0, std::min(ta, tb));
  }
  return std::nullopt;
}

/// A uniform grid over all obstacle edges for exact ray casts. Each cell stores copies of the
/// edges that touch it (contiguously, so one cell is one cache-friendly scan) and, for each of
/// the eight octants of directions, its clearance: the length m of the largest empty wedge of
/// cells ahead of it that a ray of that octant cannot leave before advancing m cells along its
/// major axis. A cast walks the cells in ray order, jumping m cells at once wherever m > 0, so
/// open space costs a step or two instead of one per cell, and testing the edges of the cells it
/// does enter. It stops at the first cell whose far side lies beyond the nearest hit so far:
/// later cells can only hold farther hits.
class EdgeGrid {
 public:
  /// Indexes every edge of `obstacles` within `box` (edges, or parts of edges, outside it are
  /// never reported). `cells_per_edge` sets the resolution: about that many square cells per
  /// edge in total.
  EdgeGrid(std::span<const Polygon> obstacles, const Aabb& box, double cells_per_edge = 16.0);
  /// Indexes the edges of `obstacles` and also `segments`, whose hits report obstacle
  /// `segment_obstacle` (not a beacon).
  EdgeGrid(std::span<const Polygon> obstacles, std::span<const Segment> segments,
           std::uint32_t segment_obstacle, const Aabb& box, double cells_per_edge = 16.0);
  /// Indexes every edge of `obstacles` over their bounding box.
  explicit EdgeGrid(std::span<const Polygon> obstacles);

  /// The nearest hit along origin + t·dir for t in [0, max_distance], `dir` a unit vector.
  /// On an exact tie in distance a beacon edge wins. nullopt when nothing is hit.
  std::optional<RayHit> cast(Vec2 origin, Vec2 dir,
                             double max_distance = std::numeric_limits<double>::infinity()) const;

  /// cast() for a ray already known to start inside the grid's box at t_start, with
  /// inv_dir = (1/dir.x, 1/dir.y): skips the clipping. Hits beyond t_stop are not reported.
  std::optional<RayHit> walk(Vec2 origin, Vec2 dir, Vec2 inv_dir, double t_start,
                             double t_stop) const;

  int columns() const { return nx_; }
  int rows() const { return ny_; }
  double cell_size() const { return cell_; }
  std::size_t stored_edges() const { return edges_.size(); }

 private:
  struct StoredEdge {
    Vec2 a;  ///< First endpoint.
    Vec2 e;  ///< Second endpoint minus first.
    std::uint32_t obstacle;
    bool beacon;
  };

  Vec2 origin_;
  double cell_ = 1.0;
  double inv_cell_ = 1.0;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<std::uint32_t> cell_start_;  ///< nx·ny + 1 offsets into edges_, row-major.
  /// Per octant (bit 0: +x, bit 1: +y, bit 2: y is the major axis), per cell row-major: the
  /// empty wedge length in cells, 0 when the cell or its first minor neighbour holds edges.
  std::vector<std::uint8_t> clearance_[8];

  void compute_clearance();
  std::vector<StoredEdge> edges_;
};

}  // namespace scout
