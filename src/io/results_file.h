#pragma once

#include <string>

#include "core/sim/simulation.h"

namespace scout::io {

/// The seed-style results file of thesis 3.6.2: one line appended per finished test,
/// `completeness accuracy` and, when the test exited early, its exit time in seconds, separated
/// by single spaces (numbers in the shortest form that reads back exactly).
std::string results_line(const RunMetrics& metrics);

/// Appends `line` (ending in a newline) to the file at `path`, creating it if needed, with one
/// write on a file opened for appending, so a line is never split or interleaved, then syncs it.
/// Whole lines or nothing: a failed or short write is cut back off the file. Throws SystemError
/// when the disk is full or failing, InputError when `path` cannot be opened.
void append_line(const std::string& path, const std::string& line);

}  // namespace scout::io
