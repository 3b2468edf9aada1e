#include "core/strategy/random_walk.h"

#include <algorithm>

namespace scout {

namespace {

class RandomWalk final : public Strategy {
 public:
  RandomWalk(double min_turn, double max_turn) : min_turn_(min_turn), max_turn_(max_turn) {}

  Command decide(const StrategyView& view, Rng& random) override {
    if (view.bumped && remaining_ == 0.0) remaining_ = random.uniform(min_turn_, max_turn_);
    if (remaining_ > 0.0) {
      const double a = std::min(remaining_, view.max_turn());
      remaining_ = a == remaining_ ? 0.0 : remaining_ - a;
      return Command::left(a);
    }
    return Command::forward(view.max_move());
  }

 private:
  double min_turn_;         ///< radians
  double max_turn_;         ///< radians
  double remaining_ = 0.0;  ///< radians of the current escape turn still to do
};

}  // namespace

StrategyInfo random_walk_info() {
  StrategyInfo info;
  info.name = "random-walk";
  info.number = 0;
  info.summary = "forward until a bump, then a uniformly random left turn (a floor baseline)";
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
