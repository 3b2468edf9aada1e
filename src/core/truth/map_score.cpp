#include "core/truth/map_score.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/check.h"
#include "core/geometry/polygon.h"

namespace scout {

namespace {

/// Per cell of the lattice (origin, cell, columns, rows), row-major: whether its interior
/// overlaps an obstacle's interior (polygons, walls, a map's pixels).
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
  // Per obstacle, only the cells its bounding box overlaps can overlap it.
  std::vector<char> occupied(nx * ny, 0);
  for (const Polygon& o : env.obstacles()) {
    const auto range = [&](double lo, double hi, double start, int count, int& first, int& last) {
      const double a = std::floor((lo - start) / cell) - 1.0;
      const double b = std::floor((hi - start) / cell) + 1.0;
      first = static_cast<int>(std::clamp(a, 0.0, static_cast<double>(count)));
      last = static_cast<int>(std::clamp(b, -1.0, static_cast<double>(count - 1)));
    };
    int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
    range(o.bounds.min.x, o.bounds.max.x, origin.x, columns, i0, i1);
    range(o.bounds.min.y, o.bounds.max.y, origin.y, rows, j0, j1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        char& occ = occupied[static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i)];
        if (occ) continue;
        const Aabb box = cell_box(i, j);
        if (!box.interiors_overlap(o.bounds)) continue;
        occ = convex_overlaps(square_of(box), box, o.vertices, o.bounds) ? 1 : 0;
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
