#include "core/grid/half_erfc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>

namespace scout {
namespace {

/// ½·erfc in long double (64-bit mantissa on x86-64), the oracle.
long double exact(double x) {
  return 0.5L * std::erfc(static_cast<long double>(x));
}

TEST(GridHalfErfc, WithinTwoAndAHalfE16OfLongDoubleEverywhere) {
  double worst = 0.0;
  for (long k = -800000; k <= 800000; ++k) {
    const double x = static_cast<double>(k) * 1e-5 + 1e-9;  // off the interval joins
    worst = std::max(worst, static_cast<double>(std::fabs(half_erfc(x) - exact(x))));
  }
  EXPECT_LT(worst, 2.5e-16);
  // At and next to every interval join, where one polynomial hands over to the next.
  for (int k = 0; k <= 26; ++k) {
    const double x = k * 0.25;
    for (const double d : {std::nextafter(x, -1.0), x, std::nextafter(x, 10.0)}) {
      EXPECT_NEAR(half_erfc(d), static_cast<double>(exact(d)), 2.5e-16) << d;
      EXPECT_NEAR(half_erfc(-d), static_cast<double>(1.0L - exact(d)), 2.5e-16) << -d;
    }
  }
}

TEST(GridHalfErfc, KnownValuesSymmetryAndTails) {
  EXPECT_EQ(half_erfc(0.0), 0.5);
  EXPECT_EQ(half_erfc(-0.0), 0.5);
  EXPECT_NEAR(half_erfc(1.0 / std::sqrt(2.0)), 0.15865525393145707, 2.5e-16);  // 1 − Φ(1)
  EXPECT_NEAR(half_erfc(3.0 / std::sqrt(2.0)), 0.0013498980316300957, 2.5e-16);
  for (const double x : {0.1, 0.7, 1.3, 2.9, 4.4, 6.2}) {
    EXPECT_EQ(half_erfc(-x), 1.0 - half_erfc(x)) << x;
    EXPECT_NEAR(half_erfc(x), 0.5 * std::erfc(x), 3e-16) << x;
  }
  EXPECT_EQ(half_erfc(6.5), 0.0);
  EXPECT_EQ(half_erfc(40.0), 0.0);
  EXPECT_EQ(half_erfc(INFINITY), 0.0);
  EXPECT_EQ(half_erfc(-6.5), 1.0);
  EXPECT_EQ(half_erfc(-INFINITY), 1.0);
}

TEST(GridHalfErfc, MonotoneAcrossEveryJoin) {
  // Non-increasing at the joins (within one ulp of the value there) so cell masses, differences
  // of two values, are never meaningfully negative.
  for (int k = 1; k < 26; ++k) {
    const double x = k * 0.25;
    EXPECT_LE(half_erfc(x), half_erfc(std::nextafter(x, 0.0)) + 1.2e-16) << x;
  }
}

}  // namespace
}  // namespace scout
