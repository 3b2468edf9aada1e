#include "core/truth/coverage_series.h"

#include <gtest/gtest.h>

#include "core/check.h"

namespace scout {
namespace {

constexpr double kDt = 1.0 / 60.0;

TEST(CoverageSeries, NeverReachedIsCensored) {
  CoverageSeries s;
  for (int n = 1; n <= 600; ++n) s.record(n * kDt, 49, 100);  // 10 s just short of half
  EXPECT_FALSE(s.t50().has_value());
  EXPECT_FALSE(s.t90().has_value());
  EXPECT_FALSE(s.t99().has_value());
  EXPECT_DOUBLE_EQ(s.final_coverage(), 0.49);
  // Samples at 0, 1, …, 10 s: 60 steps of 1/60 s reach each second despite rounding.
  ASSERT_EQ(s.samples().size(), 11u);
  for (std::size_t k = 0; k < 11; ++k) {
    EXPECT_EQ(s.samples()[k].time, static_cast<double>(k));
    EXPECT_DOUBLE_EQ(s.samples()[k].coverage, 0.49);
  }
}

TEST(CoverageSeries, ReachedAtTheFirstStep) {
  CoverageSeries s;
  s.record(kDt, 99, 100);
  EXPECT_EQ(s.t50(), kDt);
  EXPECT_EQ(s.t90(), kDt);
  EXPECT_EQ(s.t99(), kDt);
  ASSERT_EQ(s.samples().size(), 1u);
  EXPECT_EQ(s.samples()[0].time, 0.0);
}

TEST(CoverageSeries, ReachedAtTheLastStepAndExactLevels) {
  CoverageSeries s;
  const int steps = 7200;
  for (int n = 1; n <= steps; ++n) {
    // 9 of 10 cells (exactly 0.9) from step 3000, 99 of 100 only at the last step.
    const std::size_t observed = n == steps ? 990 : (n >= 3000 ? 900 : (n >= 1200 ? 500 : 499));
    s.record(n * kDt, observed, 1000);
  }
  EXPECT_EQ(s.t50(), 1200 * kDt);
  EXPECT_EQ(s.t90(), 3000 * kDt);
  EXPECT_EQ(s.t99(), steps * kDt);
  ASSERT_EQ(s.samples().size(), 121u);
  EXPECT_DOUBLE_EQ(s.samples()[19].coverage, 0.499);  // step 1140
  EXPECT_DOUBLE_EQ(s.samples()[20].coverage, 0.5);    // step 1200
  EXPECT_DOUBLE_EQ(s.samples()[120].coverage, 0.99);
  EXPECT_DOUBLE_EQ(s.final_coverage(), 0.99);
}

TEST(CoverageSeries, WithoutSamplesTheSamePassageTimesInConstantMemory) {
  CoverageSeries kept, passage_only(1.0, false);
  for (int n = 1; n <= 7200; ++n) {
    const std::size_t observed = n >= 5000 ? 95 : (n >= 700 ? 60 : 10);
    kept.record(n * kDt, observed, 100);
    passage_only.record(n * kDt, observed, 100);
  }
  EXPECT_EQ(kept.t50(), 700 * kDt);
  EXPECT_EQ(passage_only.t50(), kept.t50());
  EXPECT_EQ(passage_only.t90(), 5000 * kDt);
  EXPECT_FALSE(passage_only.t99().has_value());
  EXPECT_EQ(passage_only.final_coverage(), 0.95);
  EXPECT_EQ(kept.samples().size(), 121u);
  EXPECT_TRUE(passage_only.samples().empty());
}

TEST(CoverageSeries, NothingReachableNeverPasses) {
  CoverageSeries s(0.5);
  s.record(0.0, 0, 0);
  s.record(2.0, 0, 0);
  EXPECT_FALSE(s.t50().has_value());
  EXPECT_EQ(s.samples().size(), 5u);
  EXPECT_THROW(s.record(1.0, 0, 0), InvariantError);  // time went back
  EXPECT_THROW(CoverageSeries(0.0), InvariantError);
}

}  // namespace
}  // namespace scout
