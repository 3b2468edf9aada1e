#include "core/truth/truth_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"
#include "core/geometry/polygon.h"

namespace scout {
namespace {

/// The smallest n ≥ 1 with n·cell ≥ extent in double arithmetic, or 0 beyond `limit`.
std::size_t cells_along(double extent, double cell, std::size_t limit) {
  const double estimate = std::ceil(extent / cell);
  if (!(estimate <= static_cast<double>(limit) + 1.0)) return 0;
  auto n = static_cast<std::size_t>(std::max(1.0, estimate));
  while (n > 1 && static_cast<double>(n - 1) * cell >= extent) --n;
  while (static_cast<double>(n) * cell < extent) ++n;
  return n <= limit ? n : 0;
}

/// The pixel columns (or rows) whose closed range holds coordinate v: one, or the two beside an
/// edge v lies on exactly. Returns the first and how many (0 when outside the bitmap).
std::pair<int, int> pixels_holding(double v, int count, double (*edge)(const ObstacleBitmap&, int),
                                   const ObstacleBitmap& map, double origin) {
  const double estimate = std::floor((v - origin) / map.resolution);
  int k = static_cast<int>(std::clamp(estimate, -1.0, static_cast<double>(count)));
  while (k >= 0 && edge(map, k) > v) --k;
  while (k < count && edge(map, k + 1) <= v) ++k;
  // Now edge(k) ≤ v < edge(k + 1) (k may be −1 or count: outside).
  if (k >= 0 && k < count && edge(map, k) == v) return {k - 1, 2};
  if (k == count && edge(map, count) == v) return {count - 1, 2};
  if (k < 0 || k >= count) return {0, 0};
  return {k, 1};
}

}  // namespace

bool strictly_inside_pixels(const ObstacleBitmap& map, Vec2 p) {
  const auto [i0, ni] = pixels_holding(
      p.x, map.columns, [](const ObstacleBitmap& m, int i) { return m.x_edge(i); }, map,
      map.origin.x);
  const auto [b0, nb] = pixels_holding(
      p.y, map.rows, [](const ObstacleBitmap& m, int b) { return m.y_edge(b); }, map, map.origin.y);
  if (ni == 0 || nb == 0) return false;
  // Inside the union's interior exactly when every pixel whose closed square holds p is an
  // obstacle (a pixel outside the bitmap is free).
  for (int i = i0; i < i0 + ni; ++i) {
    for (int b = b0; b < b0 + nb; ++b) {
      if (!map.at(i, b)) return false;
    }
  }
  return true;
}

std::optional<std::size_t> TruthGrid::cell_count(double width, double height, double cell) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(width) || !positive(height) || !positive(cell)) return std::nullopt;
  // Each side is an int, so at most kMaxCells; then the product is checked.
  const std::size_t nx = cells_along(width, cell, kMaxCells);
  const std::size_t ny = cells_along(height, cell, kMaxCells);
  if (nx == 0 || ny == 0 || nx > kMaxCells / ny) return std::nullopt;
  return nx * ny;
}

TruthGrid::TruthGrid(const Environment& env, Vec2 origin, double width, double height, double cell,
                     Vec2 start) {
  SCOUT_CHECK(cell_count(width, height, cell).has_value());
  SCOUT_CHECK(std::isfinite(origin.x) && std::isfinite(origin.y));
  const std::size_t nx = cells_along(width, cell, kMaxCells);
  const std::size_t ny = cells_along(height, cell, kMaxCells);
  lattice_ = {origin, cell, static_cast<int>(nx), static_cast<int>(ny)};
  flags_.assign(nx * ny, 0);

  // Free: centres in the closed extent, then cleared where strictly inside an obstacle (only
  // the centres inside its bounding box can be).
  const double x_max = origin.x + width;
  const double y_max = origin.y + height;
  const auto centre_x = [&](int i) { return origin.x + (static_cast<double>(i) + 0.5) * cell; };
  const auto centre_y = [&](int j) { return origin.y + (static_cast<double>(j) + 0.5) * cell; };
  for (int j = 0; j < rows(); ++j) {
    if (centre_y(j) > y_max) continue;
    for (int i = 0; i < columns(); ++i) {
      if (centre_x(i) <= x_max) flags_[index(i, j)] = kFree;
    }
  }
  // The centres' index range of a coordinate interval [lo, hi], clamped to the lattice.
  const auto centre_range = [&](double lo, double hi, int count, int& first, int& last) {
    const double a = std::floor(lo / cell - 0.5) - 1.0;
    const double b = std::ceil(hi / cell - 0.5) + 1.0;
    first = static_cast<int>(std::clamp(a, 0.0, static_cast<double>(count - 1)));
    last = static_cast<int>(std::clamp(b, 0.0, static_cast<double>(count - 1)));
  };
  for (const Polygon& o : env.obstacles()) {
    if (o.bounds.max.x < origin.x || o.bounds.min.x > x_max || o.bounds.max.y < origin.y ||
        o.bounds.min.y > y_max) {
      continue;
    }
    int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
    centre_range(o.bounds.min.x - origin.x, o.bounds.max.x - origin.x, columns(), i0, i1);
    centre_range(o.bounds.min.y - origin.y, o.bounds.max.y - origin.y, rows(), j0, j1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        std::uint8_t& f = flags_[index(i, j)];
        if (f != 0 && strictly_inside(o.vertices, {centre_x(i), centre_y(j)})) f = 0;
      }
    }
  }
  if (const ObstacleBitmap* map = env.map()) {
    for (int j = 0; j < rows(); ++j) {
      for (int i = 0; i < columns(); ++i) {
        std::uint8_t& f = flags_[index(i, j)];
        if (f != 0 && strictly_inside_pixels(*map, {centre_x(i), centre_y(j)})) f = 0;
      }
    }
  }
  for (std::uint8_t f : flags_) free_ += f;

  // Reachable: a flood fill over 4-neighbours from the start's cell (clamped into the lattice).
  const auto start_index = [&](double p, double o, int count) {
    return static_cast<int>(
        std::clamp(std::floor((p - o) / cell), 0.0, static_cast<double>(count - 1)));
  };
  const int si = start_index(start.x, origin.x, columns());
  const int sj = start_index(start.y, origin.y, rows());
  if ((flags_[index(si, sj)] & kFree) == 0) {
    reset_left();
    return;
  }
  std::vector<std::size_t> stack{index(si, sj)};
  flags_[index(si, sj)] |= kReachable;
  while (!stack.empty()) {
    const std::size_t k = stack.back();
    stack.pop_back();
    ++reachable_;
    const std::size_t i = k % nx;
    const std::size_t j = k / nx;
    const auto visit = [&](std::size_t n) {
      if (flags_[n] == kFree) {
        flags_[n] |= kReachable;
        stack.push_back(n);
      }
    };
    if (i > 0) visit(k - 1);
    if (i + 1 < nx) visit(k + 1);
    if (j > 0) visit(k - nx);
    if (j + 1 < ny) visit(k + nx);
  }
  reset_left();
}

namespace {
/// The bits of a block's mask (bit 8·row + column) in column 0, every row.
constexpr std::uint64_t kColumn0 = 0x0101010101010101u;

/// The number of set bits of a mask within column 0 (at most one a byte): the bytes summed.
int column_bit_count(std::uint64_t v) {
  return static_cast<int>((v * kColumn0) >> 56);
}

/// The number of set bits of each byte value.
struct ByteCounts {
  std::uint8_t of[256] = {};
  constexpr ByteCounts() {
    for (int v = 1; v < 256; ++v) of[v] = static_cast<std::uint8_t>(of[v >> 1] + (v & 1));
  }
};
constexpr ByteCounts kByteCounts;
}  // namespace

void TruthGrid::reset_left() {
  block_columns_ = (columns() + kBlock - 1) / kBlock;
  const int block_rows = (rows() + kBlock - 1) / kBlock;
  left_.assign(static_cast<std::size_t>(block_columns_) * static_cast<std::size_t>(block_rows), 0);
  for (int j = 0; j < rows(); ++j) {
    for (int i = 0; i < columns(); ++i) {
      if (reachable(i, j)) left_[block_of(i, j)] |= bit_of(i, j);
    }
  }
}

namespace {
/// The runs' masks within a block, indexed by 8·first + last (first ≤ last, both 0..7): the bits
/// of rows [first, last] in column 0, and the bits of columns [first, last] in row 0.
struct RunMasks {
  std::uint64_t column0[64] = {};
  std::uint64_t row0[64] = {};
  constexpr RunMasks() {
    for (int lo = 0; lo < 8; ++lo) {
      for (int hi = lo; hi < 8; ++hi) {
        for (int k = lo; k <= hi; ++k) {
          column0[8 * lo + hi] |= std::uint64_t{1} << (8 * k);
          row0[8 * lo + hi] |= std::uint64_t{1} << k;
        }
      }
    }
  }
};
constexpr RunMasks kRunMasks;

/// observe's column runs: clears the run's bits of each block from the first to the last and
/// counts them. The block pointer and stride are copies and the count a 32-bit member (a beam
/// meets at most columns + rows cells), none of a type a word's store could alias, so that they
/// stay in registers. Indices are ≥ 0: shifts and masks for the divisions.
struct TakeColumnRuns {
  std::uint64_t* left;
  int stride;  // blocks a block row (at most 2¹⁸ blocks in all)
  std::uint32_t added = 0;

  void operator()(int i, int j_first, int j_past) {
    const int c = i & 7;
    const int j_last = j_past - 1;
    std::uint64_t* w = left + ((j_first >> 3) * stride + (i >> 3));
    const auto take = [&](std::uint64_t m) {
      const std::uint64_t taken = *w & (m << c);
      if (taken == 0) return;  // the usual case in explored space
      *w ^= taken;
      added += static_cast<std::uint32_t>(column_bit_count(taken >> c));
    };
    const int blocks = (j_last >> 3) - (j_first >> 3);  // past the first
    if (blocks == 0) {
      take(kRunMasks.column0[8 * (j_first & 7) + (j_last & 7)]);
      return;
    }
    take(kRunMasks.column0[8 * (j_first & 7) + 7]);
    for (int k = 1; k < blocks; ++k) {
      w += stride;
      take(kColumn0);
    }
    w += stride;
    take(kRunMasks.column0[j_last & 7]);
  }
};

/// observe's row runs: the row's byte of each block, likewise.
struct TakeRowRuns {
  std::uint64_t* left;
  int stride;
  std::uint32_t added = 0;

  void operator()(int j, int i_first, int i_past) {
    const int shift = 8 * (j & 7);
    const int i_last = i_past - 1;
    std::uint64_t* w = left + ((j >> 3) * stride + (i_first >> 3));
    const auto take = [&](std::uint64_t m) {
      const std::uint64_t taken = *w & (m << shift);
      if (taken == 0) return;
      *w ^= taken;
      added += kByteCounts.of[taken >> shift];
    };
    const int blocks = (i_last >> 3) - (i_first >> 3);
    if (blocks == 0) {
      take(kRunMasks.row0[8 * (i_first & 7) + (i_last & 7)]);
      return;
    }
    take(kRunMasks.row0[8 * (i_first & 7) + 7]);
    for (int k = 1; k < blocks; ++k) {
      ++w;
      take(0xff);
    }
    ++w;
    take(kRunMasks.row0[i_last & 7]);
  }
};
/// observe's chunk test along columns: true when no cell of columns [i0, i1) (within one block
/// column) and rows [j_lo, j_hi] is left to observe.
struct ColumnBandDone {
  const std::uint64_t* left;
  int stride;

  bool operator()(int i0, int i1, int j_lo, int j_hi) const {
    const std::uint64_t columns = kRunMasks.row0[8 * (i0 & 7) + ((i1 - 1) & 7)] * kColumn0;
    const std::uint64_t* w = left + ((j_lo >> 3) * stride + (i0 >> 3));
    const int blocks = (j_hi >> 3) - (j_lo >> 3);
    std::uint64_t mask = columns & (~std::uint64_t{0} << (8 * (j_lo & 7)));
    for (int k = 0; k < blocks; ++k, w += stride, mask = columns) {
      if ((*w & mask) != 0) return false;
    }
    return (*w & mask & (kRunMasks.column0[j_hi & 7] * 0xffu)) == 0;
  }
};

/// The same along rows: rows [j0, j1) (within one block row) and columns [i_lo, i_hi].
struct RowBandDone {
  const std::uint64_t* left;
  int stride;

  bool operator()(int j0, int j1, int i_lo, int i_hi) const {
    const std::uint64_t rows = kRunMasks.column0[8 * (j0 & 7) + ((j1 - 1) & 7)] * 0xffu;
    const std::uint64_t* w = left + ((j0 >> 3) * stride + (i_lo >> 3));
    const int blocks = (i_hi >> 3) - (i_lo >> 3);
    std::uint64_t mask = rows & (kRunMasks.row0[8 * (i_lo & 7) + 7] * kColumn0);
    for (int k = 0; k < blocks; ++k, ++w, mask = rows) {
      if ((*w & mask) != 0) return false;
    }
    return (*w & mask & (kRunMasks.row0[i_hi & 7] * kColumn0)) == 0;
  }
};
}  // namespace

std::size_t TruthGrid::observe(Vec2 from, Vec2 to) {
  TakeColumnRuns columns{left_.data(), block_columns_};
  TakeRowRuns rows{left_.data(), block_columns_};
  for_each_interior_run(lattice_, from, to, columns, rows,
                        ColumnBandDone{left_.data(), block_columns_},
                        RowBandDone{left_.data(), block_columns_}, kBlock);
  const std::size_t added = std::size_t{columns.added} + std::size_t{rows.added};
  observed_ += added;
  return added;
}

void TruthGrid::clear_observed() {
  observed_ = 0;
  reset_left();
}

}  // namespace scout
