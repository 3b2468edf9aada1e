// `scout report` end to end on generated results databases: the CSVs hold the right numbers (an
// independent computation here), the report and figures exist and are valid; bad databases get
// the one-line error, exit 2 and no output.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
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
  EXPECT_EQ(line, "environment,variant,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac");
  std::map<std::pair<std::string, std::string>, CsvStats> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string item;
    while (std::getline(ls, item, ',')) f.push_back(item);
    if (line.back() == ',') f.push_back("");
    // No sweep: the variant is empty.
    EXPECT_EQ(f.size() > 1 ? f[1] : "?", "") << line;
    if (f.size() > 1) f.erase(f.begin() + 1);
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
            "environment,variant,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac\n"
            "e,,x,1,0.25,0,0.75,0,33.5,1\n");
  EXPECT_TRUE(is_png(testing::read_file(dir.file("out/exit-times.png"))));
}

}  // namespace
}  // namespace scout

namespace scout {
namespace {

/// One line of the thesis's tables (tests/data/thesis-tables.csv).
struct ThesisPair {
  std::string environment;
  std::string strategy;
  double c_mean, c_var, a_mean, a_var, e_mean, e_frac;
};

std::vector<ThesisPair> thesis_pairs() {
  std::istringstream in(testing::read_file(testing::source_path("tests/data/thesis-tables.csv")));
  std::string line;
  std::getline(in, line);  // header
  std::vector<ThesisPair> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string item;
    while (std::getline(ls, item, ',')) f.push_back(item);
    out.push_back({f[0], f[1], std::stod(f[3]), std::stod(f[4]), std::stod(f[5]), std::stod(f[6]),
                   std::stod(f[7]), std::stod(f[8])});
  }
  return out;
}

/// `v` rounded to a multiple of 2⁻²⁴: sums and means of such values are exact, so that values
/// equal in the thesis stay equal in the database's statistics and distinct ones stay ordered.
double dyadic(double v) {
  return std::round(v * 16777216.0) / 16777216.0;
}

/// 100 tests per pair in the environment "seed-" + the thesis's name (matched by its suffix):
/// completeness and accuracy at m ± d, `exits` tests exiting early at `exit_time`. The mean and
/// variance given are mapped by x ↦ 0.25 + x / 2 (variance / 4) so that m ± d stays in [0, 1]:
/// an increasing affine map keeps every ordering, per environment and pooled.
void add_pair(std::vector<Row>& rows, const std::string& environment, const std::string& strategy,
              double c_mean, double c_var, double a_mean, double a_var, int exits,
              double exit_time) {
  const double dc = dyadic(std::sqrt(c_var / 4.0 * 99.0 / 100.0));
  const double da = dyadic(std::sqrt(a_var / 4.0 * 99.0 / 100.0));
  for (int t = 0; t < 100; ++t) {
    const double sign = t % 2 == 0 ? 1.0 : -1.0;
    rows.push_back({"seed-" + environment, strategy, t, dyadic(0.25 + c_mean / 2.0) + sign * dc,
                    dyadic(0.25 + a_mean / 2.0) + sign * da, t < exits, dyadic(exit_time)});
  }
}

/// reference.csv's rows as fields.
std::vector<std::vector<std::string>> reference_rows(const std::string& path) {
  std::istringstream in(testing::read_file(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "variant,environment,criterion,reference_order,our_order,kendall_tau,same_best");
  std::vector<std::vector<std::string>> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string item;
    while (std::getline(ls, item, ',')) f.push_back(item);
    out.push_back(f);
  }
  return out;
}

TEST(Reference, EveryOrderingOfTheThesisMatchedGivesTauOneAndTheSameBest) {
  testing::TempDir dir;
  std::vector<Row> rows;
  for (const ThesisPair& p : thesis_pairs()) {
    add_pair(rows, p.environment, p.strategy, p.c_mean, p.c_var, p.a_mean, p.a_var,
             static_cast<int>(std::lround(100 * p.e_frac)), p.e_mean);
  }
  write_db(dir.file("match.db"), rows);
  const auto o = run_scout({"report", dir.file("match.db"), "--out", dir.file("out"), "--reference",
                            testing::source_path("tests/data/thesis-tables.csv")});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto lines = reference_rows(dir.file("out/reference.csv"));
  ASSERT_EQ(lines.size(), 4u * 6u);  // three environments and combined, six criteria
  for (const auto& f : lines) {
    ASSERT_EQ(f.size(), 7u);
    EXPECT_EQ(f[0], "");
    EXPECT_EQ(f[3], f[4]) << f[1] << " " << f[2];
    EXPECT_EQ(f[5], "1") << f[1] << " " << f[2];
    EXPECT_EQ(f[6], "1") << f[1] << " " << f[2];
  }
  // Hand-read from Table 5.1: seed-one's completeness, and Table 5.2's tie on c_mean.
  EXPECT_EQ(lines[0][1], "seed-one");
  EXPECT_EQ(lines[0][3], "wall-following>implied-quadrants>random-avoidance>direct-quadrants");
  // The database holds no suite order: environments and strategies in the database's order.
  EXPECT_EQ(lines[12][1], "seed-two");
  EXPECT_EQ(lines[12][2], "c_mean");
  EXPECT_EQ(lines[12][3], "direct-quadrants=implied-quadrants>random-avoidance>wall-following");
  EXPECT_EQ(lines[18][1], "combined");
  EXPECT_NE(testing::read_file(dir.file("out/report.md")).find("## Against the reference"),
            std::string::npos);
}

TEST(Reference, EveryOrderingOfTheThesisReversedGivesTauMinusOne) {
  testing::TempDir dir;
  std::vector<Row> rows;
  // Each criterion mirrored: means 1 − m, variances 0.2 − v, 90 − k early exits at 100 − t.
  for (const ThesisPair& p : thesis_pairs()) {
    add_pair(rows, p.environment, p.strategy, 1.0 - p.c_mean, 0.2 - p.c_var, 1.0 - p.a_mean,
             0.2 - p.a_var, 90 - static_cast<int>(std::lround(100 * p.e_frac)), 100.0 - p.e_mean);
  }
  write_db(dir.file("reversed.db"), rows);
  const auto o = run_scout({"report", dir.file("reversed.db"), "--out", dir.file("out"),
                            "--reference", testing::source_path("tests/data/thesis-tables.csv")});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  int checked = 0;
  for (const auto& f : reference_rows(dir.file("out/reference.csv"))) {
    ASSERT_EQ(f.size(), 7u);
    // Pooled over environments, a mean and a fraction stay mirrored (they pool linearly); a
    // pooled variance (within plus between environments) and e_mean (weighted by the exits)
    // need not, so the combined rows of those are not asserted.
    const bool linear = f[2] == "c_mean" || f[2] == "a_mean" || f[2] == "e_frac";
    if (f[1] == "combined" && !linear) continue;
    EXPECT_EQ(f[5], "-1") << f[1] << " " << f[2] << " " << f[3] << " vs " << f[4];
    EXPECT_EQ(f[6], "0") << f[1] << " " << f[2];
    ++checked;
  }
  EXPECT_EQ(checked, 3 * 6 + 3);
}

}  // namespace
}  // namespace scout

namespace scout {
namespace {

/// A suite of `environments` (seed environment stems) and `strategies`, in that order, one test
/// of 2 s each, written into `dir` as NAME.xml.
std::string order_suite(testing::TempDir& dir, const std::string& name,
                        const std::vector<std::string>& environments,
                        const std::vector<std::string>& strategies) {
  std::string text = "<suite name=\"order\"><base file=\"" +
                     testing::source_path("configs/example.xml") +
                     "\"/><tests>1</tests><runtime>2</runtime><environments>";
  for (const std::string& e : environments) {
    text += "<environment file=\"" + testing::source_path("configs/environments/" + e + ".xml") +
            "\"/>";
  }
  text += "</environments><strategies>";
  for (const std::string& s : strategies) text += "<strategy>" + s + "</strategy>";
  text += "</strategies></suite>";
  const std::string path = dir.file(name + ".xml");
  std::ofstream(path) << text;
  return path;
}

TEST(Report, SuiteOrderAndNoStaleFigures) {
  testing::TempDir dir;
  const std::string suite =
      order_suite(dir, "s", {"seed-two", "seed-one"}, {"wall-following", "direct-quadrants"});
  ASSERT_EQ(run_scout({"batch", suite, "--db", dir.file("a.db")}).exit_code, 0);
  ASSERT_EQ(run_scout({"report", dir.file("a.db"), "--out", dir.file("out")}).exit_code, 0);
  const std::string md = testing::read_file(dir.file("out/report.md"));
  // The suite's order, not the alphabet's: seed-two before seed-one, wall-following first.
  ASSERT_NE(md.find("## Environment seed-two"), std::string::npos);
  EXPECT_LT(md.find("## Environment seed-two"), md.find("## Environment seed-one"));
  EXPECT_LT(md.find("| wall-following |"), md.find("| direct-quadrants |"));
  const std::string csv = testing::read_file(dir.file("out/stats.csv"));
  EXPECT_LT(csv.find("seed-two,,wall-following"), csv.find("seed-two,,direct-quadrants"));
  EXPECT_LT(csv.find("seed-two,"), csv.find("seed-one,"));
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/scatter-seed-one.png")));
  // The same folder for a database of seed-two alone: seed-one's figures go, other files stay.
  { std::ofstream(dir.file("out/notes.txt")) << "mine\n"; }
  const std::string two = order_suite(dir, "t", {"seed-two"}, {"wall-following"});
  ASSERT_EQ(run_scout({"batch", two, "--db", dir.file("b.db")}).exit_code, 0);
  ASSERT_EQ(run_scout({"report", dir.file("b.db"), "--out", dir.file("out")}).exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/scatter-seed-one.png")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/scatter-seed-one.svg")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/scatter-seed-two.png")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/notes.txt")));
}

}  // namespace
}  // namespace scout
