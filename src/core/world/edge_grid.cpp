#include "core/world/edge_grid.h"

#include <algorithm>
#include <cmath>

namespace scout {

namespace {

/// True when segment ab touches the closed box [lo, hi] (separating-axis test: the boxes overlap
/// and the box's corners are not all strictly on one side of the segment's line).
bool segment_touches_box(Vec2 a, Vec2 b, Vec2 lo, Vec2 hi) {
  if (std::max(a.x, b.x) < lo.x || std::min(a.x, b.x) > hi.x) return false;
  if (std::max(a.y, b.y) < lo.y || std::min(a.y, b.y) > hi.y) return false;
  const double s[4] = {orient(a, b, lo), orient(a, b, {hi.x, lo.y}), orient(a, b, hi),
                       orient(a, b, {lo.x, hi.y})};
  const bool all_pos = s[0] > 0 && s[1] > 0 && s[2] > 0 && s[3] > 0;
  const bool all_neg = s[0] < 0 && s[1] < 0 && s[2] < 0 && s[3] < 0;
  return !all_pos && !all_neg;
}

}  // namespace

EdgeGrid::EdgeGrid(std::span<const Polygon> obstacles, double cells_per_edge) {
  std::size_t edge_count = 0;
  Aabb box{{0, 0}, {0, 0}};
  bool first = true;
  for (const Polygon& p : obstacles) {
    edge_count += p.vertices.size();
    if (first) box = p.bounds;
    box.min = {std::min(box.min.x, p.bounds.min.x), std::min(box.min.y, p.bounds.min.y)};
    box.max = {std::max(box.max.x, p.bounds.max.x), std::max(box.max.y, p.bounds.max.y)};
    first = false;
  }
  const double w = std::max(box.max.x - box.min.x, 1e-9);
  const double h = std::max(box.max.y - box.min.y, 1e-9);
  const double target_cells = std::max(1.0, cells_per_edge * static_cast<double>(edge_count));
  cell_ = std::sqrt(w * h / target_cells);
  nx_ = std::clamp(static_cast<int>(std::ceil(w / cell_)), 1, 4096);
  ny_ = std::clamp(static_cast<int>(std::ceil(h / cell_)), 1, 4096);
  cell_ = std::max(w / nx_, h / ny_);
  inv_cell_ = 1.0 / cell_;
  origin_ = box.min;

  // Two passes (count, then fill) give the contiguous per-cell layout. Cells are enlarged by a
  // margin far above rounding error, so an edge through a cell's boundary is stored on both sides.
  const double margin = 1e-7 * cell_;
  const auto cell_count = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<std::uint32_t> counts(cell_count + 1, 0);
  auto for_each_cell = [&](Vec2 a, Vec2 b, auto&& visit) {
    const auto lo_i = [&](double v, double o, int n) {
      return std::clamp(static_cast<int>(std::floor((v - margin - o) * inv_cell_)), 0, n - 1);
    };
    const auto hi_i = [&](double v, double o, int n) {
      return std::clamp(static_cast<int>(std::floor((v + margin - o) * inv_cell_)), 0, n - 1);
    };
    const int i0 = lo_i(std::min(a.x, b.x), origin_.x, nx_);
    const int i1 = hi_i(std::max(a.x, b.x), origin_.x, nx_);
    const int j0 = lo_i(std::min(a.y, b.y), origin_.y, ny_);
    const int j1 = hi_i(std::max(a.y, b.y), origin_.y, ny_);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const Vec2 lo{origin_.x + i * cell_ - margin, origin_.y + j * cell_ - margin};
        const Vec2 hi{origin_.x + (i + 1) * cell_ + margin, origin_.y + (j + 1) * cell_ + margin};
        if (segment_touches_box(a, b, lo, hi)) visit(static_cast<std::size_t>(j) * nx_ + i);
      }
    }
  };
  for (const Polygon& p : obstacles) {
    const auto& v = p.vertices;
    for (std::size_t k = 0; k < v.size(); ++k) {
      for_each_cell(v[k], v[(k + 1) % v.size()], [&](std::size_t c) { ++counts[c + 1]; });
    }
  }
  for (std::size_t c = 0; c < cell_count; ++c) counts[c + 1] += counts[c];
  cell_start_ = counts;
  edges_.resize(cell_start_.back());
  for (std::uint32_t o = 0; o < obstacles.size(); ++o) {
    const auto& v = obstacles[o].vertices;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec2 a = v[k], b = v[(k + 1) % v.size()];
      for_each_cell(a, b, [&](std::size_t c) {
        edges_[counts[c]++] = StoredEdge{a, b - a, o, obstacles[o].beacon};
      });
    }
  }
}

std::optional<RayHit> EdgeGrid::cast(Vec2 origin, Vec2 dir, double max_distance) const {
  if (!std::isfinite(dir.x) || !std::isfinite(dir.y) || (dir.x == 0.0 && dir.y == 0.0) ||
      !std::isfinite(origin.x) || !std::isfinite(origin.y)) {
    return std::nullopt;
  }
  // Clip the ray to the grid's box (slab method) to find where the walk starts and ends.
  const double inf = std::numeric_limits<double>::infinity();
  const Vec2 box_max{origin_.x + nx_ * cell_, origin_.y + ny_ * cell_};
  double t_enter = 0.0, t_leave = max_distance;
  const double inv_x = 1.0 / dir.x, inv_y = 1.0 / dir.y;
  if (dir.x != 0.0) {
    double ta = (origin_.x - origin.x) * inv_x, tb = (box_max.x - origin.x) * inv_x;
    if (ta > tb) std::swap(ta, tb);
    t_enter = std::max(t_enter, ta);
    t_leave = std::min(t_leave, tb);
  } else if (origin.x < origin_.x || origin.x > box_max.x) {
    return std::nullopt;
  }
  if (dir.y != 0.0) {
    double ta = (origin_.y - origin.y) * inv_y, tb = (box_max.y - origin.y) * inv_y;
    if (ta > tb) std::swap(ta, tb);
    t_enter = std::max(t_enter, ta);
    t_leave = std::min(t_leave, tb);
  } else if (origin.y < origin_.y || origin.y > box_max.y) {
    return std::nullopt;
  }
  if (t_enter > t_leave) return std::nullopt;

  const Vec2 start = origin + t_enter * dir;
  int i = std::clamp(static_cast<int>(std::floor((start.x - origin_.x) * inv_cell_)), 0, nx_ - 1);
  int j = std::clamp(static_cast<int>(std::floor((start.y - origin_.y) * inv_cell_)), 0, ny_ - 1);
  const int step_i = dir.x > 0.0 ? 1 : (dir.x < 0.0 ? -1 : 0);
  const int step_j = dir.y > 0.0 ? 1 : (dir.y < 0.0 ? -1 : 0);
  const double delta_x = step_i != 0 ? cell_ * std::abs(inv_x) : inf;
  const double delta_y = step_j != 0 ? cell_ * std::abs(inv_y) : inf;
  double next_x = step_i > 0   ? (origin_.x + (i + 1) * cell_ - origin.x) * inv_x
                  : step_i < 0 ? (origin_.x + i * cell_ - origin.x) * inv_x
                               : inf;
  double next_y = step_j > 0   ? (origin_.y + (j + 1) * cell_ - origin.y) * inv_y
                  : step_j < 0 ? (origin_.y + j * cell_ - origin.y) * inv_y
                               : inf;

  double best = inf;
  std::uint32_t best_obstacle = 0;
  bool best_beacon = false;
  for (;;) {
    const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
    for (std::uint32_t k = cell_start_[c], end = cell_start_[c + 1]; k < end; ++k) {
      const StoredEdge& edge = edges_[k];
      // Solve origin + t·dir = a + u·e: t = (a − o)×e / dir×e, u = (a − o)×dir / dir×e.
      const Vec2 ao = edge.a - origin;
      const double denom = cross(dir, edge.e);
      double t;
      if (denom != 0.0) {
        const double u = cross(ao, dir) / denom;
        if (!(u >= 0.0 && u <= 1.0)) continue;
        t = cross(ao, edge.e) / denom;
      } else if (cross(ao, dir) == 0.0) {
        // Collinear: the nearest point of the edge at or ahead of the origin.
        const double ta = dot(ao, dir), tb = dot(ao + edge.e, dir);
        if (std::max(ta, tb) < 0.0) continue;
        t = std::max(0.0, std::min(ta, tb));
      } else {
        continue;
      }
      if (t < 0.0 || t > max_distance) continue;
      if (t < best || (t == best && edge.beacon && !best_beacon)) {
        best = t;
        best_obstacle = edge.obstacle;
        best_beacon = edge.beacon;
      }
    }
    const double cell_exit = std::min(next_x, next_y);
    // Strictly less: a hit exactly on the far boundary may tie with a beacon edge stored only in
    // the next cell, so that cell is still visited.
    if (best < cell_exit || cell_exit > t_leave) break;
    if (next_x < next_y) {
      i += step_i;
      if (i < 0 || i >= nx_) break;
      next_x += delta_x;
    } else {
      j += step_j;
      if (j < 0 || j >= ny_) break;
      next_y += delta_y;
    }
  }
  if (best == inf) return std::nullopt;
  return RayHit{best, best_obstacle, best_beacon};
}

}  // namespace scout
