#pragma once

#include <string>
#include <vector>

#include "core/strategy/escape.h"
#include "core/strategy/spin.h"
#include "core/strategy/strategy.h"

namespace scout {

/// A quadrant strategy's request to the avoidance movement: thesis 4.3's `turn` and `turnLeft`
/// flags. With `turn`, the robot turns on the spot towards `left` instead of driving forwards.
struct Steer {
  bool turn = false;
  bool left = false;
};

/// The movement of random avoidance (thesis 4.2), which the quadrant strategies steer (4.3–4.4).
///
/// Drive forwards until the collision query says the next `look_ahead` units are blocked (or a
/// forward move bumps), then turn on the spot a random angle in [min_turn, max_turn]. The
/// direction is random, except that within `keep` units of travel after a direction was chosen
/// the robot turns the same way again (the `remaining` rule), and no steering applies in that
/// stretch either. A turn that is undone starts the escape rule: one step in a direction not yet
/// tried for this move (forward, backward, left, right); after a backward escape the next move
/// is not forwards (the backwards flag) but a new turn. Where the map is so uncertain that every
/// direction looks blocked, a full turn on the spot makes it drive a robot width trusting only
/// its bump sensor.
class Avoidance {
 public:
  struct Params {
    double min_turn = 0.0;    ///< radians
    double max_turn = 0.0;    ///< radians
    double look_ahead = 0.0;  ///< units of forward travel the collision query checks
    double keep = 0.0;  ///< robot widths of travel the turning direction is kept (`remaining`)
    /// Radians of turning without getting a robot width away after which the robot, blocked
    /// all round by an uncertain map, drives a robot width ignoring the query (SpinDetector).
    double spin_limit = 2 * kPi;
    /// Implied quadrants (4.4): a steering turn is followed by a forward move (arcs).
    bool alternate = false;
  };
  explicit Avoidance(const Params& params) : params_(params) {}

  /// This step's command, with `steer` from a quadrant strategy (none for random avoidance).
  Command next(const StrategyView& view, Rng& random, Steer steer = {});
  /// The decision state in a few words, for the debug panel.
  std::string status() const;

  double turn_remaining() const { return turn_remaining_; }
  double keep_remaining() const { return keep_; }
  bool turning_left() const { return left_; }

 private:
  void begin_turn(const StrategyView& view, Rng& random);
  Command turn_step(const StrategyView& view, bool left, double limit) const;

  Params params_;
  double turn_remaining_ = 0.0;  ///< radians of the avoidance turn still to do
  bool left_ = true;             ///< its direction
  double keep_ = 0.0;            ///< units left of the `remaining` stretch
  SpinDetector spin_{params_.spin_limit};
  double free_run_ = 0.0;  ///< units left to drive ignoring the query
  Escape escape_;
  bool escaping_ = false;    ///< the previous command was an escape step
  bool steered_ = false;     ///< the previous command was a steering turn
  Command last_;             ///< the previous command
  std::string last_reason_;  ///< why it was chosen, for status()
};

/// The avoidance tunables (minTurn, maxTurn, lookAhead, keep) that every strategy built on it
/// declares, and their conversion to internal units.
std::vector<StrategyParam> avoidance_params();
Avoidance::Params avoidance_from(const StrategyParams& params);

/// `random-avoidance` (thesis 4.2, strategy 2).
StrategyInfo random_avoidance_info();

}  // namespace scout
