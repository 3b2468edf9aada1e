#include "core/strategy/random_walk.h"

#include <algorithm>

namespace scout {

namespace {

class RandomWalk final : public Strategy {
 public:
  RandomWalk(double min_turn, double max_turn) : min_turn_(min_turn), max_turn_(max_turn) {}

  Command decide(const StrategyView& view, Rng& random) override {
    if (view.bumped) {
      if (escaping_) {
        // The escape step was undone as well: try the next one (back, forward, right, back, …).
        escape_ = last_.kind == CommandKind::backward  ? CommandKind::forward
                  : last_.kind == CommandKind::forward ? CommandKind::right
                                                       : CommandKind::backward;
      } else if (last_.kind == CommandKind::forward) {  // hit something: pick an escape turn
        remaining_ = random.uniform(min_turn_, max_turn_);
      } else if (last_.kind == CommandKind::left) {  // the turn was undone: escape, then retry
        remaining_ += last_.amount;
        escape_ = CommandKind::backward;
      }
    }
    escaping_ = escape_ != CommandKind::none;
    Command c;
    if (escaping_) {
      const bool turn = escape_ == CommandKind::right;
      c = {escape_, turn ? view.max_turn() : view.max_move()};
      escape_ = CommandKind::none;
    } else if (remaining_ > 0.0) {
      const double a = std::min(remaining_, view.max_turn());
      remaining_ = a == remaining_ ? 0.0 : remaining_ - a;
      c = Command::left(a);
    } else {
      c = Command::forward(view.max_move());
    }
    last_ = c;
    return c;
  }

 private:
  double min_turn_;         ///< radians
  double max_turn_;         ///< radians
  double remaining_ = 0.0;  ///< radians of the current escape turn still to do
  /// The escape step to take next when a turn was undone (none: no escape pending).
  CommandKind escape_ = CommandKind::none;
  bool escaping_ = false;  ///< The previous command was an escape step.
  Command last_;           ///< the previous command, to know what a bump undid
};

}  // namespace

StrategyInfo random_walk_info() {
  StrategyInfo info;
  info.name = "random-walk";
  info.number = 0;
  info.summary =
      "forward until a bump, then a uniformly random left turn, backing off a step whenever the "
      "turn is blocked (a floor baseline)";
  info.params = {
      {"minTurn", 90.0, 0.0, 360.0, "smallest escape turn after a bump, degrees"},
      {"maxTurn", 270.0, 0.0, 360.0, "largest escape turn after a bump, degrees"},
  };
  info.check = [](const StrategyParams& p) -> std::optional<std::string> {
    if (p.at("minTurn") > p.at("maxTurn")) return "minTurn must not exceed maxTurn";
    return std::nullopt;
  };
  info.make = [](const StrategyParams& p) -> std::unique_ptr<Strategy> {
    return std::make_unique<RandomWalk>(degrees_to_radians(p.at("minTurn")),
                                        degrees_to_radians(p.at("maxTurn")));
  };
  return info;
}

}  // namespace scout
