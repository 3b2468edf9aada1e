#include "stats/survival.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/check.h"

namespace scout::stats {
namespace {

// The remission times (weeks) of the 6-MP leukaemia trial of Freireich et al. (Blood 21, 1963),
// as tabulated by Gehan (Biometrika 52, 1965) and worked through in Kleinbaum & Klein, Survival
// Analysis (chapters 2 and 3): 21 patients on 6-MP, 12 of them censored (marked +), and 21 on
// placebo, none censored.
std::vector<SurvivalTime> treated() {
  std::vector<SurvivalTime> t;
  for (double w : {6, 6, 6, 7, 10, 13, 16, 22, 23}) t.push_back({w, true});
  for (double w : {6, 9, 10, 11, 17, 19, 20, 25, 32, 32, 34, 35}) t.push_back({w, false});
  return t;
}

std::vector<SurvivalTime> placebo() {
  std::vector<SurvivalTime> t;
  for (double w : {1, 1, 2, 2, 3, 4, 4, 5, 5, 8, 8, 8, 8, 11, 11, 12, 12, 15, 17, 22, 23}) {
    t.push_back({w, true});
  }
  return t;
}

TEST(KaplanMeier, SixMpGroupMatchesTheTextbook) {
  // The textbook's Kaplan–Meier table for the 6-MP group (Kleinbaum & Klein; the same numbers
  // as R's survfit on the gehan data): time, at risk, events, S(t), Greenwood standard error
  // and the log-transformed 95 % band.
  struct Row {
    double time;
    std::size_t at_risk, events;
    double survival, std_error, lower, upper;
  };
  const std::vector<Row> expected{
      {6, 21, 3, 0.857, 0.0764, 0.720, 1.000},  {7, 17, 1, 0.807, 0.0869, 0.653, 0.996},
      {10, 15, 1, 0.753, 0.0963, 0.586, 0.968}, {13, 12, 1, 0.690, 0.1068, 0.510, 0.935},
      {16, 11, 1, 0.627, 0.1141, 0.439, 0.896}, {22, 7, 1, 0.538, 0.1282, 0.337, 0.858},
      {23, 6, 1, 0.448, 0.1346, 0.249, 0.807}};
  const KaplanMeier km = kaplan_meier(treated(), 0.95, SurvivalBand::log);
  ASSERT_EQ(km.steps.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const SurvivalStep& s = km.steps[k];
    const Row& e = expected[k];
    EXPECT_EQ(s.time, e.time);
    EXPECT_EQ(s.at_risk, e.at_risk);
    EXPECT_EQ(s.events, e.events);
    EXPECT_NEAR(s.survival, e.survival, 5e-4) << e.time;
    EXPECT_NEAR(s.std_error, e.std_error, 5e-5) << e.time;
    EXPECT_NEAR(s.lower, e.lower, 5e-4) << e.time;
    EXPECT_NEAR(s.upper, e.upper, 5e-4) << e.time;
  }
  EXPECT_EQ(km.runs, 21u);
  EXPECT_EQ(km.events, 9u);
  EXPECT_EQ(km.last_time, 35.0);
  EXPECT_NEAR(km.fraction_reached, 1 - 0.448, 5e-4);
  // Median 23 weeks, 95 % interval [16, ∞) (R prints "23 16 NA").
  EXPECT_EQ(km.median, 23.0);
  EXPECT_EQ(km.median_lower, 16.0);
  EXPECT_FALSE(km.median_upper.has_value());
}

TEST(KaplanMeier, PlaceboGroupAndTheLogLogBand) {
  // Without censoring S is the empirical survival; the median is 8 weeks, its log-band interval
  // [4, 12] (R: "8 4 12").
  const KaplanMeier log_band = kaplan_meier(placebo(), 0.95, SurvivalBand::log);
  EXPECT_EQ(log_band.median, 8.0);
  EXPECT_EQ(log_band.median_lower, 4.0);
  EXPECT_EQ(log_band.median_upper, 12.0);
  EXPECT_DOUBLE_EQ(log_band.fraction_reached, 1.0);
  EXPECT_DOUBLE_EQ(log_band.steps[3].survival, 14.0 / 21.0);  // after week 4
  // The log–log band (R's conf.type = "log-log"): at week 6 of the 6-MP group 0.620–0.952, at
  // week 23 0.188–0.680; the median's interval becomes [13, ∞) there and [4, 11] for placebo.
  const KaplanMeier km = kaplan_meier(treated());
  EXPECT_NEAR(km.steps.front().lower, 0.6197, 5e-4);
  EXPECT_NEAR(km.steps.front().upper, 0.9516, 5e-4);
  EXPECT_NEAR(km.steps.back().lower, 0.1881, 5e-4);
  EXPECT_NEAR(km.steps.back().upper, 0.6801, 5e-4);
  EXPECT_EQ(km.median_lower, 13.0);
  EXPECT_FALSE(km.median_upper.has_value());
  const KaplanMeier p = kaplan_meier(placebo());
  EXPECT_EQ(p.median_lower, 4.0);
  EXPECT_EQ(p.median_upper, 11.0);
}

TEST(KaplanMeier, AllCensoredAndUnsortedInput) {
  // Nothing reached: S stays 1, no median, nothing reached.
  const std::vector<SurvivalTime> none{{120, false}, {80, false}, {120, false}};
  const KaplanMeier km = kaplan_meier(none);
  EXPECT_TRUE(km.steps.empty());
  EXPECT_FALSE(km.median.has_value());
  EXPECT_EQ(km.fraction_reached, 0.0);
  EXPECT_EQ(km.last_time, 120.0);
  // Hand-computed: times 5, 3+, 2, 9, 7+ → S(2) = 4/5, S(5) = 4/5 · 2/3, S(9) = 0.
  const std::vector<SurvivalTime> mixed{{5, true}, {3, false}, {2, true}, {9, true}, {7, false}};
  const KaplanMeier m = kaplan_meier(mixed);
  ASSERT_EQ(m.steps.size(), 3u);
  EXPECT_DOUBLE_EQ(m.steps[0].survival, 0.8);
  EXPECT_DOUBLE_EQ(m.steps[1].survival, 0.8 * 2.0 / 3.0);
  EXPECT_EQ(m.steps[1].at_risk, 3u);
  EXPECT_EQ(m.steps[2].survival, 0.0);
  EXPECT_EQ(m.median, 9.0);
  EXPECT_EQ(m.fraction_reached, 1.0);
  EXPECT_THROW(kaplan_meier({}), InvariantError);
}

TEST(LogRank, LeukaemiaTrialMatchesTheTextbook) {
  // Kleinbaum & Klein (chapter 2): O₁ = 9, E₁ = 19.25 for 6-MP, O₂ = 21, E₂ = 10.75 for placebo,
  // log-rank χ² = 16.79 on 1 df, p ≈ 0.0000 (4.2e-5).
  const LogRank r = log_rank(treated(), placebo());
  EXPECT_EQ(r.observed_a, 9.0);
  EXPECT_NEAR(r.expected_a, 19.25, 5e-3);
  EXPECT_EQ(r.observed_b, 21.0);
  EXPECT_NEAR(r.expected_b, 10.75, 5e-3);
  EXPECT_NEAR(r.chi_square, 16.79, 5e-3);
  EXPECT_NEAR(r.p_value, 4.17e-5, 5e-7);
  const LogRank swapped = log_rank(placebo(), treated());
  EXPECT_DOUBLE_EQ(swapped.chi_square, r.chi_square);
}

TEST(LogRank, IdenticalGroupsAndNoEvents) {
  const LogRank same = log_rank(placebo(), placebo());
  EXPECT_NEAR(same.chi_square, 0.0, 1e-12);
  EXPECT_NEAR(same.p_value, 1.0, 1e-6);
  const std::vector<SurvivalTime> none{{120, false}, {120, false}};
  const LogRank empty = log_rank(none, none);
  EXPECT_EQ(empty.variance, 0.0);
  EXPECT_EQ(empty.chi_square, 0.0);
  EXPECT_EQ(empty.p_value, 1.0);
}

}  // namespace
}  // namespace scout::stats
