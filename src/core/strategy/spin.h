#pragma once

#include <limits>

#include "core/behaviour/behaviour.h"
#include "core/strategy/strategy.h"

namespace scout {

/// How far, in robot widths, a strategy drives ignoring the query after a spin (a bump ends it
/// sooner): far enough to leave the blurred patch behind.
inline constexpr double kFreeRunWidths = 5.0;

/// Notices a robot turning round and round on the spot or in a tight circle: `limit` radians of
/// turning (either way) before its belief gets a robot width from where the count began. Under
/// the seed's collision threshold of 0, a map blurred by a large variance shows p > 0 all round
/// the robot, so a strategy that steers by the query can spin for ever. On a spin it should
/// turn to the heading where the query was lowest during the spin (`clearest_heading`) and
/// drive a robot width trusting only its bump sensor (docs/strategies.md).
class SpinDetector {
 public:
  explicit SpinDetector(double limit) : limit_(limit) {}

  /// Feeds this step: its command and `ahead`, the collision query of the strategy's forward
  /// look-ahead from the believed pose before the command. True when the command completes a
  /// spin (the count then starts over).
  bool turned(const StrategyView& view, const Command& c, double ahead) {
    const Pose belief = view.behaviour.belief();
    const Vec2 d = belief.position - anchor_;
    if (!started_ || dot(d, d) >= view.robot.width * view.robot.width) restart(belief.position);
    if (ahead < clearest_) {
      clearest_ = ahead;
      clearest_heading_ = belief.heading;
    }
    if (is_turn(c.kind)) turned_ += c.amount;
    if (turned_ < limit_) return false;
    found_ = clearest_heading_;
    restart(belief.position);
    return true;
  }

  /// The believed heading, radians, at which the query was lowest during the last spin.
  double clearest_heading() const { return found_; }

 private:
  void restart(Vec2 p) {
    started_ = true;
    anchor_ = p;
    turned_ = 0.0;
    clearest_ = std::numeric_limits<double>::infinity();
  }

  double limit_;  ///< radians
  bool started_ = false;
  Vec2 anchor_;
  double turned_ = 0.0;
  double clearest_ = 0.0;
  double clearest_heading_ = 0.0;
  double found_ = 0.0;
};

/// The turn from `heading` to `target` (radians): its amount in [0, 2π) and direction. Turns
/// the short way unless `keep` names a turn direction (eq. 4.4 forbids reversing it), then that
/// way round.
inline Command turn_towards(double heading, double target, CommandKind keep = CommandKind::none) {
  const double left = wrap_two_pi(target - heading);
  const bool go_left = is_turn(keep) ? keep == CommandKind::left : left <= kPi;
  return go_left ? Command::left(left) : Command::right(left == 0.0 ? 0.0 : 2 * kPi - left);
}

}  // namespace scout
