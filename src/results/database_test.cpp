// The run schema reaching --json and the database, versions and migrations of the results
// database, and the committed database of the release before versions (tests/data).
#include "results/database.h"

#include <gtest/gtest.h>

#include <sqlite3.h>
#include <unistd.h>
#include <algorithm>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "results/json.h"

namespace scout::results {
namespace {

namespace fs = std::filesystem;

/// A fresh directory, removed at the end of the test.
class Scratch {
 public:
  Scratch() {
    path_ = fs::temp_directory_path() /
            ("scout-results-test-" + std::to_string(::getpid()) + "-" + std::to_string(next_++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Scratch() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// A copy of the committed database made by the release before schema versions.
  std::string v1_copy(const std::string& name) const {
    const std::string to = file(name);
    fs::copy_file(std::string(SCOUT_SOURCE_DIR) + "/tests/data/results-v1.db", to);
    return to;
  }

 private:
  static inline int next_ = 0;
  fs::path path_;
};

void sql(const std::string& path, const std::string& statement) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  EXPECT_EQ(sqlite3_exec(db, statement.c_str(), nullptr, nullptr, &error), SQLITE_OK) << error;
  sqlite3_free(error);
  sqlite3_close(db);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const DbError& e) {
    return e.located();
  }
  return "(no error)";
}

/// Values of the test-only field, by test: where its setter stores what the database returns.
std::map<std::int64_t, double>& stored() {
  static std::map<std::int64_t, double> values;
  return values;
}

/// Scout's schema and a test-only metric added at the version after Scout's: twice the path
/// length, a mean.
RunSchema extended() {
  RunSchema schema = run_schema();
  RunField f;
  f.name = "test_metric";
  f.type = FieldType::real;
  f.unit = "units";
  f.nullable = true;
  f.summary = Summary::mean_ci;
  f.key = "t";
  f.since = schema_version(run_schema()) + 1;
  f.doc = "a metric only the tests know";
  f.get = [](const RunRecord& r) { return FieldValue(2.0 * r.path_length); };
  f.set = [](RunRecord& r, const FieldValue& v) {
    if (const double* x = std::get_if<double>(&v)) stored()[r.test] = *x;
  };
  schema.push_back(std::move(f));
  return schema;
}

RunRecord record(std::int64_t test, bool early) {
  RunRecord r;
  r.suite = "s";
  r.environment = "e";
  r.strategy = "x";
  r.test = test;
  r.seed = 0xfedcba9876543210ull + static_cast<std::uint64_t>(test);  // above 2^63
  r.runtime = 120;
  r.completeness = 0.25 + 0.125 * static_cast<double>(test);
  r.accuracy = 0.5;
  r.early_exit = early;
  r.exit_time = early ? 42.5 : 0.0;
  r.sim_time = early ? 42.5 : 120.0;
  r.steps = 7200;
  r.collisions = 3;
  r.path_length = 10.0 + static_cast<double>(test);
  r.wall_seconds = 0.25;
  return r;
}

std::vector<std::string> columns(const std::string& path) {
  static const RunSchema schema = extended();
  ResultsDb db(path, ResultsDb::Mode::read_only, schema);
  return db.columns();
}

TEST(RunJson, TodaysKeysOrderAndNumbers) {
  RunRecord r = record(1, true);
  r.seed = 3894889780386334183ull;
  r.completeness = 0.1;
  r.path_length = 266.47755455742094;
  EXPECT_EQ(run_json(r),
            R"({"completeness":0.1,"accuracy":0.5,"early_exit":true,"exit_time":42.5,)"
            R"("sim_time":42.5,"steps":7200,"collisions":3,"path_length":266.47755455742094,)"
            R"("seed":3894889780386334183,"coverage":0,"t50":null,"t90":null,"t99":null,)"
            R"("ate":0,"ate_smoothed":0,"map_f1":0,"map_precision":0,"map_recall":0,)"
            R"("occupancy_f1":null,"free_f1":null,"exit_reason":"stuck"})");
  r.early_exit = false;
  r.seed = 0xffffffffffffffffull;
  EXPECT_NE(run_json(r).find(R"("early_exit":false,"exit_time":null,)"), std::string::npos);
  EXPECT_NE(run_json(r).find(R"("seed":18446744073709551615,)"), std::string::npos);
  r.t90 = 61.25;
  EXPECT_NE(run_json(r).find(R"("t90":61.25,"t99":null,)"), std::string::npos);
}

TEST(RunSchemaTest, AFieldReachesJsonAndTheDatabase) {
  const RunSchema schema = extended();
  EXPECT_EQ(schema_version(run_schema()), 3);
  EXPECT_EQ(schema_version(schema), 4);
  // --json: the new key last, after the seed.
  const std::string json = run_json(record(0, false), schema);
  EXPECT_NE(json.find(R"(,"exit_reason":null,"test_metric":20})"), std::string::npos) << json;
  // The DDL and a round trip through a new database.
  EXPECT_NE(runs_ddl(schema).find("  test_metric REAL,\n"), std::string::npos);
  Scratch dir;
  const std::string path = dir.file("new.db");
  stored().clear();
  {
    ResultsDb db(path, ResultsDb::Mode::create, schema);
    EXPECT_EQ(db.version(), 4);
    db.insert({record(0, false), record(1, true)});
  }
  EXPECT_EQ(columns(path).back(), "test_metric");
  ResultsDb db(path, ResultsDb::Mode::read_only, schema);
  const std::vector<RunRecord> rows = db.rows();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(stored(), (std::map<std::int64_t, double>{{0, 20.0}, {1, 22.0}}));
  // Every field of Scout's schema round-trips exactly.
  for (const RunRecord& r : rows) {
    const RunRecord want = record(r.test, r.test == 1);
    for (const RunField& f : run_schema()) EXPECT_EQ(f.get(r), f.get(want)) << f.name;
  }
}

TEST(RunSchemaTest, TheOldDatabaseIsReadAsItIs) {
  Scratch dir;
  const std::string path = dir.v1_copy("v1.db");
  ResultsDb db(path, ResultsDb::Mode::read_only);
  EXPECT_EQ(db.version(), 1);
  const std::vector<RunRecord> rows = db.rows();
  ASSERT_EQ(rows.size(), 3u);
  // What `scout run configs/example.xml --runtime 2 --test I --json` of that release printed.
  const std::uint64_t seeds[] = {3894889780386334183ull, 110810029643585747ull,
                                 3821958092457198005ull};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(rows[i].suite, "example");
    EXPECT_EQ(rows[i].environment, "example");
    EXPECT_EQ(rows[i].strategy, "random-walk");
    EXPECT_EQ(rows[i].test, static_cast<std::int64_t>(i));
    EXPECT_EQ(rows[i].seed, seeds[i]);
    EXPECT_EQ(rows[i].steps, 120u);
    EXPECT_EQ(rows[i].sim_time, 2.0);
    EXPECT_FALSE(rows[i].early_exit);
  }
  EXPECT_EQ(db.meta().at("format"), "scout-results 1");
  // Read-only, a column added since reads as NULL: the setter is never called.
  stored().clear();
  ResultsDb extended_db(path, ResultsDb::Mode::read_only, extended());
  EXPECT_EQ(extended_db.version(), 1);
  EXPECT_EQ(extended_db.rows().size(), 3u);
  EXPECT_TRUE(stored().empty());
}

TEST(RunSchemaTest, OpeningTheOldDatabaseForWritingMigratesIt) {
  Scratch dir;
  const std::string path = dir.v1_copy("v1.db");
  const std::vector<std::string> before = columns(path);
  {
    ResultsDb db(path, ResultsDb::Mode::create, extended());
    EXPECT_EQ(db.version(), 4);
    db.insert({record(0, false)});
  }
  // Version 2's columns (the ground truth), version 3's (variant, the occupancy scores,
  // exit_reason), then the test's.
  std::vector<std::string> truth_columns;
  for (const RunField& f : run_schema()) {
    if (f.since >= 2 && f.name != "variant") truth_columns.push_back(f.name);
  }
  truth_columns.push_back("variant");  // the key's column comes last (docs/formats.md)
  std::vector<std::string> want = before;
  want.insert(want.end(), truth_columns.begin(), truth_columns.end());
  want.push_back("test_metric");
  EXPECT_EQ(columns(path), want);
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(raw,
                               "SELECT (SELECT user_version FROM pragma_user_version), "
                               "count(*), count(test_metric), sum(test_metric) FROM runs",
                               -1, &s, nullptr),
            SQLITE_OK);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(s, 0), 4);
  EXPECT_EQ(sqlite3_column_int(s, 1), 4);  // three old rows and the new one
  EXPECT_EQ(sqlite3_column_int(s, 2), 1);  // the old rows have NULL
  EXPECT_EQ(sqlite3_column_double(s, 3), 20.0);
  sqlite3_finalize(s);
  sqlite3_close(raw);
  // With Scout's schema, opening for writing adds versions 2's and 3's columns, NULL in the old
  // rows.
  const std::string plain = dir.v1_copy("plain.db");
  { ResultsDb db(plain, ResultsDb::Mode::create); }
  std::vector<std::string> plain_want = before;
  plain_want.insert(plain_want.end(), truth_columns.begin(), truth_columns.end());
  EXPECT_EQ(columns(plain), plain_want);
  ResultsDb db(plain, ResultsDb::Mode::read_only);
  EXPECT_EQ(db.version(), 3);
  for (const RunRecord& r : db.rows()) {
    EXPECT_EQ(r.coverage, 0.0);  // NULL: never set, and said to be unknown
    EXPECT_NE(std::find(r.unknown.begin(), r.unknown.end(), "coverage"), r.unknown.end());
    EXPECT_EQ(std::find(r.unknown.begin(), r.unknown.end(), "completeness"), r.unknown.end());
    EXPECT_EQ(r.variant, "");  // the old rows are of no sweep
  }
}

TEST(RunSchemaTest, ANewerDatabaseIsRefused) {
  Scratch dir;
  const std::string path = dir.v1_copy("newer.db");
  sql(path, "PRAGMA user_version = 7");
  const std::string want =
      path +
      ": the database has schema version 7, newer than this Scout knows (3): use a newer "
      "Scout";
  EXPECT_EQ(error_of([&] { ResultsDb db(path, ResultsDb::Mode::read_only); }), want);
  EXPECT_EQ(error_of([&] { ResultsDb db(path, ResultsDb::Mode::create); }), want);
  sql(path, "PRAGMA user_version = 4");
  EXPECT_EQ(error_of([&] { ResultsDb db(path, ResultsDb::Mode::create, extended()); }),
            "(no error)");
}

TEST(RunSchemaTest, AnotherProgramsDatabaseIsNeitherWrittenNorStamped) {
  Scratch dir;
  const std::string path = dir.file("other.db");
  sql(path, "CREATE TABLE contacts (name TEXT); CREATE INDEX by_name ON contacts (name)");
  const auto tables = [&] {
    std::string out;
    sqlite3* db = nullptr;
    sqlite3_open(path.c_str(), &db);
    sqlite3_exec(
        db, "SELECT name FROM sqlite_master UNION ALL SELECT user_version FROM pragma_user_version",
        [](void* o, int, char** v, char**) {
          *static_cast<std::string*>(o) += std::string(v[0]) + ";";
          return 0;
        },
        &out, nullptr);
    sqlite3_close(db);
    return out;
  };
  const std::string before = tables();
  EXPECT_EQ(before, "contacts;by_name;0;");
  EXPECT_EQ(error_of([&] { ResultsDb db(path, ResultsDb::Mode::create); }),
            path +
                ": not a Scout results database: it has no table 'runs' but holds by_name, "
                "contacts; use another --db");
  EXPECT_EQ(tables(), before);
  sql(path, "CREATE TABLE a (x); CREATE TABLE b (x); CREATE TABLE c (x)");
  EXPECT_EQ(error_of([&] { ResultsDb db(path, ResultsDb::Mode::create); }),
            path +
                ": not a Scout results database: it has no table 'runs' but holds a, b, by_name, "
                "…; use another --db");
  const std::string stamped = dir.file("stamped.db");
  sql(stamped, "PRAGMA user_version = 12");
  EXPECT_EQ(error_of([&] { ResultsDb db(stamped, ResultsDb::Mode::create); }),
            stamped +
                ": not a Scout results database: it has no table 'runs' but user_version 12; "
                "use another --db");
  // An empty SQLite file becomes a results database.
  const std::string empty = dir.file("empty.db");
  sql(empty, "CREATE TABLE t (x); DROP TABLE t");
  EXPECT_EQ(error_of([&] { ResultsDb db(empty, ResultsDb::Mode::create); }), "(no error)");
}

TEST(RunSchemaTest, AFailedMigrationSaysWhyAndChangesNothing) {
  Scratch dir;
  const std::string path = dir.v1_copy("v1.db");
  // A broken schema (the same column twice) fails on the second ALTER TABLE: the first is rolled
  // back with it.
  RunSchema schema = extended();
  schema.push_back(schema.back());
  const std::string message =
      error_of([&] { ResultsDb db(path, ResultsDb::Mode::create, schema); });
  EXPECT_EQ(message.rfind(path + ": cannot migrate the results database from schema version 1 to "
                                 "4: ",
                          0),
            0u)
      << message;
  EXPECT_EQ(columns(path).size(), 15u);
  ResultsDb db(path, ResultsDb::Mode::read_only);
  EXPECT_EQ(db.version(), 1);
}

TEST(RunSchemaTest, MergeCopiesEveryColumnOfTheSchema) {
  Scratch dir;
  const RunSchema schema = extended();
  const Meta meta = {{"format", "scout-results 1"}, {"configuration", "c"}};
  const std::string a = dir.file("a.db");
  const std::string b = dir.file("b.db");
  {
    ResultsDb db(a, ResultsDb::Mode::create, schema);
    db.set_meta(meta);
    db.insert({record(0, false)});
    ResultsDb other(b, ResultsDb::Mode::create, schema);
    other.set_meta(meta);
    other.insert({record(1, true)});
  }
  EXPECT_EQ(merge_databases(dir.file("out.db"), {a, b}, schema), 2);
  stored().clear();
  ResultsDb out(dir.file("out.db"), ResultsDb::Mode::read_only, schema);
  const std::vector<RunRecord> rows = out.rows();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(stored(), (std::map<std::int64_t, double>{{0, 20.0}, {1, 22.0}}));
  for (const RunRecord& r : rows) {
    const RunRecord want = record(r.test, r.test == 1);
    for (const RunField& f : run_schema()) EXPECT_EQ(f.get(r), f.get(want)) << f.name;
  }
  // An old input (no test_metric column) merges with NULL there.
  const std::string old = dir.v1_copy("old.db");
  stored().clear();
  EXPECT_EQ(merge_databases(dir.file("old-out.db"), {old}, schema), 3);
  ResultsDb merged(dir.file("old-out.db"), ResultsDb::Mode::read_only, schema);
  EXPECT_EQ(merged.version(), 4);
  EXPECT_EQ(merged.rows().size(), 3u);
  EXPECT_TRUE(stored().empty());
}

TEST(RunSchemaTest, MigratingToVersion3PutsTheVariantIntoTheKeys) {
  Scratch dir;
  const std::string path = dir.v1_copy("v2.db");
  { ResultsDb db(path, ResultsDb::Mode::create, schema_up_to(run_schema(), 2)); }
  // A version 2 file's series table, without the variant.
  sql(path,
      "DROP TABLE series; CREATE TABLE series (environment TEXT NOT NULL, strategy TEXT NOT NULL, "
      "test INTEGER NOT NULL, time REAL NOT NULL, completeness REAL NOT NULL, accuracy REAL NOT "
      "NULL, coverage REAL NOT NULL, PRIMARY KEY (environment, strategy, test, time)) WITHOUT "
      "ROWID; INSERT INTO series VALUES ('example', 'random-walk', 0, 1.0, 0.25, 0.5, 0.125)");
  ASSERT_EQ(ResultsDb(path, ResultsDb::Mode::read_only).version(), 2);
  ResultsDb db(path, ResultsDb::Mode::create);
  EXPECT_EQ(db.version(), 3);
  const std::vector<RunRecord> old_rows = db.rows();
  ASSERT_EQ(old_rows.size(), 3u);
  for (const RunRecord& r : old_rows) EXPECT_EQ(r.variant, "");
  const std::vector<SeriesRow> old_series = db.series();
  ASSERT_EQ(old_series.size(), 1u);
  EXPECT_EQ(old_series[0].variant, "");
  EXPECT_EQ(old_series[0].sample.coverage, 0.125);
  // The same (environment, strategy, test) in another variant is another row; in the same
  // variant it is refused.
  RunRecord r = old_rows[0];
  r.variant = "robot.noise=0.05";
  r.series = {{1.0, 0.5, 0.5, 0.25}};
  db.insert({r});
  EXPECT_EQ(db.count(), 4);
  EXPECT_EQ(db.series().size(), 2u);
  EXPECT_NE(error_of([&] { db.insert({r}); }), "(no error)");
  EXPECT_EQ(db.count(), 4);
}

TEST(RunSchemaTest, TheDocsListTheSchema) {
  std::ifstream in(std::string(SCOUT_SOURCE_DIR) + "/docs/evaluation.md");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(schema_markdown()), std::string::npos)
      << "docs/evaluation.md must hold this table:\n"
      << schema_markdown();
}

}  // namespace
}  // namespace scout::results

namespace scout::results {
namespace {

TEST(MergeTemporary, ASymlinkPlantedAtThePredictableNameIsNeitherFollowedNorReplaced) {
  Scratch dir;
  const Meta meta = {{"format", "scout-results 1"}, {"configuration", "c"}};
  const std::string in = dir.file("in.db");
  {
    ResultsDb db(in, ResultsDb::Mode::create);
    db.set_meta(meta);
    db.insert({record(0, false), record(1, true)});
  }
  // The name merge used to write (".OUT.merge-PID"), planted as a link to a file it must not
  // touch.
  const std::string victim = dir.file("victim.txt");
  { std::ofstream(victim) << "precious\n"; }
  const std::string planted = dir.file(".out.db.merge-" + std::to_string(::getpid()));
  fs::create_symlink(victim, planted);
  EXPECT_EQ(merge_databases(dir.file("out.db"), {in}), 2);
  std::ifstream read(victim);
  std::stringstream text;
  text << read.rdbuf();
  EXPECT_EQ(text.str(), "precious\n");
  EXPECT_TRUE(fs::is_symlink(planted));
  EXPECT_EQ(ResultsDb(dir.file("out.db"), ResultsDb::Mode::read_only).count(), 2);
  // Nothing else is left beside the output: the link, the victim, the input and the output.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.file(""))) ++files;
  EXPECT_EQ(files, 4u);
}

}  // namespace
}  // namespace scout::results
