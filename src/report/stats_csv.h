#pragma once

#include <string>
#include <vector>

#include "core/sim/run_record.h"
#include "stats/summary.h"

namespace scout::report {

/// The header of the statistics table (docs/statistics.md): environment, strategy, n, then the
/// columns of each summarised field of `schema` in schema order (KEY_mean and KEY_var for a
/// mean, KEY_frac for a fraction, KEY_mean and KEY_frac for a censored time, KEY_median,
/// KEY_low, KEY_high and KEY_frac for a survival time).
std::string stats_header(const RunSchema& schema = run_schema());

/// `s` as one CSV field: quoted (quotes doubled) when it holds a comma, quote or line break
/// (RFC 4180).
std::string csv_field(const std::string& s);

/// The statistics table as CSV text: the header, then one line per pair with numbers in their
/// shortest round-trip form, a mean empty when there was no value (e_mean with no early exit).
/// Names holding a comma, quote or line break are quoted (RFC 4180).
std::string format_stats_csv(const std::vector<stats::PairStats>& stats,
                             const RunSchema& schema = run_schema());

/// Parses a statistics table. Checks the header, the number of fields per line, n a positive
/// integer, finite numbers, variances ≥ 0, fractions in [0, 1], a censored time's mean ≥ 0 and
/// empty exactly when its fraction is 0, a survival time's median and limits ≥ 0 (each may be
/// empty) with the median inside its interval, no duplicate (environment, strategy), and a complete
/// table (every environment has the same strategies). Blank lines are skipped. Throws
/// io::InputError(path, line, …).
std::vector<stats::PairStats> parse_stats_csv(const std::string& text, const std::string& path,
                                              const RunSchema& schema = run_schema());

/// Reads and parses the file at `path`.
std::vector<stats::PairStats> read_stats_csv(const std::string& path);

}  // namespace scout::report
