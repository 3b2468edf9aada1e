// The report's curves: the coverage band's mean and Student-t interval per time, and the
// Kaplan–Meier step function, against hand computation.
#include "report/curves.h"

#include <gtest/gtest.h>

namespace scout::report {
namespace {

TEST(Curves, CoverageBandMeanAndIntervalOverTests) {
  // Pair (e, x): three tests sampled at 0, 1, 2 s, the second exiting early after 1 s (its 0.4
  // holds at 2 s). Samples of other pairs are ignored.
  const std::vector<CoveragePoint> points = {
      {"e", "x", 0, 0.0, 0.0, ""}, {"e", "x", 0, 1.0, 0.2, ""}, {"e", "x", 0, 2.0, 0.4, ""},
      {"e", "x", 1, 0.0, 0.0, ""}, {"e", "x", 1, 1.0, 0.4, ""}, {"e", "x", 2, 0.0, 0.0, ""},
      {"e", "x", 2, 1.0, 0.3, ""}, {"e", "x", 2, 2.0, 0.5, ""}, {"e", "y", 0, 0.0, 0.9, ""},
      {"f", "x", 0, 3.0, 0.9, ""}};
  const BandCurve c = coverage_band(points, "e", "x");
  EXPECT_EQ(c.label, "x");
  ASSERT_EQ(c.x, (std::vector<double>{0.0, 1.0, 2.0}));
  // t = 0: all 0, no spread.
  EXPECT_EQ(c.y[0], 0.0);
  EXPECT_EQ(c.low[0], 0.0);
  EXPECT_EQ(c.high[0], 0.0);
  // t = 1: 0.2, 0.4, 0.3: mean 0.3, s² = (0.01 + 0.01 + 0) / 2 = 0.01, half width
  // t_{0.975, 2} · √(0.01 / 3) = 4.302653 · 0.0577350 = 0.248414.
  EXPECT_NEAR(c.y[1], 0.3, 1e-15);
  EXPECT_NEAR(c.low[1], 0.3 - 0.248414, 1e-6);
  EXPECT_NEAR(c.high[1], 0.3 + 0.248414, 1e-6);
  // t = 2: 0.4, 0.4 (held), 0.5: mean 0.43333, s² = (2 · (1/30)² + (2/30)²) / 2 = 1/300, half
  // width 4.302653 · √(1/900) = 0.143422.
  EXPECT_NEAR(c.y[2], 1.3 / 3.0, 1e-15);
  EXPECT_NEAR(c.high[2] - c.y[2], 0.143422, 1e-6);
  EXPECT_NEAR(c.y[2] - c.low[2], 0.143422, 1e-6);
  // One test: the band is the curve.
  const BandCurve one = coverage_band(points, "e", "y");
  ASSERT_EQ(one.x.size(), 1u);
  EXPECT_EQ(one.low[0], 0.9);
  EXPECT_EQ(one.high[0], 0.9);
  EXPECT_TRUE(coverage_band(points, "g", "x").x.empty());
}

TEST(Curves, SurvivalStepsDropAtEachEventTime) {
  stats::KaplanMeier km;
  km.last_time = 120.0;
  km.steps = {{10.0, 5, 1, 0.8, 0.0, 0.2, 0.95}, {30.0, 2, 1, 0.4, 0.0, 0.05, 0.8}};
  const BandCurve c = survival_steps("x", km);
  EXPECT_EQ(c.x, (std::vector<double>{0.0, 10.0, 10.0, 30.0, 30.0, 120.0}));
  EXPECT_EQ(c.y, (std::vector<double>{1.0, 1.0, 0.8, 0.8, 0.4, 0.4}));
  EXPECT_EQ(c.low, (std::vector<double>{1.0, 1.0, 0.2, 0.2, 0.05, 0.05}));
  EXPECT_EQ(c.high, (std::vector<double>{1.0, 1.0, 0.95, 0.95, 0.8, 0.8}));
  // No event: flat at 1 to the last time.
  stats::KaplanMeier flat;
  flat.last_time = 60.0;
  EXPECT_EQ(survival_steps("y", flat).y, (std::vector<double>{1.0, 1.0}));
}

}  // namespace
}  // namespace scout::report
