#pragma once

#include <string>
#include <vector>

#include "stats/summary.h"

namespace scout::report {

/// The header of the statistics table (SPEC 5.4).
inline constexpr const char* kStatsHeader =
    "environment,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac";

/// The statistics table as CSV text: the header, then one line per pair with numbers in their
/// shortest round-trip form, e_mean empty when there was no early exit. Names holding a comma,
/// quote or line break are quoted (RFC 4180).
std::string format_stats_csv(const std::vector<stats::PairStats>& stats);

/// Parses a statistics table. Checks the header, nine fields per line, n a positive integer,
/// finite numbers, variances ≥ 0, e_frac in [0, 1], e_mean ≥ 0 and empty exactly when e_frac is
/// 0, no duplicate (environment, strategy), and a complete table (every environment has the same
/// strategies). Blank lines are skipped. Throws io::InputError(path, line, …).
std::vector<stats::PairStats> parse_stats_csv(const std::string& text, const std::string& path);

/// Reads and parses the file at `path`.
std::vector<stats::PairStats> read_stats_csv(const std::string& path);

}  // namespace scout::report
