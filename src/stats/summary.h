#pragma once

#include <optional>
#include <string>
#include <vector>

namespace scout::stats {

/// One test's outcome as the statistics need it (a row of the results database, SPEC 5.3).
struct RunRow {
  std::string environment;
  std::string strategy;
  int test = 0;
  double completeness = 0.0;
  double accuracy = 0.0;
  bool early_exit = false;
  double exit_time = 0.0;  ///< s; meaningful only when early_exit
};

/// A closed interval [low, high].
struct Interval {
  double low = 0.0;
  double high = 0.0;
};

/// The statistics of one (environment, strategy) pair (SPEC 6, thesis Tables 5.1–5.4).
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
};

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
std::vector<PairStats> summarise(const std::vector<RunRow>& rows);

/// Statistics per strategy over all environments pooled, with environment kCombined; strategies
/// in order of first appearance.
std::vector<PairStats> summarise_combined(const std::vector<RunRow>& rows);

/// The rows of one (environment, strategy) pair.
std::vector<RunRow> select(const std::vector<RunRow>& rows, const std::string& environment,
                           const std::string& strategy);
/// The rows of one strategy in every environment.
std::vector<RunRow> select_strategy(const std::vector<RunRow>& rows, const std::string& strategy);
/// The rows `s` was computed from: its pair, or its strategy everywhere when pooled.
std::vector<RunRow> rows_of(const std::vector<RunRow>& rows, const PairStats& s);

}  // namespace scout::stats
