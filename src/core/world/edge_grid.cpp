#include "core/world/edge_grid.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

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

namespace {
Aabb bounds_of_all(std::span<const Polygon> obstacles) {
  if (obstacles.empty()) return Aabb{{0, 0}, {1, 1}};
  Aabb box = obstacles.front().bounds;
  for (const Polygon& p : obstacles) {
    box.min = {std::min(box.min.x, p.bounds.min.x), std::min(box.min.y, p.bounds.min.y)};
    box.max = {std::max(box.max.x, p.bounds.max.x), std::max(box.max.y, p.bounds.max.y)};
  }
  return box;
}
}  // namespace

EdgeGrid::EdgeGrid(std::span<const Polygon> obstacles)
    : EdgeGrid(obstacles, bounds_of_all(obstacles)) {}

EdgeGrid::EdgeGrid(std::span<const Polygon> obstacles, const Aabb& box, double cells_per_edge)
    : EdgeGrid(obstacles, {}, 0, box, cells_per_edge) {}

EdgeGrid::EdgeGrid(std::span<const Polygon> obstacles, std::span<const Segment> segments,
                   std::uint32_t segment_obstacle, const Aabb& box, double cells_per_edge) {
  std::size_t edge_count = segments.size();
  for (const Polygon& p : obstacles) edge_count += p.vertices.size();
  SCOUT_CHECK(std::isfinite(box.min.x) && std::isfinite(box.min.y) && std::isfinite(box.max.x) &&
              std::isfinite(box.max.y) && std::isfinite(cells_per_edge) && cells_per_edge > 0);
  const double w = std::max(box.max.x - box.min.x, 1e-9);
  const double h = std::max(box.max.y - box.min.y, 1e-9);
  // At most 2^22 cells (≈ 50 MB of tables in all) and 4096 per axis; the clamps are done in
  // floating point so no out-of-range value is ever converted to int.
  const double target_cells =
      std::clamp(cells_per_edge * static_cast<double>(edge_count), 1.0, 4194304.0);
  cell_ = std::sqrt(w * h / target_cells);
  nx_ = static_cast<int>(std::clamp(std::ceil(w / cell_), 1.0, 4096.0));
  ny_ = static_cast<int>(std::clamp(std::ceil(h / cell_), 1.0, 4096.0));
  cell_ = std::max(w / nx_, h / ny_);
  inv_cell_ = 1.0 / cell_;
  origin_ = box.min;

  // Two passes (count, then fill) give the contiguous per-cell layout. Cells are enlarged by a
  // margin far above rounding error, so an edge through a cell's boundary is stored on both sides.
  const double margin = 1e-7 * cell_;
  const auto cell_count = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<std::uint32_t> counts(cell_count + 1, 0);
  auto for_each_cell = [&](Vec2 a, Vec2 b, auto&& visit) {
    if (std::max(a.x, b.x) < box.min.x - margin || std::min(a.x, b.x) > box.max.x + margin ||
        std::max(a.y, b.y) < box.min.y - margin || std::min(a.y, b.y) > box.max.y + margin) {
      return;
    }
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
  for (const Segment& s : segments) {
    for_each_cell(s.a, s.b, [&](std::size_t c) { ++counts[c + 1]; });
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
  for (const Segment& s : segments) {
    for_each_cell(s.a, s.b, [&](std::size_t c) {
      edges_[counts[c]++] = StoredEdge{s.a, s.b - s.a, segment_obstacle, false};
    });
  }
  compute_clearance();
}

void EdgeGrid::compute_clearance() {
  // For each octant of ray directions — the major axis (the one the ray moves along faster) and
  // the signs su, sv along the major and minor axes — a ray starting in cell (u, v) and moving a
  // cells along the major axis stays inside the wedge of cells (u + su·k, v + sv·l) with
  // 0 ≤ k < a, 0 ≤ l ≤ k + 1 (its minor coordinate gains at most one cell per major cell, plus
  // the start cell's offset). The largest empty wedge satisfies
  //   w(u, v) = 0 if (u, v) or (u, v + sv) holds edges, else 1 + min(w(u + su, v), w(u + su, v +
  //   sv)),
  // computed from the far side back. Cells beyond the grid count as empty (255): a walk that
  // leaves the grid ends anyway.
  const auto cell_count = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  auto occupied = [&](int i, int j) {
    if (i < 0 || i >= nx_ || j < 0 || j >= ny_) return false;
    const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
    return cell_start_[c] != cell_start_[c + 1];
  };
  for (int octant = 0; octant < 8; ++octant) {
    const int sx = (octant & 1) != 0 ? 1 : -1, sy = (octant & 2) != 0 ? 1 : -1;
    const bool x_major = (octant & 4) == 0;
    std::vector<std::uint8_t>& w = clearance_[octant];
    w.assign(cell_count, 0);
    auto at = [&](int i, int j) -> int {
      if (i < 0 || i >= nx_ || j < 0 || j >= ny_) return 255;
      return w[static_cast<std::size_t>(j) * nx_ + i];
    };
    // Visit cells so that (i + sx, ·) or (·, j + sy) along the major axis is done first.
    for (int jj = 0; jj < ny_; ++jj) {
      const int j = sy > 0 ? ny_ - 1 - jj : jj;
      for (int ii = 0; ii < nx_; ++ii) {
        const int i = sx > 0 ? nx_ - 1 - ii : ii;
        const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
        int v;
        if (x_major) {
          if (occupied(i, j) || occupied(i, j + sy)) continue;
          v = 1 + std::min(at(i + sx, j), at(i + sx, j + sy));
        } else {
          if (occupied(i, j) || occupied(i + sx, j)) continue;
          v = 1 + std::min(at(i, j + sy), at(i + sx, j + sy));
        }
        w[c] = static_cast<std::uint8_t>(std::min(v, 255));
      }
    }
  }
}

std::optional<RayHit> EdgeGrid::cast(Vec2 origin, Vec2 dir, double max_distance) const {
  if (!std::isfinite(dir.x) || !std::isfinite(dir.y) || (dir.x == 0.0 && dir.y == 0.0) ||
      !std::isfinite(origin.x) || !std::isfinite(origin.y)) {
    return std::nullopt;
  }
  // Clip the ray to the grid's box (slab method) to find where the walk starts and ends.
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

  return walk(origin, dir, {inv_x, inv_y}, t_enter, t_leave);
}

std::optional<RayHit> EdgeGrid::walk(Vec2 origin, Vec2 dir, Vec2 inv_dir, double t_start,
                                     double t_stop) const {
  const double inf = std::numeric_limits<double>::infinity();
  // Work in (u, v) = (major, minor) axes: u is the axis the ray moves along faster, so du ≠ 0.
  const bool x_major = std::abs(dir.x) >= std::abs(dir.y);
  const double du = x_major ? dir.x : dir.y, dv = x_major ? dir.y : dir.x;
  const double inv_u = x_major ? inv_dir.x : inv_dir.y, inv_v = x_major ? inv_dir.y : inv_dir.x;
  const double ou = (x_major ? origin.x - origin_.x : origin.y - origin_.y);
  const double ov = (x_major ? origin.y - origin_.y : origin.x - origin_.x);
  const int nu = x_major ? nx_ : ny_, nv = x_major ? ny_ : nx_;
  const std::size_t su = x_major ? 1 : static_cast<std::size_t>(nx_);
  const std::size_t sv = x_major ? static_cast<std::size_t>(nx_) : 1;
  // Positions in cells; truncation equals floor for the non-negative values that matter and
  // negative ones clamp to 0 either way.
  const double ouc = ou * inv_cell_, ovc = ov * inv_cell_;
  const double duc = du * inv_cell_, dvc = dv * inv_cell_;
  const auto cell_of = [](double p, int n) { return std::clamp(static_cast<int>(p), 0, n - 1); };
  int iu = cell_of(ouc + t_start * duc, nu);
  int iv = cell_of(ovc + t_start * dvc, nv);
  // The ray meets the grid line u = k·cell at t = k·gu + hu (likewise v; never when dv = 0).
  // A cell's or wedge's far side along u is at k = iu + sign_u·n + off_u.
  const double gu = cell_ * inv_u, hu = -ou * inv_u;
  const double gv = dv != 0.0 ? cell_ * inv_v : 0.0, hv = dv != 0.0 ? -ov * inv_v : inf;
  const int sign_u = du > 0.0 ? 1 : -1, off_u = du > 0.0 ? 0 : 1;
  const int sign_v = dv > 0.0 ? 1 : -1, off_v = dv > 0.0 ? 0 : 1;
  const int octant = (dir.x > 0.0 ? 1 : 0) + (dir.y > 0.0 ? 2 : 0) + (x_major ? 0 : 4);
  const std::uint8_t* wedge = clearance_[octant].data();

  double best = t_stop;  // nothing beyond t_stop is reported
  bool found = false;
  std::uint32_t best_obstacle = 0;
  bool best_beacon = false;
  // Every step advances iu or iv by at least one cell in the direction of travel, so the walk
  // ends within nu + nv steps; the guard only bounds it against pathological rounding.
  for (int guard = 4 * (nx_ + ny_) + 16; guard > 0; --guard) {
    const std::size_t c = static_cast<std::size_t>(iu) * su + static_cast<std::size_t>(iv) * sv;
    const int m = wedge[c];
    if (m > 0) {
      // An empty wedge of m major cells lies ahead: jump to its far side along u.
      const double t_exit = static_cast<double>(iu + sign_u * m + off_u) * gu + hu;
      if (best < t_exit) break;
      iu += sign_u * m;
      iv = cell_of(ovc + t_exit * dvc, nv);
    } else {
      for (std::uint32_t k = cell_start_[c], end = cell_start_[c + 1]; k < end; ++k) {
        const StoredEdge& edge = edges_[k];
        // Solve origin + t·dir = a + u·e (edge_hit), a candidate only when it can win.
        const std::optional<double> hit = edge_hit(edge.a - origin, dir, edge.e, best);
        if (!hit) continue;
        const double t = *hit;
        if (t > best) continue;
        if (!found || t < best || (edge.beacon && !best_beacon)) {
          best = t;
          found = true;
          best_obstacle = edge.obstacle;
          best_beacon = edge.beacon;
        }
      }
      // Leave this one cell by its nearer far side. Strictly less: a hit exactly on the
      // boundary can still tie with a beacon edge stored only in the next cell.
      const double tu = static_cast<double>(iu + sign_u + off_u) * gu + hu;
      const double tv = static_cast<double>(iv + sign_v + off_v) * gv + hv;
      const double t_exit = std::min(tu, tv);
      if (best < t_exit) break;
      // Branch-free step (the side the ray leaves by is unpredictable), selected with masks so
      // the compiler cannot turn the choice back into a branch.
      const int u_across = cell_of(ouc + t_exit * duc, nu);
      const int v_across = cell_of(ovc + t_exit * dvc, nv);
      const int u_mask = -static_cast<int>(tu <= tv), v_mask = -static_cast<int>(tv <= tu);
      iu = ((iu + sign_u) & u_mask) | (u_across & ~u_mask);
      iv = ((iv + sign_v) & v_mask) | (v_across & ~v_mask);
    }
    if (static_cast<unsigned>(iu) >= static_cast<unsigned>(nu) ||
        static_cast<unsigned>(iv) >= static_cast<unsigned>(nv)) {
      break;
    }
  }
  if (!found) return std::nullopt;
  return RayHit{best, best_obstacle, best_beacon};
}
}  // namespace scout
