#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/run_record.h"
#include "io/error.h"

struct sqlite3;
struct sqlite3_stmt;

// The results database (docs/evaluation.md, "The results database"): table `runs`, one row per
// test with the columns of the run schema, primary key (variant, environment, strategy, test)
// since version 3 (before it, without the variant); table `meta` (key, value) recording what
// defines the configuration; the schema version in PRAGMA user_version. The only code that
// talks to SQLite.

namespace scout::results {

/// The `meta` table: what a database's rows are results of.
using Meta = std::map<std::string, std::string>;

/// A failure of SQLite on a database file: reported as bad input (exit 2) with the file.
class DbError : public io::InputError {
 public:
  DbError(const std::string& file, const std::string& message) : io::InputError(file, 0, message) {}
};

/// A prepared statement, finalised on destruction.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& file, const char* sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void bind(int index, std::int64_t v);
  void bind(int index, double v);
  void bind(int index, const std::string& v);
  void bind_null(int index);
  /// Steps once: true while a row is available.
  bool step();
  void reset();
  std::int64_t int64(int column) const;
  double real(int column) const;
  std::string text(int column) const;
  bool is_null(int column) const;
  /// SQLITE_INTEGER, SQLITE_FLOAT, SQLITE_TEXT, SQLITE_BLOB or SQLITE_NULL.
  int type(int column) const;

 private:
  sqlite3* db_;
  std::string file_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// The `CREATE TABLE runs` statement of `schema`.
std::string runs_ddl(const RunSchema& schema = run_schema());

/// The Markdown table of the `runs` columns of `schema` (docs/evaluation.md holds it; a test checks
/// that it does).
std::string schema_markdown(const RunSchema& schema = run_schema());

/// One sample of one test's series (the `series` table, docs/formats.md).
struct SeriesRow {
  std::string environment;
  std::string strategy;
  std::int64_t test = 0;
  MapSample sample;
  std::string variant;  ///< "" without sweeps (and in a database before version 3).
};

/// One connection to a results database. Not thread-safe: each thread opens its own.
class ResultsDb {
 public:
  enum class Mode { read_only, create };
  /// Opens `path`. With Mode::create it creates the file and the tables when missing (WAL mode)
  /// and migrates an older database to schema_version(schema); read-only, an older database is
  /// read as it is (columns added since read as NULL). Throws DbError when the file is missing
  /// (read-only), is not a Scout results database, has a newer version than `schema`, or cannot
  /// be migrated.
  ResultsDb(std::string path, Mode mode, const RunSchema& schema = run_schema());
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  const std::string& path() const { return path_; }
  sqlite3* handle() { return db_; }
  /// The schema version of the file (after any migration); 1 for a file made before versions.
  int version() const { return version_; }
  /// The columns of `runs` in the file.
  const std::vector<std::string>& columns() const { return columns_; }

  /// The meta table (empty for a database that has never been used or has no meta table).
  Meta meta();
  /// Writes `meta` (all keys) in one transaction.
  void set_meta(const Meta& meta);
  /// Inserts `rows` in one transaction; a row already present is an error (DbError).
  void insert(const std::vector<RunRecord>& rows);
  /// Every row, ordered by (variant, environment, strategy, test), with the schema's fields (or
  /// only `fields` and the identity when given). Checks each value read against the schema (numbers
  /// of the right type, bounds, booleans 0 or 1, a field NULL exactly when its present_iff flag
  /// is 0) and throws DbError "runs row (ENV, STRATEGY, test N): what is wrong" otherwise.
  std::vector<RunRecord> rows(const std::vector<std::string>& fields = {});
  /// Every row of the `series` table, ordered by (variant, environment, strategy, test, time),
  /// checked (times non-negative, fractions in [0, 1]); none for a database before version 2.
  std::vector<SeriesRow> series();
  /// The distinct non-NULL suite names of `runs`, sorted.
  std::vector<std::string> suites();
  std::int64_t count();
  /// SQLite's quick integrity check: nullopt when the file is sound, else its first finding.
  std::optional<std::string> damage();
  /// Runs one SQL statement without results.
  void exec(const char* sql);

 private:
  void migrate(int from);
  void read_columns();

  std::string path_;
  RunSchema schema_;
  sqlite3* db_ = nullptr;
  int version_ = 0;
  std::vector<std::string> columns_;
};

/// The meta keys that must agree for two databases to hold results of one configuration.
inline const char* const kIdentityKeys[] = {"format", "configuration", "suite", "runtime",
                                            "scout_version"};

/// One line saying how `have` (of `file`) differs from `want`, or nullopt when they agree on
/// every identity key.
std::optional<std::string> meta_mismatch(const Meta& have, const Meta& want);

/// Combines the databases `inputs` into `output` (docs/evaluation.md, "scout merge"), copying
/// every column of `schema` the inputs have. All must hold results of one configuration and no
/// (environment, strategy, test) twice; otherwise DbError and `output` is left as it was. The
/// result is written to a temporary file and renamed into place. Returns the rows written.
std::int64_t merge_databases(const std::string& output, const std::vector<std::string>& inputs,
                             const RunSchema& schema = run_schema());

}  // namespace scout::results
