#include "core/behaviour/localisation.h"

#include "core/check.h"

namespace scout {

Estimate fuse(Estimate a, Estimate b) {
  const double total = a.var + b.var;
  if (total == 0.0) return {0.5 * (a.mean + b.mean), 0.0};
  // Eq. 3.3: each mean weighted by the other's variance. Eq. 3.5 rearranged.
  return {(b.var / total) * a.mean + (a.var / total) * b.mean, (a.var * b.var) / total};
}

std::optional<Vec2> BeliefRecord::measured_point() const {
  if (!range) return std::nullopt;
  return position + *range * direction(beam_angle);
}

Localisation::Localisation(const Pose& start, double eta) : eta_(eta) {
  SCOUT_CHECK(eta >= 0.0);
  BeliefRecord initial;
  initial.position = start.position;
  initial.heading = start.heading;
  initial.beam_angle = start.heading;
  records_.push_back(initial);
}

void Localisation::step(std::uint64_t step, const Command& command, const Motion& motion,
                        std::optional<double> range, double beam_phase) {
  const BeliefRecord& prev = records_.back();
  BeliefRecord r;
  r.step = step;
  r.position = prev.position;
  r.heading = prev.heading;
  r.var_x = prev.var_x;
  r.var_y = prev.var_y;
  if (!motion.collided && command.kind != CommandKind::none) {
    // The belief moves by the requested amount along the believed heading; only translations
    // add variance.
    const IntendedMotion m = intended_motion(r.heading, {command.kind, motion.requested});
    r.displacement = m.displacement;
    r.position = r.position + m.displacement;
    if (m.turn != 0.0) r.heading = wrap_two_pi(r.heading + m.turn);
    if (command.kind == CommandKind::forward || command.kind == CommandKind::backward) {
      r.increment = eta_ * motion.requested;
      r.var_x += r.increment;
      r.var_y += r.increment;
    }
  }
  r.range = range;
  r.beam_angle = wrap_two_pi(r.heading + beam_phase);
  records_.push_back(r);
}

std::size_t Localisation::trim() {
  if (records_.size() < kMaxRecords + kMaxRecords / 4) return 0;
  const std::size_t n = records_.size() - kMaxRecords;
  records_.erase(records_.begin(), records_.begin() + static_cast<std::ptrdiff_t>(n));
  dropped_ += n;
  return n;
}

std::pair<std::size_t, std::size_t> Localisation::fix(const Pose& truth) {
  const std::size_t n = records_.size() - 1;
  SCOUT_CHECK(n >= 1);
  BeliefRecord& fixed = records_[n];
  // The beam's angle relative to the heading is unchanged; the believed heading becomes true.
  const double phase = fixed.beam_angle - fixed.heading;
  fixed.position = truth.position;
  fixed.heading = truth.heading;
  fixed.beam_angle = wrap_two_pi(truth.heading + phase);
  fixed.var_x = 0.0;
  fixed.var_y = 0.0;
  fixed.fix = true;

  // The previous zero-variance record: the start, an earlier fix, or a record fused to certainty.
  std::size_t p = n - 1;
  while (p > 0 && (records_[p].var_x != 0.0 || records_[p].var_y != 0.0)) --p;

  // Backward path from the fix: undo each step's displacement; its variance grows from 0.
  Vec2 back = truth.position;
  double back_var = 0.0;
  for (std::size_t k = n - 1; k > p; --k) {
    back = back - records_[k + 1].displacement;
    back_var += records_[k + 1].increment;
    BeliefRecord& r = records_[k];
    const Estimate x = fuse({r.position.x, r.var_x}, {back.x, back_var});
    const Estimate y = fuse({r.position.y, r.var_y}, {back.y, back_var});
    r.position = {x.mean, y.mean};
    r.var_x = x.var;
    r.var_y = y.var;
  }
  return {p + 1, n + 1};
}

}  // namespace scout
