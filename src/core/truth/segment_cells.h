#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "core/geometry/vec2.h"
#include "core/truth/orientation.h"

namespace scout {

/// A lattice of square cells: cell (i, j), 0 ≤ i < columns, 0 ≤ j < rows, is the open square
/// (edge_x(i), edge_x(i + 1)) × (edge_y(j), edge_y(j + 1)), the edges computed as below in
/// double arithmetic (so every user of the lattice sees the same edges).
struct Lattice {
  Vec2 origin;      ///< Lower-left corner of cell (0, 0).
  double cell = 1;  ///< Side of a cell, units (> 0).
  int columns = 0;  ///< Cells along x.
  int rows = 0;     ///< Cells along y.

  double edge_x(int i) const { return origin.x + static_cast<double>(i) * cell; }
  double edge_y(int j) const { return origin.y + static_cast<double>(j) * cell; }
  /// The lattice with x and y exchanged.
  Lattice transposed() const { return {{origin.y, origin.x}, cell, rows, columns}; }
};

namespace segment_cells_detail {

/// Clamps an estimated index into [lo, hi] (NaN and huge estimates included).
inline int clamp_index(double estimate, int lo, int hi) {
  if (!(estimate >= lo)) return lo;
  if (estimate >= hi) return hi;
  return static_cast<int>(estimate);
}

/// The smallest k in [lo, hi] with pred(k), for pred false below some k and true from it on
/// (hi + 1 when pred(hi) is false), searched from `guess`.
template <class Pred>
int first_true(int lo, int hi, int guess, Pred&& pred) {
  int k = std::clamp(guess, lo, hi);
  if (pred(k)) {
    while (k > lo && pred(k - 1)) --k;
    return k;
  }
  while (k < hi) {
    if (pred(++k)) return k;
  }
  return hi + 1;
}

/// A skip callback that never skips.
struct NoSkip {
  bool operator()(int, int, int, int) const { return false; }
};

/// The fixed point of walk_columns: a row position in units of 2⁻³² rows.
inline constexpr double kFixedUnit = 4294967296.0;  // 2³²

/// The walk of for_each_interior_run along the columns, for a segment with a.x ≤ b.x (and
/// a.y ≤ b.y when a.x = b.x), calling run(i, j_first, j_past) in the lattice's own frame. With
/// chunk > 0 the columns are taken in chunks that end on multiples of `chunk`; before a chunk
/// [i0, i1) the walk asks skip(i0, i1, j_lo, j_hi) with rows [j_lo, j_hi] a superset of those the
/// segment meets there, and leaves the chunk's runs out when it answers true. `band_scale`
/// multiplies the fixed point's near-edge band (1; tests set 0 to show the band is needed).
template <class Run, class Skip>
void walk_columns(const Lattice& l, Vec2 a, Vec2 b, Run& run, Skip& skip, int chunk,
                  double band_scale = 1.0) {
  const double inv = 1.0 / l.cell;
  const int last_column = l.columns - 1;
  const int last_row = l.rows - 1;
  const auto column_guess = [&](double x) {
    return clamp_index((x - l.origin.x) * inv, 0, last_column);
  };
  const auto row_guess = [&](double y) { return clamp_index((y - l.origin.y) * inv, 0, last_row); };
  // The columns whose open x-range meets [a.x, b.x]: edge_x(i + 1) > a.x and edge_x(i) < b.x.
  const int i_first =
      first_true(0, last_column, column_guess(a.x), [&](int i) { return l.edge_x(i + 1) > a.x; });
  const int i_past =
      first_true(0, last_column, column_guess(b.x), [&](int i) { return !(l.edge_x(i) < b.x); });
  if (i_first >= i_past) return;
  if (a.x == b.x) {
    // Vertical, strictly inside column i_first: the rows whose open y-range meets [a.y, b.y].
    const int j_first =
        first_true(0, last_row, row_guess(a.y), [&](int j) { return l.edge_y(j + 1) > a.y; });
    const int j_past =
        first_true(0, last_row, row_guess(b.y), [&](int j) { return !(l.edge_y(j) < b.y); });
    if (j_first < j_past) run(i_first, j_first, j_past);
    return;
  }
  const bool rising = b.y >= a.y;
  const double slope = (b.y - a.y) / (b.x - a.x);
  // a.y + (x − a.x)·slope for x in [a.x, b.x] is within 8ε(|a.y| + |b.y − a.y|) of the line's
  // y (a few roundings of terms bounded by those magnitudes); `tolerance` is generous above it.
  const double tolerance = 1e-14 * (std::abs(a.y) + 2.0 * std::abs(b.y - a.y)) + 1e-300;
  // The row whose open range holds every y within `tolerance` of `y`, or −1 (near an edge or
  // outside the lattice). Decided from the estimate's fraction, without computing the edges: the
  // estimate is within 3ε·|y − origin.y| / cell rows of the true quotient and each computed edge
  // within 2ε·(|origin.y| + rows·cell) of its true place, so a fraction farther than `margin`
  // rows from 0 and 1 puts y farther than `tolerance` from both computed edges of row j.
  const double extent = std::abs(l.origin.y) + (static_cast<double>(l.rows) + 1.0) * l.cell;
  const double margin =
      (tolerance + 1e-15 * (extent + std::abs(a.y) + std::abs(b.y))) * inv + 1e-12;
  const double rows = static_cast<double>(l.rows);
  const auto row_inside = [&](double y) {
    const double estimate = (y - l.origin.y) * inv;
    if (!(estimate >= 0.0 && estimate < rows)) return -1;
    const int j = static_cast<int>(estimate);
    const double fraction = estimate - static_cast<double>(j);  // exact (Sterbenz)
    return fraction > margin && fraction < 1.0 - margin ? j : -1;
  };
  const auto line_y = [&](double x) { return a.y + (x - a.x) * slope; };
  // The segment's y at column edge k of the walk (i_first ≤ k ≤ i_past): a's or b's where the
  // edge lies outside [a.x, b.x], else the line's.
  const auto end_y = [&](int k) {
    const double x = l.edge_x(k);
    if (x <= a.x) return a.y;
    if (x >= b.x) return b.y;
    return line_y(x);
  };

  // The inner edges k, i_first < k < i_past, lie strictly inside (a.x, b.x). There the walk
  // sums the line's row position in fixed point, v(k) = v(i_first + 1) + (k − i_first − 1)·dv in
  // units of 2⁻³² rows, exact integer sums, so that an edge costs an add. Against the exact
  // (y(k) − origin.y)/cell of the true line at the computed edge, the sum errs by
  //   start: tolerance/cell, the rounded quotient 3ε·|v| and the truncation to a unit;
  //   per column: the truncated slope (a unit) and the rounded slope 3ε·|slope|;
  //   the computed column edges, each within 2ε·(|origin.x| + columns·cell) of its place, times
  //   the slope;
  // and the computed row edges lie within 2ε·(|origin.y| + rows·cell)/cell rows of j. A position
  // whose fraction lies farther than all that (`band`, doubled, in units) from 0 and 1 decides
  // its row as row_inside would; nearer, the edge takes the exact path. The fixed point is left
  // unused (every edge takes row_inside) when the band would exceed 2⁻⁸ row or the positions
  // could leave ±2²⁸ rows.
  const int inner = i_past - i_first - 1;  // inner edges
  std::int64_t v = 0;                      // at the left edge of the current column
  std::int64_t dv = 0;
  std::uint32_t band = 0;
  bool fixed = false;
  if (inner > 0) {
    constexpr double u = 1.1102230246251565e-16;  // 2⁻⁵³
    const double v_a = (a.y - l.origin.y) * inv, v_b = (b.y - l.origin.y) * inv;
    const double v_start = (line_y(l.edge_x(i_first + 1)) - l.origin.y) * inv;
    const double s = std::abs(slope) * (1.0 + 8.0 * u);
    const double columns_across = std::abs(l.origin.x) * inv + static_cast<double>(l.columns);
    const double rows_across = std::abs(l.origin.y) * inv + static_cast<double>(l.rows) + 1.0;
    const double error = tolerance * inv * 1.01 + 4.0 * u * (std::abs(v_start) + 1.0) +
                         1.0 / kFixedUnit +
                         static_cast<double>(inner) * (1.0 / kFixedUnit + 4.0 * u * s) +
                         5.0 * u * s * columns_across + 3.0 * u * rows_across;
    const double units =
        std::ceil(2.0 * error * kFixedUnit * band_scale) + (band_scale > 0 ? 2.0 : 0.0);
    constexpr double kRange = 268435456.0;  // 2²⁸
    fixed = units < kFixedUnit / 256.0 && std::abs(v_a) < kRange && std::abs(v_b) < kRange &&
            std::abs(v_start) < kRange && s < kRange;
    if (fixed) {
      band = static_cast<std::uint32_t>(units);
      dv = static_cast<std::int64_t>(slope * kFixedUnit);
      v = static_cast<std::int64_t>(v_start * kFixedUnit) - dv;
    }
  }
  const auto rows_u = static_cast<std::uint64_t>(l.rows);
  // The row of fixed position p, or −1 near a row edge or outside the lattice.
  const auto fixed_row = [&](std::int64_t p) {
    // Below the lattice p < 0, whose bits shifted are a row far beyond it.
    const auto fraction = static_cast<std::uint32_t>(static_cast<std::uint64_t>(p));
    const auto row = static_cast<std::uint64_t>(p) >> 32;
    const bool decided =
        static_cast<std::uint32_t>(fraction - band) <= ~std::uint32_t{0} - 2 * band && row < rows_u;
    return decided ? static_cast<int>(row) : -1;
  };

  // Column i from its two end rows, when either is −1 (undecided) by the exact search: over the
  // column the segment spans x in [max(edge, a.x), min(edge, b.x)], and y between the segment's y
  // at those two ends: an end point's y (exact) or the line's y at a lattice edge, compared with
  // a row edge by the exact orientation (a point lies above the line, to the left of a → b, when
  // orient > 0).
  const auto exact_column = [&](int i, int left_row, int right_row) {
    const double x0 = l.edge_x(i);
    const double x1 = l.edge_x(i + 1);
    const bool left_is_a = x0 <= a.x;
    const bool right_is_b = x1 >= b.x;
    const double left_y = end_y(i), right_y = end_y(i + 1);
    const bool low_is_point = rising ? left_is_a : right_is_b;
    const bool high_is_point = rising ? right_is_b : left_is_a;
    const double low_x = rising ? x0 : x1;
    const double high_x = rising ? x1 : x0;
    const Vec2 low_point = rising ? a : b;
    const Vec2 high_point = rising ? b : a;
    // True when the row edge y lies strictly above the segment's lowest point over the column.
    const auto above_low = [&](double y) {
      if (low_is_point) return low_point.y < y;
      return orientation_sign(a, b, {low_x, y}) > 0;
    };
    // True when the row edge y lies strictly below the segment's highest point over the column.
    const auto below_high = [&](double y) {
      if (high_is_point) return high_point.y > y;
      return orientation_sign(a, b, {high_x, y}) < 0;
    };
    // Rows met: edge_y(j + 1) above the lowest point and edge_y(j) below the highest; a decided
    // end row stands for its search.
    const int low_row = rising ? left_row : right_row;
    const int high_row = rising ? right_row : left_row;
    const double low_y = rising ? left_y : right_y;
    const double high_y = rising ? right_y : left_y;
    const int j_first =
        low_row >= 0 ? low_row : first_true(0, last_row, row_guess(low_y), [&](int j) {
          return above_low(l.edge_y(j + 1));
        });
    const int j_past = high_row >= 0 ? high_row + 1
                                     : first_true(0, last_row, row_guess(high_y),
                                                  [&](int j) { return !below_high(l.edge_y(j)); });
    if (j_first < j_past) run(i, j_first, j_past);
  };

  // The row of edge k's y, or −1: from the fixed point at inner edges, else from row_inside.
  int left_row = row_inside(end_y(i_first));
  // The end of the current chunk; chunk ≤ 0 makes the whole walk one chunk that is never asked.
  int chunk_past = chunk > 0 ? i_first : i_past;
  for (int i = i_first; i < i_past;) {
    if (i == chunk_past) {
      chunk_past = std::min(i_past, (i / chunk + 1) * chunk);
      // The segment's rows over the chunk lie between its rows at the chunk's two ends: the fixed
      // positions widened by the band (a row met lies within it, as a decided row does), else the
      // doubles widened by `tolerance` and a row each side for the division's rounding.
      int j_lo = 0, j_hi = 0;
      if (fixed && i > i_first && chunk_past < i_past) {
        const std::int64_t v_end = v + static_cast<std::int64_t>(chunk_past - i) * dv;
        j_lo = static_cast<int>(
            std::clamp<std::int64_t>((std::min(v, v_end) - band) >> 32, 0, last_row));
        j_hi = static_cast<int>(
            std::clamp<std::int64_t>((std::max(v, v_end) + band) >> 32, 0, last_row));
      } else {
        const double y0 = end_y(i), y1 = end_y(chunk_past);
        j_lo = clamp_index((std::min(y0, y1) - tolerance - l.origin.y) * inv - 1.0, 0, last_row);
        j_hi = clamp_index((std::max(y0, y1) + tolerance - l.origin.y) * inv + 1.0, 0, last_row);
      }
      if (skip(i, chunk_past, j_lo, j_hi)) {
        v += static_cast<std::int64_t>(chunk_past - i) * dv;
        i = chunk_past;
        if (chunk_past < i_past) {
          left_row = fixed ? fixed_row(v) : row_inside(end_y(chunk_past));
        }
        continue;
      }
    }
    // The columns up to the chunk's end whose right edge is inner, while their rows are decided
    // (almost always): an add, a test and the run (both end rows decided, the rows between).
    if (fixed && left_row >= 0) {
      const int stop = std::min(chunk_past, i_past - 1);
      // Rising, the left row is the lower (both decided, so in order).
      const auto columns = [&](auto rising_now) {
        while (i < stop) {
          const std::int64_t next = v + dv;
          const int right_row = fixed_row(next);
          if (right_row < 0) break;
          if constexpr (decltype(rising_now)::value) {
            run(i, left_row, right_row + 1);
          } else {
            run(i, right_row, left_row + 1);
          }
          left_row = right_row;
          v = next;
          ++i;
        }
      };
      if (rising) {
        columns(std::true_type{});
      } else {
        columns(std::false_type{});
      }
      if (i == chunk_past || i == i_past) continue;
    }
    v += dv;  // now at edge i + 1
    const int right_row = fixed && i + 1 < i_past ? fixed_row(v) : row_inside(end_y(i + 1));
    if ((left_row | right_row) >= 0) {
      // Both ends decided: the rows between them (rising: left to right).
      const int lo = rising ? left_row : right_row;
      const int hi = rising ? right_row : left_row;
      if (lo <= hi) run(i, lo, hi + 1);
    } else {
      exact_column(i, left_row, right_row);
    }
    left_row = right_row;
    ++i;
  }
}

}  // namespace segment_cells_detail

/// Calls column_run(i, j_first, j_past) or row_run(j, i_first, i_past) for runs of cells, each
/// cell once, that together are every cell of the lattice whose open interior the closed
/// segment [a, b] meets. Exact for finite inputs: a segment along a cell edge meets neither cell
/// beside it there, one through a lattice vertex meets neither diagonal neighbour, a segment
/// ending on an edge does not enter the cell beyond, and a segment of zero length marks the
/// cell whose interior holds the point. Every decision compares exact double coordinates or
/// takes the exact orientation sign of a lattice vertex against the line (orientation.h); the
/// rounded line is used only where its error bound cannot change the answer.
///
/// The walk steps along the axis the segment spans fewer lattice lines of: along x it reports
/// one column run per column crossed, along y one row run per row. Between the end columns a run
/// costs an integer add and a test where the line's row, summed in fixed point, lies clear of a
/// row edge (almost everywhere); elsewhere it costs an exact span search; plus whatever the
/// callbacks do.
///
/// With chunk > 0 the walk first asks, for each chunk of columns (or rows) ending on a multiple of
/// `chunk`, column_skip(i0, i1, j_lo, j_hi) (or row_skip(j0, j1, i_lo, i_hi)) with a range of
/// rows (columns) that holds every run of the chunk; when it answers true the chunk's runs are
/// not reported. A caller that knows nothing is left to do there saves the walk of the chunk.
template <class ColumnRun, class RowRun, class ColumnSkip, class RowSkip>
void for_each_interior_run(const Lattice& l, Vec2 a, Vec2 b, ColumnRun&& column_run,
                           RowRun&& row_run, ColumnSkip&& column_skip, RowSkip&& row_skip,
                           int chunk) {
  if (l.columns <= 0 || l.rows <= 0) return;
  const auto ordered = [](Vec2& p, Vec2& q) {
    if (q.x < p.x || (q.x == p.x && q.y < p.y)) std::swap(p, q);
  };
  if (std::abs(b.x - a.x) <= std::abs(b.y - a.y)) {
    ordered(a, b);
    segment_cells_detail::walk_columns(l, a, b, column_run, column_skip, chunk);
    return;
  }
  // Mostly horizontal: walk the rows, as the columns of the transposed lattice.
  Vec2 ta{a.y, a.x}, tb{b.y, b.x};
  ordered(ta, tb);
  segment_cells_detail::walk_columns(l.transposed(), ta, tb, row_run, row_skip, chunk);
}

/// for_each_interior_run without skipping.
template <class ColumnRun, class RowRun>
void for_each_interior_run(const Lattice& l, Vec2 a, Vec2 b, ColumnRun&& column_run,
                           RowRun&& row_run) {
  for_each_interior_run(l, a, b, column_run, row_run, segment_cells_detail::NoSkip{},
                        segment_cells_detail::NoSkip{}, 0);
}

/// Calls visit(i, j) once for every cell of the lattice whose open interior the closed segment
/// [a, b] meets (for_each_interior_run, cell by cell).
template <class Visit>
void for_each_interior_cell(const Lattice& l, Vec2 a, Vec2 b, Visit&& visit) {
  for_each_interior_run(
      l, a, b,
      [&](int i, int j_first, int j_past) {
        for (int j = j_first; j < j_past; ++j) visit(i, j);
      },
      [&](int j, int i_first, int i_past) {
        for (int i = i_first; i < i_past; ++i) visit(i, j);
      });
}

}  // namespace scout
