#include "core/strategy/frontier_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/check.h"

namespace scout {

namespace {
/// Whether cell k is a frontier cell: free, with an unknown 4-neighbour inside the rectangle.
bool frontier_cell(const CellMap& map, std::size_t k) {
  const auto& c = map.cells;
  if (c[k] != CellClass::free) return false;
  const int w = map.columns, h = map.rows;
  const int i = static_cast<int>(k % static_cast<std::size_t>(w));
  const int j = static_cast<int>(k / static_cast<std::size_t>(w));
  return (i > 0 && c[k - 1] == CellClass::unknown) ||
         (i + 1 < w && c[k + 1] == CellClass::unknown) ||
         (j > 0 && c[k - static_cast<std::size_t>(w)] == CellClass::unknown) ||
         (j + 1 < h && c[k + static_cast<std::size_t>(w)] == CellClass::unknown);
}

/// The offsets (of(o) gives (di, dj)) as index steps in a map of `columns` columns, and the
/// largest |di| or |dj| among them.
template <class Offsets, class Of>
void index_steps(const Offsets& offsets, int columns, Of of, std::vector<std::ptrdiff_t>& steps,
                 int& reach) {
  steps.clear();
  reach = 0;
  for (const auto& o : offsets) {
    const auto [di, dj] = of(o);
    steps.push_back(static_cast<std::ptrdiff_t>(dj) * columns + di);
    reach = std::max({reach, std::abs(di), std::abs(dj)});
  }
}

/// A cell's kind for the planner (passability()): 0 not free, 1 free in the band, 2 passable.
std::uint8_t cell_kind(CellClass c, double clearance) {
  return c != CellClass::free ? 0 : (std::isinf(clearance) ? 2 : 1);
}
}  // namespace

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
  for (std::size_t k = 0; k < mask.size(); ++k) mask[k] = frontier_cell(map, k) ? 1 : 0;
  return mask;
}

std::vector<Frontier> cluster_frontiers(const CellMap& map, const std::vector<std::uint8_t>& mask,
                                        std::size_t min_cells) {
  SCOUT_CHECK(mask.size() == map.cells.size());
  // The marked cells in ascending order: each group is then found from its lowest cell.
  std::vector<std::size_t> cells;
  for (std::size_t k = 0; k < mask.size(); ++k) {
    if (mask[k] != 0) cells.push_back(k);
  }
  std::vector<std::int32_t> scratch;
  return cluster_cells(map, cells, min_cells, scratch);
}

std::vector<ClearanceOffset> clearance_stamp(double cell, double radius) {
  // The nearest point of the square of cell (0, 0) to the centre of cell (di, dj) is
  // max(|d| − ½, 0) cells away on each axis.
  const double r = radius / cell;
  const int reach = static_cast<int>(std::ceil(r + 0.5));
  std::vector<ClearanceOffset> stamp;
  for (int dj = -reach; dj <= reach; ++dj) {
    for (int di = -reach; di <= reach; ++di) {
      const double x = std::max(std::abs(di) - 0.5, 0.0);
      const double y = std::max(std::abs(dj) - 0.5, 0.0);
      if (x * x + y * y <= r * r) stamp.push_back({di, dj, std::sqrt(x * x + y * y) * cell});
    }
  }
  return stamp;
}

std::vector<double> clearance(const CellMap& map, double radius) {
  std::vector<double> out(map.cells.size(), std::numeric_limits<double>::infinity());
  const int w = map.columns, h = map.rows;
  const std::vector<ClearanceOffset> stamp = clearance_stamp(map.cell, radius);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (map.cells[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                    static_cast<std::size_t>(i)] != CellClass::occupied) {
        continue;
      }
      for (const ClearanceOffset& o : stamp) {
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

std::vector<std::uint8_t> passability(const CellMap& map, const std::vector<double>& clearance) {
  SCOUT_CHECK(clearance.size() == map.cells.size());
  std::vector<std::uint8_t> kinds(map.cells.size(), 0);
  for (std::size_t k = 0; k < kinds.size(); ++k) kinds[k] = cell_kind(map.cells[k], clearance[k]);
  return kinds;
}

std::vector<Frontier> cluster_cells(const CellMap& map, const std::vector<std::size_t>& cells,
                                    std::size_t min_cells, std::vector<std::int32_t>& scratch) {
  // Union-find over the listed cells: scratch holds each listed cell's position in `cells` + 1.
  // Each cell is joined to its listed neighbours that come before it in the raster (left, and the
  // three below), so every 8-adjacent pair is joined once, from the later cell. A root is always
  // the group's lowest position, so with `cells` ascending the groups come out ordered by their
  // lowest cell and, filled in list order, each ascending.
  if (scratch.size() != map.cells.size()) scratch.assign(map.cells.size(), 0);
  const auto n = static_cast<std::int32_t>(cells.size());
  for (std::int32_t p = 0; p < n; ++p) scratch[cells[static_cast<std::size_t>(p)]] = p + 1;
  std::vector<std::int32_t> parent(cells.size());
  const auto find = [&](std::int32_t p) {
    while (parent[static_cast<std::size_t>(p)] != p) {
      const std::int32_t up = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(p)])];
      parent[static_cast<std::size_t>(p)] = up;  // path halving
      p = up;
    }
    return p;
  };
  const int w = map.columns;
  for (std::int32_t p = 0; p < n; ++p) {
    parent[static_cast<std::size_t>(p)] = p;
    const std::size_t k = cells[static_cast<std::size_t>(p)];
    const int i = static_cast<int>(k % static_cast<std::size_t>(w));
    const int j = static_cast<int>(k / static_cast<std::size_t>(w));
    const auto join = [&](int ni, int nj) {
      if (ni < 0 || nj < 0 || ni >= w) return;
      const std::int32_t q = scratch[static_cast<std::size_t>(nj) * static_cast<std::size_t>(w) +
                                     static_cast<std::size_t>(ni)];
      if (q == 0) return;
      const std::int32_t a = find(p), b = find(q - 1);
      if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    };
    join(i - 1, j);
    join(i - 1, j - 1);
    join(i, j - 1);
    join(i + 1, j - 1);
  }
  // Sizes by root, then the kept groups numbered in order of their root (their lowest cell).
  std::vector<std::int32_t> slot(cells.size(), 0);
  for (std::int32_t p = 0; p < n; ++p) ++slot[static_cast<std::size_t>(find(p))];
  std::vector<Frontier> out;
  for (std::int32_t p = 0; p < n; ++p) {
    auto& s = slot[static_cast<std::size_t>(p)];
    if (parent[static_cast<std::size_t>(p)] != p) continue;
    if (static_cast<std::size_t>(s) < min_cells) {
      s = -1;
      continue;
    }
    out.emplace_back().cells.reserve(static_cast<std::size_t>(s));
    s = static_cast<std::int32_t>(out.size() - 1);
  }
  for (std::int32_t p = 0; p < n; ++p) {
    const std::int32_t s = slot[static_cast<std::size_t>(find(p))];
    if (s >= 0) {
      out[static_cast<std::size_t>(s)].cells.push_back(cells[static_cast<std::size_t>(p)]);
    }
  }
  for (std::size_t k : cells) scratch[k] = 0;
  return out;
}

std::vector<std::pair<int, int>> approach_offsets(double cell, double radius) {
  const int reach = static_cast<int>(std::floor(radius / cell));
  std::vector<std::pair<int, int>> offsets;
  for (int dj = -reach; dj <= reach; ++dj) {
    for (int di = -reach; di <= reach; ++di) {
      if (static_cast<double>(di * di + dj * dj) * cell * cell <= radius * radius) {
        offsets.push_back({di, dj});
      }
    }
  }
  return offsets;
}

void FrontierLayers::count_approach(std::size_t k, std::uint32_t by) {
  const int w = map_.columns, h = map_.rows;
  const int i = static_cast<int>(k % static_cast<std::size_t>(w));
  const int j = static_cast<int>(k / static_cast<std::size_t>(w));
  if (i >= approach_reach_ && j >= approach_reach_ && i + approach_reach_ < w &&
      j + approach_reach_ < h) {
    // The whole disk inside the rectangle (almost always): by index.
    for (const std::ptrdiff_t d : approach_steps_) {
      approaching_[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(k) + d)] += by;
    }
    return;
  }
  // Near the edge the disk is clipped (a radius wider than the margin reaches past it).
  for (const auto& [di, dj] : approach_) {
    const int ni = i + di, nj = j + dj;
    if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
    approaching_[static_cast<std::size_t>(nj) * static_cast<std::size_t>(w) +
                 static_cast<std::size_t>(ni)] += by;
  }
}

void FrontierLayers::rebuild(const OccupancyGrid& map, const std::vector<Vec2>& bumps,
                             double radius, double approach) {
  map_ = cell_map_of(map);
  const std::size_t n = map_.cells.size();
  bumped_.assign(n, 0);
  for (Vec2 b : bumps) {
    if (const std::ptrdiff_t k = map_.index_of(b); k >= 0) {
      bumped_[static_cast<std::size_t>(k)] = 1;
      map_.cells[static_cast<std::size_t>(k)] = CellClass::occupied;
    }
  }
  mask_ = frontier_mask(map_);
  clearance_ = scout::clearance(map_, radius);
  passable_ = passability(map_, clearance_);
  stamp_ = clearance_stamp(map_.cell, radius);
  index_steps(
      stamp_, map_.columns,
      [](const ClearanceOffset& o) {
        return std::pair{o.di, o.dj};
      },
      stamp_steps_, stamp_reach_);
  approach_ = approach_offsets(map_.cell, approach);
  index_steps(
      approach_, map_.columns, [](const std::pair<int, int>& o) { return o; }, approach_steps_,
      approach_reach_);
  approaching_.assign(n, 0);
  frontier_.clear();
  position_.assign(n, -1);
  free_ = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (mask_[k] != 0) {
      position_[k] = static_cast<std::int32_t>(frontier_.size());
      frontier_.push_back(k);
      count_approach(k, 1);
    }
    if (map_.cells[k] == CellClass::free) ++free_;
  }
  stale_.assign(n, 0);
  bumps_ = bumps.size();
  radius_ = radius;
  approach_radius_ = approach;
  identity_ = map.identity();
  generation_ = map.class_generation();
  // The map keeps no journal until a reader wants one: from here on, so that the next sync can
  // read the cells changed instead of whole tiles.
  map.keep_journal();
  i0_ = map.i0();
  j0_ = map.j0();
  columns_ = map.columns();
  rows_ = map.rows();
  ++rebuilds_;
}

void FrontierLayers::set_mask(std::size_t k) {
  const bool frontier = frontier_cell(map_, k);
  if (frontier == (mask_[k] != 0)) return;
  mask_[k] = frontier ? 1 : 0;
  count_approach(k, frontier ? 1U : ~0U);  // +1 or, wrapping, −1
  if (frontier) {
    position_[k] = static_cast<std::int32_t>(frontier_.size());
    frontier_.push_back(k);
  } else {
    const auto p = static_cast<std::size_t>(position_[k]);
    frontier_[p] = frontier_.back();
    position_[frontier_[p]] = static_cast<std::int32_t>(p);
    frontier_.pop_back();
    position_[k] = -1;
  }
}

void FrontierLayers::sync(const OccupancyGrid& map, const std::vector<Vec2>& bumps, double radius,
                          double approach) {
  if (map.identity() != identity_ || map.i0() != i0_ || map.j0() != j0_ ||
      map.columns() != columns_ || map.rows() != rows_ || map.cell_size() != map_.cell ||
      radius != radius_ || approach != approach_radius_ || bumps.size() < bumps_) {
    rebuild(map, bumps, radius, approach);
    return;
  }
  // The cells whose class changed: in the tiles the map reports, then the new bumps.
  changes_.clear();
  if (map.class_generation() != generation_) {
    const auto w = static_cast<std::size_t>(map_.columns);
    const auto visit = [&](int i, int j) {
      const std::size_t k =
          static_cast<std::size_t>(j - j0_ + 1) * w + static_cast<std::size_t>(i - i0_ + 1);
      if (bumped_[k] != 0) return;
      const CellClass now = map.classify(i, j);
      if (now == map_.cells[k]) return;
      changes_.push_back({k, map_.cells[k], now});
      map_.cells[k] = now;
    };
    cells_.clear();
    if (map.changed_cells_since(generation_, cells_)) {
      for (const auto& [i, j] : cells_) visit(i, j);
    } else {
      ++tile_syncs_;
      tiles_.clear();
      map.changed_since(generation_, tiles_);
      for (const OccupancyGrid::CellRect& t : tiles_) {
        for (int j = t.j0; j < t.j1; ++j) {
          for (int i = t.i0; i < t.i1; ++i) visit(i, j);
        }
      }
    }
    generation_ = map.class_generation();
  }
  for (; bumps_ < bumps.size(); ++bumps_) {
    const std::ptrdiff_t b = map_.index_of(bumps[bumps_]);
    if (b < 0 || bumped_[static_cast<std::size_t>(b)] != 0) continue;
    const auto k = static_cast<std::size_t>(b);
    bumped_[k] = 1;
    if (map_.cells[k] == CellClass::occupied) continue;
    changes_.push_back({k, map_.cells[k], CellClass::occupied});
    map_.cells[k] = CellClass::occupied;
  }
  if (changes_.empty()) return;

  // Free count and clearance: an occupied cell added lowers the clearance within its stamp; one
  // removed leaves the cells within its stamp to be recomputed from the classes now.
  const int w = map_.columns, h = map_.rows;
  const auto index = [w](int i, int j) {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i);
  };
  stale_cells_.clear();
  for (const Change& c : changes_) {
    if (c.before == CellClass::free) --free_;
    if (c.after == CellClass::free) ++free_;
    const int i = static_cast<int>(c.cell % static_cast<std::size_t>(w));
    const int j = static_cast<int>(c.cell / static_cast<std::size_t>(w));
    if (c.before == CellClass::occupied) {
      for (const ClearanceOffset& o : stamp_) {
        const int ni = i + o.di, nj = j + o.dj;
        if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
        const std::size_t n = index(ni, nj);
        if (stale_[n] != 0) continue;
        stale_[n] = 1;
        stale_cells_.push_back(n);
      }
    } else if (c.after == CellClass::occupied) {
      for (const ClearanceOffset& o : stamp_) {
        const int ni = i + o.di, nj = j + o.dj;
        if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
        double& v = clearance_[index(ni, nj)];
        v = std::min(v, o.distance);
      }
    }
  }
  for (std::size_t n : stale_cells_) {
    const int i = static_cast<int>(n % static_cast<std::size_t>(w));
    const int j = static_cast<int>(n / static_cast<std::size_t>(w));
    double v = std::numeric_limits<double>::infinity();
    if (i >= stamp_reach_ && j >= stamp_reach_ && i + stamp_reach_ < w && j + stamp_reach_ < h) {
      // The whole stamp inside the rectangle: by index.
      for (std::size_t o = 0; o < stamp_.size(); ++o) {
        const auto from =
            static_cast<std::size_t>(static_cast<std::ptrdiff_t>(n) - stamp_steps_[o]);
        if (map_.cells[from] == CellClass::occupied) v = std::min(v, stamp_[o].distance);
      }
    } else {
      for (const ClearanceOffset& o : stamp_) {
        const int oi = i - o.di, oj = j - o.dj;
        if (oi < 0 || oj < 0 || oi >= w || oj >= h) continue;
        if (map_.cells[index(oi, oj)] == CellClass::occupied) v = std::min(v, o.distance);
      }
    }
    clearance_[n] = v;
    stale_[n] = 0;
  }
  // The planner's kinds: a cell's own, and those within the stamp of an occupied cell added or
  // removed (whose clearance may have changed).
  const auto kind = [&](std::size_t n) { passable_[n] = cell_kind(map_.cells[n], clearance_[n]); };
  for (const Change& c : changes_) {
    if (c.before != CellClass::occupied && c.after != CellClass::occupied) {
      kind(c.cell);
      continue;
    }
    const int i = static_cast<int>(c.cell % static_cast<std::size_t>(w));
    const int j = static_cast<int>(c.cell / static_cast<std::size_t>(w));
    for (const ClearanceOffset& o : stamp_) {
      const int ni = i + o.di, nj = j + o.dj;
      if (ni >= 0 && nj >= 0 && ni < w && nj < h) kind(index(ni, nj));
    }
  }
  // The frontier mask: a cell's class decides its own status and its 4 neighbours'.
  for (const Change& c : changes_) {
    const int i = static_cast<int>(c.cell % static_cast<std::size_t>(w));
    const int j = static_cast<int>(c.cell / static_cast<std::size_t>(w));
    set_mask(c.cell);
    if (i > 0) set_mask(c.cell - 1);
    if (i + 1 < w) set_mask(c.cell + 1);
    if (j > 0) set_mask(c.cell - static_cast<std::size_t>(w));
    if (j + 1 < h) set_mask(c.cell + static_cast<std::size_t>(w));
  }
}

void GridPlanner::search(const CellMap& map, const std::vector<double>& clearance,
                         std::size_t start, const Visit& visit) {
  search_with(map, clearance, passability(map, clearance), start, visit);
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
