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

}  // namespace
}  // namespace scout::stats
