// `scout report` end to end on generated results databases: the CSVs hold the right numbers (an
// independent computation here), the report and figures exist and are valid; bad databases get
// the one-line error, exit 2 and no output.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include "support.h"

namespace scout {
namespace {

using testing::run_scout;

struct Row {
  std::string environment;
  std::string strategy;
  int test;
  double completeness;
  double accuracy;
  bool early;
  double exit_time;
};

/// Three environments × three strategies; "careful" never exits early; ("maze", "lone") has a
/// single test; values on a coarse lattice so that ties occur.
std::vector<Row> generated_rows() {
  std::vector<Row> rows;
  std::uint64_t state = 99;
  const auto next = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 40) / static_cast<double>(1ull << 24);
  };
  for (const std::string env : {"open", "maze", "big"}) {
    for (const std::string strategy : {"careful", "bold", "lone"}) {
      const int n = env == "maze" && strategy == "lone" ? 1 : 40;
      for (int i = 0; i < n; ++i) {
        Row r{
            env,   strategy, i, std::round(next() * 50) / 100, 0.5 + std::round(next() * 40) / 100,
            false, 0.0};
        if (strategy != "careful" && next() < 0.3) {
          r.early = true;
          r.exit_time = 1 + std::round(next() * 1190) / 10;
        }
        rows.push_back(r);
      }
    }
  }
  return rows;
}

void exec(sqlite3* db, const std::string& sql) {
  char* error = nullptr;
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK) << error;
}

const char* kSchema =
    "CREATE TABLE runs (suite TEXT, environment TEXT, strategy TEXT, test INTEGER, seed INTEGER, "
    "runtime REAL, sim_time REAL, completeness REAL, accuracy REAL, early_exit INTEGER, "
    "exit_time REAL, steps INTEGER, collisions INTEGER, path_length REAL, wall_seconds REAL, "
    "PRIMARY KEY (environment, strategy, test))";

/// A results database with the docs/formats.md#results-database columns holding `rows`.
void write_db(const std::string& path, const std::vector<Row>& rows) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  exec(db, kSchema);
  exec(db, "BEGIN");
  sqlite3_stmt* s = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db,
                               "INSERT INTO runs VALUES ('suite-a', ?, ?, ?, ?, 120, ?, ?, ?, ?, "
                               "?, 1000, 2, 31.5, 0.01)",
                               -1, &s, nullptr),
            SQLITE_OK);
  for (const Row& r : rows) {
    sqlite3_bind_text(s, 1, r.environment.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(s, 2, r.strategy.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_int(s, 3, r.test);
    sqlite3_bind_int64(s, 4, 1000 + r.test);
    sqlite3_bind_double(s, 5, r.early ? r.exit_time : 120.0);
    sqlite3_bind_double(s, 6, r.completeness);
    sqlite3_bind_double(s, 7, r.accuracy);
    sqlite3_bind_int(s, 8, r.early ? 1 : 0);
    if (r.early) {
      sqlite3_bind_double(s, 9, r.exit_time);
    } else {
      sqlite3_bind_null(s, 9);
    }
    ASSERT_EQ(sqlite3_step(s), SQLITE_DONE);
    sqlite3_reset(s);
  }
  sqlite3_finalize(s);
  exec(db, "COMMIT");
  sqlite3_close(db);
}

/// One parsed line of a statistics CSV.
struct CsvStats {
  int n;
  double c_mean, c_var, a_mean, a_var;
  std::optional<double> e_mean;
  double e_frac;
};

std::map<std::pair<std::string, std::string>, CsvStats> parse_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "environment,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac");
  std::map<std::pair<std::string, std::string>, CsvStats> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string item;
    while (std::getline(ls, item, ',')) f.push_back(item);
    if (line.back() == ',') f.push_back("");
    EXPECT_EQ(f.size(), 9u) << line;
    if (f.size() != 9) continue;
    CsvStats s{std::stoi(f[2]), std::stod(f[3]), std::stod(f[4]), std::stod(f[5]),
               std::stod(f[6]), std::nullopt,    std::stod(f[8])};
    if (!f[7].empty()) s.e_mean = std::stod(f[7]);
    out[{f[0], f[1]}] = s;
  }
  return out;
}

/// The independent computation: sums and sums of squares in long double.
struct Expected {
  long double n = 0, c = 0, c2 = 0, a = 0, a2 = 0, k = 0, e = 0;
  void add(const Row& r) {
    n += 1;
    c += r.completeness;
    c2 += static_cast<long double>(r.completeness) * r.completeness;
    a += r.accuracy;
    a2 += static_cast<long double>(r.accuracy) * r.accuracy;
    if (r.early) {
      k += 1;
      e += r.exit_time;
    }
  }
  void expect(const CsvStats& s) const {
    const auto var = [this](long double sum, long double squares) {
      return n < 2 ? 0.0 : static_cast<double>((squares - sum * sum / n) / (n - 1));
    };
    EXPECT_EQ(s.n, static_cast<int>(n));
    EXPECT_NEAR(s.c_mean, static_cast<double>(c / n), 1e-14);
    EXPECT_NEAR(s.a_mean, static_cast<double>(a / n), 1e-14);
    EXPECT_NEAR(s.c_var, var(c, c2), 1e-14);
    EXPECT_NEAR(s.a_var, var(a, a2), 1e-14);
    EXPECT_NEAR(s.e_frac, static_cast<double>(k / n), 1e-15);
    if (k == 0) {
      EXPECT_FALSE(s.e_mean.has_value());
    } else {
      ASSERT_TRUE(s.e_mean.has_value());
      EXPECT_NEAR(*s.e_mean, static_cast<double>(e / k), 1e-12);
    }
  }
};

bool is_png(const std::string& bytes) {
  return bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0;
}
bool is_svg(const std::string& bytes) {
  return bytes.find("<svg") != std::string::npos && bytes.find("</svg>") != std::string::npos;
}

TEST(Report, EndToEndNumbersFiguresAndReport) {
  testing::TempDir dir;
  const std::vector<Row> rows = generated_rows();
  write_db(dir.file("results.db"), rows);
  const std::string out = dir.file("out");
  const auto o = run_scout({"report", dir.file("results.db"), "--out", out});
  ASSERT_EQ(o.exit_code, 0) << o.err;

  std::map<std::pair<std::string, std::string>, Expected> pairs;
  std::map<std::string, Expected> pooled;
  for (const Row& r : rows) {
    pairs[{r.environment, r.strategy}].add(r);
    pooled[r.strategy].add(r);
  }
  const auto stats = parse_csv(testing::read_file(out + "/stats.csv"));
  ASSERT_EQ(stats.size(), 9u);
  for (const auto& [key, expected] : pairs) {
    SCOPED_TRACE(key.first + "/" + key.second);
    ASSERT_TRUE(stats.count(key));
    expected.expect(stats.at(key));
  }
  EXPECT_EQ(stats.at({"maze", "lone"}).n, 1);
  EXPECT_EQ(stats.at({"maze", "lone"}).c_var, 0.0);
  EXPECT_FALSE(stats.at({"open", "careful"}).e_mean.has_value());
  const auto combined = parse_csv(testing::read_file(out + "/stats-combined.csv"));
  ASSERT_EQ(combined.size(), 3u);
  for (const auto& [strategy, expected] : pooled) {
    SCOPED_TRACE(strategy);
    ASSERT_TRUE(combined.count({"combined", strategy}));
    expected.expect(combined.at({"combined", strategy}));
  }
  EXPECT_EQ(combined.at({"combined", "lone"}).n, 81);

  // The statistics CSV feeds `rank`, whose rank sums the report shows too.
  const auto ranked = run_scout({"rank", "--stats", out + "/stats.csv"});
  ASSERT_EQ(ranked.exit_code, 0) << ranked.err;

  for (const std::string stem : {"scatter-open", "scatter-maze", "scatter-big", "scatter-combined",
                                 "early-exits", "exit-times"}) {
    SCOPED_TRACE(stem);
    const std::string png = testing::read_file(out + "/" + stem + ".png");
    EXPECT_TRUE(is_png(png));
    EXPECT_GT(png.size(), 5000u);
    EXPECT_TRUE(is_svg(testing::read_file(out + "/" + stem + ".svg")));
  }
  const std::string md = testing::read_file(out + "/report.md");
  for (const std::string fragment :
       {"# Scout evaluation report", "suite suite-a: 321 tests, 3 environments, 3 strategies",
        "## Environment open", "## Environment maze", "## All environments combined", "## Ranking",
        "## Application scores", "| path-finding | 0.3, 0.3, 0, 0, 0, 0.4 |", "(scatter-maze.png)",
        "(early-exits.png)", "(exit-times.png)", "Fisher exact", "Brown–Forsythe", "Welch t"}) {
    EXPECT_NE(md.find(fragment), std::string::npos) << fragment;
  }
  // The single-test pair has no confidence interval; the never-stuck strategy no e_mean.
  EXPECT_NE(md.find("| lone | 1 | " +
                    [&] {
                      char buf[32];
                      std::snprintf(buf, sizeof buf, "%.4f |", stats.at({"maze", "lone"}).c_mean);
                      return std::string(buf);
                    }()),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| — | 0.000 ("), std::string::npos);
  // Nothing but the outputs is left in the directory (no temporaries).
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
    ++files;
  }
  EXPECT_EQ(files, 6 * 2 + 3);
}

TEST(Report, SameDatabaseSameReport) {
  testing::TempDir dir;
  write_db(dir.file("r.db"), generated_rows());
  ASSERT_EQ(run_scout({"report", dir.file("r.db"), "--out", dir.file("a")}).exit_code, 0);
  ASSERT_EQ(run_scout({"report", dir.file("r.db"), "--out", dir.file("b")}).exit_code, 0);
  for (const std::string f : {"report.md", "stats.csv", "stats-combined.csv"}) {
    EXPECT_EQ(testing::read_file(dir.file("a/" + f)), testing::read_file(dir.file("b/" + f))) << f;
  }
}

void expect_error_and_no_output(const std::vector<std::string>& args, const std::string& fragment,
                                const std::string& out_dir) {
  const auto o = run_scout(args);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(o.err.rfind("scout: error: ", 0), 0u) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_NE(o.err.find(fragment), std::string::npos) << o.err;
  EXPECT_TRUE(!std::filesystem::exists(out_dir) || std::filesystem::is_empty(out_dir)) << out_dir;
}

TEST(Report, BadDatabases) {
  testing::TempDir dir;
  const std::string out = dir.file("out");
  expect_error_and_no_output({"report", dir.file("missing.db"), "--out", out},
                             "missing.db: no such database file", out);
  testing::write_file(dir.file("text.db"), "this is not a database, just text\n");
  expect_error_and_no_output({"report", dir.file("text.db"), "--out", out},
                             "text.db: not a Scout results database (the file is not SQLite)", out);

  const auto make = [&](const std::string& name, const std::vector<std::string>& sql) {
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open(dir.file(name).c_str(), &db), SQLITE_OK);
    for (const std::string& s : sql) exec(db, s);
    sqlite3_close(db);
    return dir.file(name);
  };
  expect_error_and_no_output({"report", make("norun.db", {"CREATE TABLE other (x)"}), "--out", out},
                             "norun.db: the database has no table 'runs'", out);
  expect_error_and_no_output({"report", make("empty.db", {kSchema}), "--out", out},
                             "empty.db: the runs table has no rows", out);
  expect_error_and_no_output(
      {"report", make("nocol.db", {"CREATE TABLE runs (environment, strategy, test)"}), "--out",
       out},
      "no such column", out);
  const std::string insert =
      "INSERT INTO runs (suite, environment, strategy, test, completeness, accuracy, early_exit, "
      "exit_time) VALUES ";
  const struct {
    std::string values;
    std::string fragment;
  } bad_rows[] = {
      {"('s', 'e', 'x', 0, NULL, 0.5, 0, NULL)", "(e, x, test 0): completeness must be a number"},
      {"('s', 'e', 'x', 0, 'abc', 0.5, 0, NULL)", "completeness must be a number in [0, 1]"},
      {"('s', 'e', 'x', 0, 1.5, 0.5, 0, NULL)", "completeness must be a number in [0, 1]"},
      {"('s', 'e', 'x', 0, 0.5, -0.1, 0, NULL)", "accuracy must be a number in [0, 1]"},
      {"('s', 'e', 'x', 0, 0.5, 0.5, 2, NULL)", "early_exit must be 0 or 1"},
      {"('s', 'e', 'x', 0, 0.5, 0.5, 1, NULL)", "exit_time is NULL for an early exit"},
      {"('s', 'e', 'x', 0, 0.5, 0.5, 0, 12.0)", "exit_time is set but early_exit is 0"},
      {"('s', 'e', 'x', 0, 0.5, 0.5, 1, -3)", "exit_time must be a non-negative number"},
      {"('s', '', 'x', 0, 0.5, 0.5, 0, NULL)", "empty environment or strategy"},
  };
  int k = 0;
  for (const auto& b : bad_rows) {
    SCOPED_TRACE(b.values);
    const std::string path =
        make("bad" + std::to_string(k++) + ".db", {kSchema, insert + b.values});
    expect_error_and_no_output({"report", path, "--out", out}, b.fragment, out);
  }
  // An output directory that cannot be created.
  write_db(dir.file("ok.db"), {{"e", "x", 0, 0.5, 0.5, false, 0.0}});
  testing::write_file(dir.file("file"), "x");
  const auto o = run_scout({"report", dir.file("ok.db"), "--out", dir.file("file")});
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "scout: error: " + dir.file("file") +
                       ": cannot create the output folder: it is a file, not a folder\n");
  // Usage.
  EXPECT_EQ(run_scout({"report"}).exit_code, 2);
  const auto help = run_scout({"report", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--out"), std::string::npos);
}

TEST(Report, OneStrategyOneTest) {
  // The smallest database: one row. Statistics without spread, a ranking of one, figures.
  testing::TempDir dir;
  write_db(dir.file("one.db"), {{"e", "x", 0, 0.25, 0.75, true, 33.5}});
  const auto o = run_scout({"report", dir.file("one.db"), "--out", dir.file("out")});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(testing::read_file(dir.file("out/stats.csv")),
            "environment,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac\n"
            "e,x,1,0.25,0,0.75,0,33.5,1\n");
  EXPECT_TRUE(is_png(testing::read_file(dir.file("out/exit-times.png"))));
}

}  // namespace
}  // namespace scout
