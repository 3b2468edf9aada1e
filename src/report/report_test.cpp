// The report's ground truth on a constructed input: the Kaplan–Meier t90 row, the log-rank
// comparison, the ranked truth criteria and custom weights, and the figures' files.
#include "report/report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "report/runs_db.h"
#include "report/stats_csv.h"
#include "results/database.h"

#if defined(__SANITIZE_ADDRESS__)
// The report's figures reach fontconfig through PLplot's cairo drivers, which keeps its
// configuration until the process ends (as in src/cli/report.cpp): suppressed by library, so
// leaks of our own still fail the sanitizer tests.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\n";
}
extern "C" const char* __lsan_default_options() {
  return "print_suppressions=0";
}
#endif

namespace scout::report {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

RunRecord run(std::string strategy, std::int64_t test, std::optional<double> t90, double sim_time,
              double coverage) {
  RunRecord r;
  r.environment = std::string("e");
  r.strategy = std::move(strategy);
  r.test = test;
  r.completeness = 0.5;
  r.accuracy = 0.5;
  r.early_exit = sim_time < 120.0;
  r.exit_time = sim_time;
  r.sim_time = sim_time;
  r.coverage = coverage;
  r.t50 = t90 ? std::optional<double>(*t90 / 2) : std::nullopt;
  r.t90 = t90;
  r.ate = 0.25;
  r.ate_smoothed = 0.125;
  r.map_f1 = 0.5;
  return r;
}

// Rows of an older Scout in a migrated database have no ground truth: their coverage is unknown,
// left out of the statistics, not a 0 that drags the mean down.
TEST(ReportInputs, FieldsUnknownInOlderRowsAreLeftOut) {
  std::vector<RunRecord> records = {run("x", 0, 10.0, 120.0, 0.8), run("x", 1, 20.0, 120.0, 0.6),
                                    run("x", 2, std::nullopt, 120.0, 0.0)};
  records[2].unknown = {"coverage"};
  const stats::Runs runs = stats_input(records);
  const std::size_t c = runs.column("coverage").value();
  EXPECT_EQ(runs.rows[0].values[c], 0.8);
  EXPECT_FALSE(runs.rows[2].values[c].has_value());
  const std::vector<stats::PairStats> s = stats::summarise(runs);
  ASSERT_EQ(s.size(), 1u);
  const stats::FieldStats* f = s[0].field("coverage");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->count, 2);
  EXPECT_DOUBLE_EQ(*f->mean, 0.7);
  EXPECT_DOUBLE_EQ(s[0].c_mean, 0.5);  // completeness is known in every row
}

class ReportTruth : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("scout-report-test-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(ReportTruth, KaplanMeierT90RowLogRankAndRanks) {
  // x: t90 reached at 10, 20, 30; censored at 25 (an early exit) and 120. Kaplan–Meier: S = 0.8,
  // 0.6, 0.3 after 10, 20, 30: median 30, lower limit 10 (the log–log band's lower edge is
  // 0.8^7.13 ≈ 0.20 at 10), upper limit open (0.3^(1/3.65) ≈ 0.72 > 1/2 at 30), 70 % reached.
  // y: four runs, none reached (censored at 120).
  const std::vector<RunRecord> records = {
      run("x", 0, 10.0, 120.0, 0.95),         run("x", 1, std::nullopt, 25.0, 0.5),
      run("x", 2, 20.0, 120.0, 0.92),         run("x", 3, 30.0, 120.0, 0.91),
      run("x", 4, std::nullopt, 120.0, 0.72), run("y", 0, std::nullopt, 120.0, 0.6),
      run("y", 1, std::nullopt, 120.0, 0.6),  run("y", 2, std::nullopt, 120.0, 0.6),
      run("y", 3, std::nullopt, 120.0, 0.6)};
  ReportInput input;
  input.source = "constructed.db";
  input.runs = stats_input(records);
  for (const RunRecord& r : records) {
    input.coverage.push_back({r.environment, r.strategy, r.test, 0.0, 0.0, ""});
    input.coverage.push_back({r.environment, r.strategy, r.test, 1.0, r.coverage, ""});
  }
  Selection custom{"custom", {}};
  custom.weights[static_cast<std::size_t>(stats::Criterion::t90)] = 1.0;
  input.selection = custom;
  const std::vector<std::string> files = write_report(input, dir_.string());
  for (const char* f : {"coverage-e.png", "coverage-e.svg", "t90-e.png", "t90-e.svg"}) {
    EXPECT_NE(std::find(files.begin(), files.end(), f), files.end()) << f;
    EXPECT_GT(std::filesystem::file_size(dir_ / f), 1000u) << f;
  }
  const std::string md = read(dir_ / "report.md");
  // coverage mean (0.95 + 0.5 + 0.92 + 0.91 + 0.72) / 5 = 0.8; t50 = t90 / 2: median 15.
  EXPECT_NE(md.find("| x | 5 | 0.8000 ("), std::string::npos) << md;
  EXPECT_NE(md.find(" | 15.0 (5.0–open) | 30.0 (10.0–open) | 70.0 % | 0.250 (0.250–0.250) | "
                    "0.125 (0.125–0.125) | 0.5000 (0.5000–0.5000) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| y | 4 | 0.6000 (0.6000–0.6000) | not reached (open–open) | "
                    "not reached (open–open) | 0.0 % |"),
            std::string::npos)
      << md;
  // Log-rank, x against y: at 10 (9 at risk, 5 of x), 20 (8, 4), 30 (6, 2) one event each:
  // E_x = 5/9 + 4/8 + 2/6 = 25/18, V = 20/81 + 1/4 + 2/9, χ² = (3 − 25/18)² / V = 3.609,
  // p = erfc(√(χ²/2)) = 0.05745.
  EXPECT_NE(md.find("| x | y | 3 / 1.4 | 0 / 1.6 | 3.61 | 0.0575 | no |"), std::string::npos) << md;
  EXPECT_NE(md.find("| t90 | x | y | log-rank | 0.0575 |"), std::string::npos) << md;
  // Ranked on t90 (x has a median, y none) and scored with the custom weight: 1 · rank.
  EXPECT_NE(md.find("| t90 | 1 | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| coverage | 1 | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| custom | t90=1 | 1 | 2 | x |"), std::string::npos) << md;
  // The statistics CSV carries the estimate and reads back.
  const std::string csv = read(dir_ / "stats.csv");
  EXPECT_NE(csv.find(",t90_median,t90_low,t90_high,t90_frac,"), std::string::npos) << csv;
  const std::vector<stats::PairStats> back = parse_stats_csv(csv, "stats.csv");
  ASSERT_EQ(back.size(), 2u);
  const stats::FieldStats* t90 = back[0].field("t90");
  ASSERT_NE(t90, nullptr);
  EXPECT_EQ(t90->median, 30.0);
  EXPECT_EQ(t90->median_low, 10.0);
  EXPECT_FALSE(t90->median_high.has_value());
  EXPECT_NEAR(t90->frac, 0.7, 1e-15);
  EXPECT_FALSE(back[1].field("t90")->median.has_value());
}

// How the tests ended, from a results database written here: x has 3 complete, 1 stuck and 1 that
// ran to the end; y 0, 2 and 2. The counts come back per pair, pooled, in the CSV and the report.
TEST_F(ReportTruth, CompleteStuckAndRanToTheEndAreCountedApart) {
  std::vector<RunRecord> records;
  const auto add = [&](const char* strategy, std::int64_t test, const char* how) {
    RunRecord r = run(strategy, test, std::nullopt, 120.0, 0.5);
    r.suite = std::string("s");
    r.runtime = 120.0;
    r.early_exit = std::string(how) == "stuck";
    r.complete = std::string(how) == "complete";
    r.sim_time = r.exit_time = std::string(how) == "end" ? 120.0 : 40.0 + static_cast<double>(test);
    records.push_back(r);
  };
  add("x", 0, "complete");
  add("x", 1, "stuck");
  add("x", 2, "complete");
  add("x", 3, "end");
  add("x", 4, "complete");
  add("y", 0, "stuck");
  add("y", 1, "end");
  add("y", 2, "end");
  add("y", 3, "stuck");
  std::filesystem::create_directories(dir_);
  const std::string db = (dir_ / "exits.db").string();
  {
    results::ResultsDb out(db, results::ResultsDb::Mode::create);
    out.insert(records);
  }
  ReportInput input;
  input.source = "exits.db";
  input.runs = read_runs(db);
  const std::vector<stats::PairStats> pairs = stats::summarise(input.runs);
  ASSERT_EQ(pairs.size(), 2u);
  const stats::FieldStats* x = pairs[0].field("exit");
  const stats::FieldStats* y = pairs[1].field("exit");
  ASSERT_NE(x, nullptr);
  ASSERT_NE(y, nullptr);
  EXPECT_EQ(x->categories, (std::vector<std::string>{"complete", "stuck", "end"}));
  EXPECT_EQ(x->counts, (std::vector<int>{3, 1, 1}));
  EXPECT_EQ(y->counts, (std::vector<int>{0, 2, 2}));
  EXPECT_EQ(x->fracs, (std::vector<double>{0.6, 0.2, 0.2}));
  EXPECT_EQ(pairs[0].early_exits, 1);  // the thesis's e_frac counts the stuck tests alone
  EXPECT_DOUBLE_EQ(pairs[1].e_frac, 0.5);
  // Wilson, 3 of 5: (0.6 + z²/10) / (1 + z²/5) ∓ z √(0.048 + z²/100) / (1 + z²/5), z = 1.96.
  const double z = 1.959963984540054;
  const double centre = (0.6 + z * z / 10) / (1 + z * z / 5);
  const double half = z * std::sqrt(0.048 + z * z / 100) / (1 + z * z / 5);
  EXPECT_NEAR(x->frac_cis[0].low, centre - half, 1e-12);
  EXPECT_NEAR(x->frac_cis[0].high, centre + half, 1e-12);
  const std::vector<stats::PairStats> pooled = stats::summarise_combined(input.runs);
  EXPECT_EQ(pooled[0].field("exit")->counts, (std::vector<int>{3, 1, 1}));

  write_report(input, (dir_ / "out").string());
  const std::string md = read(dir_ / "out" / "report.md");
  EXPECT_NE(md.find("| strategy | n | complete (fraction, 95 % CI) | stuck (fraction, 95 % CI) | "
                    "ran to the end (fraction, 95 % CI) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| x | 5 | 3 · 0.600 ("), std::string::npos) << md;
  EXPECT_NE(md.find(") | 1 · 0.200 ("), std::string::npos) << md;
  EXPECT_NE(md.find("| y | 4 | 0 · 0.000 (0.000–"), std::string::npos) << md;
  const std::string csv = read(dir_ / "out" / "stats.csv");
  EXPECT_NE(csv.find(",exit_complete_n,exit_complete_frac,exit_stuck_n,exit_stuck_frac,"
                     "exit_end_n,exit_end_frac\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find(",3,0.6,1,0.2,1,0.2\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0,0,2,0.5,2,0.5\n"), std::string::npos) << csv;
  const std::vector<stats::PairStats> back = parse_stats_csv(csv, "stats.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].field("exit")->counts, (std::vector<int>{3, 1, 1}));
  EXPECT_EQ(back[1].field("exit")->fracs, (std::vector<double>{0.0, 0.5, 0.5}));
}

}  // namespace
}  // namespace scout::report
