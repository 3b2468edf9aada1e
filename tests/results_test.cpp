// End-to-end tests of the run record: `scout run --json` as the release before the run schema
// printed it, and the committed database of that release (tests/data/results-v1.db) read by
// report, resumed by batch and merged.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "eval/db.h"
#include "support.h"

namespace scout::testing {
namespace {

void expect_one_line_error(const Outcome& o, const std::string& contains) {
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(o.err.rfind("scout: error: ", 0), 0u) << o.err;
  EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << o.err;
  EXPECT_NE(o.err.find(contains), std::string::npos) << o.err;
}

std::string v1_copy(const TempDir& dir, const std::string& name) {
  const std::string to = dir.file(name);
  std::filesystem::copy_file(source_path("tests/data/results-v1.db"), to);
  return to;
}

/// Every column but wall_seconds of every row, in key order, exactly (hex floats).
std::vector<std::string> rows_of(const std::string& db_path) {
  eval::ResultsDb db(db_path, eval::ResultsDb::Mode::read_only);
  std::vector<std::string> out;
  for (const eval::RunRow& r : db.rows()) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "%s|%s|%s|%lld|%llu|%a|%a|%a|%a|%d|%a|%llu|%llu|%a",
                  r.suite.c_str(), r.environment.c_str(), r.strategy.c_str(),
                  static_cast<long long>(r.test), static_cast<unsigned long long>(r.seed),
                  r.runtime, r.sim_time, r.completeness, r.accuracy, r.early_exit ? 1 : 0,
                  r.early_exit ? r.exit_time : -1.0, static_cast<unsigned long long>(r.steps),
                  static_cast<unsigned long long>(r.collisions), r.path_length);
    out.emplace_back(buf);
  }
  return out;
}

TEST(RunRecord, JsonIsByteIdenticalToTheReleaseBeforeTheSchema) {
  // Printed by that release's `scout run configs/example.xml --test 0 --json`.
  const Outcome o = run_scout({"run", source_path("configs/example.xml"), "--test", "0", "--json"});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  // The keys of that release, byte for byte, then the ground truth's (version 2).
  const std::string then =
      R"({"completeness":0.2922008547008547,"accuracy":0.2280100566192543,)"
      R"("early_exit":false,"exit_time":null,"sim_time":120,"steps":7200,"collisions":163,)"
      R"("path_length":266.47755455742094,"seed":3894889780386334183)";
  EXPECT_EQ(o.out.substr(0, then.size()), then);
  EXPECT_EQ(o.out.substr(then.size(), 13), R"(,"coverage":0)");
}

TEST(RunRecord, TheOldDatabaseIsReported) {
  TempDir dir;
  const std::string db = v1_copy(dir, "v1.db");
  const Outcome o = run_scout({"report", db, "--out", dir.file("report")});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  // What that release's `scout report` wrote for the same file.
  EXPECT_EQ(read_file(dir.file("report/stats.csv")),
            "environment,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac\n"
            "example,random-walk,3,0.04661002114107968,2.071611712715152e-06,0.18199925091088456,"
            "5.046214677486807e-05,,0\n");
}

TEST(RunRecord, TheOldDatabaseIsResumedAndMerged) {
  TempDir dir;
  const std::string old = v1_copy(dir, "v1.db");
  const std::string config = source_path("configs/example.xml");
  const std::vector<std::string> before = rows_of(old);
  ASSERT_EQ(before.size(), 3u);
  const Outcome resumed =
      run_scout({"batch", config, "--db", old, "--tests", "5", "--runtime", "2"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("3 already done, 2 run"), std::string::npos) << resumed.out;
  const Outcome fresh =
      run_scout({"batch", config, "--db", dir.file("fresh.db"), "--tests", "5", "--runtime", "2"});
  ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
  const std::vector<std::string> after = rows_of(old);
  EXPECT_EQ(after.size(), 5u);
  EXPECT_EQ(after, rows_of(dir.file("fresh.db")));
  EXPECT_EQ(std::vector<std::string>(after.begin(), after.begin() + 3), before);

  // merge: the old file alone, and the old file with a fresh shard holding the other tests.
  const std::string untouched = v1_copy(dir, "untouched.db");
  const Outcome alone = run_scout({"merge", dir.file("m1.db"), untouched});
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  EXPECT_EQ(rows_of(dir.file("m1.db")), before);
  expect_one_line_error(run_scout({"merge", dir.file("m2.db"), untouched, dir.file("fresh.db")}),
                        "duplicate row (environment example, strategy random-walk, test 0)");
}

TEST(RunRecord, ANewerDatabaseIsRefusedWithOneLine) {
  TempDir dir;
  const std::string db = v1_copy(dir, "newer.db");
  {
    eval::ResultsDb handle(db, eval::ResultsDb::Mode::create);
    handle.exec("PRAGMA user_version = 9");
  }
  const std::string why =
      "newer.db: the database has schema version 9, newer than this Scout "
      "knows (3): use a newer Scout";
  expect_one_line_error(run_scout({"report", db, "--out", dir.file("report")}), why);
  EXPECT_FALSE(std::filesystem::exists(dir.file("report")));
  expect_one_line_error(run_scout({"batch", source_path("configs/example.xml"), "--db", db,
                                   "--tests", "5", "--runtime", "2"}),
                        why);
  expect_one_line_error(run_scout({"merge", dir.file("out.db"), db}), why);
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.db")));
}

}  // namespace
}  // namespace scout::testing
