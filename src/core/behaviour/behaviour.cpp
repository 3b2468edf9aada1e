#include "core/behaviour/behaviour.h"

#include <algorithm>

#include "core/check.h"

namespace scout {

Behaviour::Behaviour(const RobotParams& robot, const Pose& start, const GridParams& grid)
    : robot_(robot), localisation_(start, robot.noise), grid_(grid), point_of_record_(1) {}

void Behaviour::update(std::uint64_t step, const Command& command, const Motion& motion,
                       const LidarReading& lidar, double beam_phase, const Pose& truth) {
  const Beam beam{truth.position, lidar.angle, beam_phase, lidar.range, lidar.beacon};
  update(step, command, motion, std::span<const Beam>(&beam, 1), truth);
}

void Behaviour::update(std::uint64_t step, const Command& command, const Motion& motion,
                       std::span<const Beam> beams, const Pose& truth) {
  SCOUT_CHECK(beams.size() <= 1);
  const bool measured = !beams.empty();
  localisation_.step(step, command, motion, measured ? beams[0].range : std::nullopt,
                     measured ? beams[0].bearing : 0.0);
  point_of_record_.emplace_back();
  // History is bounded (docs/model.md#memory): the oldest records go, with their point ids.
  if (const std::size_t dropped = localisation_.trim()) {
    point_of_record_.erase(point_of_record_.begin(),
                           point_of_record_.begin() + static_cast<std::ptrdiff_t>(dropped));
  }
  const bool sighted =
      std::any_of(beams.begin(), beams.end(), [](const Beam& b) { return b.range && b.beacon; });
  if (sighted) {
    const auto [first, last] = localisation_.fix(truth);
    // Records [first, last − 1) were smoothed; the last is this step's, not mapped yet.
    updates_.clear();
    const auto records = localisation_.records();
    for (std::size_t k = first; k + 1 < last; ++k) {
      if (!point_of_record_[k]) continue;
      const BeliefRecord& r = records[k];
      updates_.push_back({*point_of_record_[k], *r.measured_point(), r.var_x, r.var_y});
    }
    if (!updates_.empty()) grid_.update_points(updates_);
  }
  const BeliefRecord& now = localisation_.current();
  if (const auto p = now.measured_point(); p && grid_.can_map(*p, now.var_x, now.var_y)) {
    point_of_record_.back() = grid_.map_point(*p, now.var_x, now.var_y);
    point_steps_.push_back(step);
  }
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
