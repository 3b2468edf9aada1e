#include "stats/ranking.h"

#include <gtest/gtest.h>

#include "core/check.h"
#include "stats/outcomes_for_tests.h"
#include "stats/significance.h"

namespace scout::stats {
namespace {

using testing::Outcome;
using testing::runs_of;

using Values = std::vector<std::optional<double>>;

TEST(StatsRanking, TiesShareTheBestRankAndTheNextSkips) {
  EXPECT_EQ(competition_ranks(Values{0.5, 0.5, 0.3, 0.2}, true), (std::vector<int>{1, 1, 3, 4}));
  EXPECT_EQ(competition_ranks(Values{0.3, 0.2, 0.2, 0.1}, false), (std::vector<int>{4, 2, 2, 1}));
  EXPECT_EQ(competition_ranks(Values{0.2, 0.9, 0.9, 0.9}, true), (std::vector<int>{4, 1, 1, 1}));
  EXPECT_EQ(competition_ranks(Values{7, 7, 7, 7}, false), (std::vector<int>{1, 1, 1, 1}));
  EXPECT_EQ(competition_ranks(Values{1, 2, 2, 3, 3, 3}, false),
            (std::vector<int>{1, 2, 2, 4, 4, 4}));
}

TEST(StatsRanking, MissingExitTimeRanksBest) {
  EXPECT_EQ(competition_ranks(Values{20.0, std::nullopt, 50.0, 10.0}, true),
            (std::vector<int>{3, 1, 2, 4}));
  EXPECT_EQ(competition_ranks(Values{std::nullopt, 10.0, std::nullopt, 20.0}, true),
            (std::vector<int>{1, 4, 1, 3}));
}

PairStats pair(std::string env, std::string strategy, double c, double cv, double a, double av,
               std::optional<double> e, double ef) {
  PairStats s;
  s.environment = std::move(env);
  s.strategy = std::move(strategy);
  s.n = 100;
  s.c_mean = c;
  s.c_var = cv;
  s.a_mean = a;
  s.a_var = av;
  s.e_mean = e;
  s.e_frac = ef;
  return s;
}

TEST(StatsRanking, SumsOverEnvironmentsAndScores) {
  const std::vector<PairStats> stats = {
      pair("one", "x", 0.3, 0.01, 0.8, 0.002, 40.0, 0.1),
      pair("one", "y", 0.3, 0.02, 0.7, 0.001, std::nullopt, 0.0),
      pair("one", "z", 0.2, 0.01, 0.9, 0.003, 50.0, 0.1),
      pair("two", "x", 0.1, 0.05, 0.6, 0.004, 10.0, 0.5),
      pair("two", "y", 0.2, 0.04, 0.6, 0.004, 20.0, 0.4),
      pair("two", "z", 0.3, 0.03, 0.7, 0.005, 30.0, 0.3),
  };
  const RankTable t = rank(stats);
  ASSERT_EQ(t.environments, (std::vector<std::string>{"one", "two"}));
  ASSERT_EQ(t.strategies, (std::vector<std::string>{"x", "y", "z"}));
  using R = std::array<int, kCriterionCount>;
  EXPECT_EQ(t.ranks[0][0], (R{1, 1, 2, 2, 3, 2}));
  EXPECT_EQ(t.ranks[0][1], (R{1, 3, 3, 1, 1, 1}));
  EXPECT_EQ(t.ranks[0][2], (R{3, 1, 1, 3, 2, 2}));
  EXPECT_EQ(t.ranks[1][0], (R{3, 3, 2, 1, 3, 3}));
  EXPECT_EQ(t.sums[0], (R{4, 4, 4, 3, 6, 5}));
  EXPECT_EQ(t.sums[1], (R{3, 5, 5, 2, 3, 3}));
  EXPECT_EQ(t.sums[2], (R{4, 2, 2, 6, 3, 3}));
  const std::vector<double> s = scores(t, find_application("cleaning")->weights);
  // 0.1 · (4 + 4 + 4 + 3 + 6) + 0.5 · 5 and so on, rounded to the decimal they are.
  EXPECT_EQ(s, (std::vector<double>{4.6, 3.3, 3.2}));
  EXPECT_FALSE(find_application("no-such").has_value());
  EXPECT_EQ(builtin_applications().size(), 4u);
}

TEST(StatsRanking, IncompleteTableIsABug) {
  const std::vector<PairStats> stats = {pair("one", "x", 0.3, 0.01, 0.8, 0.002, 40.0, 0.1),
                                        pair("one", "y", 0.3, 0.01, 0.8, 0.002, 40.0, 0.1),
                                        pair("two", "x", 0.3, 0.01, 0.8, 0.002, 40.0, 0.1)};
  EXPECT_THROW(rank(stats), InvariantError);
}

TEST(StatsSignificance, TwoTestsPerPairAreNotTestableForVariances) {
  // With two values per sample the deviations from the median are equal, so Brown–Forsythe's
  // within-group spread is zero and it used to report p = 0 for any difference.
  const std::vector<Outcome> rows = {{"e", "a", 0, 0.40, 0.5, false, 0.0},
                                     {"e", "a", 1, 0.60, 0.5, false, 0.0},
                                     {"e", "b", 0, 0.59, 0.5, false, 0.0},
                                     {"e", "b", 1, 0.61, 0.5, false, 0.0}};
  const std::vector<Lead> l = leads(summarise(runs_of(rows)), runs_of(rows));
  ASSERT_EQ(l.size(), 6u);
  EXPECT_EQ(l[1].test, "Brown–Forsythe");
  EXPECT_EQ(l[1].best, "b");  // lower variance is better
  EXPECT_FALSE(l[1].p.has_value());
  EXPECT_FALSE(l[1].significant);
  EXPECT_EQ(l[1].untestable, "fewer than 3 values in a sample");
  // The means: Welch's t-test has what it needs (2 values each, not constant).
  EXPECT_TRUE(l[0].untestable.empty());
  EXPECT_TRUE(l[0].p.has_value());
}

TEST(StatsSignificance, ConstantSamplesAreNotTestable) {
  std::vector<Outcome> rows;
  for (int i = 0; i < 5; ++i) {
    rows.push_back({"e", "a", i, 0.7, 0.5, false, 0.0});
    rows.push_back({"e", "b", i, 0.3, 0.5, false, 0.0});
  }
  const std::vector<Lead> l = leads(summarise(runs_of(rows)), runs_of(rows));
  EXPECT_EQ(l[0].best, "a");
  EXPECT_EQ(l[0].untestable, "both samples constant");
  EXPECT_FALSE(l[0].p.has_value());
  EXPECT_FALSE(l[0].significant);
}

TEST(StatsSignificance, ClearLeadIsSignificantTieIsNot) {
  std::vector<Outcome> rows;
  for (int i = 0; i < 30; ++i) {
    const double d = (i % 5) * 0.01;
    rows.push_back({"e", "good", i, 0.50 + d, 0.8 + d, i < 3, 30.0 + i});
    rows.push_back({"e", "bad", i, 0.20 + 3 * d, 0.8 + d, i < 20, 60.0 + (i % 7)});
  }
  const std::vector<PairStats> stats = summarise(runs_of(rows));
  const std::vector<Lead> l = leads(stats, runs_of(rows));
  ASSERT_EQ(l.size(), 6u);
  EXPECT_EQ(l[0].best, "good");
  EXPECT_EQ(l[0].second, "bad");
  EXPECT_EQ(l[0].test, "Welch t");
  ASSERT_TRUE(l[0].p.has_value());
  EXPECT_LT(*l[0].p, 1e-10);
  EXPECT_TRUE(l[0].significant);
  ASSERT_TRUE(l[0].p_mann_whitney.has_value());
  EXPECT_LT(*l[0].p_mann_whitney, 1e-6);
  EXPECT_FALSE(l[1].p_mann_whitney.has_value());
  EXPECT_EQ(l[1].test, "Brown–Forsythe");
  EXPECT_EQ(l[1].best, "good");
  EXPECT_TRUE(l[1].significant);
  // Identical accuracy samples: both lead and variance tie at rank 1, nothing to test.
  EXPECT_TRUE(l[2].tied);
  EXPECT_FALSE(l[2].p.has_value());
  EXPECT_FALSE(l[2].significant);
  EXPECT_TRUE(l[3].tied);
  // e_mean: "bad" gets stuck later (higher is better); Welch on the exit times.
  EXPECT_EQ(l[4].best, "bad");
  EXPECT_EQ(l[4].test, "Welch t");
  EXPECT_TRUE(l[4].significant);
  // e_frac 3/30 versus 20/30: Fisher exact.
  EXPECT_EQ(l[5].best, "good");
  EXPECT_EQ(l[5].test, "Fisher exact");
  EXPECT_LT(*l[5].p, 1e-4);
}

}  // namespace
}  // namespace scout::stats
