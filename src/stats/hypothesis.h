#pragma once

#include <span>

namespace scout::stats {

/// Result of a two-sample test: its statistic, degrees of freedom where it has them, and the
/// two-sided p-value.
struct TestResult {
  double statistic = 0.0;
  double df = 0.0;
  double p = 1.0;
};

/// Welch's unequal-variance t-test of equal means: t = (x̄ − ȳ) / √(s_x²/n_x + s_y²/n_y) with the
/// Welch–Satterthwaite degrees of freedom
/// ν = (s_x²/n_x + s_y²/n_y)² / ((s_x²/n_x)²/(n_x−1) + (s_y²/n_y)²/(n_y−1)).
/// Needs n ≥ 2 in both. Two identical constant samples give p = 1; distinct constant samples p = 0.
TestResult welch_t_test(double mean_x, double var_x, int n_x, double mean_y, double var_y, int n_y);
/// The same from samples.
TestResult welch_t_test(std::span<const double> x, std::span<const double> y);

/// Brown–Forsythe test of equal variances (Levene's test about the medians): a one-way ANOVA F
/// on z = |x − median(x)|, with (1, n_x + n_y − 2) degrees of freedom. Needs n ≥ 2 in both.
TestResult brown_forsythe_test(std::span<const double> x, std::span<const double> y);

/// Fisher's exact test of equal proportions k_x/n_x and k_y/n_y: the two-sided p-value sums the
/// hypergeometric probabilities of all tables with the same margins that are no more likely than
/// the observed one (with a relative tolerance of 1e-7 for ties). The statistic is the observed
/// table's probability.
TestResult fisher_exact_test(int k_x, int n_x, int k_y, int n_y);

/// Mann–Whitney U test (two-sided, normal approximation with tie correction and no continuity
/// correction): statistic U of x, p from z = (U − n_x n_y / 2) / σ_U with
/// σ_U² = n_x n_y / 12 · ((N + 1) − Σ(t³ − t) / (N (N − 1))).
TestResult mann_whitney_test(std::span<const double> x, std::span<const double> y);

}  // namespace scout::stats
