#pragma once

#include <string>

#include "core/sim/simulation.h"

namespace scout::io {

/// The trace header line (docs/formats.md#trace), without the newline.
std::string trace_header(const ScenarioSpec& spec, std::uint64_t seed);

/// One trace line for a step (docs/formats.md#trace), without the newline: angles in degrees, turn
/// amounts in degrees, `range` null when nothing was measured.
std::string trace_line(const StepRecord& record);

}  // namespace scout::io
