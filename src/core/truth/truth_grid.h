#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/truth/segment_cells.h"
#include "core/world/environment.h"

namespace scout {

/// True when `p` lies in the interior of the union of the map's obstacle pixels (closed squares):
/// every pixel whose closed square holds p is an obstacle. Exact.
bool strictly_inside_pixels(const ObstacleBitmap& map, Vec2 p);

/// The ground-truth grid of docs/truth.md: square cells of side c over the environment's extent,
/// which cells are free, which are reachable from the start, and which of those some beam has
/// observed, with the counters that make coverage O(1).
///
/// Cell (i, j) is the open square (ox + i·c, ox + (i+1)·c) × (oy + j·c, oy + (j+1)·c); there
/// are ⌈W/c⌉ × ⌈H/c⌉ cells, the last column and row reaching past the extent when c does not
/// divide it. A cell is free when its centre lies in the closed extent and strictly inside no
/// obstacle (a centre on an obstacle's boundary is free); reachable when free and 4-connected
/// through free cells to the cell holding the start (none when that cell is not free).
///
/// The state (the observed flags and count) changes with observe; the rest is fixed at
/// construction. Not thread-safe for concurrent observe (each run owns its grid).
class TruthGrid {
 public:
  /// The most cells a grid may have (2²⁴, 16 MB of flags); the io layer refuses larger grids
  /// with cell_count before building one.
  static constexpr std::size_t kMaxCells = std::size_t{1} << 24;

  /// The number of cells of a grid over a width × height extent at cell side `cell`, or nullopt
  /// when the sizes are not finite and positive or the count exceeds kMaxCells.
  static std::optional<std::size_t> cell_count(double width, double height, double cell);

  /// Builds the grid over [origin, origin + (width, height)] of `env` (its obstacles, walls
  /// included) and floods the reachable cells from `start`. Requires cell_count(width, height,
  /// cell) to be a value. O(cells + Σ over obstacles of cells in its bounds × its vertices).
  TruthGrid(const Environment& env, Vec2 origin, double width, double height, double cell,
            Vec2 start);

  const Lattice& lattice() const { return lattice_; }
  int columns() const { return lattice_.columns; }
  int rows() const { return lattice_.rows; }

  /// True when cell (i, j), inside the lattice, is free.
  bool free(int i, int j) const { return (flags_[index(i, j)] & kFree) != 0; }
  /// True when cell (i, j), inside the lattice, is reachable.
  bool reachable(int i, int j) const { return (flags_[index(i, j)] & kReachable) != 0; }
  /// True when cell (i, j), inside the lattice, is reachable and observed.
  bool observed(int i, int j) const {
    return reachable(i, j) && (left_[block_of(i, j)] & bit_of(i, j)) == 0;
  }

  std::size_t free_count() const { return free_; }
  std::size_t reachable_count() const { return reachable_; }
  std::size_t observed_count() const { return observed_; }
  /// observed / reachable, 0 when nothing is reachable. O(1).
  double coverage() const {
    return reachable_ == 0 ? 0.0 : static_cast<double>(observed_) / static_cast<double>(reachable_);
  }

  /// Marks every reachable cell whose interior the closed segment [from, to] (finite end points)
  /// meets (exactly, as for_each_interior_cell) and returns how many were not observed before. The
  /// cost is that of the walk, a fixed-point step and a masked word or two per column (or row) it
  /// crosses, except that a chunk of 8 columns (rows) whose band of cells holds nothing left to
  /// observe costs a word test per block: a beam through explored space costs part of its walk.
  std::size_t observe(Vec2 from, Vec2 to);

  /// Forgets every observation (the flags and counter), keeping free and reachable.
  void clear_observed();

 private:
  static constexpr std::uint8_t kFree = 1;
  static constexpr std::uint8_t kReachable = 2;

  Lattice lattice_;
  std::vector<std::uint8_t> flags_;  ///< kFree | kReachable, row-major from the lowest row.
  // The cells left to observe (reachable, not yet observed) as bits, one 64-bit word per block
  // of 8 × 8 cells (blocks row-major; bit 8·(j mod 8) + (i mod 8) within a block), so that a run
  // of cells along either axis, and a chunk's band of cells, is a word or two of masks.
  static constexpr int kBlock = 8;
  int block_columns_ = 0;
  std::vector<std::uint64_t> left_;
  std::size_t free_ = 0;
  std::size_t reachable_ = 0;
  std::size_t observed_ = 0;

  std::size_t block_of(int i, int j) const {
    return static_cast<std::size_t>(j / kBlock) * static_cast<std::size_t>(block_columns_) +
           static_cast<std::size_t>(i / kBlock);
  }
  static std::uint64_t bit_of(int i, int j) {
    return std::uint64_t{1} << ((j % kBlock) * kBlock + i % kBlock);
  }
  void reset_left();

  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(lattice_.columns) +
           static_cast<std::size_t>(i);
  }
};

}  // namespace scout
