#include "report/runs_db.h"

#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "io/error.h"

namespace scout::report {
namespace {

struct CloseDb {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct Finalize {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Db = std::unique_ptr<sqlite3, CloseDb>;
using Statement = std::unique_ptr<sqlite3_stmt, Finalize>;

Db open_read_only(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw io::InputError(path, 0, "no such database file");
  }
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
  Db db(raw);
  if (rc != SQLITE_OK) {
    throw io::InputError(path, 0, std::string("cannot open database: ") + sqlite3_errstr(rc));
  }
  // A batch may be writing the database: wait for its transaction rather than fail at once.
  sqlite3_busy_timeout(db.get(), 10000);
  return db;
}

Statement prepare(sqlite3* db, const std::string& path, const char* sql) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &raw, nullptr) != SQLITE_OK) {
    throw io::InputError(path, 0, std::string("cannot read the database: ") + sqlite3_errmsg(db));
  }
  return Statement(raw);
}

void require_runs_table(sqlite3* db, const std::string& path) {
  const Statement s =
      prepare(db, path, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'runs'");
  const int rc = sqlite3_step(s.get());
  if (rc == SQLITE_DONE) throw io::InputError(path, 0, "the database has no table 'runs'");
  if (rc != SQLITE_ROW) {
    throw io::InputError(path, 0, std::string("cannot read the database: ") + sqlite3_errmsg(db));
  }
}

std::string text_column(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}

/// A REAL or INTEGER column as a double; anything else (NULL, text, blob) is not a number.
bool number_column(sqlite3_stmt* s, int i, double& out) {
  const int type = sqlite3_column_type(s, i);
  if (type != SQLITE_FLOAT && type != SQLITE_INTEGER) return false;
  out = sqlite3_column_double(s, i);
  return std::isfinite(out);
}

}  // namespace

std::vector<stats::RunRow> read_runs(const std::string& path) {
  const Db db = open_read_only(path);
  require_runs_table(db.get(), path);
  const Statement s =
      prepare(db.get(), path,
              "SELECT environment, strategy, test, completeness, accuracy, "
              "early_exit, exit_time FROM runs ORDER BY environment, strategy, test");
  std::vector<stats::RunRow> rows;
  for (;;) {
    const int rc = sqlite3_step(s.get());
    if (rc == SQLITE_DONE) break;
    if (rc != SQLITE_ROW) {
      throw io::InputError(path, 0,
                           std::string("cannot read the runs table: ") + sqlite3_errmsg(db.get()));
    }
    stats::RunRow r;
    r.environment = text_column(s.get(), 0);
    r.strategy = text_column(s.get(), 1);
    r.test = sqlite3_column_int(s.get(), 2);
    const std::string where = "runs row (" + r.environment + ", " + r.strategy + ", test " +
                              std::to_string(r.test) + "): ";
    if (r.environment.empty() || r.strategy.empty()) {
      throw io::InputError(path, 0, where + "empty environment or strategy");
    }
    if (!number_column(s.get(), 3, r.completeness) || r.completeness < 0 || r.completeness > 1) {
      throw io::InputError(path, 0, where + "completeness must be a number in [0, 1]");
    }
    if (!number_column(s.get(), 4, r.accuracy) || r.accuracy < 0 || r.accuracy > 1) {
      throw io::InputError(path, 0, where + "accuracy must be a number in [0, 1]");
    }
    double early = 0;
    if (!number_column(s.get(), 5, early) || (early != 0 && early != 1)) {
      throw io::InputError(path, 0, where + "early_exit must be 0 or 1");
    }
    r.early_exit = early == 1;
    const bool has_time = sqlite3_column_type(s.get(), 6) != SQLITE_NULL;
    if (r.early_exit != has_time) {
      throw io::InputError(path, 0,
                           where + (r.early_exit ? "exit_time is NULL for an early exit"
                                                 : "exit_time is set but early_exit is 0"));
    }
    if (has_time && (!number_column(s.get(), 6, r.exit_time) || r.exit_time < 0)) {
      throw io::InputError(path, 0, where + "exit_time must be a non-negative number");
    }
    rows.push_back(std::move(r));
  }
  if (rows.empty()) throw io::InputError(path, 0, "the runs table has no rows");
  return rows;
}

std::vector<std::string> read_suites(const std::string& path) {
  const Db db = open_read_only(path);
  require_runs_table(db.get(), path);
  const Statement s =
      prepare(db.get(), path, "SELECT DISTINCT suite FROM runs WHERE suite IS NOT NULL ORDER BY 1");
  std::vector<std::string> out;
  while (sqlite3_step(s.get()) == SQLITE_ROW) out.push_back(text_column(s.get(), 0));
  return out;
}

}  // namespace scout::report
