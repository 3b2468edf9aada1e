#include "core/strategy/strategy.h"

#include "core/behaviour/behaviour.h"

namespace scout {

bool StrategyView::blocked(const Command& move) const {
  return behaviour.collision(move) > collision_threshold;
}

void Strategy::draw(DebugDraw&, const Behaviour&, LayerSet, DrawStage) const {}

}  // namespace scout
