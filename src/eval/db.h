#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/error.h"

struct sqlite3;
struct sqlite3_stmt;

// The results database of SPEC 5.3: table `runs`, one row per test, primary key (environment,
// strategy, test), and table `meta` (key, value) recording what defines the configuration.

namespace scout::eval {

/// One row of `runs`. `seed` is stored as the signed 64-bit integer with the same bits.
struct RunRow {
  std::string suite;
  std::string environment;
  std::string strategy;
  std::int64_t test = 0;
  std::uint64_t seed = 0;
  double runtime = 0.0;
  double sim_time = 0.0;
  double completeness = 0.0;
  double accuracy = 0.0;
  bool early_exit = false;
  std::optional<double> exit_time;  ///< NULL unless early_exit.
  std::int64_t steps = 0;
  std::int64_t collisions = 0;
  double path_length = 0.0;
  double wall_seconds = 0.0;
};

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

 private:
  sqlite3* db_;
  std::string file_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// One connection to a results database. Not thread-safe: each thread opens its own.
class ResultsDb {
 public:
  enum class Mode { read_only, create };
  /// Opens `path`; with Mode::create it creates the file and the schema when missing, in WAL
  /// mode. Throws DbError when the file is not a Scout results database.
  ResultsDb(std::string path, Mode mode);
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  const std::string& path() const { return path_; }
  sqlite3* handle() { return db_; }

  /// The meta table (empty for a database that has never been used).
  Meta meta();
  /// Writes `meta` (all keys) in one transaction.
  void set_meta(const Meta& meta);
  /// Inserts `rows` in one transaction; a row already present is an error (DbError).
  void insert(const std::vector<RunRow>& rows);
  /// Every row, ordered by (environment, strategy, test).
  std::vector<RunRow> rows();
  std::int64_t count();
  /// Runs one SQL statement without results.
  void exec(const char* sql);

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

/// The meta keys that must agree for two databases to hold results of one configuration.
inline const char* const kIdentityKeys[] = {"format", "configuration", "suite", "runtime",
                                            "scout_version"};

/// One line saying how `have` (of `file`) differs from `want`, or nullopt when they agree on
/// every identity key.
std::optional<std::string> meta_mismatch(const Meta& have, const Meta& want);

/// Combines the databases `inputs` into `output` (SPEC 4 `merge`). All must hold results of one
/// configuration and no (environment, strategy, test) twice; otherwise DbError and `output` is
/// left as it was. The result is written to a temporary file and renamed into place. Returns the
/// number of rows written.
std::int64_t merge_databases(const std::string& output, const std::vector<std::string>& inputs);

}  // namespace scout::eval
