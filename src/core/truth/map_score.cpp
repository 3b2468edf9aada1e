#include "core/truth/map_score.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/check.h"
#include "core/geometry/polygon.h"

namespace scout {

MapScore score_map(const Environment& env, Vec2 extent_origin, double width, double height,
                   const MapView& map, double threshold) {
  SCOUT_CHECK(map.columns >= 0 && map.rows >= 0 && std::isfinite(map.cell) && map.cell > 0.0);
  const auto nx = static_cast<std::size_t>(map.columns);
  const auto ny = static_cast<std::size_t>(map.rows);
  SCOUT_CHECK(map.p.size() == nx * ny);
  const auto edge_x = [&](int i) { return map.origin.x + static_cast<double>(i) * map.cell; };
  const auto edge_y = [&](int j) { return map.origin.y + static_cast<double>(j) * map.cell; };
  const auto cell_box = [&](int i, int j) {
    return Aabb{{edge_x(i), edge_y(j)}, {edge_x(i + 1), edge_y(j + 1)}};
  };

  // Truly occupied: per obstacle, only the cells its bounding box overlaps can overlap it.
  std::vector<char> occupied(nx * ny, 0);
  for (const Polygon& o : env.obstacles()) {
    const auto range = [&](double lo, double hi, double origin, int count, int& first, int& last) {
      const double a = std::floor((lo - origin) / map.cell) - 1.0;
      const double b = std::floor((hi - origin) / map.cell) + 1.0;
      first = static_cast<int>(std::clamp(a, 0.0, static_cast<double>(count)));
      last = static_cast<int>(std::clamp(b, -1.0, static_cast<double>(count - 1)));
    };
    int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
    range(o.bounds.min.x, o.bounds.max.x, map.origin.x, map.columns, i0, i1);
    range(o.bounds.min.y, o.bounds.max.y, map.origin.y, map.rows, j0, j1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        char& occ = occupied[static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i)];
        if (occ) continue;
        const Aabb box = cell_box(i, j);
        if (!box.interiors_overlap(o.bounds)) continue;
        const std::array<Vec2, 4> square{
            {box.min, {box.max.x, box.min.y}, box.max, {box.min.x, box.max.y}}};
        occ = convex_overlaps(square, box, o.vertices, o.bounds) ? 1 : 0;
      }
    }
  }

  if (env.map() != nullptr) {
    for (int j = 0; j < map.rows; ++j) {
      for (int i = 0; i < map.columns; ++i) {
        char& occ = occupied[static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i)];
        if (occ) continue;
        const Aabb box = cell_box(i, j);
        const std::array<Vec2, 4> square{
            {box.min, {box.max.x, box.min.y}, box.max, {box.min.x, box.max.y}}};
        occ = env.overlaps_map(square) ? 1 : 0;
      }
    }
  }
  const Aabb extent{extent_origin, {extent_origin.x + width, extent_origin.y + height}};
  MapScore s;
  for (int j = 0; j < map.rows; ++j) {
    for (int i = 0; i < map.columns; ++i) {
      if (!cell_box(i, j).interiors_overlap(extent)) continue;
      const std::size_t k = static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i);
      const bool claimed = map.p[k] >= threshold;
      ++s.cells;
      if (claimed && occupied[k]) ++s.true_positive;
      if (claimed && !occupied[k]) ++s.false_positive;
      if (!claimed && occupied[k]) ++s.false_negative;
    }
  }
  const auto ratio = [](std::size_t num, std::size_t den) {
    return den == 0 ? 1.0 : static_cast<double>(num) / static_cast<double>(den);
  };
  s.precision = ratio(s.true_positive, s.true_positive + s.false_positive);
  s.recall = ratio(s.true_positive, s.true_positive + s.false_negative);
  s.f1 = ratio(2 * s.true_positive, 2 * s.true_positive + s.false_positive + s.false_negative);
  return s;
}

}  // namespace scout
