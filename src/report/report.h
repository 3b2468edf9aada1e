#pragma once

#include <string>
#include <vector>

#include "report/curves.h"
#include "report/rank_output.h"
#include "stats/summary.h"

namespace scout::report {

/// What a report is made from.
struct ReportInput {
  std::string source;                   ///< the database path, named in the report
  std::vector<std::string> suites;      ///< suite names found in it
  stats::Runs runs;                     ///< the statistics' input, one row per test
  std::vector<CoveragePoint> coverage;  ///< the coverage series (none before version 2)
  std::optional<Selection> selection;   ///< custom weights scored beside the applications
};

/// Writes the report into `out_dir` (created if missing): the figures (scatter-*.svg/png per
/// environment and combined, early-exits and exit-times; with the ground truth coverage-* and
/// t90-* per environment), stats.csv (per environment,
/// docs/formats.md#statistics-csv), stats-combined.csv (environment "combined"), and last
/// report.md, each file written to a temporary name and renamed. Returns the names of the files
/// written, in order.
std::vector<std::string> write_report(const ReportInput& input, const std::string& out_dir);

}  // namespace scout::report
