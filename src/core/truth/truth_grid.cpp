#include "core/truth/truth_grid.h"

#include <algorithm>
#include <bit>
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

}  // namespace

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
  for (std::uint8_t f : flags_) free_ += f;

  // Reachable: a flood fill over 4-neighbours from the start's cell (clamped into the lattice).
  const auto start_index = [&](double p, double o, int count) {
    return static_cast<int>(
        std::clamp(std::floor((p - o) / cell), 0.0, static_cast<double>(count - 1)));
  };
  const int si = start_index(start.x, origin.x, columns());
  const int sj = start_index(start.y, origin.y, rows());
  if ((flags_[index(si, sj)] & kFree) == 0) {
    reset_done();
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
  reset_done();
}

void TruthGrid::reset_done() {
  const std::size_t cells = flags_.size();
  done_by_row_.assign((cells + 63) / 64, 0);
  done_by_column_.assign((cells + 63) / 64, 0);
  const auto nx = static_cast<std::size_t>(columns());
  const auto ny = static_cast<std::size_t>(rows());
  for (std::size_t k = 0; k < cells; ++k) {
    if ((flags_[k] & kReachable) != 0) continue;
    const std::size_t c = (k % nx) * ny + k / nx;
    done_by_row_[k / 64] |= std::uint64_t{1} << (k % 64);
    done_by_column_[c / 64] |= std::uint64_t{1} << (c % 64);
  }
}

template <class OtherOf>
std::size_t TruthGrid::mark_run(std::vector<std::uint64_t>& done, std::size_t first,
                                std::size_t past, std::vector<std::uint64_t>& other_done,
                                OtherOf&& other_of) {
  std::size_t added = 0;
  for (std::size_t w = first / 64; w * 64 < past; ++w) {
    const std::size_t lo = std::max(first, w * 64) - w * 64;
    const std::size_t hi = std::min(past, w * 64 + 64) - w * 64;
    const std::uint64_t mask = (hi == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << hi) - 1) &
                               ~((std::uint64_t{1} << lo) - 1);
    std::uint64_t fresh = mask & ~done[w];
    if (fresh == 0) continue;
    done[w] |= fresh;
    added += static_cast<std::size_t>(std::popcount(fresh));
    while (fresh != 0) {
      const std::size_t bit = w * 64 + static_cast<std::size_t>(std::countr_zero(fresh));
      fresh &= fresh - 1;
      const std::size_t other = other_of(bit);
      other_done[other / 64] |= std::uint64_t{1} << (other % 64);
    }
  }
  return added;
}

std::size_t TruthGrid::observe(Vec2 from, Vec2 to) {
  const auto nx = static_cast<std::size_t>(columns());
  const auto ny = static_cast<std::size_t>(rows());
  std::size_t added = 0;
  for_each_interior_run(
      lattice_, from, to,
      [&](int i, int j_first, int j_past) {
        const auto column = static_cast<std::size_t>(i);
        const std::size_t base = column * ny;
        added += mark_run(done_by_column_, base + static_cast<std::size_t>(j_first),
                          base + static_cast<std::size_t>(j_past), done_by_row_,
                          [&](std::size_t bit) { return (bit - base) * nx + column; });
      },
      [&](int j, int i_first, int i_past) {
        const auto row = static_cast<std::size_t>(j);
        const std::size_t base = row * nx;
        added += mark_run(done_by_row_, base + static_cast<std::size_t>(i_first),
                          base + static_cast<std::size_t>(i_past), done_by_column_,
                          [&](std::size_t bit) { return (bit - base) * ny + row; });
      });
  observed_ += added;
  return added;
}

void TruthGrid::clear_observed() {
  observed_ = 0;
  reset_done();
}

}  // namespace scout
