#include "core/strategy/frontier_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/check.h"

namespace scout {

Vec2 CellMap::centre(std::size_t k) const {
  const auto c = static_cast<std::size_t>(columns);
  return origin + cell * Vec2{static_cast<double>(k % c) + 0.5, static_cast<double>(k / c) + 0.5};
}

std::ptrdiff_t CellMap::index_of(Vec2 p) const {
  const double fi = std::floor((p.x - origin.x) / cell);
  const double fj = std::floor((p.y - origin.y) / cell);
  if (!(fi >= 0.0 && fj >= 0.0 && fi < columns && fj < rows)) return -1;
  return static_cast<std::ptrdiff_t>(fj) * columns + static_cast<std::ptrdiff_t>(fi);
}

CellMap cell_map_of(const OccupancyGrid& map) {
  CellMap m;
  m.columns = map.columns() + 2;
  m.rows = map.rows() + 2;
  m.cell = map.cell_size();
  m.origin = map.origin() - Vec2{m.cell, m.cell};
  map.copy_classes(map.i0() - 1, map.j0() - 1, m.columns, m.rows, m.cells);
  return m;
}

std::vector<std::uint8_t> frontier_mask(const CellMap& map) {
  std::vector<std::uint8_t> mask(map.cells.size(), 0);
  const int w = map.columns, h = map.rows;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const std::size_t k =
          static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i);
      if (map.cells[k] != CellClass::free) continue;
      const bool unknown =
          (i > 0 && map.cells[k - 1] == CellClass::unknown) ||
          (i + 1 < w && map.cells[k + 1] == CellClass::unknown) ||
          (j > 0 && map.cells[k - static_cast<std::size_t>(w)] == CellClass::unknown) ||
          (j + 1 < h && map.cells[k + static_cast<std::size_t>(w)] == CellClass::unknown);
      mask[k] = unknown ? 1 : 0;
    }
  }
  return mask;
}

std::vector<Frontier> cluster_frontiers(const CellMap& map, const std::vector<std::uint8_t>& mask,
                                        std::size_t min_cells) {
  SCOUT_CHECK(mask.size() == map.cells.size());
  const int w = map.columns, h = map.rows;
  std::vector<std::uint8_t> seen(mask.size(), 0);
  std::vector<Frontier> out;
  std::vector<std::size_t> stack;
  for (std::size_t first = 0; first < mask.size(); ++first) {
    if (mask[first] == 0 || seen[first] != 0) continue;
    Frontier f;
    seen[first] = 1;
    stack.assign(1, first);
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      f.cells.push_back(k);
      const int i = static_cast<int>(k % static_cast<std::size_t>(w));
      const int j = static_cast<int>(k / static_cast<std::size_t>(w));
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int ni = i + di, nj = j + dj;
          if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
          const std::size_t n = static_cast<std::size_t>(nj) * static_cast<std::size_t>(w) +
                                static_cast<std::size_t>(ni);
          if (mask[n] == 0 || seen[n] != 0) continue;
          seen[n] = 1;
          stack.push_back(n);
        }
      }
    }
    if (f.cells.size() < min_cells) continue;
    std::sort(f.cells.begin(), f.cells.end());
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<double> clearance(const CellMap& map, double radius) {
  std::vector<double> out(map.cells.size(), std::numeric_limits<double>::infinity());
  const int w = map.columns, h = map.rows;
  // The offsets (di, dj) whose cell centre lies within `radius` of the square of the cell at
  // (0, 0), with that distance: the nearest point of the square is max(|d| − ½, 0) cells away
  // on each axis.
  const double r = radius / map.cell;
  const int reach = static_cast<int>(std::ceil(r + 0.5));
  struct Offset {
    int di, dj;
    double distance;  ///< units
  };
  std::vector<Offset> stamp;
  for (int dj = -reach; dj <= reach; ++dj) {
    for (int di = -reach; di <= reach; ++di) {
      const double x = std::max(std::abs(di) - 0.5, 0.0);
      const double y = std::max(std::abs(dj) - 0.5, 0.0);
      if (x * x + y * y <= r * r) stamp.push_back({di, dj, std::sqrt(x * x + y * y) * map.cell});
    }
  }
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (map.cells[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                    static_cast<std::size_t>(i)] != CellClass::occupied) {
        continue;
      }
      for (const Offset& o : stamp) {
        const int ni = i + o.di, nj = j + o.dj;
        if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
        double& c = out[static_cast<std::size_t>(nj) * static_cast<std::size_t>(w) +
                        static_cast<std::size_t>(ni)];
        c = std::min(c, o.distance);
      }
    }
  }
  return out;
}

std::vector<std::uint8_t> inflate(const CellMap& map, double radius) {
  const std::vector<double> c = clearance(map, radius);
  std::vector<std::uint8_t> blocked(c.size(), 0);
  for (std::size_t k = 0; k < c.size(); ++k) blocked[k] = std::isinf(c[k]) ? 0 : 1;
  return blocked;
}

void GridPlanner::search(const CellMap& map, const std::vector<double>& clearance,
                         std::size_t start, const Visit& visit) {
  SCOUT_CHECK(clearance.size() == map.cells.size() && start < map.cells.size());
  const std::size_t n = map.cells.size();
  distance_.assign(n, std::numeric_limits<double>::infinity());
  parent_.assign(n, -1);
  settled_.assign(n, 0);
  heap_.clear();
  cell_ = map.cell;
  const int w = map.columns, h = map.rows;
  const auto passable = [&](std::size_t k) {
    return map.cells[k] == CellClass::free && std::isinf(clearance[k]);
  };
  const auto later = [](const Entry& a, const Entry& b) {
    return a.distance > b.distance || (a.distance == b.distance && a.cell > b.cell);
  };
  distance_[start] = 0.0;
  heap_.push_back({0.0, start});
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const Entry e = heap_.back();
    heap_.pop_back();
    if (settled_[e.cell] != 0) continue;
    settled_[e.cell] = 1;
    if (!visit(e.cell, e.distance * map.cell)) return;
    // Out of the band only passable cells; in it, passable ones or free ones no nearer a wall.
    const bool escaping = !passable(e.cell);
    const double here = clearance[e.cell];
    const auto enter = [&](std::size_t k) {
      return passable(k) || (escaping && map.cells[k] == CellClass::free && clearance[k] >= here);
    };
    const int i = static_cast<int>(e.cell % static_cast<std::size_t>(w));
    const int j = static_cast<int>(e.cell / static_cast<std::size_t>(w));
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int ni = i + di, nj = j + dj;
        if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
        const std::size_t k = static_cast<std::size_t>(nj) * static_cast<std::size_t>(w) +
                              static_cast<std::size_t>(ni);
        if (settled_[k] != 0 || !enter(k)) continue;
        const bool diagonal = di != 0 && dj != 0;
        if (diagonal) {
          const std::size_t side_a = static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                                     static_cast<std::size_t>(ni);
          const std::size_t side_b = static_cast<std::size_t>(nj) * static_cast<std::size_t>(w) +
                                     static_cast<std::size_t>(i);
          if (!enter(side_a) || !enter(side_b)) continue;
        }
        const double d = e.distance + (diagonal ? std::numbers::sqrt2 : 1.0);
        if (d < distance_[k]) {
          distance_[k] = d;
          parent_[k] = static_cast<std::ptrdiff_t>(e.cell);
          heap_.push_back({d, k});
          std::push_heap(heap_.begin(), heap_.end(), later);
        }
      }
    }
  }
}

double GridPlanner::distance(std::size_t cell) const {
  if (cell >= settled_.size() || settled_[cell] == 0) {
    return std::numeric_limits<double>::infinity();
  }
  return distance_[cell] * cell_;
}

std::vector<std::size_t> GridPlanner::path_to(std::size_t cell) const {
  SCOUT_CHECK(cell < settled_.size() && settled_[cell] != 0);
  std::vector<std::size_t> path;
  for (std::ptrdiff_t k = static_cast<std::ptrdiff_t>(cell); k >= 0;
       k = parent_[static_cast<std::size_t>(k)]) {
    path.push_back(static_cast<std::size_t>(k));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace scout
