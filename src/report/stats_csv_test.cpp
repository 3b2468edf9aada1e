// The statistics CSV derived from the run schema: today's header, and a test-only field reaching
// its own columns.
#include "report/stats_csv.h"

#include <gtest/gtest.h>

#include "io/error.h"
#include "report/runs_db.h"

namespace scout::report {
namespace {

/// Scout's schema of version 1 (the thesis's criteria) and a test-only metric, summarised as a
/// mean under key "t": twice the path.
RunSchema extended() {
  RunSchema schema = schema_up_to(run_schema(), 1);
  RunField f;
  f.name = std::string("test_metric");
  f.type = FieldType::real;
  f.nullable = true;
  f.summary = Summary::mean_ci;
  f.key = std::string("t");
  f.since = 2;
  f.get = [](const RunRecord& r) { return FieldValue(2.0 * r.path_length); };
  f.set = [](RunRecord&, const FieldValue&) {};
  schema.push_back(std::move(f));
  return schema;
}

RunRecord record(std::int64_t test, double completeness, double path, bool early) {
  RunRecord r;
  r.environment = std::string("e");
  r.strategy = std::string("x");
  r.test = test;
  r.completeness = completeness;
  r.accuracy = 0.5;
  r.early_exit = early;
  r.exit_time = early ? 30.0 : 0.0;
  r.path_length = path;
  return r;
}

TEST(StatsCsv, TheHeaderOfTheThesisTables) {
  EXPECT_EQ(stats_header(schema_up_to(run_schema(), 1)),
            "environment,variant,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac");
  // Version 2 adds the ground truth's criteria (docs/truth.md); the first-passage times are
  // Kaplan–Meier estimates (median, its interval, fraction reached), never a mean. Version 3
  // adds the occupancy map's scores.
  EXPECT_EQ(stats_header(),
            "environment,variant,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac,"
            "coverage_mean,coverage_var,t50_median,t50_low,t50_high,t50_frac,t90_median,t90_low,"
            "t90_high,t90_frac,t99_median,t99_low,t99_high,t99_frac,ate_mean,ate_var,ates_mean,"
            "ates_var,f1_mean,f1_var,of1_mean,of1_var,ff1_mean,ff1_var,exit_complete_n,"
            "exit_complete_frac,exit_stuck_n,exit_stuck_frac,exit_end_n,exit_end_frac");
}

// A table of version 3 written before the exit outcome's columns still reads; its rows have no
// exit field. Counts that are not counts, or add up to more than n, are refused.
TEST(StatsCsv, TheExitOutcomeColumns) {
  const std::string all = stats_header();
  const std::string older = all.substr(0, all.find(",exit_complete_n"));
  const std::string row = "e,,x,4,0.5,0,0.5,0,30,0.25,0.5,0,,,,0,,,,0,,,,0,0.1,0,0.1,0,0.5,0,,0,,0";
  const std::vector<stats::PairStats> old = parse_stats_csv(older + "\n" + row + "\n", "old.csv");
  ASSERT_EQ(old.size(), 1u);
  EXPECT_EQ(old[0].field("exit"), nullptr);
  const std::vector<stats::PairStats> now =
      parse_stats_csv(all + "\n" + row + ",2,0.5,1,0.25,1,0.25\n", "new.csv");
  ASSERT_NE(now[0].field("exit"), nullptr);
  EXPECT_EQ(now[0].field("exit")->counts, (std::vector<int>{2, 1, 1}));
  EXPECT_THROW(parse_stats_csv(all + "\n" + row + ",2,0.5,2,0.5,1,0.25\n", "more.csv"),
               io::InputError);
  EXPECT_THROW(parse_stats_csv(all + "\n" + row + ",1.5,0.5,1,0.25,1,0.25\n", "half.csv"),
               io::InputError);
}

TEST(StatsCsv, ASummarisedFieldGetsItsColumns) {
  const RunSchema schema = extended();
  EXPECT_EQ(stats_header(schema),
            "environment,variant,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac,t_mean,t_var");
  // Paths 1, 2, 6: test_metric 2, 4, 12, mean 6, variance ((−4)² + (−2)² + 6²) / 2 = 28.
  const std::vector<RunRecord> records = {record(0, 0.25, 1.0, false), record(1, 0.5, 2.0, true),
                                          record(2, 0.75, 6.0, false)};
  const stats::Runs runs = stats_input(records, schema);
  ASSERT_EQ(runs.columns.size(), 4u);
  EXPECT_EQ(runs.columns.back().name, "test_metric");
  const std::vector<stats::PairStats> s = stats::summarise(runs);
  ASSERT_EQ(s.size(), 1u);
  const std::string csv = format_stats_csv(s, schema);
  EXPECT_EQ(csv,
            "environment,variant,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac,t_mean,t_var\n"
            "e,,x,3,0.5,0.0625,0.5,0,30,0.3333333333333333,6,28\n");
  // Read back: the field's summary and the thesis criteria.
  const std::vector<stats::PairStats> back = parse_stats_csv(csv, "stats.csv", schema);
  ASSERT_EQ(back.size(), 1u);
  const stats::FieldStats* t = back[0].field("t");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->mean, 6.0);
  EXPECT_EQ(t->var, 28.0);
  EXPECT_EQ(back[0].c_mean, 0.5);
  EXPECT_EQ(back[0].early_exits, 1);
  // Scout's own schema does not know the column.
  EXPECT_THROW(parse_stats_csv(csv, "stats.csv"), io::InputError);
}

TEST(StatsCsv, SurvivalColumnsAreChecked) {
  const RunSchema schema = schema_up_to(run_schema(), 2);
  const std::string header = stats_header(schema) + "\n";
  // The variant (none), the thesis's and the coverage columns, then t50, t90, t99 (median, low,
  // high, frac), then ate, ates and f1.
  const std::string head = "e,,x,4,0.5,0,0.5,0,,0,0.8,0,";
  const std::string tail = ",0.2,0,0.1,0,0.7,0\n";
  const auto csv = [&](const std::string& t90) {
    return header + head + "20,10,,0.75," + t90 + ",,,,0" + tail;
  };
  const std::vector<stats::PairStats> ok = parse_stats_csv(csv("60,30,90,0.5"), "s.csv", schema);
  const stats::FieldStats* t90 = ok.at(0).field("t90");
  ASSERT_NE(t90, nullptr);
  EXPECT_EQ(t90->median, 60.0);
  EXPECT_EQ(t90->median_low, 30.0);
  EXPECT_EQ(t90->median_high, 90.0);
  EXPECT_EQ(t90->frac, 0.5);
  EXPECT_FALSE(ok.at(0).field("t99")->median.has_value());
  // Formatting it again gives the same line.
  EXPECT_EQ(format_stats_csv(ok, schema), csv("60,30,90,0.5"));
  for (const char* bad : {"60,70,90,0.5", "60,30,50,0.5", "-1,,,0.5", "60,30,90,1.5", "x,,,0.5"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_stats_csv(csv(bad), "s.csv", schema), io::InputError);
  }
}

TEST(StatsCsv, TheVariantColumnIsReadAndAnOlderTableIsOfTheVariantNone) {
  const std::string with =
      "environment,variant,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac\n"
      "one,\"robot.noise=0.5,behaviour.grid.minGran=1\",wall,2,0.5,0,0.5,0,,0\n"
      "one,robot.noise=0.05,wall,2,0.25,0,0.5,0,10,0.5\n";
  const std::vector<stats::PairStats> rows =
      parse_stats_csv(with, "s.csv", schema_up_to(run_schema(), 1));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].variant, "robot.noise=0.5,behaviour.grid.minGran=1");
  EXPECT_EQ(rows[1].variant, "robot.noise=0.05");
  EXPECT_EQ(rows[1].c_mean, 0.25);
  EXPECT_EQ(rows[1].e_mean, 10.0);
  // Written back byte for byte.
  EXPECT_EQ(format_stats_csv(rows, schema_up_to(run_schema(), 1)), with);
  const std::vector<stats::PairStats> old = parse_stats_csv(
      "environment,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac\none,wall,2,0.5,0,0.5,0,,0\n",
      "t.csv", schema_up_to(run_schema(), 1));
  ASSERT_EQ(old.size(), 1u);
  EXPECT_EQ(old[0].variant, "");
  EXPECT_EQ(old[0].strategy, "wall");
  // The same pair in the same variant twice is refused; a variant missing a strategy too.
  EXPECT_THROW(parse_stats_csv(with + "one,robot.noise=0.05,wall,2,0.25,0,0.5,0,10,0.5\n", "u.csv",
                               schema_up_to(run_schema(), 1)),
               io::InputError);
  EXPECT_THROW(parse_stats_csv(with + "one,robot.noise=0.05,random,2,0.25,0,0.5,0,10,0.5\n",
                               "v.csv", schema_up_to(run_schema(), 1)),
               io::InputError);
}

}  // namespace
}  // namespace scout::report
