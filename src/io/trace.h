#pragma once

#include <string>

#include "core/sim/simulation.h"

namespace scout::io {

/// The trace header line (SPEC 5.1), without the newline.
std::string trace_header(const ScenarioSpec& spec, std::uint64_t seed);

/// One trace line for a step (SPEC 5.1), without the newline: angles in degrees, turn amounts
/// in degrees, `range` null when nothing was measured.
std::string trace_line(const StepRecord& record);

}  // namespace scout::io
