#pragma once
// A grid header that uses only what the grid may use.
#include <vector>
#include "core/geometry/vec2.h"
#include "core/grid/grid.h"
#include "pcg_random.hpp"
