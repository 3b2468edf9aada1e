#include "core/grid/grid.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>

#include "core/check.h"
#include "core/grid/half_erfc.h"

namespace scout {
namespace {

/// Cell indices stay within ±2²⁹ of the origin, so index arithmetic never overflows an int.
constexpr double kMaxIndex = 536870912.0;
/// The directory never spans more than 2²⁸ cells and at most 2²² tiles get a block (4 GiB): a
/// larger demand is a bug upstream.
constexpr std::size_t kMaxCells = std::size_t{1} << 28;
constexpr std::size_t kMaxBlocks = std::size_t{1} << 22;

[[noreturn, gnu::cold, gnu::noinline]] void fail_coordinate(double x) {
  throw InvariantError("grid: coordinate " + std::to_string(x) +
                       " is not finite or too far from the origin for the cell size");
}

/// p as a fixed-point integer of 62 fractional bits (p ≤ 1, so it fits a signed 64-bit integer,
/// whose conversion is one instruction).
std::uint64_t fixed(double p) {
  return static_cast<std::uint64_t>(static_cast<std::int64_t>(p * 0x1p62));
}

/// Per-cell probability masses of N(mean, var) along one axis for the n cells from `lo`
/// (eqs. 3.9–3.10): F(b_{k+1}) − F(b_k) with F(b) = Φ((b − μ)/σ) = ½·erfc((μ − b)·r),
/// r = 1/√(2σ²), and b_k = (lo + k)·g. Each boundary's ½·erfc is evaluated once and shared by
/// its two cells. With var = 0 the single cell (the one containing μ) gets 1.
void axis_masses(double mean, double var, double g, int lo, int n, double* out) {
  if (var == 0.0) {
    out[0] = 1.0;
    return;
  }
  const double r = 1.0 / std::sqrt(2.0 * var);
  double below = half_erfc((mean - static_cast<double>(lo) * g) * r);
  for (int k = 0; k < n; ++k) {
    const double above = half_erfc((mean - static_cast<double>(lo + k + 1) * g) * r);
    out[k] = std::max(0.0, above - below);
    below = above;
  }
}

}  // namespace

GridModel::GridModel(const GridParams& params)
    : GridModel(params.start_gran, params.min_gran, params.split) {}

GridModel::GridModel(double start_gran, double min_gran, double split)
    : g_(start_gran), inv_g_(1.0 / start_gran), min_gran_(min_gran), split_(split) {
  SCOUT_CHECK(std::isfinite(start_gran) && min_gran > 0.0 && min_gran <= start_gran);
  SCOUT_CHECK(split > 0.0 && split <= 1.0);
}

inline int GridModel::cell_of(double x) const {
  const double q = x * inv_g_;
  if (!(std::abs(q) < kMaxIndex)) fail_coordinate(x);  // also NaN
  // q is rounded: floor it, then step to the i with edge(i) <= x < edge(i + 1) exactly (a step
  // or none). Truncation and a compare, since std::floor is a libm call on baseline x86-64.
  int i = static_cast<int>(q);
  if (static_cast<double>(i) > q) --i;
  while (edge(i) > x) --i;
  while (edge(i + 1) <= x) ++i;
  return i;
}

CellIndex GridModel::cell_containing(Vec2 p) const {
  return {cell_of(p.x), cell_of(p.y)};
}

void GridModel::axis_range(double mean, double var, int& lo, int& hi) const {
  axis_range_3s(mean, var == 0.0 ? 0.0 : 3.0 * std::sqrt(var), lo, hi);
}

void GridModel::axis_range_3s(double mean, double three_sigma, int& lo, int& hi) const {
  if (three_sigma == 0.0) {
    lo = hi = cell_of(mean);
    return;
  }
  // Cell [a, b) meets [μ − 3σ, μ + 3σ] iff a ≤ μ + 3σ and b > μ − 3σ; the reach is capped at
  // kMaxBoxReach cells, so a point of huge variance cannot claim millions of cells.
  const double r = std::min(three_sigma, kMaxBoxReach * g_);
  lo = cell_of(mean - r);
  hi = cell_of(mean + r);
}

GridModel::Box GridModel::box_of(Vec2 mean, double three_sigma_x, double three_sigma_y) const {
  Box b;
  axis_range_3s(mean.x, three_sigma_x, b.i0, b.i1);
  axis_range_3s(mean.y, three_sigma_y, b.j0, b.j1);
  return b;
}

GridModel::Box GridModel::box_of(const MappedPoint& p) const {
  Box b;
  axis_range(p.mean.x, p.var_x, b.i0, b.i1);
  axis_range(p.mean.y, p.var_y, b.j0, b.j1);
  return b;
}

void GridModel::masses_of(std::uint32_t id, double* out) const {
  const Box& b = boxes_[id];
  const MappedPoint& p = points_[id];
  const int nx = b.i1 - b.i0 + 1;
  axis_masses(p.mean.x, p.var_x, g_, b.i0, nx, out);
  axis_masses(p.mean.y, p.var_y, g_, b.j0, b.j1 - b.j0 + 1, out + nx);
}

void GridModel::add_recent_masses(std::uint32_t id) {
  const std::size_t k = id - checkpoint_;
  if (recent_at_.size() <= k) recent_at_.resize(k + 1);
  recent_at_[k] = recent_masses_.size();
  recent_masses_.resize(recent_masses_.size() + mass_count(id));
  masses_of(id, recent_masses_.data() + recent_at_[k]);
}

const double* GridModel::memo_masses(std::uint32_t id) {
  if (id >= checkpoint_ && stamp_[id] != epoch_) return recent_masses(id);
  if (memo_epoch_[id] != epoch_) {
    memo_epoch_[id] = epoch_;
    memo_at_[id] = static_cast<std::uint32_t>(memo_masses_.size());
    memo_masses_.resize(memo_masses_.size() + mass_count(id));
    masses_of(id, memo_masses_.data() + memo_at_[id]);
  }
  return memo_masses_.data() + memo_at_[id];
}

std::uint32_t GridModel::new_block(int ti, int tj) {
  SCOUT_CHECK(blocks_ < kMaxBlocks);
  const std::size_t b = blocks_++;
  if (b / kChunkBlocks >= chunks_.size()) {
    chunks_.push_back(std::make_unique_for_overwrite<Block[]>(kChunkBlocks));
  }
  Block& blk = block(b);
  blk.p.fill(0.0);
  blk.owner.fill(kNoOwner);
  blk.logged.fill(0);
  blk.row_floor.fill(0.0);
  blk.floor = 0.0;
  if (b >= tiles_.size()) tiles_.emplace_back();
  TileInfo& info = tiles_[b];
  tile_refs_ -= info.ids.size();
  info.ids.clear();
  info.nonzero = 0;
  info.mask = 0;
  info.saved_epoch = 0;
  info.ti = ti;
  info.tj = tj;
  dir_[static_cast<std::size_t>(tj - tj0_) * static_cast<std::size_t>(dw_) +
       static_cast<std::size_t>(ti - ti0_)] = static_cast<std::int32_t>(b);
  return static_cast<std::uint32_t>(b);
}

double GridModel::value(int i, int j) const {
  const std::int32_t b = block_at(i >> 3, j >> 3);
  if (b == kNoBlock) return 0.0;
  return block(static_cast<std::size_t>(b)).p[static_cast<std::size_t>((j & 7) * kTile + (i & 7))];
}

void GridModel::set_cell(std::uint32_t c, double v, std::uint32_t owner) {
  Block& blk = block(c / kTileCells);
  TileInfo& info = tiles_[c / kTileCells];
  double& p = blk.p[c % kTileCells];
  if (p > 0.0) {
    sum_.sub(fixed(p));
    --nonzero_;
    --info.nonzero;
  }
  if (v > 0.0) {
    sum_.add(fixed(v));
    ++nonzero_;
    ++info.nonzero;
  }
  if (v < p) lower_floors(blk, c % kTileCells, v);
  p = v;
  blk.owner[c % kTileCells] = owner;
}

void GridModel::ensure_directory(const Box& need) {
  const int a0 = need.i0 >> 3, a1 = need.i1 >> 3, b0 = need.j0 >> 3, b1 = need.j1 >> 3;
  const int d1 = ti0_ + dw_, e1 = tj0_ + dh_;  // exclusive
  if (dw_ > 0 && a0 >= ti0_ && a1 < d1 && b0 >= tj0_ && b1 < e1) return;
  // The union of the directory and the box, widened on each side that grew by half the union's
  // size (at least two tiles), so each growth multiplies the grown dimension by ≥ 1.5 and the
  // copying is amortised O(1). Only the directory (4 bytes a tile) and the extent's counters
  // are copied; the blocks stay where they are.
  int n0 = a0, n1 = a1 + 1, m0 = b0, m1 = b1 + 1;
  const bool empty = dw_ == 0;
  if (!empty) {
    n0 = std::min(n0, ti0_);
    n1 = std::max(n1, d1);
    m0 = std::min(m0, tj0_);
    m1 = std::max(m1, e1);
  }
  const int mx = std::max(2, (n1 - n0) / 2), my = std::max(2, (m1 - m0) / 2);
  if (empty || a0 < ti0_) n0 -= mx;
  if (empty || a1 >= d1) n1 += mx;
  if (empty || b0 < tj0_) m0 -= my;
  if (empty || b1 >= e1) m1 += my;
  const int nw = n1 - n0, nh = m1 - m0;
  SCOUT_CHECK(static_cast<std::size_t>(nw) * static_cast<std::size_t>(nh) * kTileCells <=
              kMaxCells);
  std::vector<std::int32_t> dir(static_cast<std::size_t>(nw) * static_cast<std::size_t>(nh),
                                kNoBlock);
  for (int tj = tj0_; tj < e1; ++tj) {
    const auto from = dir_.begin() + static_cast<std::ptrdiff_t>(tj - tj0_) * dw_;
    std::copy_n(from, dw_, dir.begin() + static_cast<std::ptrdiff_t>(tj - m0) * nw + (ti0_ - n0));
  }
  auto shift = [](std::vector<std::uint32_t>& counts, int old0, int new0, int n) {
    std::vector<std::uint32_t> moved(static_cast<std::size_t>(n), 0);
    if (!counts.empty()) std::copy(counts.begin(), counts.end(), moved.begin() + (old0 - new0));
    counts = std::move(moved);
  };
  shift(starts_i_, ti0_ * kTile, n0 * kTile, nw * kTile);
  shift(ends_i_, ti0_ * kTile, n0 * kTile, nw * kTile);
  shift(starts_j_, tj0_ * kTile, m0 * kTile, nh * kTile);
  shift(ends_j_, tj0_ * kTile, m0 * kTile, nh * kTile);
  dir_ = std::move(dir);
  ti0_ = n0;
  tj0_ = m0;
  dw_ = nw;
  dh_ = nh;
}

void GridModel::count_box(const Box& b, std::uint32_t delta) {
  // delta is 1 or, wrapping, −1.
  const int i_origin = ti0_ * kTile, j_origin = tj0_ * kTile;
  starts_i_[static_cast<std::size_t>(b.i0 - i_origin)] += delta;
  ends_i_[static_cast<std::size_t>(b.i1 - i_origin)] += delta;
  starts_j_[static_cast<std::size_t>(b.j0 - j_origin)] += delta;
  ends_j_[static_cast<std::size_t>(b.j1 - j_origin)] += delta;
}

void GridModel::index_add(std::uint32_t id) {
  const Box& b = boxes_[id];
  for (int tj = b.j0 >> 3; tj <= b.j1 >> 3; ++tj) {
    for (int ti = b.i0 >> 3; ti <= b.i1 >> 3; ++ti) {
      std::int32_t k = block_at(ti, tj);
      if (k == kNoBlock) k = static_cast<std::int32_t>(new_block(ti, tj));
      std::vector<std::uint32_t>& ids = tiles_[static_cast<std::size_t>(k)].ids;
      if (ids.empty() || ids.back() < id) {
        ids.push_back(id);  // the usual case: ids are added in increasing order
      } else {
        ids.insert(std::lower_bound(ids.begin(), ids.end(), id), id);
      }
      ++tile_refs_;
    }
  }
  count_box(b, 1);
  grow_extent(b);
}

void GridModel::grow_extent(const Box& b) {
  if (extent_.i1 < extent_.i0) {
    extent_ = b;
  } else {
    extent_ = {std::min(extent_.i0, b.i0), std::max(extent_.i1, b.i1), std::min(extent_.j0, b.j0),
               std::max(extent_.j1, b.j1)};
  }
}

void GridModel::reindex(std::span<const PointUpdate> updates) {
  // The same index as removing every changed point from the tiles of its old box and then
  // index_add() of each with its new box, in a pass per tile instead of an erase and an insert
  // per point and tile (each moving the rest of a list that holds thousands of ids once a lidar
  // has mapped a while). Removal: every tile under an old box drops the ids of this update
  // (stamp_ == epoch_); a tile's merge_from marks it listed.
  batch_tiles_.clear();
  std::size_t removed = 0;
  for (const PointUpdate& u : updates) {
    const Box& b = boxes_[u.id];
    for (int tj = b.j0 >> 3; tj <= b.j1 >> 3; ++tj) {
      for (int ti = b.i0 >> 3; ti <= b.i1 >> 3; ++ti) {
        const auto k = static_cast<std::uint32_t>(block_at(ti, tj));
        if (tiles_[k].merge_from == kNoMerge) {
          tiles_[k].merge_from = 0;
          batch_tiles_.push_back(k);
        }
        ++removed;
      }
    }
    count_box(b, static_cast<std::uint32_t>(-1));
  }
  std::size_t dropped = 0;
  for (const std::uint32_t k : batch_tiles_) {
    std::vector<std::uint32_t>& ids = tiles_[k].ids;
    const std::size_t before = ids.size();
    std::erase_if(ids, [&](std::uint32_t id) { return stamp_[id] == epoch_; });
    dropped += before - ids.size();
    tiles_[k].merge_from = kNoMerge;
  }
  SCOUT_CHECK(dropped == removed);  // each changed point was in every tile of its old box
  tile_refs_ -= removed;
  // Addition, in index_add()'s order (so blocks are made in the same order): each id appended to
  // its tiles' lists, whose first appended position merge_from keeps; then each such list's tail
  // sorted and merged into its ascending head.
  batch_tiles_.clear();
  for (std::size_t n = 0; n < updates.size(); ++n) {
    const auto id = static_cast<std::uint32_t>(updates[n].id);
    points_[id] = {updates[n].mean, updates[n].var_x, updates[n].var_y};
    const Box& b = boxes_[id] = new_boxes_[n];
    for (int tj = b.j0 >> 3; tj <= b.j1 >> 3; ++tj) {
      for (int ti = b.i0 >> 3; ti <= b.i1 >> 3; ++ti) {
        std::int32_t k = block_at(ti, tj);
        if (k == kNoBlock) k = static_cast<std::int32_t>(new_block(ti, tj));
        TileInfo& info = tiles_[static_cast<std::size_t>(k)];
        if (info.merge_from == kNoMerge) {
          info.merge_from = static_cast<std::uint32_t>(info.ids.size());
          batch_tiles_.push_back(static_cast<std::uint32_t>(k));
        }
        info.ids.push_back(id);
        ++tile_refs_;
      }
    }
    count_box(b, 1);
    grow_extent(b);
  }
  for (const std::uint32_t k : batch_tiles_) {
    TileInfo& info = tiles_[k];
    const auto head = info.ids.begin() + static_cast<std::ptrdiff_t>(info.merge_from);
    if (!std::is_sorted(head, info.ids.end())) std::sort(head, info.ids.end());
    std::inplace_merge(info.ids.begin(), head, info.ids.end());
    info.merge_from = kNoMerge;
  }
}

void GridModel::index_pop_from(std::uint32_t id, std::uint32_t first) {
  // Every id ≥ first leaves the index: in ascending lists they are the tails.
  const Box& b = boxes_[id];
  for (int tj = b.j0 >> 3; tj <= b.j1 >> 3; ++tj) {
    for (int ti = b.i0 >> 3; ti <= b.i1 >> 3; ++ti) {
      std::vector<std::uint32_t>& ids = tiles_[static_cast<std::size_t>(block_at(ti, tj))].ids;
      while (!ids.empty() && ids.back() >= first) {
        ids.pop_back();
        --tile_refs_;
      }
    }
  }
  count_box(b, static_cast<std::uint32_t>(-1));
}

void GridModel::refresh_extent() {
  // The extent is a superset of the true one (removals only shrink it): move each side inwards
  // to the first column (row) where some box starts (ends).
  const int i_origin = ti0_ * kTile, j_origin = tj0_ * kTile;
  while (starts_i_[static_cast<std::size_t>(extent_.i0 - i_origin)] == 0) ++extent_.i0;
  while (ends_i_[static_cast<std::size_t>(extent_.i1 - i_origin)] == 0) --extent_.i1;
  while (starts_j_[static_cast<std::size_t>(extent_.j0 - j_origin)] == 0) ++extent_.j0;
  while (ends_j_[static_cast<std::size_t>(extent_.j1 - j_origin)] == 0) --extent_.j1;
}

void GridModel::raise_box(std::uint32_t id, const double* masses, bool logged) {
  // Separable evaluation: the mass of cell (i, j) is Px(i)·Py(j) (eq. 3.11), one product each.
  // The box is walked tile by tile, each tile row by row in runs of consecutive cells; the
  // counters take a tile's changes at its end. A tile (a row) is skipped when its floor is at
  // least the largest product there: every mass there is at most that product (rounding is
  // monotone), so no cell of it would rise. After a tile is walked its floors are recomputed.
  const Box& b = boxes_[id];
  const int nx = b.i1 - b.i0 + 1;
  const double* fx = masses;
  const double* fy = fx + nx;
  const int ta = b.i0 >> 3, tb = b.i1 >> 3;
  tile_max_.resize(static_cast<std::size_t>(tb - ta + 1));
  for (int ti = ta; ti <= tb; ++ti) {
    double m = 0.0;
    for (int i = std::max(b.i0, ti * kTile); i <= std::min(b.i1, ti * kTile + kTile - 1); ++i) {
      m = std::max(m, fx[i - b.i0]);
    }
    tile_max_[static_cast<std::size_t>(ti - ta)] = m;
  }
  FixedSum gain;
  std::size_t fresh = 0;
  for (int tj = b.j0 >> 3; tj <= b.j1 >> 3; ++tj) {
    const int j_lo = std::max(b.j0, tj * kTile), j_hi = std::min(b.j1, tj * kTile + kTile - 1);
    double my = 0.0;
    for (int j = j_lo; j <= j_hi; ++j) my = std::max(my, fy[j - b.j0]);
    for (int ti = ta; ti <= tb; ++ti) {
      const double mx = tile_max_[static_cast<std::size_t>(ti - ta)];
      const auto k = static_cast<std::uint32_t>(block_at(ti, tj));
      Block& blk = block(k);
      if (!(mx * my > blk.floor)) continue;
      TileInfo& info = tiles_[k];
      if (logged && info.saved_epoch != log_epoch_) {
        info.saved_epoch = log_epoch_;
        info.saved_nonzero = info.nonzero;
        tile_log_.push_back(k);
      }
      const int i_lo = std::max(b.i0, ti * kTile), i_hi = std::min(b.i1, ti * kTile + kTile - 1);
      std::uint32_t fresh_here = 0;
      for (int j = j_lo; j <= j_hi; ++j) {
        const double py = fy[j - b.j0];
        const int r = j & 7, row = r * kTile;
        if (!(mx * py > blk.row_floor[static_cast<std::size_t>(r)])) continue;
        for (int i = i_lo; i <= i_hi; ++i) {
          const double v = fx[i - b.i0] * py;
          const auto local = static_cast<std::size_t>(row + (i & 7));
          double& p = blk.p[local];
          if (!(v > p)) continue;
          if (logged && blk.logged[local] != log_epoch_) {
            blk.logged[local] = log_epoch_;
            log_.push_back(
                {k * kTileCells + static_cast<std::uint32_t>(local), blk.owner[local], p});
          }
          gain.add(fixed(v) - fixed(p));  // v > p ≥ 0 and fixed is monotone; fixed(0) = 0
          fresh_here += p == 0.0;
          p = v;
          blk.owner[local] = id;
        }
        double low = blk.p[static_cast<std::size_t>(row)];
        for (int c = 1; c < kTile; ++c)
          low = std::min(low, blk.p[static_cast<std::size_t>(row + c)]);
        blk.row_floor[static_cast<std::size_t>(r)] = low;
      }
      double low = blk.row_floor[0];
      for (int r = 1; r < kTile; ++r)
        low = std::min(low, blk.row_floor[static_cast<std::size_t>(r)]);
      blk.floor = low;
      info.nonzero += fresh_here;
      fresh += fresh_here;
    }
  }
  sum_.add(gain);
  nonzero_ += fresh;
}

void GridModel::recompute_marked() {
  for (const std::uint32_t k : touched_) {
    TileInfo& info = tiles_[k];
    const std::uint64_t mask = info.mask;
    info.mask = 0;
    const int ci = info.ti * kTile, cj = info.tj * kTile;  // the tile's lowest cell
    for (std::size_t n = 0; n < info.ids.size(); ++n) {
      const std::uint32_t id = info.ids[n];
      if (stamp_[id] == epoch_) continue;  // a changed point: raised with its new box later
      const Box& b = boxes_[id];
      const int c0 = std::max(b.i0, ci) - ci, c1 = std::min(b.i1, ci + kTile - 1) - ci;
      const int r0 = std::max(b.j0, cj) - cj, r1 = std::min(b.j1, cj + kTile - 1) - cj;
      const std::uint64_t row_bits = (std::uint64_t{2} << c1) - (std::uint64_t{1} << c0);
      std::uint64_t box_bits = 0;
      for (int r = r0; r <= r1; ++r) box_bits |= row_bits << (r * kTile);
      std::uint64_t m = mask & box_bits;
      if (m == 0) continue;
      const double* fx = memo_masses(id);
      const double* fy = fx + (b.i1 - b.i0 + 1);
      while (m != 0) {
        const int bit = std::countr_zero(m);
        m &= m - 1;
        const double v = fx[ci + bit % kTile - b.i0] * fy[cj + bit / kTile - b.j0];
        const std::uint32_t c = k * kTileCells + static_cast<std::uint32_t>(bit);
        if (v > p_at(c)) set_cell(c, v, id);
      }
    }
  }
  touched_.clear();
}

std::size_t GridModel::map_point(Vec2 mean, double var_x, double var_y) {
  SCOUT_CHECK(std::isfinite(mean.x) && std::isfinite(mean.y));
  SCOUT_CHECK(var_x >= 0.0 && var_y >= 0.0 && std::isfinite(var_x) && std::isfinite(var_y));
  const MappedPoint point{mean, var_x, var_y};
  return map_boxed(point, box_of(point));
}

std::size_t GridModel::map_points(std::span<const Vec2> means, double var_x, double var_y,
                                  std::vector<std::uint8_t>& mapped) {
  SCOUT_CHECK(var_x >= 0.0 && var_y >= 0.0 && std::isfinite(var_x) && std::isfinite(var_y));
  mapped.assign(means.size(), 0);
  const double sx = var_x == 0.0 ? 0.0 : 3.0 * std::sqrt(var_x);
  const double sy = var_y == 0.0 ? 0.0 : 3.0 * std::sqrt(var_y);
  std::size_t count = 0;
  for (std::size_t k = 0; k < means.size(); ++k) {
    const Vec2 mean = means[k];
    SCOUT_CHECK(std::isfinite(mean.x) && std::isfinite(mean.y));
    const Box b = box_of(mean, sx, sy);  // at the current g: a split may have halved it
    if (!fits(b)) continue;
    map_boxed({mean, var_x, var_y}, b);
    mapped[k] = 1;
    ++count;
  }
  return count;
}

std::size_t GridModel::map_boxed(const MappedPoint& point, const Box& b) {
  SCOUT_CHECK(points_.size() < kNoOwner);
  const Vec2 mean = point.mean;
  ensure_directory(b);
  if (points_.size() - checkpoint_ >= kRecentMax) set_checkpoint();  // bound the replay state
  const auto id = static_cast<std::uint32_t>(points_.size());
  points_.push_back(point);
  boxes_.push_back(b);
  stamp_.push_back(0);
  memo_epoch_.push_back(0);
  memo_at_.push_back(0);
  index_add(id);
  add_recent_masses(id);
  raise_box(id, recent_masses(id), true);
  // Halving g makes a box of n tiles per side at most 2n + 1 ≤ 3n: at most 9 times the index,
  // blocks and directory. A split that might not fit the storage cap is not made.
  const std::size_t tiles = static_cast<std::size_t>(dw_) * static_cast<std::size_t>(dh_);
  if (g_ / 2.0 >= min_gran_ && should_split(mean) && 9 * tiles * kTileCells <= kMaxCells &&
      9 * blocks_ <= kMaxBlocks &&
      bytes_for(points_.size(), 9 * tile_refs_, 9 * blocks_, 9 * tiles) <= kMaxBytes) {
    g_ /= 2.0;
    inv_g_ = 1.0 / g_;
    rebuild();
  }
  return id;
}

std::size_t GridModel::bytes_for(std::size_t points, std::size_t refs, std::size_t blocks,
                                 std::size_t tiles) const {
  // Vectors may hold up to twice their size: per-point arrays and index lists count double.
  constexpr std::size_t kPerPoint =
      2 * (sizeof(MappedPoint) + sizeof(Box) + 3 * sizeof(std::uint32_t));
  constexpr std::size_t kPerBlock = sizeof(Block) + sizeof(TileInfo);
  // The directory's entries and the extent's four counters per cell column and row.
  const std::size_t side = static_cast<std::size_t>(std::sqrt(static_cast<double>(tiles))) + 1;
  return points * kPerPoint + refs * 2 * sizeof(std::uint32_t) + blocks * kPerBlock +
         tiles * sizeof(std::int32_t) + 8 * side * kTile * sizeof(std::uint32_t) +
         kRecentMax * (2 * (2 * kMaxBoxReach + 2)) * sizeof(double);
}

std::size_t GridModel::bytes() const {
  return bytes_for(points_.size(), tile_refs_, blocks_,
                   static_cast<std::size_t>(dw_) * static_cast<std::size_t>(dh_));
}

bool GridModel::can_map(Vec2 mean, double var_x, double var_y) const {
  return fits(box_of({mean, var_x, var_y}));
}

bool GridModel::fits(const Box& b) const {
  const int a0 = b.i0 >> 3, a1 = b.i1 >> 3, c0 = b.j0 >> 3, c1 = b.j1 >> 3;
  std::size_t fresh = 0;
  for (int tj = c0; tj <= c1; ++tj) {
    for (int ti = a0; ti <= a1; ++ti) fresh += block_at(ti, tj) == kNoBlock ? 1 : 0;
  }
  const auto box_tiles =
      static_cast<std::size_t>(a1 - a0 + 1) * static_cast<std::size_t>(c1 - c0 + 1);
  // The directory after mapping: at most the union with the box, widened by half on each side
  // (ensure_directory's rule).
  std::size_t tiles = static_cast<std::size_t>(dw_) * static_cast<std::size_t>(dh_);
  const bool inside = dw_ > 0 && a0 >= ti0_ && a1 < ti0_ + dw_ && c0 >= tj0_ && c1 < tj0_ + dh_;
  if (!inside) {
    const auto widened = [](int lo, int hi) {
      const auto n = static_cast<std::size_t>(hi - lo);
      return n + 2 * std::max<std::size_t>(2, n / 2);
    };
    const bool empty = dw_ == 0;
    tiles =
        widened(empty ? a0 : std::min(a0, ti0_), empty ? a1 + 1 : std::max(a1 + 1, ti0_ + dw_)) *
        widened(empty ? c0 : std::min(c0, tj0_), empty ? c1 + 1 : std::max(c1 + 1, tj0_ + dh_));
  }
  return tiles * kTileCells <= kMaxCells && blocks_ + fresh <= kMaxBlocks &&
         points_.size() + 1 < kNoOwner &&
         bytes_for(points_.size() + 1, tile_refs_ + box_tiles, blocks_ + fresh, tiles) <= kMaxBytes;
}

bool GridModel::should_split(Vec2 mean) const {
  const CellIndex c = cell_containing(mean);
  if (!(value(c.i, c.j) > split_)) return false;
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      if ((di != 0 || dj != 0) && value(c.i + di, c.j + dj) > split_) return true;
    }
  }
  return false;
}

void GridModel::rebuild() {
  // From scratch at the current g: every box, the directory for their union, then every point
  // in id order (logging and caching those from the checkpoint on, as their mapping did).
  ti0_ = tj0_ = dw_ = dh_ = 0;
  dir_.clear();
  blocks_ = 0;
  for (TileInfo& t : tiles_) t.ids.clear();
  tile_refs_ = 0;
  starts_i_.clear();
  ends_i_.clear();
  starts_j_.clear();
  ends_j_.clear();
  nonzero_ = 0;
  sum_ = {};
  extent_ = {};
  recent_masses_.clear();
  recent_at_.clear();
  if (points_.empty()) {
    save_counters();
    return;
  }
  Box all;
  for (std::size_t id = 0; id < points_.size(); ++id) {
    const Box b = box_of(points_[id]);
    boxes_[id] = b;
    all = id == 0 ? b
                  : Box{std::min(all.i0, b.i0), std::max(all.i1, b.i1), std::min(all.j0, b.j0),
                        std::max(all.j1, b.j1)};
  }
  ensure_directory(all);
  for (std::size_t id = 0; id < points_.size(); ++id) {
    const auto k = static_cast<std::uint32_t>(id);
    index_add(k);
    if (id == checkpoint_) save_counters();
    if (id >= checkpoint_) {
      add_recent_masses(k);
      raise_box(k, recent_masses(k), true);
    } else {
      memo_masses_.resize(mass_count(k));
      masses_of(k, memo_masses_.data());
      raise_box(k, memo_masses_.data(), false);
    }
  }
  if (checkpoint_ == points_.size()) save_counters();
}

void GridModel::rewind() {
  // Since the checkpoint cells have only been raised, and only the logged ones: restoring them
  // and the counters saved then gives the state of the checkpoint exactly.
  for (const Undo& e : log_) {
    Block& blk = block(e.cell / kTileCells);
    blk.p[e.cell % kTileCells] = e.p;
    lower_floors(blk, e.cell % kTileCells, e.p);
    blk.owner[e.cell % kTileCells] = e.owner;
  }
  for (const std::uint32_t k : tile_log_) tiles_[k].nonzero = tiles_[k].saved_nonzero;
  nonzero_ = saved_nonzero_;
  sum_ = saved_sum_;
}

void GridModel::save_counters() {
  log_.clear();
  tile_log_.clear();
  saved_nonzero_ = nonzero_;
  saved_sum_ = sum_;
  if (++log_epoch_ == 0) {
    for (std::size_t b = 0; b < blocks_; ++b) block(b).logged.fill(0);
    for (TileInfo& info : tiles_) info.saved_epoch = 0;
    log_epoch_ = 1;
  }
}

void GridModel::set_checkpoint() {
  checkpoint_ = points_.size();
  recent_masses_.clear();
  recent_at_.clear();
  save_counters();
}

void GridModel::update_points(std::span<const PointUpdate> updates) {
  if (updates.empty()) return;
  // Validate everything before changing anything.
  if (++epoch_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    std::fill(memo_epoch_.begin(), memo_epoch_.end(), 0);
    epoch_ = 1;
  }
  new_boxes_.clear();
  Box need;
  std::size_t first = points_.size();
  for (const PointUpdate& u : updates) {
    SCOUT_CHECK(u.id < points_.size());
    SCOUT_CHECK(stamp_[u.id] != epoch_);  // distinct ids
    stamp_[u.id] = epoch_;
    SCOUT_CHECK(std::isfinite(u.mean.x) && std::isfinite(u.mean.y));
    SCOUT_CHECK(u.var_x >= 0.0 && u.var_y >= 0.0 && std::isfinite(u.var_x) &&
                std::isfinite(u.var_y));
    const Box b = box_of({u.mean, u.var_x, u.var_y});
    need = new_boxes_.empty() ? b
                              : Box{std::min(need.i0, b.i0), std::max(need.i1, b.i1),
                                    std::min(need.j0, b.j0), std::max(need.j1, b.j1)};
    new_boxes_.push_back(b);
    first = std::min(first, u.id);
  }
  ensure_directory(need);
  // Smoothing changes the points mapped since the previous smoothing (the previous beacon fix):
  // undoing the log and replaying them costs about as much as mapping them. Replay when every
  // changed point is past the checkpoint and the points to replay are not many more than the
  // changed ones; otherwise recompute the affected cells from the index. Either way the next
  // checkpoint is now.
  if (first >= checkpoint_ && points_.size() - checkpoint_ <= 16 * updates.size() + 256) {
    update_by_replay(updates);
  } else {
    update_by_recompute(updates);
  }
  set_checkpoint();
  refresh_extent();
}

void GridModel::update_by_replay(std::span<const PointUpdate> updates) {
  // Undo the log: the cells then hold the grid of the points before the checkpoint. Then raise
  // every point from the checkpoint on again (changed or not) with its current estimate.
  rewind();
  const auto first = static_cast<std::uint32_t>(checkpoint_);
  const std::size_t n = points_.size();
  for (std::size_t id = first; id < n; ++id) {
    index_pop_from(static_cast<std::uint32_t>(id), first);
  }
  for (std::size_t k = 0; k < updates.size(); ++k) {
    const PointUpdate& u = updates[k];
    const auto id = static_cast<std::uint32_t>(u.id);
    points_[id] = {u.mean, u.var_x, u.var_y};
    boxes_[id] = new_boxes_[k];
    add_recent_masses(id);
  }
  for (std::size_t id = first; id < n; ++id) {
    const auto k = static_cast<std::uint32_t>(id);
    index_add(k);
    raise_box(k, recent_masses(k), false);
  }
}

void GridModel::update_by_recompute(std::span<const PointUpdate> updates) {
  // Only cells under an old or a new box of a changed point can change. A cell whose mass
  // belongs to an unchanged point keeps it (that point still covers the cell with the same
  // mass, and max is over a superset minus points that did not attain it), so it only needs
  // the changed points' new masses. A cell owned by a changed point must be recomputed from
  // every unchanged point covering it (max is not invertible): clear and mark those.
  memo_masses_.clear();
  for (const PointUpdate& u : updates) {
    const auto id = static_cast<std::uint32_t>(u.id);
    const Box& b = boxes_[id];
    for (int j = b.j0; j <= b.j1; ++j) {
      for (int i = b.i0; i <= b.i1; ++i) {
        const auto k = static_cast<std::uint32_t>(block_at(i >> 3, j >> 3));
        const auto local = static_cast<std::uint32_t>((j & 7) * kTile + (i & 7));
        if (block(k).owner[local] != id) continue;
        set_cell(k * kTileCells + local, 0.0, kNoOwner);
        TileInfo& info = tiles_[k];
        if (info.mask == 0) touched_.push_back(k);
        info.mask |= std::uint64_t{1} << local;
      }
    }
  }
  reindex(updates);
  recompute_marked();
  for (const PointUpdate& u : updates) {
    const auto id = static_cast<std::uint32_t>(u.id);
    raise_box(id, memo_masses(id), false);
  }
}

void GridModel::copy_values(std::vector<double>& out) const {
  out.clear();
  if (points_.empty()) return;
  out.reserve(static_cast<std::size_t>(columns()) * static_cast<std::size_t>(rows()));
  for (int j = extent_.j0; j <= extent_.j1; ++j) {
    for (int i = extent_.i0; i <= extent_.i1; ++i) out.push_back(value(i, j));
  }
}

double GridModel::completeness() const {
  if (points_.empty()) return 0.0;
  // Cells outside every box are 0, so every non-zero cell lies in the extent.
  return static_cast<double>(nonzero_) /
         (static_cast<double>(columns()) * static_cast<double>(rows()));
}

double GridModel::accuracy() const {
  if (nonzero_ == 0) return 0.0;
  const double sum = std::ldexp(static_cast<double>(sum_.hi), 64) + static_cast<double>(sum_.lo);
  return sum * 0x1p-62 / static_cast<double>(nonzero_);
}

GridModel::Shape GridModel::shape_of(const std::array<Vec2, 4>& footprint) const {
  Shape s{};
  s.xmin = s.xmax = footprint[0].x;
  s.ymin = s.ymax = footprint[0].y;
  for (std::size_t k = 0; k < 4; ++k) {
    Vec2 a = footprint[k], b = footprint[(k + 1) % 4];
    if (a.y > b.y) std::swap(a, b);
    s.edges[k] = {a, b, a.y == b.y ? 0.0 : (b.x - a.x) / (b.y - a.y)};
    s.xmin = std::min(s.xmin, footprint[k].x);
    s.xmax = std::max(s.xmax, footprint[k].x);
    s.ymin = std::min(s.ymin, a.y);
    s.ymax = std::max(s.ymax, b.y);
  }
  s.j_lo = 0;
  s.j_hi = -1;
  if (!(s.ymin < s.ymax)) return s;  // no interior: no rows
  // Rows whose open interior meets (ymin, ymax): j·g < ymax and (j+1)·g > ymin.
  s.j_lo = cell_of(s.ymin);
  s.j_hi = cell_of(s.ymax);
  if (edge(s.j_hi) == s.ymax) --s.j_hi;
  return s;
}

bool GridModel::row_span(const Shape& s, int j, int& lo, int& hi) const {
  // The footprint's interior within the row's open slab is an open convex set; it meets a
  // cell's interior iff its projection on x, the open interval between the extreme x of the
  // footprint clipped to the closed slab, meets the cell's open x interval. Those extremes lie
  // at vertices inside the slab or where edges cross its bounding lines.
  const double ya = std::max(edge(j), s.ymin), yb = std::min(edge(j + 1), s.ymax);
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  for (const Edge& e : s.edges) {
    if (e.hi.y < ya || e.lo.y > yb) continue;
    const double x_from = e.lo.y >= ya ? e.lo.x : e.lo.x + (ya - e.lo.y) * e.slope;
    const double x_to = e.hi.y <= yb ? e.hi.x : e.lo.x + (yb - e.lo.y) * e.slope;
    xmin = std::min(xmin, std::min(x_from, x_to));
    xmax = std::max(xmax, std::max(x_from, x_to));
  }
  if (!(xmin < xmax)) return false;
  lo = cell_of(xmin);
  hi = cell_of(xmax);
  if (edge(hi) == xmax) --hi;
  return lo <= hi;
}

void GridModel::overlay(const std::array<Vec2, 4>& footprint, std::vector<CellIndex>& out) const {
  out.clear();
  const Shape s = shape_of(footprint);
  for (int j = s.j_lo; j <= s.j_hi; ++j) {
    int lo = 0, hi = -1;
    if (!row_span(s, j, lo, hi)) continue;
    for (int i = lo; i <= hi; ++i) out.push_back({i, j});
  }
}

double GridModel::row_sum(int j, int lo, int hi) const {
  double sum = 0.0;
  const int tj = j >> 3, row = (j & 7) * kTile;
  for (int i = lo; i <= hi;) {
    const int ti = i >> 3, run_end = std::min(hi, ti * kTile + kTile - 1);
    const std::int32_t k = block_at(ti, tj);
    if (k == kNoBlock) {
      i = run_end + 1;
      continue;
    }
    const Block& blk = block(static_cast<std::size_t>(k));
    for (; i <= run_end; ++i) sum += blk.p[static_cast<std::size_t>(row + (i & 7))];
  }
  return sum;
}

double GridModel::collision(const std::array<Vec2, 4>& before,
                            const std::array<Vec2, 4>& after) const {
  if (nonzero_ == 0) return 0.0;
  const Shape a = shape_of(after);
  if (a.j_lo > a.j_hi) return 0.0;
  // Tiles without a block or without a non-zero cell hold only 0. In open space every tile
  // under the footprint's bounding box is empty and the query ends here.
  bool any = false;
  const int ti_lo = cell_of(a.xmin) >> 3, ti_hi = cell_of(a.xmax) >> 3;
  for (int tj = a.j_lo >> 3; tj <= a.j_hi >> 3 && !any; ++tj) {
    for (int ti = ti_lo; ti <= ti_hi && !any; ++ti) {
      const std::int32_t k = block_at(ti, tj);
      any = k != kNoBlock && tiles_[static_cast<std::size_t>(k)].nonzero != 0;
    }
  }
  if (!any) return 0.0;
  // Per row, overlay(after) and overlay(before) are single spans (the footprints are convex),
  // so their difference is at most two spans.
  const Shape b = shape_of(before);
  double sum = 0.0;
  for (int j = a.j_lo; j <= a.j_hi; ++j) {
    int lo = 0, hi = -1;
    if (!row_span(a, j, lo, hi)) continue;
    int blo = 0, bhi = -1;
    const bool shared =
        j >= b.j_lo && j <= b.j_hi && row_span(b, j, blo, bhi) && blo <= hi && bhi >= lo;
    if (!shared) {
      sum += row_sum(j, lo, hi);
    } else {
      if (lo < blo) sum += row_sum(j, lo, blo - 1);
      if (bhi < hi) sum += row_sum(j, bhi + 1, hi);
    }
    if (sum >= 1.0) return 1.0;
  }
  return sum;
}

}  // namespace scout
