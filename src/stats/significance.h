#pragma once

#include <optional>
#include <string>
#include <vector>

#include "stats/ranking.h"
#include "stats/summary.h"

namespace scout::stats {

/// Whether the best strategy's lead over the second on one criterion is statistically
/// significant: what the thesis's tables lacked.
struct Lead {
  Criterion criterion = Criterion::c_mean;
  std::string best;    ///< strategy ranked first (the first listed when several share rank 1)
  std::string second;  ///< the next strategy in rank order; empty with fewer than two strategies
  bool tied = false;   ///< best and second share rank 1: no lead to test
  std::string test;    ///< "Welch t", "Brown–Forsythe", "Fisher exact", "log-rank"
  std::optional<double> p;  ///< two-sided p-value; none when untested (tie, too few values)
  /// For the means (c_mean, a_mean, e_mean): the two-sided p of the Mann–Whitney U test on the
  /// same samples, a check that does not assume normality; none otherwise or when untested.
  std::optional<double> p_mann_whitney;
  bool significant = false;  ///< p < alpha
  /// Why the difference was not tested although there is a lead (e.g. "fewer than 3 values in a
  /// sample"); empty when it was tested, tied, or there is no runner-up.
  std::string untestable;
};

/// What each test needs to say anything (the report prints it): Welch's t-test ≥ 2 values in
/// each sample and not both samples constant; the Brown–Forsythe test ≥ 3 values in each (with 2
/// the deviations from the median are equal by construction, so its within-group spread is 0)
/// and some spread of those deviations; Fisher's exact test ≥ 1 test in each.
inline constexpr const char* kTestRequirements =
    "Welch t needs at least 2 values in each sample and not both samples constant; "
    "Brown–Forsythe at least 3 values in each and some spread of their deviations from the "
    "median; Fisher's exact test at least 1 test in each";

/// The significance level of the report.
inline constexpr double kAlpha = 0.05;

/// For one group (an environment, or kCombined) and each of its criteria (criteria_of): the
/// leader, the runner-up and the test of the difference between them on the raw rows. Means
/// (the ground truth's too) use Welch's t-test, variances the Brown–Forsythe test, e_mean
/// Welch's t-test on the exit times (both need ≥ 2 early exits), e_frac Fisher's exact test,
/// t90 the log-rank test of the censored times. `stats` are the group's pairs
/// (from summarise or summarise_combined) and `runs` all rows (rows_of() picks each pair's).
std::vector<Lead> leads(const std::vector<PairStats>& stats, const Runs& runs);

/// The log-rank test of the best strategy's time (e.g. t90) against one other strategy's.
struct SurvivalComparison {
  std::string best;
  std::string other;
  LogRank test;  ///< group a is `best`
};

/// For one group and the survival column keyed `key` ("t90", "t50"): the strategy first on it
/// (lowest Kaplan–Meier median; a median not reached after any reached, then the highest
/// fraction reached: the t90 criterion's order; the first listed among equals) against each
/// other strategy in listing order, by the log-rank test of their censored times. Empty when the
/// group has fewer than two strategies or no such column.
std::vector<SurvivalComparison> survival_comparisons(const std::vector<PairStats>& stats,
                                                     const Runs& runs,
                                                     const std::string& key = "t90");

}  // namespace scout::stats
