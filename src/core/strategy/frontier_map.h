#pragma once

#include <algorithm>
#include <array>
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
/// group's cells ascending. `scratch` is all 0 (of the map's size, or empty) before and after.
std::vector<Frontier> cluster_cells(const CellMap& map, const std::vector<std::size_t>& cells,
                                    std::size_t min_cells, std::vector<std::int32_t>& scratch);

/// The offsets (di, dj) of the cells whose centre lies within `radius` units (≤) of the centre
/// of cell (0, 0): those from which a frontier cell is approached. Rows ascending, then columns.
std::vector<std::pair<int, int>> approach_offsets(double cell, double radius);

/// The layers a frontier plan needs, kept up to date from the occupancy map's changes: the
/// classes with margin (cell_map_of() with the bumped cells occupied), the frontier mask and
/// frontier_mask()'s cells, clearance() at a radius, the count of free cells, and for each cell
/// the number of frontier cells it approaches. Each equals its from-scratch computation on the
/// same map and bumps after every sync(). A sync applies the cells that changed class since the
/// last one (the map's journal of changed cells, or its changed tiles when the journal does not
/// reach back so far) and the bumps added since; a map that is another object or whose stored
/// rectangle grew, or a new inflation or approach radius, rebuilds everything.
class FrontierLayers {
 public:
  /// Brings the layers up to date with `map` and the bumped points `bumps` (those of the last
  /// sync first: the list only grows), at inflation radius `radius` and approach radius
  /// `approach` (units).
  void sync(const OccupancyGrid& map, const std::vector<Vec2>& bumps, double radius,
            double approach);

  const CellMap& map() const { return map_; }
  const std::vector<std::uint8_t>& mask() const { return mask_; }
  /// The frontier cells (those marked in mask()), in no particular order.
  const std::vector<std::size_t>& frontier_cells() const { return frontier_; }
  const std::vector<double>& clearance() const { return clearance_; }
  /// passability() of the classes and the clearance.
  const std::vector<std::uint8_t>& passable() const { return passable_; }
  std::size_t free_cells() const { return free_; }
  /// Each cell's number of frontier cells whose centre lies within the approach radius of its
  /// own (approach_offsets() of a frontier cell, counted).
  const std::vector<std::uint32_t>& approaching() const { return approaching_; }
  /// approach_offsets() at the approach radius.
  const std::vector<std::pair<int, int>>& approach() const { return approach_; }
  /// approach() as index steps in map(), and the largest |di| or |dj| among them.
  const std::vector<std::ptrdiff_t>& approach_steps() const { return approach_steps_; }
  int approach_reach() const { return approach_reach_; }
  /// Syncs so far that rebuilt everything.
  std::size_t rebuilds() const { return rebuilds_; }
  /// Syncs so far that read the changed tiles (the map's journal of changed cells did not reach
  /// back to the last sync).
  std::size_t tile_syncs() const { return tile_syncs_; }

 private:
  void rebuild(const OccupancyGrid& map, const std::vector<Vec2>& bumps, double radius,
               double approach);
  void set_mask(std::size_t k);
  /// Adds `by` (±1) to the approach count of the cells that approach frontier cell k.
  void count_approach(std::size_t k, std::uint32_t by);

  CellMap map_;
  std::vector<std::uint8_t> mask_;
  std::vector<std::size_t> frontier_;
  std::vector<std::int32_t> position_;  ///< Each cell's index in frontier_, or −1.
  std::vector<double> clearance_;
  std::vector<std::uint8_t> passable_;
  std::vector<std::uint8_t> bumped_;
  std::vector<ClearanceOffset> stamp_;
  std::vector<std::ptrdiff_t> stamp_steps_;  ///< stamp_ as index steps in map_.
  int stamp_reach_ = 0;                      ///< The largest |di| or |dj| of stamp_.
  std::vector<std::uint32_t> approaching_;
  std::vector<std::pair<int, int>> approach_;
  std::vector<std::ptrdiff_t> approach_steps_;
  int approach_reach_ = 0;
  double approach_radius_ = -1.0;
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
  /// Whether some cell a full search from `start` would settle satisfies `found(cell)`: a
  /// flood over the same moves (the reachable cells do not depend on distances), cheaper than a
  /// search and stopping at the first such cell. Leaves the last search's results as they were.
  template <class F>
  bool reaches(const CellMap& map, const std::vector<double>& clearance,
               const std::vector<std::uint8_t>& kinds, std::size_t start, F&& found);
  /// The distance of `cell` found by the last search, units; infinite when not settled.
  double distance(std::size_t cell) const;
  /// The cells of a shortest path from the start to a settled `cell`, the start first.
  std::vector<std::size_t> path_to(std::size_t cell) const;

 private:
  struct Entry {
    double distance;
    std::size_t cell;
  };
  /// Whether a path at a cell may step to cell k: out of the band (not `escaping`) only to a
  /// passable cell; in it (clearance `here`), to a passable one or a free one no nearer a wall.
  static bool enters(const std::uint8_t* kinds, const double* clearance, bool escaping, double here,
                     std::size_t k) {
    return kinds[k] == 2 || (escaping && kinds[k] != 0 && clearance[k] >= here);
  }
  /// Calls move(k, diagonal) for each cell k a path at cell c may step to, with bounds checks:
  /// the eight neighbours it enters(), a diagonal only past the two straight neighbours it
  /// passes between.
  template <class F>
  static void moves(const CellMap& map, const std::uint8_t* kinds, const double* clearance,
                    std::size_t c, F&& move);
  /// search_with()'s loop, with bounds checks or without.
  template <bool Checked, class F>
  void settle(const CellMap& map, const std::vector<double>& clearance,
              const std::vector<std::uint8_t>& kinds, std::size_t start, F& visit);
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
  // reaches(): the flood's stack and each cell's mark (flood_mark_ when reached this flood).
  std::vector<std::size_t> flood_;
  std::vector<std::uint32_t> flooded_;
  std::uint32_t flood_mark_ = 0;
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
  // Only free cells are entered, so when no cell of the rectangle's edge is free every cell
  // settled after the start has its eight neighbours inside (a CellMap of the occupancy map has
  // an unknown margin): the loop then needs no bounds checks. A start on the edge, or a free
  // edge cell (hand-made maps), takes the checked loop.
  const auto on_edge = [&](std::size_t k) {
    const std::size_t i = k % static_cast<std::size_t>(w), j = k / static_cast<std::size_t>(w);
    return i == 0 || j == 0 || i + 1 == static_cast<std::size_t>(w) ||
           j + 1 == static_cast<std::size_t>(h);
  };
  bool checked = on_edge(start);
  for (int i = 0; i < w && !checked; ++i) {
    checked = kinds[static_cast<std::size_t>(i)] != 0 ||
              kinds[static_cast<std::size_t>(h - 1) * static_cast<std::size_t>(w) +
                    static_cast<std::size_t>(i)] != 0;
  }
  for (int j = 0; j < h && !checked; ++j) {
    checked = kinds[static_cast<std::size_t>(j) * static_cast<std::size_t>(w)] != 0 ||
              kinds[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                    static_cast<std::size_t>(w - 1)] != 0;
  }
  if (checked) {
    settle<true>(map, clearance, kinds, start, visit);
  } else {
    settle<false>(map, clearance, kinds, start, visit);
  }
}

template <bool Checked, class F>
void GridPlanner::settle(const CellMap& map, const std::vector<double>& clearance,
                         const std::vector<std::uint8_t>& kinds, std::size_t start, F& visit) {
  const auto stride = static_cast<std::size_t>(map.columns);
  const std::uint8_t* const kind = kinds.data();
  const double* const clear = clearance.data();
  double* const distance = distance_.data();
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
  // A shorter way to k from `from`. A settled cell is never shortened (its distance is at most
  // the settling one's, and a step is at least a cell), so settled cells need no test here.
  const auto relax = [&](std::size_t k, double d, std::size_t from) {
    if (d < distance[k]) {
      if (std::isinf(distance[k])) touched_.push_back(k);
      distance[k] = d;
      parent_[k] = static_cast<std::ptrdiff_t>(from);
      push(d, k);
    }
  };
  distance[start] = 0.0;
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
      const std::size_t c = e.cell;
      const double straight = e.distance + 1.0, diagonal = e.distance + std::numbers::sqrt2;
      if constexpr (Checked) {
        moves(map, kind, clear, c, [&](std::size_t k, bool diagonal_move) {
          relax(k, diagonal_move ? diagonal : straight, c);
        });
      } else {
        const bool escaping = kind[c] != 2;
        const double here = clear[c];
        const auto enter = [&](std::size_t k) { return enters(kind, clear, escaping, here, k); };
        // The same moves by index: left, right, down, up, then the diagonals, each past the
        // two straight neighbours it passes between. Gathered first, so that the relaxing is
        // one loop (inlined, where eight calls were not).
        const bool left = enter(c - 1), right = enter(c + 1);
        const bool down = enter(c - stride), up = enter(c + stride);
        std::array<std::size_t, 8> next;
        std::array<double, 8> step;
        int count = 0;
        const auto add = [&](bool ok, std::size_t k, double d) {
          next[static_cast<std::size_t>(count)] = k;
          step[static_cast<std::size_t>(count)] = d;
          count += ok ? 1 : 0;
        };
        add(left, c - 1, straight);
        add(right, c + 1, straight);
        add(down, c - stride, straight);
        add(up, c + stride, straight);
        add(down && left && enter(c - stride - 1), c - stride - 1, diagonal);
        add(down && right && enter(c - stride + 1), c - stride + 1, diagonal);
        add(up && left && enter(c + stride - 1), c + stride - 1, diagonal);
        add(up && right && enter(c + stride + 1), c + stride + 1, diagonal);
        for (int t = 0; t < count; ++t) {
          relax(next[static_cast<std::size_t>(t)], step[static_cast<std::size_t>(t)], c);
        }
      }
    }
  }
}

template <class F>
void GridPlanner::moves(const CellMap& map, const std::uint8_t* kinds, const double* clearance,
                        std::size_t c, F&& move) {
  const int w = map.columns, h = map.rows;
  const auto stride = static_cast<std::size_t>(w);
  const bool escaping = kinds[c] != 2;
  const double here = clearance[c];
  const auto enter = [&](std::size_t k) { return enters(kinds, clearance, escaping, here, k); };
  const int i = static_cast<int>(c % stride), j = static_cast<int>(c / stride);
  const auto at_cell = [&](int ni, int nj) {
    return static_cast<std::size_t>(nj) * stride + static_cast<std::size_t>(ni);
  };
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      const int ni = i + di, nj = j + dj;
      if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
      const std::size_t k = at_cell(ni, nj);
      if (!enter(k)) continue;
      const bool diagonal = di != 0 && dj != 0;
      if (diagonal && (!enter(at_cell(ni, j)) || !enter(at_cell(i, nj)))) continue;
      move(k, diagonal);
    }
  }
}

template <class F>
bool GridPlanner::reaches(const CellMap& map, const std::vector<double>& clearance,
                          const std::vector<std::uint8_t>& kinds, std::size_t start, F&& found) {
  SCOUT_CHECK(clearance.size() == map.cells.size() && kinds.size() == map.cells.size() &&
              start < map.cells.size());
  if (flooded_.size() != map.cells.size() || ++flood_mark_ == 0) {
    flooded_.assign(map.cells.size(), 0);
    flood_mark_ = 1;
  }
  flood_.assign(1, start);
  flooded_[start] = flood_mark_;
  while (!flood_.empty()) {
    const std::size_t c = flood_.back();
    flood_.pop_back();
    if (found(c)) return true;
    moves(map, kinds.data(), clearance.data(), c, [&](std::size_t k, bool) {
      if (flooded_[k] == flood_mark_) return;
      flooded_[k] = flood_mark_;
      flood_.push_back(k);
    });
  }
  return false;
}

}  // namespace scout
