#include "core/behaviour/behaviour.h"

#include <algorithm>

#include "core/check.h"

namespace scout {

namespace {
OccupancyParams default_occupancy(const GridParams& grid) {
  OccupancyParams p;
  p.cell = grid.min_gran;
  p.limit_min = {-1e4, -1e4};
  p.limit_max = {1e4, 1e4};
  return p;
}
}  // namespace

Behaviour::Behaviour(const RobotParams& robot, const Pose& start, const GridParams& grid,
                     const std::optional<OccupancyParams>& occupancy)
    : robot_(robot),
      localisation_(start, robot.noise),
      grid_(grid),
      occupancy_(occupancy.value_or(default_occupancy(grid))),
      builds_occupancy_(occupancy.has_value()),
      first_point_{0, 0} {}

Behaviour::Behaviour(const RobotParams& robot, const Pose& start, const GridParams& grid)
    : Behaviour(robot, start, grid, default_occupancy(grid)) {}

void Behaviour::update(std::uint64_t step, const Command& command, const Motion& motion,
                       const LidarReading& lidar, double beam_phase, const Pose& truth) {
  const Beam beam{truth.position, lidar.angle, beam_phase,     lidar.range,
                  lidar.beacon,   lidar.reach, lidar.direction};
  update(step, command, motion, std::span<const Beam>(&beam, 1), truth);
}

void Behaviour::update(std::uint64_t step, const Command& command, const Motion& motion,
                       std::span<const Beam> beams, const Pose& truth) {
  // One beam is the record's own measurement (the thesis's case, unchanged); a scan's ranges
  // are kept beside the record.
  const bool single = beams.size() == 1;
  localisation_.step(step, command, motion, single ? beams[0].range : std::nullopt,
                     single ? beams[0].bearing : 0.0);
  first_point_.push_back(first_point_.back());
  // History is bounded (docs/model.md#memory): the oldest records go, with their point ranges.
  if (const std::size_t dropped = localisation_.trim()) {
    first_point_.erase(first_point_.begin(),
                       first_point_.begin() + static_cast<std::ptrdiff_t>(dropped));
  }
  const bool sighted =
      std::any_of(beams.begin(), beams.end(), [](const Beam& b) { return b.range && b.beacon; });
  if (sighted) {
    const auto [first, last] = localisation_.fix(truth);
    // Records [first, last − 1) were smoothed; the last is this step's, not mapped yet.
    updates_.clear();
    const auto records = localisation_.records();
    for (std::size_t k = first; k + 1 < last; ++k) {
      const std::size_t begin = first_point_[k], end = first_point_[k + 1];
      if (begin == end) continue;
      const BeliefRecord& r = records[k];
      if (r.range) {
        updates_.push_back({begin, *r.measured_point(), r.var_x, r.var_y});
        continue;
      }
      for (std::size_t id = begin; id < end; ++id) {
        updates_.push_back({id, scan_point(r, readings_[id]), r.var_x, r.var_y});
      }
    }
    if (!updates_.empty()) grid_.update_points(updates_);
  }
  const BeliefRecord& now = localisation_.current();
  if (single) {
    if (const auto p = now.measured_point(); p && grid_.can_map(*p, now.var_x, now.var_y)) {
      const std::size_t id = grid_.map_point(*p, now.var_x, now.var_y);
      SCOUT_CHECK(id == first_point_.back());
      readings_.emplace_back();
      point_steps_.push_back(step);
      ++first_point_.back();
    }
    if (builds_occupancy_) {
      const double* range = beams[0].range ? &*beams[0].range : nullptr;
      occupancy_.insert(now.position, direction(now.beam_angle), range);
    }
    return;
  }
  // The scan's points share this record's variance: they are mapped in one call, in beam order.
  scan_means_.clear();
  scan_readings_.clear();
  for (const Beam& b : beams) {
    const Vec2 dir = direction(wrap_two_pi(now.heading + b.bearing));
    if (b.range) {
      scan_means_.push_back(now.position + *b.range * dir);
      scan_readings_.push_back({*b.range, b.bearing});
    }
    if (builds_occupancy_) occupancy_.insert(now.position, dir, b.range ? &*b.range : nullptr);
  }
  grid_.map_points(scan_means_, now.var_x, now.var_y, scan_mapped_);
  for (std::size_t k = 0; k < scan_means_.size(); ++k) {
    if (scan_mapped_[k] == 0) continue;
    readings_.push_back(scan_readings_[k]);
    point_steps_.push_back(step);
    ++first_point_.back();
  }
  SCOUT_CHECK(first_point_.back() == grid_.points().size());
}

Pose Behaviour::belief() const {
  const BeliefRecord& r = localisation_.current();
  return {r.position, r.heading};
}

double Behaviour::collision(const Command& move) const {
  if (move.kind == CommandKind::none) return 0.0;
  const Pose before = belief();
  const Vec2 f = direction(before.heading);  // one sin/cos: a move keeps the heading
  const IntendedMotion m = intended_motion(f, move);
  const auto after =
      m.turn != 0.0 ? footprint({before.position, wrap_two_pi(before.heading + m.turn)},
                                robot_.width, robot_.height)
                    : footprint(before.position + m.displacement, f, robot_.width, robot_.height);
  return grid_.collision(footprint(before.position, f, robot_.width, robot_.height), after);
}

}  // namespace scout
