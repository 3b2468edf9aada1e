#include "core/occupancy/occupancy.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <utility>

#include "core/check.h"
#include "core/truth/segment_cells.h"

namespace scout {

namespace {
/// floor(v) as an int, clamped into [lo, hi] (NaN to lo).
int clamped_floor(double v, int lo, int hi) {
  if (!(v >= lo)) return lo;
  if (v >= hi) return hi;
  return static_cast<int>(std::floor(v));
}
}  // namespace

std::uint64_t OccupancyGrid::Identity::next() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}

OccupancyGrid::OccupancyGrid(const OccupancyParams& params)
    : cell_(params.cell),
      inv_cell_(1.0 / params.cell),
      free_range_(params.free_range),
      anchor_(params.limit_min) {
  SCOUT_CHECK(std::isfinite(cell_) && cell_ > 0.0 && params.limit_min.x < params.limit_max.x &&
              params.limit_min.y < params.limit_max.y && !(free_range_ < 0.0));
  const auto count = [&](double extent) {
    const double n = std::ceil(extent * inv_cell_);
    SCOUT_CHECK(n >= 1.0 && n < 1e9);
    return static_cast<int>(n);
  };
  lattice_columns_ = count(params.limit_max.x - params.limit_min.x);
  lattice_rows_ = count(params.limit_max.y - params.limit_min.y);
}

Vec2 OccupancyGrid::origin() const {
  return {anchor_.x + static_cast<double>(i0_) * cell_,
          anchor_.y + static_cast<double>(j0_) * cell_};
}

void OccupancyGrid::cell_of(Vec2 p, int& i, int& j) const {
  // The lattice's own edges decide: an estimate, corrected against edge_x(i) ≤ p.x < edge_x(i+1).
  const Lattice l{anchor_, cell_, lattice_columns_, lattice_rows_};
  const auto locate = [](double v, double origin, double inv, auto edge) {
    const double e = std::floor((v - origin) * inv);
    int k = e >= -2e9 && e <= 2e9 ? static_cast<int>(e) : (e < 0 ? -2000000000 : 2000000000);
    if (edge(k) > v)
      --k;
    else if (edge(k + 1) <= v)
      ++k;
    return k;
  };
  i = locate(p.x, anchor_.x, inv_cell_, [&](int k) { return l.edge_x(k); });
  j = locate(p.y, anchor_.y, inv_cell_, [&](int k) { return l.edge_y(k); });
}

bool OccupancyGrid::known(int i, int j) const {
  return stored(i, j) && *at(i, j) != kUnknown;
}

float OccupancyGrid::log_odds(int i, int j) const {
  return known(i, j) ? *at(i, j) : 0.0f;
}

double OccupancyGrid::probability(int i, int j) const {
  if (!known(i, j)) return 0.5;
  return 1.0 - 1.0 / (1.0 + std::exp(static_cast<double>(*at(i, j))));
}

CellClass OccupancyGrid::classify(int i, int j) const {
  if (!known(i, j)) return CellClass::unknown;
  return *at(i, j) > 0.0f ? CellClass::occupied : CellClass::free;
}

void OccupancyGrid::copy_classes(int i0, int j0, int columns, int rows,
                                 std::vector<CellClass>& out) const {
  out.assign(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows),
             CellClass::unknown);
  for (int j = std::max(j0, j0_); j < std::min(j0 + rows, j0_ + rows_); ++j) {
    for (int i = std::max(i0, i0_); i < std::min(i0 + columns, i0_ + columns_); ++i) {
      out[static_cast<std::size_t>(j - j0) * static_cast<std::size_t>(columns) +
          static_cast<std::size_t>(i - i0)] = classify(i, j);
    }
  }
}

void OccupancyGrid::changed(const float* v) {
  const auto k = static_cast<std::size_t>(v - values_.data());
  const auto c = static_cast<std::size_t>(columns_);
  const int ti = (static_cast<int>(k % c) + i0_) / kTile;
  const int tj = (static_cast<int>(k / c) + j0_) / kTile;
  tiles_[static_cast<std::size_t>(tj - tj0_) * static_cast<std::size_t>(tile_columns_) +
         static_cast<std::size_t>(ti - ti0_)] = ++generation_;
  if (!journal_wanted_) {  // no reader yet: the journal would start with the next change
    journal_first_ = generation_ + 1;
    return;
  }
  if (journal_.size() >= values_.size()) {  // restart: older readers fall back to the tiles
    journal_.clear();
    journal_first_ = generation_;
  }
  journal_.push_back(static_cast<std::uint32_t>(k));
}

void OccupancyGrid::keep_journal() const {
  // The journal starts with the next change (journal_first_ is already past every change so
  // far, none of them journalled).
  if (values_.size() <= std::numeric_limits<std::uint32_t>::max()) journal_wanted_ = true;
}

bool OccupancyGrid::changed_cells_since(std::uint64_t since,
                                        std::vector<std::pair<int, int>>& out) const {
  keep_journal();  // the first reader starts it
  if (since >= generation_) return true;
  if (!journal_wanted_ || since + 1 < journal_first_) return false;
  const auto c = static_cast<std::size_t>(columns_);
  for (auto e = static_cast<std::size_t>(since + 1 - journal_first_); e < journal_.size(); ++e) {
    const std::size_t k = journal_[e];
    out.emplace_back(static_cast<int>(k % c) + i0_, static_cast<int>(k / c) + j0_);
  }
  return true;
}

void OccupancyGrid::changed_since(std::uint64_t since, std::vector<CellRect>& out) const {
  for (int tj = 0; tj < tile_rows_; ++tj) {
    for (int ti = 0; ti < tile_columns_; ++ti) {
      if (tiles_[static_cast<std::size_t>(tj) * static_cast<std::size_t>(tile_columns_) +
                 static_cast<std::size_t>(ti)] <= since) {
        continue;
      }
      const int i = (ti0_ + ti) * kTile, j = (tj0_ + tj) * kTile;
      out.push_back({std::max(i, i0_), std::max(j, j0_), std::min(i + kTile, i0_ + columns_),
                     std::min(j + kTile, j0_ + rows_)});
    }
  }
}

void OccupancyGrid::cover(int ia, int ja, int ib, int jb) {
  // [ia, ib] × [ja, jb], already clipped to the lattice.
  if (columns_ > 0 && ia >= i0_ && ja >= j0_ && ib < i0_ + columns_ && jb < j0_ + rows_) return;
  int ni0 = ia, nj0 = ja, ni1 = ib + 1, nj1 = jb + 1;
  if (columns_ > 0) {
    // Grow to the union, at least doubling an axis that grows, within the lattice.
    ni0 = std::min(ni0, i0_);
    nj0 = std::min(nj0, j0_);
    ni1 = std::max(ni1, i0_ + columns_);
    nj1 = std::max(nj1, j0_ + rows_);
    const auto widen = [](int& lo, int& hi, int old_lo, int old_hi, int limit) {
      const int need = 2 * (old_hi - old_lo) - (hi - lo);
      const bool down = lo<old_lo, up = hi> old_hi;
      if (need <= 0 || (!down && !up)) return;
      if (down && up) {
        lo -= need / 2;
        hi += need - need / 2;
      } else if (down) {
        lo -= need;
      } else {
        hi += need;
      }
      lo = std::max(0, lo);
      hi = std::min(limit, hi);
    };
    widen(ni0, ni1, i0_, i0_ + columns_, lattice_columns_);
    widen(nj0, nj1, j0_, j0_ + rows_, lattice_rows_);
  }
  std::vector<float> grown(
      static_cast<std::size_t>(ni1 - ni0) * static_cast<std::size_t>(nj1 - nj0), kUnknown);
  for (int j = j0_; j < j0_ + rows_; ++j) {
    std::copy_n(at(i0_, j), columns_,
                grown.data() +
                    static_cast<std::size_t>(j - nj0) * static_cast<std::size_t>(ni1 - ni0) +
                    static_cast<std::size_t>(i0_ - ni0));
  }
  values_ = std::move(grown);
  i0_ = ni0;
  j0_ = nj0;
  columns_ = ni1 - ni0;
  rows_ = nj1 - nj0;
  // A growth counts as a change of every tile (a reader remaps or rebuilds on it).
  ti0_ = i0_ / kTile;
  tj0_ = j0_ / kTile;
  tile_columns_ = (i0_ + columns_ - 1) / kTile - ti0_ + 1;
  tile_rows_ = (j0_ + rows_ - 1) / kTile - tj0_ + 1;
  tiles_.assign(static_cast<std::size_t>(tile_columns_) * static_cast<std::size_t>(tile_rows_),
                ++generation_);
  journal_.clear();  // the indices are of the old rectangle
  journal_first_ = generation_ + 1;
  if (values_.size() > std::numeric_limits<std::uint32_t>::max()) journal_wanted_ = false;
}

void OccupancyGrid::insert(Vec2 origin, Vec2 dir, const double* range) {
  if (range != nullptr) {
    beam(origin, origin + *range * dir, true);
  } else if (std::isfinite(free_range_)) {
    beam(origin, origin + free_range_ * dir, false);
  }
}

void OccupancyGrid::insert_hit(Vec2 origin, Vec2 end) {
  beam(origin, end, true);
}

void OccupancyGrid::insert_miss(Vec2 origin, Vec2 end) {
  beam(origin, end, false);
}

void OccupancyGrid::beam(Vec2 origin, Vec2 end, bool hit) {
  if (!(std::isfinite(origin.x) && std::isfinite(origin.y) && std::isfinite(end.x) &&
        std::isfinite(end.y))) {
    return;
  }
  // The cells the segment can meet: its bounding box's, one more on each side for edges, clipped.
  const double lo_x = std::min(origin.x, end.x), hi_x = std::max(origin.x, end.x);
  const double lo_y = std::min(origin.y, end.y), hi_y = std::max(origin.y, end.y);
  const int ia = clamped_floor((lo_x - anchor_.x) * inv_cell_ - 1.0, 0, lattice_columns_ - 1);
  const int ib = clamped_floor((hi_x - anchor_.x) * inv_cell_ + 1.0, 0, lattice_columns_ - 1);
  const int ja = clamped_floor((lo_y - anchor_.y) * inv_cell_ - 1.0, 0, lattice_rows_ - 1);
  const int jb = clamped_floor((hi_y - anchor_.y) * inv_cell_ + 1.0, 0, lattice_rows_ - 1);
  const bool outside = hi_x < anchor_.x || hi_y < anchor_.y ||
                       lo_x > anchor_.x + lattice_columns_ * cell_ ||
                       lo_y > anchor_.y + lattice_rows_ * cell_;
  if (outside) return;
  cover(ia, ja, ib, jb);
  const Lattice whole{anchor_, cell_, lattice_columns_, lattice_rows_};
  int hit_i = -1, hit_j = -1;
  if (hit) {
    cell_of(end, hit_i, hit_j);
    // An end exactly on a cell edge that the beam reaches going down that axis: the hit is the
    // cell below the edge, the one the beam enters at its end (where what it hit lies), as for
    // end + ε·dir; going up, the half-open cell is already that one.
    if (end.x < origin.x && whole.edge_x(hit_i) == end.x) --hit_i;
    if (end.y < origin.y && whole.edge_y(hit_j) == end.y) --hit_j;
    if (stored(hit_i, hit_j)) {
      update(at(hit_i, hit_j), log_odds::kHit);
    } else {
      hit_i = hit_j = -1;
    }
  }
  // Every cell the segment meets lies in its box grown by one cell, which is stored now.
  const std::size_t stride = static_cast<std::size_t>(columns_);
  for_each_interior_run(
      whole, origin, end,
      [&](int i, int j_first, int j_past) {
        float* v = at(i, j_first);
        for (int j = j_first; j < j_past; ++j, v += stride) {
          if (i == hit_i && j == hit_j) continue;
          update(v, log_odds::kMiss);
        }
      },
      [&](int j, int i_first, int i_past) {
        float* v = at(i_first, j);
        for (int i = i_first; i < i_past; ++i, ++v) {
          if (i == hit_i && j == hit_j) continue;
          update(v, log_odds::kMiss);
        }
      });
}

}  // namespace scout
