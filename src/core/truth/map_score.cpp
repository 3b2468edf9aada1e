#include "core/truth/map_score.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/check.h"
#include "core/geometry/polygon.h"

namespace scout {

std::vector<char> truly_occupied(const Environment& env, Vec2 origin, double cell, int columns,
                                 int rows) {
  SCOUT_CHECK(columns >= 0 && rows >= 0 && std::isfinite(cell) && cell > 0.0);
  const auto nx = static_cast<std::size_t>(columns);
  const auto ny = static_cast<std::size_t>(rows);
  const auto edge_x = [&](int i) { return origin.x + static_cast<double>(i) * cell; };
  const auto edge_y = [&](int j) { return origin.y + static_cast<double>(j) * cell; };
  const auto cell_box = [&](int i, int j) {
    return Aabb{{edge_x(i), edge_y(j)}, {edge_x(i + 1), edge_y(j + 1)}};
  };
  const auto square_of = [](const Aabb& box) {
    return std::array<Vec2, 4>{{box.min, {box.max.x, box.min.y}, box.max, {box.min.x, box.max.y}}};
  };
  // The cells from `start` in steps of `cell` that [lo, hi] reaches, one more on each side,
  // clamped to the lattice (last < first when none).
  const auto range = [&](double lo, double hi, double start, int count, int& first, int& last) {
    const double a = std::floor((lo - start) / cell) - 1.0;
    const double b = std::floor((hi - start) / cell) + 1.0;
    first = static_cast<int>(std::clamp(a, 0.0, static_cast<double>(count)));
    last = static_cast<int>(std::clamp(b, -1.0, static_cast<double>(count - 1)));
  };
  // A cell counts as touched by an edge when the edge comes within `margin` of it: far more than
  // the rounding of the interpolations below, so a cell left untouched lies wholly on one side
  // of the boundary, at least `margin` from it.
  const double margin = 1e-3 * cell;
  std::vector<char> occupied(nx * ny, 0);
  std::vector<char> touched;
  std::vector<double> crossings;
  for (const Polygon& o : env.obstacles()) {
    int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
    range(o.bounds.min.x, o.bounds.max.x, origin.x, columns, i0, i1);
    range(o.bounds.min.y, o.bounds.max.y, origin.y, rows, j0, j1);
    if (i1 < i0 || j1 < j0) continue;
    const int w = i1 - i0 + 1;
    touched.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(j1 - j0 + 1), 0);
    const auto mark_rows = [&](int i, double y_lo, double y_hi) {
      const int r0 = std::max(j0, static_cast<int>(std::floor((y_lo - margin - origin.y) / cell)));
      const int r1 = std::min(j1, static_cast<int>(std::floor((y_hi + margin - origin.y) / cell)));
      for (int j = r0; j <= r1; ++j)
        touched[static_cast<std::size_t>(j - j0) * static_cast<std::size_t>(w) +
                static_cast<std::size_t>(i - i0)] = 1;
    };
    const auto& v = o.vertices;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec2 a = v[k], b = v[(k + 1) % v.size()];
      const double x_lo = std::min(a.x, b.x), x_hi = std::max(a.x, b.x);
      const int c0 = std::max(i0, static_cast<int>(std::floor((x_lo - margin - origin.x) / cell)));
      const int c1 = std::min(i1, static_cast<int>(std::floor((x_hi + margin - origin.x) / cell)));
      for (int i = c0; i <= c1; ++i) {
        if (a.x == b.x) {
          mark_rows(i, std::min(a.y, b.y), std::max(a.y, b.y));
          continue;
        }
        // The edge's y over its part within the column's slab (widened by the margin).
        const double s0 = std::max(x_lo, edge_x(i) - margin);
        const double s1 = std::min(x_hi, edge_x(i + 1) + margin);
        const double slope = (b.y - a.y) / (b.x - a.x);
        const double ya = a.y + (s0 - a.x) * slope, yb = a.y + (s1 - a.x) * slope;
        mark_rows(i, std::min(ya, yb), std::max(ya, yb));
      }
    }
    for (int j = j0; j <= j1; ++j) {
      // Where the boundary crosses the row's centre line (half-open in y, so a vertex on the
      // line counts once): a cell no edge touches is inside when an odd number lie left of it.
      const double yc = origin.y + (static_cast<double>(j) + 0.5) * cell;
      crossings.clear();
      for (std::size_t k = 0; k < v.size(); ++k) {
        const Vec2 a = v[k], b = v[(k + 1) % v.size()];
        if ((a.y > yc) == (b.y > yc)) continue;
        crossings.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
      }
      std::sort(crossings.begin(), crossings.end());
      std::size_t left = 0;
      for (int i = i0; i <= i1; ++i) {
        char& occ = occupied[static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i)];
        const double xc = origin.x + (static_cast<double>(i) + 0.5) * cell;
        while (left < crossings.size() && crossings[left] < xc) ++left;
        if (occ) continue;
        if (touched[static_cast<std::size_t>(j - j0) * static_cast<std::size_t>(w) +
                    static_cast<std::size_t>(i - i0)]) {
          const Aabb box = cell_box(i, j);
          occ = convex_overlaps(square_of(box), box, o.vertices, o.bounds) ? 1 : 0;
        } else {
          occ = (left % 2 == 1) ? 1 : 0;
        }
      }
    }
  }
  if (env.map() != nullptr) {
    for (int j = 0; j < rows; ++j) {
      for (int i = 0; i < columns; ++i) {
        char& occ = occupied[static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i)];
        if (!occ && env.overlaps_map(square_of(cell_box(i, j)))) occ = 1;
      }
    }
  }
  return occupied;
}

namespace {

/// Precision, recall and F1 from the counts.
void finish(MapScore& s) {
  const auto ratio = [](std::size_t num, std::size_t den) {
    return den == 0 ? 1.0 : static_cast<double>(num) / static_cast<double>(den);
  };
  s.precision = ratio(s.true_positive, s.true_positive + s.false_positive);
  s.recall = ratio(s.true_positive, s.true_positive + s.false_negative);
  s.f1 = ratio(2 * s.true_positive, 2 * s.true_positive + s.false_positive + s.false_negative);
}

/// Counts one cell: claimed or not, truly positive or not.
void count(MapScore& s, bool claimed, bool positive) {
  ++s.cells;
  if (claimed && positive) ++s.true_positive;
  if (claimed && !positive) ++s.false_positive;
  if (!claimed && positive) ++s.false_negative;
}

}  // namespace

MapScore score_map(const Environment& env, Vec2 extent_origin, double width, double height,
                   const MapView& map, double threshold) {
  SCOUT_CHECK(map.columns >= 0 && map.rows >= 0 && std::isfinite(map.cell) && map.cell > 0.0);
  const auto nx = static_cast<std::size_t>(map.columns);
  const auto ny = static_cast<std::size_t>(map.rows);
  SCOUT_CHECK(map.p.size() == nx * ny);
  const std::vector<char> occupied =
      truly_occupied(env, map.origin, map.cell, map.columns, map.rows);
  const auto edge_x = [&](int i) { return map.origin.x + static_cast<double>(i) * map.cell; };
  const auto edge_y = [&](int j) { return map.origin.y + static_cast<double>(j) * map.cell; };
  const auto cell_box = [&](int i, int j) {
    return Aabb{{edge_x(i), edge_y(j)}, {edge_x(i + 1), edge_y(j + 1)}};
  };

  const Aabb extent{extent_origin, {extent_origin.x + width, extent_origin.y + height}};
  MapScore s;
  for (int j = 0; j < map.rows; ++j) {
    for (int i = 0; i < map.columns; ++i) {
      if (!cell_box(i, j).interiors_overlap(extent)) continue;
      const std::size_t k = static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i);
      count(s, map.p[k] >= threshold, occupied[k] != 0);
    }
  }
  finish(s);
  return s;
}

OccupancyScore score_occupancy(const Environment& env, Vec2 extent_origin, double width,
                               double height, const OccupancyView& map) {
  SCOUT_CHECK(map.columns >= 0 && map.rows >= 0 && std::isfinite(map.cell) && map.cell > 0.0);
  const auto nx = static_cast<std::size_t>(map.columns);
  const auto ny = static_cast<std::size_t>(map.rows);
  SCOUT_CHECK(map.classes.size() == nx * ny);
  const std::vector<char> occupied =
      truly_occupied(env, map.origin, map.cell, map.columns, map.rows);
  const Aabb extent{extent_origin, {extent_origin.x + width, extent_origin.y + height}};
  OccupancyScore s;
  for (int j = 0; j < map.rows; ++j) {
    for (int i = 0; i < map.columns; ++i) {
      const Aabb box{{map.origin.x + static_cast<double>(i) * map.cell,
                      map.origin.y + static_cast<double>(j) * map.cell},
                     {map.origin.x + static_cast<double>(i + 1) * map.cell,
                      map.origin.y + static_cast<double>(j + 1) * map.cell}};
      if (!box.interiors_overlap(extent)) continue;
      const std::size_t k = static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i);
      const std::uint8_t c = map.classes[k];
      SCOUT_CHECK(c <= 2);
      count(s.occupied, c == 2, occupied[k] != 0);
      count(s.free, c == 1, occupied[k] == 0);
    }
  }
  finish(s.occupied);
  finish(s.free);
  return s;
}

}  // namespace scout
