#pragma once

#include <string>
#include <vector>

#include "core/sim/run_record.h"
#include "report/curves.h"
#include "report/report.h"
#include "stats/summary.h"

namespace scout::report {

/// The statistics' input from run records: one column per summarised field of `schema`, in
/// schema order (key and summary as the schema says), then, unsummarised, the fields the
/// survival columns are censored at (censored_at); numbers as doubles and NULL as missing.
stats::Runs stats_input(const std::vector<RunRecord>& records,
                        const RunSchema& schema = run_schema());

/// Reads the `runs` table of a results database (docs/evaluation.md) as the statistics' input,
/// ordered by environment, strategy and test: the summarised fields and the flags they depend
/// on, checked by the results database's reader. Throws io::InputError(path, 0, …) when the
/// file is missing or not a database, has no `runs` table or lacks a column, has no rows, or
/// holds an invalid value (a completeness or accuracy outside [0, 1] or not a number,
/// early_exit not 0/1, exit_time NULL for an early exit or set for a complete one, a negative
/// or non-finite exit time, a NULL t50/t90/t99 whose sim_time is not a time ≥ 0).
stats::Runs read_runs(const std::string& path, const RunSchema& schema = run_schema());

/// The order of the suite whose results `path` holds, from the configuration text of its meta
/// table (docs/evaluation.md, "The report"): its environments, strategies and the variants of
/// its sweeps. Empty lists for a database without that text.
SuiteOrder read_suite_order(const std::string& path);
/// The `series` table's coverage samples (docs/truth.md), ordered by environment, strategy, test
/// and time; none for a database before version 2. Throws io::InputError like read_runs.
std::vector<CoveragePoint> read_coverage(const std::string& path);

/// The distinct suite names of the `runs` table, sorted.
std::vector<std::string> read_suites(const std::string& path);

}  // namespace scout::report
