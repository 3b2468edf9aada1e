#include "core/world/environment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"

namespace scout {

std::vector<Polygon> wall_polygons(double w, double h) {
  return wall_polygons({0, 0}, {w, h});
}

std::vector<Polygon> wall_polygons(Vec2 lo, Vec2 hi) {
  const double t = Environment::kWallThickness;
  auto box = [](double x0, double y0, double x1, double y1) {
    return Polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, false);
  };
  return {box(lo.x - t, lo.y - t, hi.x + t, lo.y), box(lo.x - t, hi.y, hi.x + t, hi.y + t),
          box(lo.x - t, lo.y, lo.x, hi.y), box(hi.x, lo.y, hi.x + t, hi.y)};
}

namespace {
/// Up to this many configured obstacles, a map world's cast tests their bounding boxes before
/// walking the edge grid (whose set-up costs more than a few box tests).
constexpr std::size_t kBoxTestObstacles = 8;

/// Whether origin + t·dir, t in [0, t_stop], may touch `grown`, a box grown by a margin far
/// above the rounding of this slab test, so that it never misses a touch of the box itself.
/// `dir` has no zero component.
bool may_touch(const Aabb& grown, Vec2 origin, Vec2 inv, double t_stop) {
  const double ax = (grown.min.x - origin.x) * inv.x, bx = (grown.max.x - origin.x) * inv.x;
  const double ay = (grown.min.y - origin.y) * inv.y, by = (grown.max.y - origin.y) * inv.y;
  const double enter = std::max({std::min(ax, bx), std::min(ay, by), 0.0});
  const double leave = std::min({std::max(ax, bx), std::max(ay, by), t_stop});
  return enter <= leave;
}

std::vector<Polygon> with_walls(std::vector<Polygon> obstacles, Vec2 lo, double w, double h) {
  SCOUT_CHECK(std::isfinite(w) && std::isfinite(h) && w > 0 && h > 0);
  SCOUT_CHECK(std::isfinite(lo.x) && std::isfinite(lo.y));
  for (Polygon& wall : wall_polygons(lo, {lo.x + w, lo.y + h}))
    obstacles.push_back(std::move(wall));
  return obstacles;
}
}  // namespace

Environment::Environment(double width, double height, std::vector<Polygon> obstacles)
    : Environment({0, 0}, width, height, std::move(obstacles), nullptr) {}

Environment::Environment(Vec2 lower_left, double width, double height,
                         std::vector<Polygon> obstacles, std::shared_ptr<const ObstacleBitmap> map)
    : lower_left_(lower_left),
      upper_right_{lower_left.x + width, lower_left.y + height},
      width_(width),
      height_(height),
      obstacles_(with_walls(std::move(obstacles), lower_left, width, height)),
      map_(std::move(map)),
      edges_(std::span<const Polygon>(obstacles_).first(obstacles_.size() - 4),
             Aabb{lower_left_, upper_right_}) {
  if (map_ != nullptr) {
    // The map spans exactly the extent (the loader builds both from the same numbers).
    SCOUT_CHECK(map_->origin == lower_left_ && map_->width() == width_ &&
                map_->height() == height_);
    map_collider_.emplace(*map_);
    map_caster_.emplace(*map_);
    if (configured_obstacles() <= kBoxTestObstacles) {
      for (std::size_t k = 0; k < configured_obstacles(); ++k) {
        const Aabb& b = obstacles_[k].bounds;
        const double margin = 1e-9 * (1.0 + std::max({std::abs(b.min.x), std::abs(b.min.y),
                                                      std::abs(b.max.x), std::abs(b.max.y)}));
        grown_bounds_.push_back({b.min - Vec2{margin, margin}, b.max + Vec2{margin, margin}});
      }
    }
  }
  build_bins();
}

void Environment::build_bins() {
  // About one bin per obstacle, square, at most 1024 per axis.
  const auto n = static_cast<double>(std::max<std::size_t>(configured_obstacles(), 1));
  bin_size_ = std::sqrt(width_ * height_ / n);
  bins_x_ = static_cast<int>(std::clamp(std::ceil(width_ / bin_size_), 1.0, 1024.0));
  bins_y_ = static_cast<int>(std::clamp(std::ceil(height_ / bin_size_), 1.0, 1024.0));
  bin_size_ = std::max(width_ / bins_x_, height_ / bins_y_);
  const auto bins = static_cast<std::size_t>(bins_x_) * static_cast<std::size_t>(bins_y_);
  std::vector<std::uint32_t> counts(bins + 1, 0);
  const auto lo = [&](double v, double corner, int count) {
    return static_cast<int>(std::clamp(std::floor((v - corner) / bin_size_), 0.0, count - 1.0));
  };
  first_bin_.clear();
  for (std::size_t k = 0; k < configured_obstacles(); ++k) {
    const Aabb& b = obstacles_[k].bounds;
    first_bin_.push_back(
        {lo(b.min.x, lower_left_.x, bins_x_), lo(b.min.y, lower_left_.y, bins_y_)});
  }
  auto for_each_bin = [&](const Aabb& b, auto&& visit) {
    const int i0 = lo(b.min.x, lower_left_.x, bins_x_), i1 = lo(b.max.x, lower_left_.x, bins_x_);
    const int j0 = lo(b.min.y, lower_left_.y, bins_y_), j1 = lo(b.max.y, lower_left_.y, bins_y_);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        visit(static_cast<std::size_t>(j) * bins_x_ + i);
      }
    }
  };
  for (std::size_t k = 0; k < configured_obstacles(); ++k) {
    for_each_bin(obstacles_[k].bounds, [&](std::size_t c) { ++counts[c + 1]; });
  }
  for (std::size_t c = 0; c < bins; ++c) counts[c + 1] += counts[c];
  bin_start_ = counts;
  bin_obstacles_.resize(bin_start_.back());
  for (std::size_t k = 0; k < configured_obstacles(); ++k) {
    for_each_bin(obstacles_[k].bounds, [&](std::size_t c) {
      bin_obstacles_[counts[c]++] = static_cast<std::uint32_t>(k);
    });
  }
}

std::optional<RayHit> Environment::cast(Vec2 origin, Vec2 dir, double max_distance) const {
  if (!inside(origin)) return std::nullopt;
  return cast_inside(origin, dir, max_distance);
}

void Environment::cast_fan(Vec2 origin, std::span<const Vec2> dirs, double max_distance,
                           std::span<std::optional<RayHit>> hits) const {
  SCOUT_CHECK(hits.size() >= dirs.size());
  if (!inside(origin)) {
    std::fill(hits.begin(), hits.begin() + static_cast<std::ptrdiff_t>(dirs.size()), std::nullopt);
    return;
  }
  for (std::size_t k = 0; k < dirs.size(); ++k)
    hits[k] = cast_inside(origin, dirs[k], max_distance);
}

bool Environment::inside(Vec2 p) const {
  return p.x >= lower_left_.x && p.x <= upper_right_.x && p.y >= lower_left_.y &&
         p.y <= upper_right_.y;
}

std::optional<RayHit> Environment::cast_inside(Vec2 origin, Vec2 dir, double max_distance) const {
  const Vec2 lo = lower_left_;
  // A unit direction has |x|, |y| ≤ 1 and x² + y² ≈ 1; this also rejects NaN, ±∞ and zero.
  if (!(std::abs(dir.x) <= 1.0 && std::abs(dir.y) <= 1.0 && dir.x * dir.x + dir.y * dir.y > 0.5)) {
    return std::nullopt;
  }
  // The exit from the rectangle: t = (border − origin)/dir on each moving axis, the nearer wins.
  // Selected arithmetically (no branch on the direction's signs, which a rotating or random beam
  // makes unpredictable); an axis the ray does not move along never exits.
  const double inf = std::numeric_limits<double>::infinity();
  const Vec2 inv{1.0 / dir.x, 1.0 / dir.y};
  const bool right = dir.x > 0.0, up = dir.y > 0.0;
  // lo + extent·1 is hi and lo + extent·0 is lo, exactly.
  const double tx =
      dir.x != 0.0 ? (lo.x + width_ * static_cast<double>(right) - origin.x) * inv.x : inf;
  const double ty =
      dir.y != 0.0 ? (lo.y + height_ * static_cast<double>(up) - origin.y) * inv.y : inf;
  const double t_wall = std::min(tx, ty);
  // The grid's box is the extent, so the origin is inside it.
  const double t_stop = std::min(t_wall, max_distance);
  if (map_caster_) {
    // The map's pixels first (a walk over the bitmap is faster than its outline in the edge
    // grid, bench/map_bench.cpp), then the polygons only up to the map's hit: a polygon hit at
    // the same distance wins (it may be a beacon). The margin keeps a polygon edge exactly at
    // that distance inside the walk's bound whatever the rounding of its test.
    const std::optional<double> t = map_caster_->cast(origin, dir, inv, t_stop);
    if (t) {
      const double bound = *t + 1e-9 * (1.0 + *t);
      const RayHit map_hit{*t, kMapObstacle, false};
      if (grown_bounds_.size() == configured_obstacles() && dir.x != 0.0 && dir.y != 0.0 &&
          std::none_of(grown_bounds_.begin(), grown_bounds_.end(),
                       [&](const Aabb& b) { return may_touch(b, origin, inv, bound); })) {
        return map_hit;
      }
      const std::optional<RayHit> hit = edges_.walk(origin, dir, inv, 0.0, bound);
      if (hit && hit->distance <= *t) return hit;
      return map_hit;
    }
  }
  const std::optional<RayHit> hit = edges_.walk(origin, dir, inv, 0.0, t_stop);
  if (hit) return hit;
  if (t_wall > max_distance) return std::nullopt;
  // Walls are stored last: bottom, top, left, right.
  const std::size_t walls = obstacles_.size() - 4;
  const std::size_t wall =
      walls + (tx <= ty ? 2 + static_cast<std::size_t>(right) : static_cast<std::size_t>(up));
  return RayHit{t_wall, static_cast<std::uint32_t>(wall), false};
}

bool Environment::collides(std::span<const Vec2> footprint) const {
  // Leaving the border is exactly overlapping a wall (they abut it); testing the bounds first
  // makes the walls free and keeps the guarantee even for a move longer than a wall is thick.
  for (Vec2 p : footprint) {
    if (p.x < lower_left_.x || p.x > upper_right_.x || p.y < lower_left_.y ||
        p.y > upper_right_.y) {
      return true;
    }
  }
  const Aabb fb = bounds_of(footprint);
  if (map_collider_ && map_collider_->overlaps(footprint, fb)) return true;
  // The footprint lies within the extent here, so truncation is floor.
  const double inv_bin = 1.0 / bin_size_;
  const auto bin = [&](double v, double corner, int count) {
    return std::min(static_cast<int>((v - corner) * inv_bin), count - 1);
  };
  const int i0 = bin(fb.min.x, lower_left_.x, bins_x_), i1 = bin(fb.max.x, lower_left_.x, bins_x_);
  const int j0 = bin(fb.min.y, lower_left_.y, bins_y_), j1 = bin(fb.max.y, lower_left_.y, bins_y_);
  const bool one_bin = i0 == i1 && j0 == j1;
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * bins_x_ + i;
      for (std::uint32_t k = bin_start_[c]; k < bin_start_[c + 1]; ++k) {
        const std::uint32_t o = bin_obstacles_[k];
        // An obstacle listed in several of the footprint's bins is tested in the first only:
        // the lowest (i, j) of the bins it shares with the footprint.
        if (!one_bin &&
            (i != std::max(i0, first_bin_[o][0]) || j != std::max(j0, first_bin_[o][1]))) {
          continue;
        }
        const Polygon& p = obstacles_[o];
        if (convex_overlaps(footprint, fb, p.vertices, p.bounds)) return true;
      }
    }
  }
  return false;
}

bool Environment::overlaps_map(std::span<const Vec2> footprint) const {
  return map_collider_ && map_collider_->overlaps(footprint, bounds_of(footprint));
}

}  // namespace scout
