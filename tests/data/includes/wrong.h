#pragma once
// A grid header that reaches up into the simulation: the dependency rule must refuse it.
#include "core/geometry/vec2.h"
#include "core/sim/scenario.h"
