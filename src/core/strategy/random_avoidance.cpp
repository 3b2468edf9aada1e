#include "core/strategy/random_avoidance.h"

#include <algorithm>
#include <cstdio>

namespace scout {

void Avoidance::begin_turn(const StrategyView& view, Rng& random) {
  if (keep_ <= 0.0) {  // a new direction, kept for the next stretch (the remaining rule)
    left_ = random.uniform() <= 0.5;
    keep_ = params_.keep * view.robot.width;
  }
  turn_remaining_ = random.uniform(params_.min_turn, params_.max_turn);
}

Command Avoidance::turn_step(const StrategyView& view, bool left, double limit) const {
  const double a = std::min(limit, view.max_turn());
  return left ? Command::left(a) : Command::right(a);
}

Command Avoidance::next(const StrategyView& view, Rng& random, Steer steer) {
  const bool turned = is_turn(last_.kind);
  bool escape = false;
  if (view.bumped) {
    if (escaping_ || turned) {  // stuck: this move needs a direction not yet tried
      if (!escaping_ && !steered_) turn_remaining_ += last_.amount;  // retry the undone step
      free_run_ = 0.0;
      escape_.undone(last_.kind);
      escape = true;
    } else {  // a forward move hit what the query missed: turn away as if it had seen it
      free_run_ = 0.0;
      begin_turn(view, random);
    }
  } else if (escaping_) {
    escape_.reset();  // the escape step moved the robot
  }
  // The backwards flag: right after a backward move the robot does not drive forwards.
  const bool backwards = !view.bumped && last_.kind == CommandKind::backward;

  // The query costs about 0.1 µs; ask it once a step.
  const double ahead = view.behaviour.collision(Command::forward(params_.look_ahead));
  const auto blocked = [&] { return ahead > view.collision_threshold; };
  Command c;
  const bool steered = steered_;
  steered_ = false;
  escaping_ = escape;
  if (escape) {
    const CommandKind k =
        backwards
            ? escape_.pick({CommandKind::backward, CommandKind::left, CommandKind::right}, random)
            : escape_.pick({CommandKind::forward, CommandKind::backward, CommandKind::left,
                            CommandKind::right},
                           random);
    c = {k, is_turn(k) ? view.max_turn() : view.max_move()};
    last_reason_ = "escaping";
  } else {
    if (backwards && turn_remaining_ <= 0.0) begin_turn(view, random);
    if (turn_remaining_ > 0.0) {
      c = turn_step(view, left_, turn_remaining_);
      turn_remaining_ = c.amount == turn_remaining_ ? 0.0 : turn_remaining_ - c.amount;
      last_reason_ = "avoiding";
    } else if (steer.turn && keep_ <= 0.0 && free_run_ <= 0.0 &&
               !(params_.alternate && steered && !view.bumped && !blocked())) {
      c = turn_step(view, steer.left, view.max_turn());
      steered_ = true;
      last_reason_ = "steering";
    } else if (free_run_ <= 0.0 && blocked()) {
      begin_turn(view, random);
      c = turn_step(view, left_, turn_remaining_);
      turn_remaining_ = c.amount == turn_remaining_ ? 0.0 : turn_remaining_ - c.amount;
      last_reason_ = "avoiding";
    } else {
      c = Command::forward(view.max_move());
      keep_ = std::max(0.0, keep_ - c.amount);
      free_run_ = std::max(0.0, free_run_ - c.amount);
      last_reason_ = free_run_ > 0.0 ? "blocked all round: trusting the bump sensor" : "forward";
    }
  }
  if (spin_.turned(view, c, ahead)) {
    // Turn to where the map looked clearest during the spin, then drive a robot width.
    const Pose b = view.behaviour.belief();
    const double after = b.heading + (c.kind == CommandKind::left    ? c.amount
                                      : c.kind == CommandKind::right ? -c.amount
                                                                     : 0.0);
    const Command t = turn_towards(after, spin_.clearest_heading());
    turn_remaining_ = t.amount;
    left_ = t.kind == CommandKind::left;
    free_run_ = kFreeRunWidths * view.robot.width;
  }
  last_ = c;
  return c;
}

std::string Avoidance::status() const {
  char s[160];
  std::snprintf(s, sizeof s, "%s; turn %s %.0f° to go; keeping direction %.2f more units",
                last_reason_.c_str(), left_ ? "left" : "right", turn_remaining_ * 180.0 / kPi,
                keep_);
  return s;
}

namespace {

class RandomAvoidance final : public Strategy {
 public:
  explicit RandomAvoidance(const Avoidance::Params& p) : motion_(p) {}
  Command decide(const StrategyView& view, Rng& random) override {
    return motion_.next(view, random);
  }
  std::string status() const override { return motion_.status(); }

 private:
  Avoidance motion_;
};

}  // namespace

std::vector<StrategyParam> avoidance_params() {
  return {
      {"minTurn", 20.0, 0.0, 360.0, "smallest random avoidance turn, degrees"},
      {"maxTurn", 180.0, 0.0, 360.0, "largest random avoidance turn, degrees"},
      {"lookAhead", 0.5, 0.0, 1e6,
       "forward travel the collision query checks before each forward move, units"},
      {"keep", 2.0, 0.0, 1e6,
       "travel after choosing a turning direction during which it is kept, robot widths"},
      {"spinLimit", 360.0, 0.0, 1e6,
       "turning without getting a robot width away after which the query is ignored for a "
       "robot width of travel, degrees"},
  };
}

Avoidance::Params avoidance_from(const StrategyParams& p) {
  Avoidance::Params a;
  a.min_turn = degrees_to_radians(p.at("minTurn"));
  a.max_turn = degrees_to_radians(p.at("maxTurn"));
  a.look_ahead = p.at("lookAhead");
  a.keep = p.at("keep");
  a.spin_limit = degrees_to_radians(p.at("spinLimit"));
  return a;
}

StrategyInfo random_avoidance_info() {
  StrategyInfo info;
  info.name = "random-avoidance";
  info.number = 2;
  info.summary =
      "straight on until the grid says a collision is near, then a random turn (thesis 4.2)";
  info.params = avoidance_params();
  info.check = [](const StrategyParams& p) -> std::optional<std::string> {
    if (p.at("minTurn") > p.at("maxTurn")) return "minTurn must not exceed maxTurn";
    return std::nullopt;
  };
  info.make = [](const StrategyParams& p) -> std::unique_ptr<Strategy> {
    return std::make_unique<RandomAvoidance>(avoidance_from(p));
  };
  return info;
}

}  // namespace scout
