#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "stats/survival.h"

namespace scout::stats {

/// How a column is summarised (docs/statistics.md).
enum class Summary {
  none,           ///< Not summarised.
  mean_ci,        ///< Mean, sample variance, 95 % CI: CSV columns KEY_mean, KEY_var.
  fraction,       ///< Fraction of tests with a non-zero value: KEY_frac.
  censored_time,  ///< A time that may be missing (not reached): mean of the present values,
                  ///< KEY_mean, and the fraction present, KEY_frac.
  survival,       ///< A time to an event, missing when not reached and then right-censored at
                  ///< the row's value of column `censored_at`: the Kaplan–Meier median with
                  ///< its 95 % CI (KEY_median, KEY_low, KEY_high) and fraction reached (KEY_frac).
  outcome,        ///< How a test ended: the value is the index of one of the column's
                  ///< `categories`; per category CAT the count KEY_CAT_n and the fraction of the
                  ///< tests with a value KEY_CAT_frac.
};

/// One column of the statistics' input.
struct Column {
  std::string name;  ///< e.g. "completeness"
  std::string key;   ///< prefix of its statistics columns, e.g. "c"
  Summary summary = Summary::none;
  /// Summary::survival: the column holding each row's censoring time (e.g. sim_time).
  std::optional<std::size_t> censored_at;
  /// Summary::outcome: the names of the categories a value indexes.
  std::vector<std::string> categories = {};
};

/// One test's outcome as the statistics need it: values[i] belongs to column i of its Runs
/// (none for a missing value: a time not reached, a column the test's database lacked).
struct RunRow {
  std::string environment;
  std::string strategy;
  int test = 0;
  std::vector<std::optional<double>> values;
  std::string variant;  ///< The sweep's variant ("" without sweeps); summarise one at a time.
};

/// The statistics' input: columns and one row per test.
struct Runs {
  std::vector<Column> columns;
  std::vector<RunRow> rows;
  /// The index of the column with `key`, if any.
  std::optional<std::size_t> column(const std::string& key) const;
};

/// A closed interval [low, high].
struct Interval {
  double low = 0.0;
  double high = 0.0;
};

/// The summary of one column over a pair's tests.
struct FieldStats {
  std::string key;
  Summary summary = Summary::none;
  int count = 0;               ///< values present
  std::optional<double> mean;  ///< of the present values; none when there are none
  double var = 0.0;            ///< sample variance (n − 1); 0 for fewer than two values
  std::optional<Interval> ci;  ///< 95 % Student-t interval of the mean; none for count < 2
  double frac = 0.0;           ///< fraction / fraction present, of the pair's n tests
  Interval frac_ci;            ///< 95 % Wilson score interval of frac
  /// Summary::survival: the Kaplan–Meier median and the limits of its 95 % CI, each none when
  /// not reached; frac is then the estimate's fraction reached 1 − S(t_max), count the events
  /// and mean none (the reached times alone are never averaged).
  std::optional<double> median;
  std::optional<double> median_low;
  std::optional<double> median_high;
  /// Summary::outcome: the category names, the tests in each and their fraction of `count` (the
  /// tests with a value), each with its 95 % Wilson interval.
  std::vector<std::string> categories;
  std::vector<int> counts;
  std::vector<double> fracs;
  std::vector<Interval> frac_cis;
};

/// The statistics of one (environment, strategy) pair
/// (docs/overview.md#evaluation-ranking-and-applications, thesis Tables 5.1–5.4). The thesis's
/// criteria (c_…, a_…, e_…) are the summaries of the columns keyed "c", "a" and "e".
struct PairStats {
  std::string environment;
  std::string strategy;
  int n = 0;
  double c_mean = 0.0;
  double c_var = 0.0;  ///< sample variance (n − 1); 0 when n = 1
  double a_mean = 0.0;
  double a_var = 0.0;
  std::optional<double> e_mean;  ///< mean exit time of the early exits; none when there were none
  double e_frac = 0.0;           ///< fraction of the n tests that exited early
  int early_exits = 0;
  /// 95 % Student-t confidence intervals of the means; none when there are fewer than two values.
  std::optional<Interval> c_ci;
  std::optional<Interval> a_ci;
  std::optional<Interval> e_ci;
  Interval e_frac_ci;   ///< 95 % Wilson score interval of e_frac
  bool pooled = false;  ///< all environments pooled (summarise_combined)
  /// Every summarised column's summary, in column order (the statistics CSV's columns).
  std::vector<FieldStats> fields;
  /// The summary of the column keyed `key`, or nullptr.
  const FieldStats* field(const std::string& key) const;
  std::string variant;  ///< The sweep's variant of the tests ("" without sweeps).
};

/// Sets the thesis's criteria of `s` (c_mean … e_frac, the CIs, early_exits) from its fields
/// keyed "c", "a" and "e"; those absent leave their members as they are.
void set_criteria(PairStats& s);

/// The environment name of pooled statistics (Table 5.4).
inline constexpr const char* kCombined = "combined";

/// Mean and sample variance (divide by n − 1) of `values`; the variance of one value is defined
/// as 0 (no spread observed). `values` must not be empty.
struct MeanVar {
  double mean = 0.0;
  double var = 0.0;
};
MeanVar mean_var(const std::vector<double>& values);

/// 95 % confidence interval mean ± t_{0.975, n−1} · s / √n; none for n < 2.
std::optional<Interval> mean_interval(const MeanVar& mv, int n);

/// Statistics of `rows`, one entry per (environment, strategy) pair in order of first
/// appearance of the environment, then of the strategy.
std::vector<PairStats> summarise(const Runs& runs);

/// Statistics per strategy over all environments pooled, with environment kCombined; strategies
/// in order of first appearance.
std::vector<PairStats> summarise_combined(const Runs& runs);

/// The times of a survival column (Summary::survival) of `rows`: reached at the value, or
/// censored at the column's `censored_at` value when it is missing (a row missing both is left
/// out).
std::vector<SurvivalTime> survival_times(const Runs& runs, std::size_t column,
                                         const std::vector<RunRow>& rows);

/// The rows of one (environment, strategy) pair.
std::vector<RunRow> select(const std::vector<RunRow>& rows, const std::string& environment,
                           const std::string& strategy);
/// The rows of one strategy in every environment.
std::vector<RunRow> select_strategy(const std::vector<RunRow>& rows, const std::string& strategy);
/// The rows `s` was computed from: its pair, or its strategy everywhere when pooled.
std::vector<RunRow> rows_of(const std::vector<RunRow>& rows, const PairStats& s);

}  // namespace scout::stats
