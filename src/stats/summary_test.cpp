#include "stats/summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>

#include "stats/outcomes_for_tests.h"

namespace scout::stats {
namespace {

using testing::Outcome;
using testing::runs_of;

/// Generated rows: three environments × three strategies, with values on a coarse lattice so
/// that ties are common; strategy "never" never exits early, pair (e3, solo) has one test.
std::vector<Outcome> generated_rows() {
  std::vector<Outcome> rows;
  std::uint64_t state = 12345;
  const auto next = [&state] {  // a small LCG: the test's own numbers, not the product's RNG
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 40) / static_cast<double>(1ull << 24);
  };
  for (const char* env : {"e1", "e2", "e3"}) {
    for (const char* strategy : {"alpha", "never", "solo"}) {
      const int n = std::string(env) == "e3" && std::string(strategy) == "solo" ? 1 : 25;
      for (int i = 0; i < n; ++i) {
        Outcome r{env,   strategy, i, std::round(next() * 20) / 20, std::round(next() * 40) / 40,
                  false, 0.0};
        if (std::string(strategy) != "never" && next() < 0.4) {
          r.early_exit = true;
          r.exit_time = std::round(next() * 120);
        }
        rows.push_back(r);
      }
    }
  }
  return rows;
}

/// The second implementation: Σx and Σx² in long double, variance (Σx² − (Σx)²/n)/(n − 1).
struct Naive {
  long double n = 0, c = 0, c2 = 0, a = 0, a2 = 0, e = 0, e2 = 0, k = 0;
  void add(const Outcome& r) {
    n += 1;
    c += r.completeness;
    c2 += static_cast<long double>(r.completeness) * r.completeness;
    a += r.accuracy;
    a2 += static_cast<long double>(r.accuracy) * r.accuracy;
    if (r.early_exit) {
      k += 1;
      e += r.exit_time;
      e2 += static_cast<long double>(r.exit_time) * r.exit_time;
    }
  }
  static double var(long double s, long double s2, long double m) {
    return m < 2 ? 0.0 : static_cast<double>((s2 - s * s / m) / (m - 1));
  }
};

void expect_matches(const PairStats& s, const Naive& x) {
  EXPECT_EQ(s.n, static_cast<int>(x.n));
  EXPECT_NEAR(s.c_mean, static_cast<double>(x.c / x.n), 1e-15);
  EXPECT_NEAR(s.a_mean, static_cast<double>(x.a / x.n), 1e-15);
  EXPECT_NEAR(s.c_var, Naive::var(x.c, x.c2, x.n), 1e-15);
  EXPECT_NEAR(s.a_var, Naive::var(x.a, x.a2, x.n), 1e-15);
  EXPECT_EQ(s.early_exits, static_cast<int>(x.k));
  EXPECT_DOUBLE_EQ(s.e_frac, static_cast<double>(x.k / x.n));
  if (x.k == 0) {
    EXPECT_FALSE(s.e_mean.has_value());
    EXPECT_FALSE(s.e_ci.has_value());
  } else {
    ASSERT_TRUE(s.e_mean.has_value());
    EXPECT_NEAR(*s.e_mean, static_cast<double>(x.e / x.k), 1e-12);
  }
}

TEST(StatsSummary, MatchesNaiveSumsPerPairAndCombined) {
  const std::vector<Outcome> rows = generated_rows();
  std::map<std::pair<std::string, std::string>, Naive> naive;
  std::map<std::string, Naive> pooled;
  for (const Outcome& r : rows) {
    naive[{r.environment, r.strategy}].add(r);
    pooled[r.strategy].add(r);
  }
  const std::vector<PairStats> stats = summarise(runs_of(rows));
  ASSERT_EQ(stats.size(), 9u);
  EXPECT_EQ(stats[0].environment, "e1");
  EXPECT_EQ(stats[0].strategy, "alpha");
  EXPECT_EQ(stats[8].environment, "e3");
  EXPECT_EQ(stats[8].strategy, "solo");
  for (const PairStats& s : stats) {
    SCOPED_TRACE(s.environment + "/" + s.strategy);
    expect_matches(s, naive[{s.environment, s.strategy}]);
  }
  const std::vector<PairStats> combined = summarise_combined(runs_of(rows));
  ASSERT_EQ(combined.size(), 3u);
  for (const PairStats& s : combined) {
    SCOPED_TRACE(s.strategy);
    EXPECT_EQ(s.environment, kCombined);
    expect_matches(s, pooled[s.strategy]);
  }
  EXPECT_EQ(combined[2].n, 51);
}

TEST(StatsSummary, SingleTestHasZeroVarianceAndNoInterval) {
  const std::vector<Outcome> rows = {{"e", "s", 0, 0.25, 0.75, true, 42.0}};
  const PairStats s = summarise(runs_of(rows)).at(0);
  EXPECT_EQ(s.n, 1);
  EXPECT_EQ(s.c_mean, 0.25);
  EXPECT_EQ(s.c_var, 0.0);
  EXPECT_EQ(s.a_var, 0.0);
  EXPECT_FALSE(s.c_ci.has_value());
  EXPECT_FALSE(s.a_ci.has_value());
  EXPECT_EQ(s.e_mean, 42.0);
  EXPECT_FALSE(s.e_ci.has_value());
  EXPECT_EQ(s.e_frac, 1.0);
}

TEST(StatsSummary, ConfidenceIntervalUsesPublishedTQuantile) {
  // Eleven values 0, 0.1, …, 1.0: mean 0.5, s² = 0.11, df 10 with t_{0.975} = 2.228 (table).
  std::vector<Outcome> rows;
  for (int i = 0; i <= 10; ++i) rows.push_back({"e", "s", i, i / 10.0, 0.5, i == 3, 7.0});
  const PairStats s = summarise(runs_of(rows)).at(0);
  EXPECT_NEAR(s.c_var, 0.11, 1e-15);
  ASSERT_TRUE(s.c_ci.has_value());
  const double half = 2.228 * std::sqrt(0.11 / 11);
  EXPECT_NEAR(s.c_ci->low, 0.5 - half, 5e-4 * std::sqrt(0.11 / 11));
  EXPECT_NEAR(s.c_ci->high, 0.5 + half, 5e-4 * std::sqrt(0.11 / 11));
  // Constant accuracy: a zero-width interval.
  EXPECT_EQ(s.a_ci->low, 0.5);
  EXPECT_EQ(s.a_ci->high, 0.5);
  // Wilson interval for 1 of 11: (p + z²/2n ± z√(p(1−p)/n + z²/4n²)) / (1 + z²/n).
  const double z = 1.959963984540054, n = 11, p = 1 / n;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double w = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
  EXPECT_NEAR(s.e_frac_ci.low, centre - w, 1e-15);
  EXPECT_NEAR(s.e_frac_ci.high, centre + w, 1e-15);
  EXPECT_NEAR(s.e_frac_ci.low, 0.0162, 1e-4);  // the textbook Wilson 1/11 lower bound
}

/// Runs with a survival column "t90" censored at column "sim_time", one pair (e, s).
Runs survival_runs(const std::vector<std::pair<std::optional<double>, double>>& t90_sim) {
  Runs runs;
  runs.columns = {{"t90", "t90", Summary::survival, 1},
                  {"sim_time", "", Summary::none, std::nullopt}};
  int test = 0;
  for (const auto& [t90, sim] : t90_sim) runs.rows.push_back({"e", "s", test++, {t90, sim}, ""});
  return runs;
}

TEST(StatsSummary, SurvivalColumnIsKaplanMeierNotTheMeanOfTheReached) {
  // Reached at 10, 20, 30; censored at 25 (an early exit) and 120 (the run's end).
  // S = 4/5 after 10, 0.8 · 3/4 = 0.6 after 20 (the 25 leaves the risk set), 0.6 · 1/2 = 0.3
  // after 30: median 30, fraction reached 0.7 (the raw 3/5 and the mean 20 of the reached
  // ones would understate both). Greenwood's Σ d/(n(n−d)): 1/20 at 10, so the log–log band's
  // lower edge there is 0.8^exp(z·√0.05/|log 0.8|) = 0.8^7.13 ≈ 0.20 ≤ 1/2: the median's lower
  // limit is 10; at 30 (Σ = 1/20 + 1/12 + 1/2) its upper edge is 0.3^(1/3.65) ≈ 0.72 > 1/2, so
  // the upper limit is open.
  const Runs runs = survival_runs(
      {{10.0, 120.0}, {std::nullopt, 25.0}, {20.0, 120.0}, {30.0, 120.0}, {std::nullopt, 120.0}});
  const std::vector<SurvivalTime> times = survival_times(runs, 0, runs.rows);
  ASSERT_EQ(times.size(), 5u);
  EXPECT_EQ(times[1].time, 25.0);
  EXPECT_FALSE(times[1].reached);
  EXPECT_EQ(times[3].time, 30.0);
  EXPECT_TRUE(times[3].reached);
  const PairStats s = summarise(runs).at(0);
  ASSERT_EQ(s.fields.size(), 1u);
  const FieldStats* f = s.field("t90");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->summary, Summary::survival);
  EXPECT_EQ(f->count, 3);
  EXPECT_NEAR(f->frac, 0.7, 1e-15);
  EXPECT_EQ(f->median, 30.0);
  EXPECT_EQ(f->median_low, 10.0);
  EXPECT_FALSE(f->median_high.has_value());
  EXPECT_FALSE(f->mean.has_value());
  // None reached: no median, fraction 0.
  const std::vector<PairStats> never =
      summarise(survival_runs({{std::nullopt, 120.0}, {std::nullopt, 60.0}}));
  const FieldStats* none = never.at(0).field("t90");
  ASSERT_NE(none, nullptr);
  EXPECT_EQ(none->frac, 0.0);
  EXPECT_FALSE(none->median.has_value());
  EXPECT_EQ(none->count, 0);
}

}  // namespace
}  // namespace scout::stats
