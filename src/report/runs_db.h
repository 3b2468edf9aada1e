#pragma once

#include <string>
#include <vector>

#include "stats/summary.h"

namespace scout::report {

/// Reads the `runs` table of a results database (SPEC 5.3), ordered by environment, strategy
/// and test. Throws io::InputError(path, 0, …) when the file is missing or not a database, has
/// no `runs` table or lacks a column, has no rows, or holds an invalid value (a completeness or
/// accuracy outside [0, 1] or not a number, early_exit not 0/1, exit_time NULL for an early exit
/// or set for a complete one, a negative or non-finite exit time).
std::vector<stats::RunRow> read_runs(const std::string& path);

/// The distinct suite names of the `runs` table, sorted.
std::vector<std::string> read_suites(const std::string& path);

}  // namespace scout::report
