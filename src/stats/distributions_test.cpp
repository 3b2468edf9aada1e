#include "stats/distributions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace scout::stats {
namespace {

TEST(StatsIncompleteBeta, ClosedForms) {
  for (const double x : {0.0, 1e-6, 0.05, 0.3, 0.5, 0.77, 0.999, 1.0}) {
    EXPECT_NEAR(incomplete_beta(1, 1, x), x, 1e-15) << x;
    EXPECT_NEAR(incomplete_beta(3.5, 1, x), std::pow(x, 3.5), 1e-14) << x;
    EXPECT_NEAR(incomplete_beta(1, 4, x), 1 - std::pow(1 - x, 4), 1e-14) << x;
    EXPECT_NEAR(incomplete_beta(2, 2, x), 3 * x * x - 2 * x * x * x, 1e-14) << x;
    // I_x(1/2, 1/2) = (2/π) asin √x, the arcsine distribution.
    EXPECT_NEAR(incomplete_beta(0.5, 0.5, x), 2 / std::numbers::pi * std::asin(std::sqrt(x)), 1e-14)
        << x;
    EXPECT_NEAR(incomplete_beta(7.25, 30, x), 1 - incomplete_beta(30, 7.25, 1 - x), 1e-14) << x;
  }
}

TEST(StatsStudentT, CdfMatchesClosedFormsForOneTwoThreeAndFourDegrees) {
  for (const double t : {-40.0, -6.0, -2.5, -1.0, -0.1, 0.0, 0.3, 1.7, 3.0, 12.0, 300.0}) {
    EXPECT_NEAR(student_t_cdf(t, 1), 0.5 + std::atan(t) / std::numbers::pi, 1e-14) << t;
    EXPECT_NEAR(student_t_cdf(t, 2), 0.5 + t / (2 * std::sqrt(2 + t * t)), 1e-14) << t;
    const double s3 = std::sqrt(3.0);
    EXPECT_NEAR(student_t_cdf(t, 3),
                0.5 + (t / (s3 * (1 + t * t / 3)) + std::atan(t / s3)) / std::numbers::pi, 1e-14)
        << t;
    const double u = 1 + t * t / 4;
    EXPECT_NEAR(student_t_cdf(t, 4), 0.5 + 0.375 * t / std::sqrt(u) * (1 - t * t / (12 * u)), 1e-14)
        << t;
  }
  // Even df, any size: P(T ≤ t) = ½ + (u/2) Σ_{j<ν/2} C(2j, j)/4^j (1 − u²)^j, u = t/√(ν + t²).
  for (const int df : {6, 50, 200, 1000, 20000}) {
    for (const double t : {-3.0, -1.0, 0.4, 1.96, 2.6, 5.0}) {
      const double u = t / std::sqrt(df + t * t);
      double term = 1.0;  // C(2j, j)/4^j (1 − u²)^j
      double sum = 0.0;
      for (int j = 0; j < df / 2; ++j) {
        sum += term;
        term *= (2.0 * j + 1.0) / (2.0 * j + 2.0) * (1 - u * u);
      }
      EXPECT_NEAR(student_t_cdf(t, df), 0.5 + 0.5 * u * sum, 2e-13) << df << " " << t;
    }
  }
  // Many degrees of freedom: the normal distribution (the difference is about 1e-10 here).
  EXPECT_NEAR(student_t_cdf(1.959963984540054, 1e9), 0.975, 3e-9);
  EXPECT_NEAR(normal_cdf(1.959963984540054), 0.975, 1e-15);
  EXPECT_NEAR(normal_cdf(-1.0), 0.15865525393145707, 1e-16);
}

TEST(StatsStudentT, QuantilesMatchClosedForms) {
  for (const double p : {0.001, 0.025, 0.2, 0.5, 0.6, 0.95, 0.975, 0.995, 0.9999}) {
    EXPECT_NEAR(student_t_quantile(p, 1), std::tan(std::numbers::pi * (p - 0.5)),
                1e-12 * std::max(1.0, std::fabs(std::tan(std::numbers::pi * (p - 0.5)))))
        << p;
    EXPECT_NEAR(student_t_quantile(p, 2), (2 * p - 1) / std::sqrt(2 * p * (1 - p)), 1e-12) << p;
  }
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706204736174707, 1e-11);
}

/// Two-sided critical values of the familiar printed t table (three decimals).
TEST(StatsStudentT, QuantilesMatchPublishedTable) {
  struct Row {
    double df, t95, t975, t995;
  };
  const Row table[] = {
      {1, 6.314, 12.706, 63.657}, {2, 2.920, 4.303, 9.925},  {3, 2.353, 3.182, 5.841},
      {4, 2.132, 2.776, 4.604},   {5, 2.015, 2.571, 4.032},  {6, 1.943, 2.447, 3.707},
      {8, 1.860, 2.306, 3.355},   {10, 1.812, 2.228, 3.169}, {15, 1.753, 2.131, 2.947},
      {20, 1.725, 2.086, 2.845},  {30, 1.697, 2.042, 2.750}, {60, 1.671, 2.000, 2.660},
      {120, 1.658, 1.980, 2.617},
  };
  for (const Row& r : table) {
    EXPECT_NEAR(student_t_quantile(0.95, r.df), r.t95, 5e-4) << r.df;
    EXPECT_NEAR(student_t_quantile(0.975, r.df), r.t975, 5e-4) << r.df;
    EXPECT_NEAR(student_t_quantile(0.995, r.df), r.t995, 5e-4) << r.df;
    EXPECT_NEAR(student_t_quantile(0.025, r.df), -r.t975, 5e-4) << r.df;
    // And back: the table's t gives its two-sided p-value (to the table's rounding).
    EXPECT_NEAR(2 * student_t_cdf(-r.t975, r.df), 0.05, 2e-4 * r.t975) << r.df;
  }
  EXPECT_NEAR(student_t_quantile(0.975, 1e8), 1.959963984540054, 1e-6);
}

TEST(StatsStudentT, QuantileInvertsCdf) {
  for (const double df : {0.5, 1.0, 2.7, 9.0, 33.3, 1000.0}) {
    for (const double p : {1e-10, 1e-4, 0.01, 0.3, 0.5, 0.77, 0.99, 1 - 1e-6}) {
      const double t = student_t_quantile(p, df);
      const double back = student_t_cdf(t, df);
      EXPECT_NEAR(back, p, 1e-12 * std::max(1.0, p / (1 - p)) + 1e-13 * p) << df << " " << p;
    }
  }
}

TEST(StatsF, UpperTailMatchesTSquared) {
  // F(1, d) is T² with d degrees of freedom.
  for (const double d : {1.0, 4.0, 17.0, 200.0}) {
    for (const double t : {0.2, 1.0, 2.5, 7.0}) {
      EXPECT_NEAR(f_upper_tail(t * t, 1, d), 2 * student_t_cdf(-t, d), 1e-13) << d << " " << t;
    }
  }
  // F(2, d2) has the closed-form tail (1 + 2f/d2)^(−d2/2).
  EXPECT_NEAR(f_upper_tail(3.0, 2, 10), std::pow(1 + 0.6, -5.0), 1e-14);
  EXPECT_EQ(f_upper_tail(0.0, 3, 3), 1.0);
}

}  // namespace
}  // namespace scout::stats
