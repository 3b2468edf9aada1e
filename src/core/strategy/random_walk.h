#pragma once

#include "core/strategy/strategy.h"

namespace scout {

/// `random-walk` (docs/overview.md#strategies): drive forward; when a move collides, turn left by
/// an angle drawn uniformly from [minTurn, maxTurn] (default 90°–270°), spread over as many steps
/// as the turn rate needs, then drive on. A rectangle flush against a wall cannot rotate in place,
/// so when a turn step is undone it takes one escape step and retries the turn: back off, or when
/// that is undone too forward, then a right turn step, then back again, until one succeeds. It uses
/// only bump feedback: a floor baseline and a test driver.
StrategyInfo random_walk_info();

}  // namespace scout
