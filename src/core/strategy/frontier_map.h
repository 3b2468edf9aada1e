#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "core/check.h"
#include "core/geometry/vec2.h"
#include "core/occupancy/occupancy.h"

// Frontier detection and path planning on the occupancy map's classes (docs/strategies.md,
// "Frontier exploration"): pure functions and one reusable planner, tested against brute force.

namespace scout {

/// A rectangle of the occupancy map's cell classes, row-major from the lowest row: cell (i, j)
/// has index j · columns + i and its centre at origin + cell · (i + ½, j + ½).
struct CellMap {
  int columns = 0;
  int rows = 0;
  double cell = 1.0;  ///< Cell side, units.
  Vec2 origin;        ///< Lower-left corner of cell (0, 0).
  std::vector<CellClass> cells;

  /// Cell k's class.
  CellClass at(std::size_t k) const { return cells[k]; }
  /// The centre of cell k.
  Vec2 centre(std::size_t k) const;
  /// The index of the cell containing p, or −1 outside the rectangle.
  std::ptrdiff_t index_of(Vec2 p) const;
};

/// The occupancy map's stored rectangle with one unknown cell of margin all round (so every
/// free cell at its edge has its four neighbours in the copy).
CellMap cell_map_of(const OccupancyGrid& map);

/// 1 for each frontier cell: a free cell with an unknown 4-neighbour (cells beyond the rectangle
/// do not count as neighbours).
std::vector<std::uint8_t> frontier_mask(const CellMap& map);

/// One frontier: an 8-connected group of frontier cells, their indices ascending.
struct Frontier {
  std::vector<std::size_t> cells;
};

/// The 8-connected groups of the cells marked in `mask` with at least `min_cells` cells, ordered
/// by their lowest index: cluster_cells() of the marked cells.
std::vector<Frontier> cluster_frontiers(const CellMap& map, const std::vector<std::uint8_t>& mask,
                                        std::size_t min_cells);

/// Each cell's clearance: the distance in units from its centre to the nearest point of an
/// occupied cell's square (0 for an occupied cell) when that is within `radius` (≤), else
/// infinity. The cells of finite clearance are those the robot's centre may not occupy.
std::vector<double> clearance(const CellMap& map, double radius);

/// The offsets (di, dj) whose cell centre lies within `radius` units (≤) of the square of cell
/// (0, 0), with that distance in units: clearance()'s stamp, rows ascending, then columns.
struct ClearanceOffset {
  int di, dj;
  double distance;
};
std::vector<ClearanceOffset> clearance_stamp(double cell, double radius);

/// 1 for each cell the robot's centre may not occupy: an occupied cell, or one whose centre is
/// within `radius` units (≤) of some point of an occupied cell's square (clearance() finite).
std::vector<std::uint8_t> inflate(const CellMap& map, double radius);

/// Each cell's kind for the planner: 0 not free, 1 free but of finite clearance (in the inflated
/// band), 2 passable (free, clearance infinite). `clearance` is clearance()'s of `map`.
std::vector<std::uint8_t> passability(const CellMap& map, const std::vector<double>& clearance);

/// The 8-connected groups of the cells `cells` (ascending indices; cells not listed count as
/// outside every group) with at least `min_cells` cells, ordered by their lowest index, each
/// group's cells ascending. `scratch` is all 0 (of the map's size, or empty) before
/// and after.
std::vector<Frontier> cluster_cells(const CellMap& map, const std::vector<std::size_t>& cells,
                                    std::size_t min_cells, std::vector<std::uint8_t>& scratch);

/// The layers a frontier plan needs, kept up to date from the occupancy map's changes: the
/// classes with margin (cell_map_of() with the bumped cells occupied), the frontier mask and
/// frontier_mask()'s cells, clearance() at a radius, and the count of free cells. Each equals
/// its from-scratch computation on the same map and bumps after every sync(). A sync applies the
/// cells that changed class since the last one (the map's journal of changed cells, or its
/// changed tiles when the journal does not reach back so far) and the bumps added since; a map
/// that is another object or whose stored rectangle grew, or a new radius, rebuilds everything.
class FrontierLayers {
 public:
  /// Brings the layers up to date with `map` and the bumped points `bumps` (those of the last
  /// sync first: the list only grows), at inflation radius `radius`.
  void sync(const OccupancyGrid& map, const std::vector<Vec2>& bumps, double radius);

  const CellMap& map() const { return map_; }
  const std::vector<std::uint8_t>& mask() const { return mask_; }
  /// The frontier cells (those marked in mask()), in no particular order.
  const std::vector<std::size_t>& frontier_cells() const { return frontier_; }
  const std::vector<double>& clearance() const { return clearance_; }
  /// passability() of the classes and the clearance.
  const std::vector<std::uint8_t>& passable() const { return passable_; }
  std::size_t free_cells() const { return free_; }
  /// Syncs so far that rebuilt everything.
  std::size_t rebuilds() const { return rebuilds_; }
  /// Syncs so far that read the changed tiles (the map's journal of changed cells did not reach
  /// back to the last sync).
  std::size_t tile_syncs() const { return tile_syncs_; }

 private:
  void rebuild(const OccupancyGrid& map, const std::vector<Vec2>& bumps, double radius);
  void set_mask(std::size_t k);

  CellMap map_;
  std::vector<std::uint8_t> mask_;
  std::vector<std::size_t> frontier_;
  std::vector<std::int32_t> position_;  ///< Each cell's index in frontier_, or −1.
  std::vector<double> clearance_;
  std::vector<std::uint8_t> passable_;
  std::vector<std::uint8_t> bumped_;
  std::vector<ClearanceOffset> stamp_;
  std::size_t free_ = 0;
  std::size_t rebuilds_ = 0;
  std::size_t tile_syncs_ = 0;
  std::size_t bumps_ = 0;  ///< Bumps applied.
  double radius_ = -1.0;
  std::uint64_t identity_ = 0;
  std::uint64_t generation_ = 0;
  int i0_ = 0, j0_ = 0, columns_ = 0, rows_ = 0;  ///< The map's stored rectangle.
  // Scratch of sync().
  std::vector<OccupancyGrid::CellRect> tiles_;
  std::vector<std::pair<int, int>> cells_;
  struct Change {
    std::size_t cell;
    CellClass before, after;
  };
  std::vector<Change> changes_;
  std::vector<std::uint8_t> stale_;
  std::vector<std::size_t> stale_cells_;
};

/// Shortest paths over the cells (Dijkstra; 8-connected, steps of 1 and √2 cells, no diagonal
/// past a cell the move could not enter). A cell is passable when free and not inflated. From
/// a cell that is not passable (the start, or one reached from it) a path may also enter a free
/// inflated cell of no smaller clearance: a robot whose belief is too near a wall first leaves
/// the inflated band without going nearer any occupied cell, and a path never re-enters the
/// band once it has left it.
class GridPlanner {
 public:
  /// What search() reports for each cell it settles, nearest first (distance in units); false
  /// stops the search.
  using Visit = std::function<bool(std::size_t cell, double distance)>;

  /// Settles cells from `start` in order of distance until every reachable cell is settled or
  /// `visit` returns false. `clearance` is clearance()'s of `map` at the inflation radius.
  void search(const CellMap& map, const std::vector<double>& clearance, std::size_t start,
              const Visit& visit);
  /// The same with `kinds`, passability() of the map and clearance, given, and any callable
  /// `visit(cell, distance)` returning bool, called directly.
  template <class F>
  void search_with(const CellMap& map, const std::vector<double>& clearance,
                   const std::vector<std::uint8_t>& kinds, std::size_t start, F&& visit);
  /// The distance of `cell` found by the last search, units; infinite when not settled.
  double distance(std::size_t cell) const;
  /// The cells of a shortest path from the start to a settled `cell`, the start first.
  std::vector<std::size_t> path_to(std::size_t cell) const;

 private:
  struct Entry {
    double distance;
    std::size_t cell;
  };
  double cell_ = 1.0;
  std::vector<double> distance_;  ///< In cells.
  std::vector<std::ptrdiff_t> parent_;
  std::vector<std::uint8_t> settled_;
  std::vector<std::size_t> touched_;  ///< The cells of finite distance: reset at the next search.
  /// The queue: bucket b holds the entries of distance in [b, b + 1) cells. Every step is at
  /// least a cell, so settling from bucket b only adds to later buckets, and each bucket, sorted
  /// by (distance, cell) when its turn comes, is settled in the order a priority queue of
  /// (distance, cell) would give: the same order, without a heap's sifting.
  std::vector<std::vector<Entry>> buckets_;
  std::size_t buckets_used_ = 0;  ///< Buckets [0, buckets_used_) may hold entries.
};

template <class F>
void GridPlanner::search_with(const CellMap& map, const std::vector<double>& clearance,
                              const std::vector<std::uint8_t>& kinds, std::size_t start,
                              F&& visit) {
  SCOUT_CHECK(clearance.size() == map.cells.size() && kinds.size() == map.cells.size() &&
              start < map.cells.size());
  const std::size_t n = map.cells.size();
  if (distance_.size() != n) {
    distance_.assign(n, std::numeric_limits<double>::infinity());
    parent_.assign(n, -1);
    settled_.assign(n, 0);
  } else {
    for (std::size_t k : touched_) {
      distance_[k] = std::numeric_limits<double>::infinity();
      parent_[k] = -1;
      settled_[k] = 0;
    }
  }
  touched_.clear();
  for (std::size_t b = 0; b < buckets_used_; ++b) buckets_[b].clear();
  buckets_used_ = 0;
  cell_ = map.cell;
  const int w = map.columns, h = map.rows;
  const auto passable = [&](std::size_t k) { return kinds[k] == 2; };
  const auto sooner = [](const Entry& a, const Entry& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.cell < b.cell);
  };
  // fl(d + step) ≥ floor(d) + 1 for a step ≥ 1, so an entry's bucket is later than its parent's.
  const auto push = [&](double d, std::size_t k) {
    const auto b = static_cast<std::size_t>(d);
    if (b >= buckets_.size()) buckets_.resize(b + 1);
    buckets_used_ = std::max(buckets_used_, b + 1);
    buckets_[b].push_back({d, k});
  };
  distance_[start] = 0.0;
  touched_.push_back(start);
  push(0.0, start);
  for (std::size_t bucket = 0; bucket < buckets_used_; ++bucket) {
    // By index: settling adds buckets, which may move this one (never adds to it).
    std::sort(buckets_[bucket].begin(), buckets_[bucket].end(), sooner);
    for (std::size_t at = 0; at < buckets_[bucket].size(); ++at) {
      const Entry e = buckets_[bucket][at];
      if (settled_[e.cell] != 0) continue;
      settled_[e.cell] = 1;
      if (!visit(e.cell, e.distance * map.cell)) return;
      // Out of the band only passable cells; in it, passable ones or free ones no nearer a wall.
      const bool escaping = !passable(e.cell);
      const double here = clearance[e.cell];
      const auto enter = [&](std::size_t k) {
        return passable(k) || (escaping && kinds[k] != 0 && clearance[k] >= here);
      };
      const int i = static_cast<int>(e.cell % static_cast<std::size_t>(w));
      const int j = static_cast<int>(e.cell / static_cast<std::size_t>(w));
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int ni = i + di, nj = j + dj;
          if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
          const std::size_t k = static_cast<std::size_t>(nj) * static_cast<std::size_t>(w) +
                                static_cast<std::size_t>(ni);
          if (settled_[k] != 0 || !enter(k)) continue;
          const bool diagonal = di != 0 && dj != 0;
          if (diagonal) {
            const std::size_t side_a = static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                                       static_cast<std::size_t>(ni);
            const std::size_t side_b = static_cast<std::size_t>(nj) * static_cast<std::size_t>(w) +
                                       static_cast<std::size_t>(i);
            if (!enter(side_a) || !enter(side_b)) continue;
          }
          const double d = e.distance + (diagonal ? std::numbers::sqrt2 : 1.0);
          if (d < distance_[k]) {
            if (std::isinf(distance_[k])) touched_.push_back(k);
            distance_[k] = d;
            parent_[k] = static_cast<std::ptrdiff_t>(e.cell);
            push(d, k);
          }
        }
      }
    }
  }
}

}  // namespace scout
