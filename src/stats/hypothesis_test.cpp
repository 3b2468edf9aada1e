#include "stats/hypothesis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stats/distributions.h"

namespace scout::stats {
namespace {

TEST(StatsWelch, HandWorkedExample) {
  // x = {1, 2, 3}, y = {4, 5, 6}: means 2 and 5, variances 1, so t = −3/√(2/3) and
  // ν = (2/3)² / (2 · (1/3)² / 2) = 4 exactly.
  const std::vector<double> x = {1, 2, 3};
  const std::vector<double> y = {4, 5, 6};
  const TestResult r = welch_t_test(x, y);
  EXPECT_NEAR(r.statistic, -3 / std::sqrt(2.0 / 3), 1e-14);
  EXPECT_NEAR(r.df, 4.0, 1e-14);
  // p from the closed-form cdf of t with 4 degrees of freedom.
  const double t = 3 / std::sqrt(2.0 / 3);
  const double u = 1 + t * t / 4;
  const double upper = 0.5 - 0.375 * t / std::sqrt(u) * (1 - t * t / (12 * u));
  EXPECT_NEAR(r.p, 2 * upper, 1e-13);
  EXPECT_NEAR(r.p, 0.02131, 1e-5);
}

TEST(StatsWelch, SatterthwaiteWithUnequalVariancesAndSizes) {
  const std::vector<double> x = {0.31, 0.28, 0.35, 0.30, 0.29, 0.33, 0.36, 0.27};
  const std::vector<double> y = {0.20, 0.45, 0.12, 0.38, 0.25};
  // Independent arithmetic: Σx, Σx² in long double.
  const auto moments = [](const std::vector<double>& v) {
    long double s = 0, s2 = 0;
    for (const double a : v) {
      s += a;
      s2 += static_cast<long double>(a) * a;
    }
    const long double n = v.size();
    return std::pair<double, double>(static_cast<double>(s / n),
                                     static_cast<double>((s2 - s * s / n) / (n - 1)));
  };
  const auto [mx, vx] = moments(x);
  const auto [my, vy] = moments(y);
  const double a = vx / 8, b = vy / 5;
  const double df = (a + b) * (a + b) / (a * a / 7 + b * b / 4);
  const double t = (mx - my) / std::sqrt(a + b);
  const TestResult r = welch_t_test(x, y);
  EXPECT_NEAR(r.statistic, t, 1e-12);
  EXPECT_NEAR(r.df, df, 1e-10);
  EXPECT_NEAR(r.p, 2 * (1 - student_t_cdf(std::fabs(t), df)), 1e-12);
  EXPECT_LT(df, 5.0);  // dominated by the noisy small sample: far below n_x + n_y − 2 = 11
}

TEST(StatsWelch, ConstantSamples) {
  EXPECT_EQ(welch_t_test(0.5, 0, 3, 0.5, 0, 4).p, 1.0);
  EXPECT_EQ(welch_t_test(0.5, 0, 3, 0.25, 0, 4).p, 0.0);
}

TEST(StatsBrownForsythe, EqualsPooledTOnAbsoluteDeviationsFromMedians) {
  const std::vector<double> x = {1.0, 2.0, 2.0, 3.0, 9.0};
  const std::vector<double> y = {4.0, 4.5, 5.0, 5.5, 6.0, 4.0};
  // Independent route for two groups: F = t² of the pooled-variance t-test on the deviations
  // z = |x − median|, medians 2 and 4.75.
  const std::vector<double> zx = {1, 0, 0, 1, 7};
  const std::vector<double> zy = {0.75, 0.25, 0.25, 0.75, 1.25, 0.75};
  const double mx = 9.0 / 5, my = 4.0 / 6;
  double ss = 0;
  for (const double z : zx) ss += (z - mx) * (z - mx);
  for (const double z : zy) ss += (z - my) * (z - my);
  const double pooled = ss / 9;
  const double t = (mx - my) / std::sqrt(pooled * (1.0 / 5 + 1.0 / 6));
  const TestResult r = brown_forsythe_test(x, y);
  EXPECT_NEAR(r.statistic, t * t, 1e-12);
  EXPECT_EQ(r.df, 9.0);
  EXPECT_NEAR(r.p, 2 * student_t_cdf(-std::fabs(t), 9), 1e-13);
}

TEST(StatsFisher, LadyTastingTea) {
  // Fisher's 3/4 versus 1/4: the hypergeometric probabilities are 1, 16, 36, 16, 1 over 70.
  const TestResult r = fisher_exact_test(3, 4, 1, 4);
  EXPECT_NEAR(r.statistic, 16.0 / 70, 1e-14);
  EXPECT_NEAR(r.p, 34.0 / 70, 1e-14);
  EXPECT_NEAR(fisher_exact_test(4, 4, 0, 4).p, 2.0 / 70, 1e-14);
  EXPECT_NEAR(fisher_exact_test(2, 4, 2, 4).p, 1.0, 1e-14);
  EXPECT_NEAR(fisher_exact_test(0, 10, 10, 10).p, 2.0 / 184756, 1e-18);
  // Unequal rows, the p-value of the equal-proportion tables is 1.
  EXPECT_NEAR(fisher_exact_test(3, 30, 30, 300).p, 1.0, 1e-12);
  EXPECT_NEAR(fisher_exact_test(0, 5, 0, 7).p, 1.0, 1e-14);
}

TEST(StatsMannWhitney, BruteForceCountsWithTies) {
  const std::vector<double> x = {0.1, 0.4, 0.4, 0.7, 0.9, 0.2, 0.4};
  const std::vector<double> y = {0.3, 0.4, 0.5, 0.5, 0.8, 0.05};
  double u = 0;  // pairs with x > y, ties counting a half
  for (const double a : x) {
    for (const double b : y) u += a > b ? 1.0 : (a == b ? 0.5 : 0.0);
  }
  // Tie groups in the pooled sample: 0.4 ×4, 0.5 ×2.
  const double n = 13, nx = 7, ny = 6;
  const double ties = (64 - 4) + (8 - 2);
  const double sigma = std::sqrt(nx * ny / 12 * ((n + 1) - ties / (n * (n - 1))));
  const double z = (u - nx * ny / 2) / sigma;
  const TestResult r = mann_whitney_test(x, y);
  EXPECT_NEAR(r.statistic, u, 1e-12);
  EXPECT_NEAR(r.p, 2 * normal_cdf(-std::fabs(z)), 1e-14);
}

}  // namespace
}  // namespace scout::stats
