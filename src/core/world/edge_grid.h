#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "core/geometry/polygon.h"

namespace scout {

/// The nearest intersection of a ray with the obstacle edges.
struct RayHit {
  double distance = 0.0;  ///< Along the ray, in environment units (the ray direction is unit).
  std::uint32_t obstacle = 0;  ///< Index of the obstacle the hit edge belongs to.
  bool beacon = false;         ///< Whether that obstacle is a beacon.
};

/// A uniform grid over all obstacle edges, walked with a DDA (Amanatides–Woo), for exact ray
/// casts. Each cell stores copies of the edges that touch it (contiguously, so one cell is one
/// cache-friendly scan). A cast visits cells in ray order and stops at the first cell whose far
/// side lies beyond the nearest hit found so far: later cells can only hold farther hits.
class EdgeGrid {
 public:
  /// Indexes every edge of `obstacles`. `cells_per_edge` sets the grid resolution: about that
  /// many cells per edge in total, with square cells.
  explicit EdgeGrid(std::span<const Polygon> obstacles, double cells_per_edge = 2.0);

  /// The nearest hit along origin + t·dir for t in [0, max_distance], `dir` a unit vector.
  /// On an exact tie in distance a beacon edge wins. nullopt when nothing is hit.
  std::optional<RayHit> cast(Vec2 origin, Vec2 dir,
                             double max_distance = std::numeric_limits<double>::infinity()) const;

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
  std::vector<StoredEdge> edges_;
};

}  // namespace scout
