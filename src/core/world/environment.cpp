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
  if (map_ == nullptr) {
    edge_fan_ = EdgeFan(std::span<const Polygon>(obstacles_).first(configured_obstacles()),
                        Aabb{lower_left_, upper_right_});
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

namespace {
/// A fan casts its rays together from this many on.
constexpr std::size_t kMinFan = 8;
/// Above this many index tiles per ray within the fan's reach, single casts are cheaper.
constexpr double kTilesPerRay = 8.0;

/// Below this gap a polygon hit is not trusted to be the walk's (see cast_fan).
double near(double t) {
  return 1e-9 * (1.0 + std::abs(t));
}

/// One thread's scratch for its fans.
struct FanScratch {
  FanRays rays;
  std::vector<std::uint8_t> valid;
  std::vector<double> map_t;
  std::vector<double> limit;
  std::vector<RayHit> best;
  std::vector<double> second;
  std::size_t alone = 0;
};

FanScratch& fan_scratch() {
  thread_local FanScratch s;
  return s;
}
}  // namespace

std::size_t Environment::fan_alone_count() {
  return fan_scratch().alone;
}

void Environment::cast_fan(Vec2 origin, std::span<const Vec2> dirs, double max_distance,
                           std::span<std::optional<RayHit>> hits) const {
  SCOUT_CHECK(hits.size() >= dirs.size());
  const std::size_t n = dirs.size();
  FanScratch& s = fan_scratch();
  s.alone = 0;
  if (!inside(origin)) {
    std::fill(hits.begin(), hits.begin() + static_cast<std::ptrdiff_t>(n), std::nullopt);
    return;
  }
  // No ray goes farther than width + height inside the extent. A map's pixels are cast ray by
  // ray (PixelCaster): PixelFan, the fan over the map's boundary, measured slower
  // (bench/results/cast.txt); only the polygons' distance is shared.
  const double reach = std::min(max_distance, width_ + height_);
  if (map_caster_ && reach >= 0.0) {
    // What the scan shares in a map world: whether any configured polygon lies within reach
    // (with a margin far above the rounding of any hit time). When none does, no ray can meet
    // one before its stop, so each ray is the map's hit or the border's, as cast() finds.
    const double margin = 1e-6 * (1.0 + reach + std::abs(origin.x) + std::abs(origin.y));
    const bool polygons_near = std::any_of(
        obstacles_.begin(),
        obstacles_.begin() + static_cast<std::ptrdiff_t>(configured_obstacles()),
        [&](const Polygon& p) {
          const double dx = std::max({p.bounds.min.x - origin.x, 0.0, origin.x - p.bounds.max.x});
          const double dy = std::max({p.bounds.min.y - origin.y, 0.0, origin.y - p.bounds.max.y});
          return std::sqrt(dx * dx + dy * dy) <= reach + margin;
        });
    if (!polygons_near) {
      for (std::size_t k = 0; k < n; ++k) {
        const Vec2 d = dirs[k];
        if (!unit(d)) {
          hits[k] = std::nullopt;
          continue;
        }
        const Exit x = exit_of(origin, d, max_distance);
        const std::optional<double> t = map_caster_->cast(origin, d, x.inv, x.t_stop);
        hits[k] =
            t ? std::optional<RayHit>(RayHit{*t, kMapObstacle, false}) : wall_hit(x, max_distance);
      }
      s.alone = n;
      return;
    }
  }
  if (map_caster_ || n < kMinFan || !(reach >= 0.0) ||
      edge_fan_.tiles_within(reach) > kTilesPerRay * static_cast<double>(n)) {
    for (std::size_t k = 0; k < n; ++k) hits[k] = cast_inside(origin, dirs[k], max_distance);
    s.alone = n;
    return;
  }
  thread_local std::vector<Exit> exits;
  exits.resize(n);
  FanRays& rays = s.rays;
  rays.dir.assign(dirs.begin(), dirs.end());
  rays.inv.resize(n);
  rays.stop.resize(n);
  rays.alone.resize(n);
  s.valid.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 d = dirs[k];
    s.valid[k] = unit(d);
    if (s.valid[k] == 0) {
      rays.alone[k] = 1;
      rays.stop[k] = 0.0;
      continue;
    }
    const Exit& x = exits[k] = exit_of(origin, d, max_distance);
    rays.inv[k] = x.inv;
    rays.stop[k] = x.t_stop;
    // Along an axis (the pixel walk grazes both sides of a pixel edge line), or so close to one
    // that 1/d overflows: alone.
    rays.alone[k] = d.x == 0.0 || d.y == 0.0 || !std::isfinite(x.inv.x) || !std::isfinite(x.inv.y);
  }
  rays.bucket();
  const auto alone = [&](std::size_t k) {
    ++s.alone;
    return cast_inside(origin, dirs[k], max_distance);
  };
  // Polygons: the fan's nearest edge is the walk's when no other edge and not the stop lie
  // within near() of it (the walk accepts a hit by tn ≤ best·|denom|, which rounds, and prefers
  // a beacon or the first found on an exact tie); otherwise the ray is cast alone.
  s.limit.resize(n);
  for (std::size_t k = 0; k < n; ++k) s.limit[k] = rays.stop[k] + 2.0 * near(rays.stop[k]);
  edge_fan_.cast(origin, rays, s.limit, reach, s.best, s.second);
  for (std::size_t k = 0; k < n; ++k) {
    if (s.valid[k] == 0) {
      hits[k] = std::nullopt;
      continue;
    }
    if (rays.alone[k] != 0) {
      hits[k] = alone(k);
      continue;
    }
    const RayHit& b = s.best[k];
    if (!(b.distance < s.limit[k])) {
      hits[k] = wall_hit(exits[k], max_distance);
    } else if (s.second[k] - b.distance > near(b.distance) &&
               rays.stop[k] - b.distance > near(b.distance)) {
      hits[k] = b;
    } else {
      hits[k] = alone(k);
    }
  }
}

bool Environment::inside(Vec2 p) const {
  return p.x >= lower_left_.x && p.x <= upper_right_.x && p.y >= lower_left_.y &&
         p.y <= upper_right_.y;
}

bool Environment::unit(Vec2 dir) {
  // A unit direction has |x|, |y| ≤ 1 and x² + y² ≈ 1; this also rejects NaN, ±∞ and zero.
  return std::abs(dir.x) <= 1.0 && std::abs(dir.y) <= 1.0 && dir.x * dir.x + dir.y * dir.y > 0.5;
}

Environment::Exit Environment::exit_of(Vec2 origin, Vec2 dir, double max_distance) const {
  const Vec2 lo = lower_left_;
  // The exit from the rectangle: t = (border − origin)/dir on each moving axis, the nearer wins.
  // Selected arithmetically (no branch on the direction's signs, which a rotating or random beam
  // makes unpredictable); an axis the ray does not move along never exits.
  const double inf = std::numeric_limits<double>::infinity();
  Exit x;
  x.inv = {1.0 / dir.x, 1.0 / dir.y};
  x.right = dir.x > 0.0;
  x.up = dir.y > 0.0;
  // lo + extent·1 is hi and lo + extent·0 is lo, exactly.
  x.tx = dir.x != 0.0 ? (lo.x + width_ * static_cast<double>(x.right) - origin.x) * x.inv.x : inf;
  x.ty = dir.y != 0.0 ? (lo.y + height_ * static_cast<double>(x.up) - origin.y) * x.inv.y : inf;
  x.t_wall = std::min(x.tx, x.ty);
  x.t_stop = std::min(x.t_wall, max_distance);
  return x;
}

std::optional<RayHit> Environment::cast_inside(Vec2 origin, Vec2 dir, double max_distance) const {
  if (!unit(dir)) return std::nullopt;
  const Exit x = exit_of(origin, dir, max_distance);
  // The grid's box is the extent, so the origin is inside it.
  std::optional<double> map_t;
  if (map_caster_) map_t = map_caster_->cast(origin, dir, x.inv, x.t_stop);
  return after_map(origin, dir, x, max_distance, map_t);
}

std::optional<RayHit> Environment::after_map(Vec2 origin, Vec2 dir, const Exit& x,
                                             double max_distance,
                                             std::optional<double> map_t) const {
  const Vec2 inv = x.inv;
  if (map_t) {
    // The map's pixels first (a walk over the bitmap is faster than its outline in the edge
    // grid, bench/map_bench.cpp), then the polygons only up to the map's hit: a polygon hit at
    // the same distance wins (it may be a beacon). The margin keeps a polygon edge exactly at
    // that distance inside the walk's bound whatever the rounding of its test.
    const double t = *map_t;
    const double bound = t + 1e-9 * (1.0 + t);
    const RayHit map_hit{t, kMapObstacle, false};
    if (grown_bounds_.size() == configured_obstacles() && dir.x != 0.0 && dir.y != 0.0 &&
        std::none_of(grown_bounds_.begin(), grown_bounds_.end(),
                     [&](const Aabb& b) { return may_touch(b, origin, inv, bound); })) {
      return map_hit;
    }
    const std::optional<RayHit> hit = edges_.walk(origin, dir, inv, 0.0, bound);
    if (hit && hit->distance <= t) return hit;
    return map_hit;
  }
  const std::optional<RayHit> hit = edges_.walk(origin, dir, inv, 0.0, x.t_stop);
  if (hit) return hit;
  return wall_hit(x, max_distance);
}

std::optional<RayHit> Environment::wall_hit(const Exit& x, double max_distance) const {
  if (x.t_wall > max_distance) return std::nullopt;
  // Walls are stored last: bottom, top, left, right.
  const std::size_t walls = obstacles_.size() - 4;
  const std::size_t wall = walls + (x.tx <= x.ty ? 2 + static_cast<std::size_t>(x.right)
                                                 : static_cast<std::size_t>(x.up));
  return RayHit{x.t_wall, static_cast<std::uint32_t>(wall), false};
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
