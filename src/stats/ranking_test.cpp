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
  using R = std::vector<int>;
  // A table without the ground truth's statistics ranks on the thesis's six criteria only.
  EXPECT_EQ(t.criteria.size(), 6u);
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

/// A pair with the ground truth's statistics: coverage, ate and f1 means, a t90 median (none when
/// not reached) with its fraction reached.
PairStats truth_pair(std::string env, std::string strategy, double coverage,
                     std::optional<double> t90, double t90_frac, double ate, double f1) {
  PairStats s = pair(std::move(env), std::move(strategy), 0.3, 0.01, 0.5, 0.01, std::nullopt, 0.0);
  const auto mean = [](std::string key, double v) {
    FieldStats f;
    f.key = std::move(key);
    f.summary = Summary::mean_ci;
    f.mean = v;
    return f;
  };
  FieldStats t;
  t.key = "t90";
  t.summary = Summary::survival;
  t.median = t90;
  t.frac = t90_frac;
  s.fields = {mean("coverage", coverage), t, mean("ate", ate), mean("f1", f1)};
  return s;
}

TEST(StatsRanking, GroundTruthCriteriaAndTheirWeights) {
  // Environment one: coverage 0.8, 0.6, 0.8 → ranks 1, 3, 1; t90 medians 50, 40, none (frac 0.3)
  // → 2, 1, 3; ate 0.2, 0.1, 0.3 → 2, 1, 3; f1 0.5, 0.7, 0.6 → 3, 1, 2.
  // Environment two: coverage 0.5, 0.7, 0.6 → 3, 1, 2; t90 none (0.4), none (0.2), 90 → 2, 3, 1;
  // ate 0.2 for all → 1, 1, 1; f1 0.9, 0.8, 0.9 → 1, 3, 1.
  const std::vector<PairStats> stats = {
      truth_pair("one", "x", 0.8, 50.0, 0.9, 0.2, 0.5),
      truth_pair("one", "y", 0.6, 40.0, 0.6, 0.1, 0.7),
      truth_pair("one", "z", 0.8, std::nullopt, 0.3, 0.3, 0.6),
      truth_pair("two", "x", 0.5, std::nullopt, 0.4, 0.2, 0.9),
      truth_pair("two", "y", 0.7, std::nullopt, 0.2, 0.2, 0.8),
      truth_pair("two", "z", 0.6, 90.0, 0.5, 0.2, 0.9),
  };
  const RankTable t = rank(stats);
  ASSERT_EQ(t.criteria, (std::vector<Criterion>(kCriteria.begin(), kCriteria.end())));
  // The truth's criteria follow the thesis's six: coverage, t90, ate, map_f1.
  EXPECT_EQ(std::vector<int>(t.ranks[0][0].begin() + 6, t.ranks[0][0].end()),
            (std::vector<int>{1, 2, 2, 3}));
  EXPECT_EQ(std::vector<int>(t.ranks[0][2].begin() + 6, t.ranks[0][2].end()),
            (std::vector<int>{1, 3, 3, 2}));
  EXPECT_EQ(std::vector<int>(t.ranks[1][1].begin() + 6, t.ranks[1][1].end()),
            (std::vector<int>{1, 3, 1, 3}));
  const auto truth_sums = [&t](std::size_t s) {
    return std::vector<int>(t.sums[s].begin() + 6, t.sums[s].end());
  };
  EXPECT_EQ(truth_sums(0), (std::vector<int>{1 + 3, 2 + 2, 2 + 1, 3 + 1}));
  EXPECT_EQ(truth_sums(1), (std::vector<int>{3 + 1, 1 + 3, 1 + 1, 1 + 3}));
  EXPECT_EQ(truth_sums(2), (std::vector<int>{1 + 2, 3 + 1, 3 + 1, 2 + 1}));
  // Weights on the truth alone: 0.5 coverage + 0.25 t90 + 0.25 map_f1.
  Weights w{};
  w[static_cast<std::size_t>(Criterion::coverage)] = 0.5;
  w[static_cast<std::size_t>(Criterion::t90)] = 0.25;
  w[static_cast<std::size_t>(Criterion::map_f1)] = 0.25;
  EXPECT_EQ(scores(t, w),
            (std::vector<double>{0.5 * 4 + 0.25 * 4 + 0.25 * 4, 0.5 * 4 + 0.25 * 4 + 0.25 * 4,
                                 0.5 * 3 + 0.25 * 4 + 0.25 * 3}));
  EXPECT_FALSE(unranked(t, w).has_value());
  // The thesis's applications give no weight to the truth: their scores are unchanged by it.
  const RankTable thesis = rank({pair("one", "x", 0.3, 0.01, 0.5, 0.01, std::nullopt, 0.0)});
  EXPECT_EQ(thesis.criteria.size(), 6u);
  EXPECT_EQ(unranked(thesis, w), Criterion::coverage);
  EXPECT_FALSE(unranked(thesis, find_application("cleaning")->weights).has_value());
}

TEST(StatsRanking, T90MissingMedianRanksWorstThenByFractionReached) {
  const PairStats fast = truth_pair("e", "fast", 0.5, 30.0, 0.9, 0.1, 0.5);
  const PairStats slow = truth_pair("e", "slow", 0.5, 60.0, 0.6, 0.1, 0.5);
  const PairStats most = truth_pair("e", "most", 0.5, std::nullopt, 0.45, 0.1, 0.5);
  const PairStats few = truth_pair("e", "few", 0.5, std::nullopt, 0.1, 0.1, 0.5);
  EXPECT_TRUE(ranks_better(fast, slow, Criterion::t90));
  EXPECT_FALSE(ranks_better(slow, fast, Criterion::t90));
  EXPECT_TRUE(ranks_better(slow, most, Criterion::t90));
  EXPECT_TRUE(ranks_better(most, few, Criterion::t90));
  EXPECT_FALSE(ranks_better(few, most, Criterion::t90));
  EXPECT_FALSE(ranks_better(few, few, Criterion::t90));
  EXPECT_EQ(criterion_value(most, Criterion::t90), std::nullopt);
  EXPECT_EQ(criterion_value(fast, Criterion::ate), 0.1);
  EXPECT_FALSE(higher_is_better(Criterion::t90));
  EXPECT_FALSE(higher_is_better(Criterion::ate));
  EXPECT_TRUE(higher_is_better(Criterion::coverage));
  EXPECT_TRUE(higher_is_better(Criterion::map_f1));
  EXPECT_EQ(find_criterion("map_f1"), Criterion::map_f1);
  EXPECT_FALSE(find_criterion("f1").has_value());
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
