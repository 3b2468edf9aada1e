#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/geometry/vec2.h"

namespace scout {

/// The grid model's parameters (docs/overview.md#grid), validated by the config loader.
struct GridParams {
  double start_gran = 2.0;  ///< Initial cell size, units.
  double min_gran = 0.5;    ///< Smallest cell size, units.
  double split = 0.5;       ///< Halve the cell size when a cell and a neighbour exceed this.
};

/// A mapped measurement: the mean and per-axis variances (units²) of one obstacle point.
struct MappedPoint {
  Vec2 mean;
  double var_x = 0.0;
  double var_y = 0.0;
};

/// A new estimate for an already mapped point (after smoothing, docs/overview.md#localisation).
struct PointUpdate {
  std::size_t id = 0;  ///< As returned by GridModel::map_point.
  Vec2 mean;
  double var_x = 0.0;
  double var_y = 0.0;
};

/// A cell of the lattice: (i, j) covers [i·g, (i+1)·g) × [j·g, (j+1)·g).
struct CellIndex {
  int i = 0;
  int j = 0;
  friend constexpr bool operator==(CellIndex, CellIndex) = default;
};

/// The probabilistic occupancy grid of docs/overview.md#grid (thesis 3.4.2) and its collision query
/// (docs/overview.md#collision-query, thesis 3.4.3).
///
/// Square cells of size g on a lattice anchored at the world origin hold p ∈ [0, 1]. A point
/// with mean μ and variances σ² raises every cell meeting its box μ ± 3σ to at least Px·Py, the
/// probability mass of N(μ, σ²) in the cell (eqs. 3.7–3.11). At all times every cell equals the
/// maximum of that mass over the current points, at the current g: the grid is a pure function
/// of (g, points), whatever the order of map_point and update_points calls.
///
/// Cells live in 8 × 8 tiles allocated when a box first meets them, so memory follows the mapped
/// area and growth never moves cells. update_points undoes a log of the cells changed since the
/// previous update and replays the points mapped since (the smoothing case), or else recomputes
/// the cells whose maximum a changed point held from a per-tile index of boxes. docs/model.md (grid
/// model) has the details and the numerical choices.
///
/// Not thread-safe for concurrent mutation (each run owns its grid); the const queries,
/// collision included, use no scratch state and may run concurrently with each other.
class GridModel {
 public:
  /// An empty grid with g = start_gran. Requires 0 < min_gran ≤ start_gran and 0 < split ≤ 1.
  explicit GridModel(const GridParams& params);
  GridModel(double start_gran, double min_gran, double split);

  /// Maps a point (finite mean, variances ≥ 0) and returns its id (0, 1, 2, … in insertion
  /// order). Grows the storage when its box leaves it, then halves g and rebuilds when the cell
  /// containing μ and one of its 8 neighbours exceed `split` and g/2 ≥ min_gran.
  std::size_t map_point(Vec2 mean, double var_x, double var_y);

  /// The most storage the grid accounts for (points, their per-tile index, cell blocks, the
  /// directory), bytes. A point whose mapping would take the grid past it is not mapped (the
  /// caller asks can_map first), and a split that would is not made (docs/model.md#grid-memory).
  static constexpr std::size_t kMaxBytes = std::size_t{160} << 20;
  /// A point's box reaches at most this many cells beyond its mean on each axis (then each of
  /// its cells' masses is below 4·10⁻⁴), so one point never touches more than 130 × 130 cells.
  static constexpr int kMaxBoxReach = 64;

  /// Whether map_point(mean, var_x, var_y) would keep the grid within kMaxBytes (and its
  /// directory within its cell limit). Same preconditions as map_point.
  bool can_map(Vec2 mean, double var_x, double var_y) const;
  /// A scan's points, which share one pose and so one variance: for each mean in order, what
  /// `if (can_map(mean, var_x, var_y)) map_point(mean, var_x, var_y)` does, with each box
  /// computed once (and √var once per call). mapped[k] says whether means[k] was mapped (its id
  /// is then the next in order); returns how many were. The same grid as the one-point calls,
  /// splits included.
  std::size_t map_points(std::span<const Vec2> means, double var_x, double var_y,
                         std::vector<std::uint8_t>& mapped);
  /// The storage the grid accounts for now, bytes (what kMaxBytes bounds).
  std::size_t bytes() const;

  /// Replaces the estimates of existing points (distinct ids) and restores the invariant,
  /// touching only cells under their old and new boxes. Never rescales. Fastest when the
  /// changed points are those mapped since the previous call (a smoothing run,
  /// docs/overview.md#localisation).
  void update_points(std::span<const PointUpdate> updates);

  /// The current cell size g, units.
  double cell_size() const { return g_; }
  /// The cell containing p: the (i, j) with i·g ≤ p.x < (i+1)·g, likewise j.
  CellIndex cell_containing(Vec2 p) const;

  /// The logical extent: the tightest rectangle of cells holding every cell that a current
  /// point's box meets (all zero for an empty grid).
  int i0() const { return extent_.i0; }
  int j0() const { return extent_.j0; }
  int columns() const { return points_.empty() ? 0 : extent_.i1 - extent_.i0 + 1; }
  int rows() const { return points_.empty() ? 0 : extent_.j1 - extent_.j0 + 1; }

  /// p of cell (i, j); 0 for any cell no point's box meets.
  double value(int i, int j) const;
  /// The logical extent's values, row-major from row j0 (lowest y), columns() per row
  /// (docs/formats.md#map-export).
  void copy_values(std::vector<double>& out) const;

  /// The current points, indexed by id.
  std::span<const MappedPoint> points() const { return points_; }

  /// Cells with p > 0 over cells in the logical extent (0 for an empty grid). O(1).
  double completeness() const;
  /// Mean p over the cells with p > 0 (0 when there are none). O(1).
  double accuracy() const;

  /// The cells whose interiors the footprint's interior overlaps with positive area (cells only
  /// touched by an edge or a corner are left out), row by row from the lowest, each row from the
  /// lowest i. `footprint` is a convex quadrilateral of positive area, either orientation. Cells
  /// outside the logical extent may be listed (their p is 0).
  void overlay(const std::array<Vec2, 4>& footprint, std::vector<CellIndex>& out) const;

  /// min(1, Σ p over overlay(after) \ overlay(before)) (eqs. 3.12–3.13); stops summing at 1.
  /// Allocates nothing.
  double collision(const std::array<Vec2, 4>& before, const std::array<Vec2, 4>& after) const;

 private:
  friend class GridModelProbe;  // grid_test.cpp: recounts the counters and checks the owners

  /// Inclusive cell ranges [i0, i1] × [j0, j1].
  struct Box {
    int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
  };
  /// Σ over non-zero cells of ⌊p·2⁶²⌋, exact in 128 bits (never drifts, order-independent).
  struct FixedSum {
    std::uint64_t hi = 0, lo = 0;
    void add(std::uint64_t v) {
      lo += v;
      hi += (lo < v);
    }
    void sub(std::uint64_t v) {
      hi -= (lo < v);
      lo -= v;
    }
    void add(const FixedSum& o) {
      lo += o.lo;
      hi += o.hi + (lo < o.lo);
    }
  };

  /// Cells are stored in tiles of kTile × kTile, row-major inside the tile. A tile gets a block
  /// when a box first meets it; blocks never move, so a cell's handle (block · 64 + position)
  /// stays valid while the directory of tiles grows.
  static constexpr int kTile = 8;
  static constexpr int kTileCells = kTile * kTile;
  static constexpr std::size_t kChunkBlocks = 64;  ///< Blocks are allocated 64 at a time.
  static constexpr std::uint32_t kNoOwner = 0xffffffffu;
  static constexpr std::int32_t kNoBlock = -1;
  static constexpr std::uint32_t kNoMerge = 0xffffffffu;  ///< TileInfo::merge_from when unused.
  /// Masses are cached for at most this many points since the checkpoint.
  static constexpr std::size_t kRecentMax = 4096;

  struct Block {
    std::array<double, kTileCells> p;
    std::array<std::uint32_t, kTileCells> owner;   ///< A point whose mass is p (kNoOwner if 0).
    std::array<std::uint32_t, kTileCells> logged;  ///< log_epoch_ once the cell is in the log.
    /// Lower bounds of p: per row of the tile, and over the whole tile (≤ every row's). Raising
    /// keeps them valid; every decrease lowers them. raise_box skips a tile or a row whose bound
    /// is at least the point's largest mass there (docs/model.md, grid model).
    std::array<double, kTile> row_floor;
    double floor;
  };
  /// Per block: the points whose box meets the tile (ascending ids), its non-zero cells, and
  /// the cells update_points must recompute.
  struct TileInfo {
    std::vector<std::uint32_t> ids;
    std::uint32_t nonzero = 0;
    std::uint64_t mask = 0;
    int ti = 0, tj = 0;               ///< The tile's coordinates (cell index >> 3).
    std::uint32_t saved_nonzero = 0;  ///< nonzero at the checkpoint, once saved_epoch = log_epoch_.
    std::uint32_t saved_epoch = 0;
    /// reindex(): the first id appended to ids (or, while removing, 0 once listed); kNoMerge
    /// outside it.
    std::uint32_t merge_from = kNoMerge;
  };
  /// One logged cell change: the cell's handle and what it held before.
  struct Undo {
    std::uint32_t cell;
    std::uint32_t owner;
    double p;
  };
  /// A footprint edge with its lower end first, and dx/dy (0 when horizontal).
  struct Edge {
    Vec2 lo, hi;
    double slope;
  };
  /// A footprint prepared for row spans: its edges, x and y ranges and rows.
  struct Shape {
    std::array<Edge, 4> edges;
    double xmin, xmax, ymin, ymax;
    int j_lo, j_hi;
  };

  double g_;
  double inv_g_;
  double min_gran_;
  double split_;

  std::vector<MappedPoint> points_;
  std::vector<Box> boxes_;  ///< Per point, the cells its box meets (at g_).

  // The directory: tiles [ti0_, ti0_ + dw_) × [tj0_, tj0_ + dh_), each a block or kNoBlock.
  int ti0_ = 0, tj0_ = 0, dw_ = 0, dh_ = 0;
  std::vector<std::int32_t> dir_;
  std::vector<std::unique_ptr<Block[]>> chunks_;
  std::size_t blocks_ = 0;  ///< Blocks in use.
  std::vector<TileInfo> tiles_;

  // The logical extent, kept tight by counting, per directory column (row) of cells, the boxes
  // that start and end there.
  Box extent_;
  std::vector<std::uint32_t> starts_i_, ends_i_, starts_j_, ends_j_;

  std::size_t nonzero_ = 0;
  FixedSum sum_;
  std::size_t tile_refs_ = 0;  ///< Ids in all TileInfo::ids lists.

  // The replay log: what each cell held before the first change made by a point ≥ checkpoint_
  // (one entry per cell), so undoing it gives the grid of the points before the checkpoint,
  // with the counters as they stood then (globally, and per tile for the tiles in tile_log_).
  // The masses of the points since the checkpoint are kept, for replaying them.
  std::size_t checkpoint_ = 0;
  std::vector<Undo> log_;
  std::vector<std::uint32_t> tile_log_;
  std::uint32_t log_epoch_ = 1;
  std::size_t saved_nonzero_ = 0;
  FixedSum saved_sum_;
  std::vector<double> recent_masses_;
  std::vector<std::size_t> recent_at_;  ///< Per point since the checkpoint, its masses' offset.

  // update_points scratch. Masses of older points are computed when needed, once per update.
  std::vector<std::uint32_t> touched_;     ///< Blocks with a non-zero mask.
  std::vector<std::uint32_t> stamp_;       ///< Per point, epoch_ when in the current update.
  std::vector<std::uint32_t> memo_epoch_;  ///< Per point, epoch_ once memo_at_ is valid.
  std::vector<std::uint32_t> memo_at_;
  std::vector<double> memo_masses_;
  std::uint32_t epoch_ = 0;
  std::vector<Box> new_boxes_;
  std::vector<std::uint32_t> batch_tiles_;  ///< reindex scratch: the blocks it lists.
  std::vector<double> tile_max_;  ///< raise_box scratch: per tile column, the largest x mass.

  double edge(int i) const { return static_cast<double>(i) * g_; }
  int cell_of(double x) const;
  void axis_range(double mean, double var, int& lo, int& hi) const;
  Box box_of(const MappedPoint& p) const;
  /// box_of with 3σ per axis given (3·√var, or 0 for var = 0).
  Box box_of(Vec2 mean, double three_sigma_x, double three_sigma_y) const;
  void axis_range_3s(double mean, double three_sigma, int& lo, int& hi) const;
  bool fits(const Box& b) const;
  std::size_t map_boxed(const MappedPoint& point, const Box& b);
  void masses_of(std::uint32_t id, double* out) const;
  std::size_t mass_count(std::uint32_t id) const {
    const Box& b = boxes_[id];
    return static_cast<std::size_t>(b.i1 - b.i0 + 1 + b.j1 - b.j0 + 1);
  }
  const double* recent_masses(std::uint32_t id) const {
    return recent_masses_.data() + recent_at_[id - checkpoint_];
  }
  void add_recent_masses(std::uint32_t id);
  const double* memo_masses(std::uint32_t id);

  Block& block(std::size_t b) { return chunks_[b / kChunkBlocks][b % kChunkBlocks]; }
  const Block& block(std::size_t b) const { return chunks_[b / kChunkBlocks][b % kChunkBlocks]; }
  /// The block of tile (ti, tj) (tile coordinates: cell index >> 3), or kNoBlock.
  std::int32_t block_at(int ti, int tj) const {
    if (ti < ti0_ || tj < tj0_ || ti >= ti0_ + dw_ || tj >= tj0_ + dh_) return kNoBlock;
    return dir_[static_cast<std::size_t>(tj - tj0_) * static_cast<std::size_t>(dw_) +
                static_cast<std::size_t>(ti - ti0_)];
  }
  std::uint32_t new_block(int ti, int tj);
  double p_at(std::uint32_t c) const { return block(c / kTileCells).p[c % kTileCells]; }

  void set_cell(std::uint32_t c, double v, std::uint32_t owner);
  /// Keeps block b's floors below v, a new value of its cell `local`.
  void lower_floors(Block& blk, std::size_t local, double v) {
    blk.row_floor[local / kTile] = std::min(blk.row_floor[local / kTile], v);
    blk.floor = std::min(blk.floor, v);
  }
  void ensure_directory(const Box& need);
  void index_add(std::uint32_t id);
  /// Removes every point in `updates` from the tiles of its old box, then index_add() of each
  /// with its new box (new_boxes_, stored in boxes_ with the new estimate in points_): one pass
  /// per tile.
  void reindex(std::span<const PointUpdate> updates);
  void index_pop_from(std::uint32_t id, std::uint32_t first);
  void count_box(const Box& b, std::uint32_t delta);
  /// Widens the logical extent to hold box b (the extent of b alone when it was empty).
  void grow_extent(const Box& b);
  void refresh_extent();
  void raise_box(std::uint32_t id, const double* masses, bool logged);
  void recompute_marked();
  void rewind();
  void set_checkpoint();
  void save_counters();
  void update_by_replay(std::span<const PointUpdate> updates);
  void update_by_recompute(std::span<const PointUpdate> updates);
  void rebuild();
  bool should_split(Vec2 mean) const;
  /// Bytes accounted for `points` points, `refs` index entries, `blocks` blocks and a directory
  /// of `tiles` tiles.
  std::size_t bytes_for(std::size_t points, std::size_t refs, std::size_t blocks,
                        std::size_t tiles) const;
  Shape shape_of(const std::array<Vec2, 4>& footprint) const;
  bool row_span(const Shape& s, int j, int& lo, int& hi) const;
  double row_sum(int j, int lo, int hi) const;
};

}  // namespace scout
