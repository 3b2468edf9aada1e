#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "core/geometry/vec2.h"

namespace scout {

/// OctoMap's default sensor model in log-odds, log(p / (1 − p)) (docs/sensors.md).
namespace log_odds {
inline constexpr float kHit = 0.84729786f;    ///< p_hit 0.7.
inline constexpr float kMiss = -0.40546511f;  ///< p_miss 0.4.
inline constexpr float kMin = -1.99243016f;   ///< Clamp at p 0.12.
inline constexpr float kMax = 3.47609869f;    ///< Clamp at p 0.97.
}  // namespace log_odds

/// What a cell of the occupancy map says.
enum class CellClass : std::uint8_t {
  unknown = 0,  ///< Never updated.
  free = 1,     ///< p < 0.5.
  occupied = 2  ///< p > 0.5 (p = 0.5 after updates counts as free).
};

/// The occupancy map's configuration (docs/sensors.md).
struct OccupancyParams {
  double cell = 0.5;  ///< Cell size, units (> 0).
  /// A beam without a range clears the cells up to this distance (the sensor's maximum range);
  /// infinite: such a beam changes nothing.
  double free_range = std::numeric_limits<double>::infinity();
  /// The rectangle the map may grow over (a guard on memory only: the map grows with what is
  /// seen, from nothing). Cells are anchored at its lower-left corner.
  Vec2 limit_min;
  Vec2 limit_max;
};

/// A log-odds occupancy grid (docs/sensors.md): square cells of side `cell` on a lattice anchored
/// at limit_min, cell (i, j) the open square (edge_x(i), edge_x(i + 1)) × (edge_y(j), edge_y(j +
/// 1)). A beam from o to e gives every cell whose interior the closed segment [o, e] meets a miss,
/// except the cell it enters at e, which gets a hit: the one containing e + ε·(e − o) for a
/// small ε > 0 (on an axis the beam does not move along, the half-open [edge, edge + cell));
/// each cell is updated at most once per beam. An update adds its log-odds and clamps to [kMin,
/// kMax]; a cell never updated is unknown. Storage is a rectangle of cells that grows (doubling) to
/// hold every beam's cells, clipped to the limit; parts of beams beyond the limit are ignored.
///
/// The map also tells a reader which cells changed class since it last looked (so a reader can
/// keep its own layers up to date from the changes only): a class generation counts the class
/// changes and growths, and each tile of kTile × kTile lattice cells remembers the generation of
/// its latest change. Each map object has its own identity (a copy gets a new one), so a reader
/// can tell whether it is looking at the map it looked at before.
class OccupancyGrid {
 public:
  /// Side of a change tile, cells.
  static constexpr int kTile = 16;

  /// A rectangle of lattice cells [i0, i1) × [j0, j1).
  struct CellRect {
    int i0, j0, i1, j1;
  };

  /// An empty map. Requires a positive finite cell and limit_min < limit_max.
  explicit OccupancyGrid(const OccupancyParams& params);

  /// One beam from `origin` along the unit vector `dir`: to origin + range·dir with a hit at
  /// its end when `range` is given (finite, ≥ 0), else clearing up to free_range.
  void insert(Vec2 origin, Vec2 dir, const double* range);
  /// One beam from `origin` to `end` with a hit at `end`.
  void insert_hit(Vec2 origin, Vec2 end);
  /// One beam from `origin` to `end` with misses only.
  void insert_miss(Vec2 origin, Vec2 end);

  double cell_size() const { return cell_; }
  /// The lower-left corner of the lattice's cell (0, 0).
  Vec2 anchor() const { return anchor_; }
  /// Lattice columns and rows under the limit.
  int lattice_columns() const { return lattice_columns_; }
  int lattice_rows() const { return lattice_rows_; }
  /// The stored rectangle: lattice cells [i0, i0 + columns) × [j0, j0 + rows); empty at first.
  int i0() const { return i0_; }
  int j0() const { return j0_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  /// The lower-left corner of the stored rectangle in the world frame.
  Vec2 origin() const;

  /// Whether cell (i, j) of the lattice was ever updated.
  bool known(int i, int j) const;
  /// Its log-odds (0 when unknown).
  float log_odds(int i, int j) const;
  /// Its probability 1 − 1/(1 + exp(log-odds)); 0.5 when unknown.
  double probability(int i, int j) const;
  /// Its class.
  CellClass classify(int i, int j) const;
  /// The cell (i, j) of the lattice containing p ([edge, edge + cell) on each axis; may be
  /// outside the lattice).
  void cell_of(Vec2 p, int& i, int& j) const;
  /// Cells known (ever updated). O(1).
  std::size_t known_cells() const { return known_; }
  /// Updates applied so far (each a cell's log-odds changed or confirmed at a clamp).
  std::uint64_t updates() const { return updates_; }

  /// The classes of `columns` × `rows` lattice cells from (i0, j0), row-major from the lowest
  /// row; cells outside the storage or the lattice are unknown.
  void copy_classes(int i0, int j0, int columns, int rows, std::vector<CellClass>& out) const;

  /// This map object's identity: unique among the maps of the process (copies included).
  std::uint64_t identity() const { return identity_.value; }
  /// Counts the events that change what copy_classes() gives: a cell changing class (unknown to
  /// known, free to occupied or back) and the stored rectangle growing. 0 for a new map.
  std::uint64_t class_generation() const { return generation_; }
  /// Appends to `out` the tiles (clipped to the stored rectangle) holding every cell that
  /// changed class after class generation `since`: a superset of the cells changed (whole tiles,
  /// and after a growth every tile). Tiles ascend by row, then column.
  void changed_since(std::uint64_t since, std::vector<CellRect>& out) const;
  /// Appends to `out` the lattice cells (i, j) that changed class after class generation
  /// `since`, in the order of the changes (a cell once per change), and returns true; or returns
  /// false, appending nothing, when the map's journal of changes does not reach back that far:
  /// then changed_since() still tells. The journal is kept only once a reader has asked (the
  /// first call starts it, so it reaches back only to that call; a run whose strategy never asks
  /// keeps none), restarts at each growth and when it reaches as many entries as stored cells,
  /// and is not kept for a map of more than 2³² − 1 stored cells: at most 4 bytes a cell.
  bool changed_cells_since(std::uint64_t since, std::vector<std::pair<int, int>>& out) const;
  /// Starts the journal, as a reader's first changed_cells_since() does, without asking
  /// anything: changes from now on are journalled (for a map of at most 2³² − 1 stored cells).
  void keep_journal() const;
  /// The entries the journal holds now (for the memory bound of docs/reliability.md).
  std::size_t journal_entries() const { return journal_.size(); }

 private:
  static constexpr float kUnknown = -std::numeric_limits<float>::infinity();

  double cell_;
  double inv_cell_;
  double free_range_;
  Vec2 anchor_;
  int lattice_columns_ = 0;
  int lattice_rows_ = 0;
  int i0_ = 0, j0_ = 0, columns_ = 0, rows_ = 0;
  std::vector<float> values_;  ///< Row-major from row j0; kUnknown for unknown.
  std::size_t known_ = 0;
  std::uint64_t updates_ = 0;
  /// A copy's identity is new; a move takes the source's and gives the source a new one.
  struct Identity {
    std::uint64_t value = next();
    Identity() = default;
    Identity(const Identity&) : value(next()) {}
    Identity(Identity&& o) noexcept : value(o.value) { o.value = next(); }
    Identity& operator=(const Identity&) {
      value = next();
      return *this;
    }
    Identity& operator=(Identity&& o) noexcept {
      value = o.value;
      o.value = next();
      return *this;
    }
    ~Identity() = default;
    static std::uint64_t next();
  };
  Identity identity_;
  std::uint64_t generation_ = 0;
  /// Tiles over the stored rectangle: lattice tile (ti, tj) covers cells [ti · kTile, (ti + 1) ·
  /// kTile) × [tj · kTile, …); stored from tile (ti0_, tj0_), tile_columns_ a row.
  int ti0_ = 0, tj0_ = 0, tile_columns_ = 0, tile_rows_ = 0;
  std::vector<std::uint64_t> tiles_;  ///< The generation of each tile's latest change.
  /// The stored cells' indices (row-major in the stored rectangle) of the latest class changes:
  /// journal_[e] is the change of generation journal_first_ + e (without a journal, the next
  /// change's generation). Kept while journal_wanted_: from a reader's first
  /// changed_cells_since() on (mutable: asking starts it, which changes no answer of any other
  /// query), and only while the stored cells fit 32-bit indices.
  std::vector<std::uint32_t> journal_;
  std::uint64_t journal_first_ = 1;
  mutable bool journal_wanted_ = false;

  /// Records that the cell at `v` changed class.
  void changed(const float* v);

  void beam(Vec2 origin, Vec2 end, bool hit);
  void cover(int ia, int ja, int ib, int jb);
  float* at(int i, int j) {
    return values_.data() + static_cast<std::size_t>(j - j0_) * static_cast<std::size_t>(columns_) +
           static_cast<std::size_t>(i - i0_);
  }
  const float* at(int i, int j) const {
    return values_.data() + static_cast<std::size_t>(j - j0_) * static_cast<std::size_t>(columns_) +
           static_cast<std::size_t>(i - i0_);
  }
  bool stored(int i, int j) const {
    return i >= i0_ && j >= j0_ && i < i0_ + columns_ && j < j0_ + rows_;
  }
  void update(float* v, float delta) {
    const float old = *v;
    if (old == kUnknown) {
      *v = 0.0f;
      ++known_;
    }
    const float u = *v + delta;
    *v = u < log_odds::kMin ? log_odds::kMin : (u > log_odds::kMax ? log_odds::kMax : u);
    ++updates_;
    // Unknown is −∞, so `old > 0` is false for it: an unknown cell always changes class.
    if (old == kUnknown || (old > 0.0f) != (*v > 0.0f)) changed(v);
  }
};

}  // namespace scout
