#pragma once

#include "core/behaviour/behaviour.h"
#include "core/strategy/strategy.h"

namespace scout {

/// Notices a robot turning round and round on the spot or in a tight circle: `limit` radians of
/// turning (either way) before its belief gets a robot width from where the count began. Under
/// the seed's collision threshold of 0, a map blurred by a large variance shows p > 0 all round
/// the robot, so a strategy that steers by the query can spin for ever; on a spin it should
/// drive a robot width trusting only its bump sensor (docs/strategies.md).
class SpinDetector {
 public:
  explicit SpinDetector(double limit) : limit_(limit) {}

  /// Feeds this step's command; true when it completes a spin (the count then starts over).
  bool turned(const StrategyView& view, const Command& c) {
    const Vec2 p = view.behaviour.belief().position;
    const Vec2 d = p - anchor_;
    if (!started_ || dot(d, d) >= view.robot.width * view.robot.width) {
      started_ = true;
      anchor_ = p;
      turned_ = 0.0;
    }
    if (c.kind == CommandKind::left || c.kind == CommandKind::right) turned_ += c.amount;
    if (turned_ < limit_) return false;
    anchor_ = p;
    turned_ = 0.0;
    return true;
  }

 private:
  double limit_;  ///< radians
  bool started_ = false;
  Vec2 anchor_;
  double turned_ = 0.0;
};

}  // namespace scout
