// The issue's standing test of frontier exploration (docs/strategies.md, "Frontier against the
// thesis strategies"): the frontier suite in the three seed worlds, 20 tests of 120 s a pair with
// the default rotating beam; frontier's mean final coverage beats every thesis strategy's in
// every world, each lead significant by Welch's t-test.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <map>
#include <string>
#include <vector>

#include "stats/hypothesis.h"
#include "support.h"

namespace scout {
namespace {

TEST(FrontierSuite, FrontierLeadsEveryThesisStrategyInEverySeedWorld) {
  testing::TempDir dir;
  const std::string db_path = dir.file("frontier.db");
  const testing::Outcome r =
      testing::run_scout({"batch", testing::source_path("configs/frontier-suite.xml"), "--db",
                          db_path, "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // coverage[environment][strategy]: the tests' final coverage, read straight from the database.
  std::map<std::string, std::map<std::string, std::vector<double>>> coverage;
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  ASSERT_EQ(
      sqlite3_prepare_v2(db, "SELECT environment, strategy, coverage FROM runs", -1, &s, nullptr),
      SQLITE_OK);
  while (sqlite3_step(s) == SQLITE_ROW) {
    const std::string env = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
    const std::string strategy = reinterpret_cast<const char*>(sqlite3_column_text(s, 1));
    coverage[env][strategy].push_back(sqlite3_column_double(s, 2));
  }
  sqlite3_finalize(s);
  sqlite3_close(db);

  ASSERT_EQ(coverage.size(), 3u);
  for (const auto& [env, by_strategy] : coverage) {
    ASSERT_EQ(by_strategy.size(), 5u) << env;
    const std::vector<double>& frontier = by_strategy.at("frontier");
    ASSERT_EQ(frontier.size(), 20u) << env;
    double frontier_mean = 0.0;
    for (const double c : frontier) frontier_mean += c / 20.0;
    for (const auto& [strategy, other] : by_strategy) {
      if (strategy == "frontier") continue;
      double mean = 0.0;
      for (const double c : other) mean += c / static_cast<double>(other.size());
      EXPECT_GT(frontier_mean, mean) << env << ": frontier against " << strategy;
      const stats::TestResult t = stats::welch_t_test(frontier, other);
      EXPECT_LT(t.p, 0.05) << env << ": frontier against " << strategy;
    }
  }
}

}  // namespace
}  // namespace scout
