#pragma once

#include <string>

#include "core/sim/simulation.h"

namespace scout::io {

/// The map export of docs/formats.md#map-export for a run as it stands: the grid over its logical
/// extent (`p` row-major from the lowest row) and the mapped points after smoothing, in step order.
std::string map_json(const Simulation& sim);

/// Writes map_json to PREFIX.json, atomically (temporary name, then rename).
void write_map(const std::string& prefix, const Simulation& sim);

}  // namespace scout::io
