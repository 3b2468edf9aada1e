#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/curves.h"
#include "report/rank_output.h"
#include "stats/summary.h"

namespace scout::report {

/// The order a suite lists its variants, environments and strategies in (docs/evaluation.md,
/// "The report"); a report shows names missing from it after these, in database order.
struct SuiteOrder {
  std::vector<std::string> variants;
  std::vector<std::string> environments;
  std::vector<std::string> strategies;
};

/// What a report is made from.
struct ReportInput {
  std::string source;                   ///< the database path, named in the report
  std::vector<std::string> suites;      ///< suite names found in it
  stats::Runs runs;                     ///< the statistics' input, one row per test
  std::vector<CoveragePoint> coverage;  ///< the coverage series (none before version 2)
  std::optional<Selection> selection;   ///< custom weights scored beside the applications
  SuiteOrder order;                     ///< empty: the database's order
  /// A reference statistics table to compare the orderings with (`--reference`), and its path.
  std::optional<std::vector<stats::PairStats>> reference = std::nullopt;
  std::string reference_source = {};
};

/// Writes the report into `out_dir` (created if missing): the figures (scatter-*.svg/png per
/// environment and combined, early-exits and exit-times, and with the ground truth coverage-*
/// and t90-* per environment, per variant; sweep-* per swept parameter and criterion), stats.csv
/// (per variant and environment, docs/formats.md#statistics-csv), stats-combined.csv
/// (environment "combined"), reference.csv with a reference, and last report.md, each file
/// written to a temporary name and renamed. Figures of an earlier report in `out_dir` that this
/// one did not write are removed. Returns the names of the files written, in order.
std::vector<std::string> write_report(const ReportInput& input, const std::string& out_dir);

}  // namespace scout::report
