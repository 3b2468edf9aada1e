#include "results/database.h"

#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "io/atomic_file.h"

namespace scout::results {

namespace {

namespace fs = std::filesystem;

// The tables beside `runs`: meta, and (since version 2) each test's per-second series, keyed by
// the variant too since version 3.
constexpr const char* kMetaDdl = R"sql(
CREATE TABLE IF NOT EXISTS meta (
  key TEXT PRIMARY KEY NOT NULL,
  value TEXT NOT NULL
);
)sql";

/// The `series` table under the name `table`.
std::string series_ddl(const std::string& table) {
  return "CREATE TABLE IF NOT EXISTS " + table + R"sql( (
  variant TEXT NOT NULL DEFAULT '',
  environment TEXT NOT NULL,
  strategy TEXT NOT NULL,
  test INTEGER NOT NULL,
  time REAL NOT NULL,
  completeness REAL NOT NULL,
  accuracy REAL NOT NULL,
  coverage REAL NOT NULL,
  PRIMARY KEY (variant, environment, strategy, test, time)
) WITHOUT ROWID;
)sql";
}

/// The version that made the variant part of the key of `runs` and `series`.
constexpr int kVariantVersion = 3;

[[noreturn]] void fail(sqlite3* db, const std::string& file, const std::string& doing) {
  throw DbError(file, doing + ": " + (db != nullptr ? sqlite3_errmsg(db) : "out of memory"));
}

const char* sql_type(FieldType t) {
  switch (t) {
    case FieldType::real:
      return "REAL";
    case FieldType::text:
      return "TEXT";
    case FieldType::integer:
    case FieldType::unsigned_integer:
    case FieldType::boolean:
      break;
  }
  return "INTEGER";
}

/// A column's definition: name, type, NOT NULL unless nullable, booleans checked. The variant
/// is part of the key: never NULL, '' in rows written before it existed.
std::string column_definition(const RunField& f, bool added_later) {
  if (f.name == "variant") return "variant TEXT NOT NULL DEFAULT ''";
  std::string s = f.name + " " + sql_type(f.type);
  // A column added to existing rows must accept NULL for them.
  if (!f.nullable && !added_later && f.since <= 1) s += " NOT NULL";
  if (f.type == FieldType::boolean) s += " CHECK (" + f.name + " IN (0, 1))";
  return s;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// What a value of `f` must be, for messages: "a number in [0, 1]", "a non-negative number".
std::string expectation(const RunField& f) {
  if (f.min && f.max)
    return "a number in [" + number_text(*f.min) + ", " + number_text(*f.max) + "]";
  if (f.min && *f.min == 0.0) return "a non-negative number";
  if (f.min) return "a number ≥ " + number_text(*f.min);
  if (f.max) return "a number ≤ " + number_text(*f.max);
  return "a finite number";
}

/// Binds `v` at `index` (an unsigned integer as the signed one with the same bits).
void bind_value(Statement& s, int index, const FieldValue& v) {
  if (std::holds_alternative<std::monostate>(v)) {
    s.bind_null(index);
  } else if (const auto* i = std::get_if<std::int64_t>(&v)) {
    s.bind(index, *i);
  } else if (const auto* u = std::get_if<std::uint64_t>(&v)) {
    s.bind(index, static_cast<std::int64_t>(*u));  // the same bits
  } else if (const auto* d = std::get_if<double>(&v)) {
    s.bind(index, *d);
  } else if (const auto* b = std::get_if<bool>(&v)) {
    s.bind(index, std::int64_t{*b ? 1 : 0});
  } else {
    s.bind(index, std::get<std::string>(v));
  }
}

/// Reads column `c` as a value of `f`, checking it; throws DbError(path, where + why).
FieldValue read_value(const Statement& s, int c, const RunField& f, const std::string& path,
                      const std::string& where) {
  const int type = s.type(c);
  if (type == SQLITE_NULL) {
    if (f.nullable || f.type == FieldType::text) {
      return f.type == FieldType::text && !f.nullable ? FieldValue(std::string()) : FieldValue();
    }
    // A column added by a migration is NULL in the rows written before it: unknown.
    if (f.since > 1) return FieldValue();
  }
  switch (f.type) {
    case FieldType::text:
      return s.text(c);
    case FieldType::integer:
      if (type != SQLITE_INTEGER) throw DbError(path, where + f.name + " must be an integer");
      return s.int64(c);
    case FieldType::unsigned_integer:
      if (type != SQLITE_INTEGER) throw DbError(path, where + f.name + " must be an integer");
      return static_cast<std::uint64_t>(s.int64(c));
    case FieldType::boolean: {
      const double v = s.real(c);
      if ((type != SQLITE_INTEGER && type != SQLITE_FLOAT) || (v != 0 && v != 1)) {
        throw DbError(path, where + f.name + " must be 0 or 1");
      }
      return v == 1;
    }
    case FieldType::real:
      break;
  }
  const double v = s.real(c);
  if ((type != SQLITE_INTEGER && type != SQLITE_FLOAT) || !std::isfinite(v) ||
      (f.min && v < *f.min) || (f.max && v > *f.max)) {
    throw DbError(path, where + f.name + " must be " + expectation(f));
  }
  return v;
}

}  // namespace

namespace {

/// The `runs` table of `schema` under the name `table`.
std::string runs_ddl_named(const RunSchema& schema, const std::string& table) {
  std::string s = "CREATE TABLE IF NOT EXISTS " + table + " (\n";
  for (const RunField& f : schema) s += "  " + column_definition(f, false) + ",\n";
  const bool variant = find_field(schema, "variant") != nullptr;
  return s + "  PRIMARY KEY (" + (variant ? "variant, " : "") +
         "environment, strategy, test)\n);\n";
}

/// Whether `table` (possibly "input.runs") has a column `column`.
bool has_column(sqlite3* db, const std::string& file, const std::string& schema_name,
                const std::string& table, const std::string& column) {
  const std::string sql = "SELECT count(*) FROM pragma_table_info(?1, ?2) WHERE name = ?3";
  Statement s(db, file, sql.c_str());
  s.bind(1, table);
  s.bind(2, schema_name);
  s.bind(3, column);
  s.step();
  return s.int64(0) > 0;
}

}  // namespace

std::string runs_ddl(const RunSchema& schema) {
  return runs_ddl_named(schema, "runs");
}

std::string schema_markdown(const RunSchema& schema) {
  std::string s =
      "| column | type | unit | NULL | statistics | since | meaning |\n"
      "|---|---|---|---|---|---:|---|\n";
  for (const RunField& f : schema) {
    std::string summary = "—";
    switch (f.summary) {
      case Summary::mean_ci:
        summary = "mean, variance, CI (`" + f.key + "_mean`, `" + f.key + "_var`)";
        break;
      case Summary::fraction:
        summary = "fraction (`" + f.key + "_frac`)";
        break;
      case Summary::censored_time:
        summary = "censored time (`" + f.key + "_mean`, `" + f.key + "_frac`)";
        break;
      case Summary::survival:
        summary = "Kaplan–Meier (`" + f.key + "_median`, `" + f.key + "_low`, `" + f.key +
                  "_high`, `" + f.key + "_frac`)";
        break;
      case Summary::outcome: {
        std::string columns;
        for (const std::string& c : outcome_categories(f)) {
          const std::string stem = f.key + "_" + c;
          columns +=
              std::string(columns.empty() ? "" : ", ") + "`" + stem + "_n`, `" + stem + "_frac`";
        }
        summary = "tests per outcome (" + columns + ")";
        break;
      }
      case Summary::none:
        break;
    }
    const char* type = f.type == FieldType::boolean ? "INTEGER 0/1" : sql_type(f.type);
    s += "| `" + f.name + "` | " + type + " | " + (f.unit.empty() ? "—" : f.unit) + " | " +
         (f.nullable ? "yes" : "no") + " | " + summary + " | " + std::to_string(f.since) + " | " +
         f.doc + (f.json ? "" : " (not in `--json`)") + " |\n";
  }
  return s;
}

Statement::Statement(sqlite3* db, const std::string& file, const char* sql) : db_(db), file_(file) {
  if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
    fail(db, file, "cannot read the database");
  }
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

void Statement::bind(int index, std::int64_t v) {
  sqlite3_bind_int64(stmt_, index, v);
}
void Statement::bind(int index, double v) {
  sqlite3_bind_double(stmt_, index, v);
}
void Statement::bind(int index, const std::string& v) {
  sqlite3_bind_text(stmt_, index, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
}
void Statement::bind_null(int index) {
  sqlite3_bind_null(stmt_, index);
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(db_, file_, "cannot run a statement");
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t Statement::int64(int column) const {
  return sqlite3_column_int64(stmt_, column);
}
double Statement::real(int column) const {
  return sqlite3_column_double(stmt_, column);
}
std::string Statement::text(int column) const {
  const unsigned char* t = sqlite3_column_text(stmt_, column);
  return t == nullptr ? std::string()
                      : std::string(reinterpret_cast<const char*>(t),
                                    static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)));
}
bool Statement::is_null(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}
int Statement::type(int column) const {
  return sqlite3_column_type(stmt_, column);
}

ResultsDb::ResultsDb(std::string path, Mode mode, const RunSchema& schema)
    : path_(std::move(path)), schema_(schema) {
  std::error_code ec;
  if (mode == Mode::read_only && !fs::is_regular_file(path_, ec)) {
    throw DbError(path_, "no such database file");
  }
  const int flags =
      mode == Mode::create ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE : SQLITE_OPEN_READONLY;
  if (sqlite3_open_v2(path_.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
    const std::string why = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw DbError(path_, "cannot open the results database: " + why);
  }
  sqlite3_extended_result_codes(db_, 1);
  // A batch may be writing the database: wait for its transaction rather than fail at once.
  sqlite3_busy_timeout(db_, 10'000);
  const int known = schema_version(schema);
  int stamped = 0;
  try {
    // A file that is not SQLite fails here, on its first read.
    {
      Statement v(db_, path_, "PRAGMA user_version");
      v.step();
      stamped = static_cast<int>(v.int64(0));
    }
    read_columns();
    // A database made before versions has user_version 0 and is version 1.
    version_ = columns_.empty() ? 0 : std::max(1, stamped);
  } catch (const DbError& e) {
    // SQLite's "file is not a database" said once, in our words, whatever the mode.
    const std::string why =
        sqlite3_errcode(db_) == SQLITE_NOTADB
            ? std::string("not a Scout results database (the file is not SQLite)")
        : mode == Mode::create ? std::string("not a Scout results database: ") + e.what()
                               : std::string("cannot read the database: ") + sqlite3_errmsg(db_);
    sqlite3_close(db_);
    db_ = nullptr;
    throw DbError(path_, why);
  }
  try {
    if (version_ > known) {
      throw DbError(path_, "the database has schema version " + std::to_string(version_) +
                               ", newer than this Scout knows (" + std::to_string(known) +
                               "): use a newer Scout");
    }
    if (mode == Mode::create) {
      if (version_ == 0) {
        // Another program's database is never written into: only an empty one becomes Scout's.
        Statement other(db_, path_,
                        "SELECT name FROM sqlite_master WHERE name NOT LIKE 'sqlite_%' ORDER BY "
                        "name LIMIT 4");
        std::string names;
        for (int n = 0; other.step(); ++n)
          names += n == 3 ? ", …" : (n ? ", " : "") + other.text(0);
        if (!names.empty() || stamped != 0) {
          throw DbError(path_, "not a Scout results database: it has no table 'runs' but " +
                                   (names.empty() ? "user_version " + std::to_string(stamped)
                                                  : "holds " + names) +
                                   "; use another --db");
        }
        exec("BEGIN IMMEDIATE");
        try {
          exec(kMetaDdl);
          exec(series_ddl("series").c_str());
          exec(runs_ddl(schema).c_str());
          exec(("PRAGMA user_version = " + std::to_string(known)).c_str());
          exec("COMMIT");
        } catch (...) {
          sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
          throw;
        }
        version_ = known;
        read_columns();
      } else if (version_ < known || stamped == 0) {
        migrate(version_);
      }
      exec("PRAGMA journal_mode=WAL");
      exec("PRAGMA synchronous=NORMAL");
      Statement check(db_, path_,
                      "SELECT count(*) FROM sqlite_master WHERE type='table' AND name IN ('runs', "
                      "'meta')");
      check.step();
      if (check.int64(0) != 2) throw DbError(path_, "not a Scout results database (no runs/meta)");
    } else if (columns_.empty()) {
      throw DbError(path_, "the database has no table 'runs'");
    }
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

ResultsDb::~ResultsDb() {
  sqlite3_close(db_);
}

void ResultsDb::read_columns() {
  columns_.clear();
  Statement s(db_, path_, "SELECT name FROM pragma_table_info('runs') ORDER BY cid");
  while (s.step()) columns_.push_back(s.text(0));
}

void ResultsDb::migrate(int from) {
  const int to = schema_version(schema_);
  try {
    exec("BEGIN IMMEDIATE");
    try {
      // Each version adds the schema's fields of that version (docs/evaluation.md, "Versions").
      for (int v = from + 1; v <= to; ++v) {
        for (const RunField& f : schema_) {
          if (f.since != v || f.name == "variant") continue;
          if (std::find(columns_.begin(), columns_.end(), f.name) != columns_.end()) continue;
          exec(("ALTER TABLE runs ADD COLUMN " + column_definition(f, true)).c_str());
        }
        if (v != kVariantVersion) continue;
        // The variant joins the primary keys: SQLite cannot alter a key, so `runs` and `series`
        // are copied into tables of the new shape, every old row getting the variant ''.
        if (!has_column(db_, path_, "main", "runs", "variant")) {
          read_columns();
          // The file's columns in its order (a column the schema lacks keeps its declared type),
          // then the schema's missing ones.
          std::string ddl = "CREATE TABLE runs_migrated (\n";
          for (const std::string& name : columns_) {
            if (const RunField* f = find_field(schema_, name)) {
              ddl += "  " + column_definition(*f, f->since > 1) + ",\n";
            } else {
              Statement type(db_, path_,
                             "SELECT type FROM pragma_table_info('runs') WHERE name = ?1");
              type.bind(1, name);
              type.step();
              ddl += "  " + name + " " + type.text(0) + ",\n";
            }
          }
          for (const RunField& f : schema_) {
            if (f.since <= kVariantVersion &&
                std::find(columns_.begin(), columns_.end(), f.name) == columns_.end()) {
              ddl += "  " + column_definition(f, true) + ",\n";
            }
          }
          ddl += "  PRIMARY KEY (variant, environment, strategy, test)\n);\n";
          const std::string names = join_names(columns_);
          exec(ddl.c_str());
          exec(
              ("INSERT INTO runs_migrated (" + names + ") SELECT " + names + " FROM runs").c_str());
          exec("DROP TABLE runs");
          exec("ALTER TABLE runs_migrated RENAME TO runs");
          read_columns();
        }
      }
      exec(kMetaDdl);
      exec(series_ddl("series").c_str());
      if (!has_column(db_, path_, "main", "series", "variant")) {
        const char* names = "environment, strategy, test, time, completeness, accuracy, coverage";
        exec(series_ddl("series_migrated").c_str());
        exec((std::string("INSERT INTO series_migrated (") + names + ") SELECT " + names +
              " FROM series")
                 .c_str());
        exec("DROP TABLE series");
        exec("ALTER TABLE series_migrated RENAME TO series");
      }
      exec(("PRAGMA user_version = " + std::to_string(to)).c_str());
      exec("COMMIT");
    } catch (...) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  } catch (const DbError& e) {
    throw DbError(path_, (from < to ? "cannot migrate the results database from schema version " +
                                          std::to_string(from) + " to " + std::to_string(to)
                                    : "cannot record schema version " + std::to_string(to) +
                                          " in the results database") +
                             ": " + e.what());
  }
  version_ = to;
  read_columns();
}

void ResultsDb::exec(const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string why = message != nullptr ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    throw DbError(path_, why);
  }
}

Meta ResultsDb::meta() {
  Meta out;
  {
    Statement has(db_, path_, "SELECT 1 FROM sqlite_master WHERE type='table' AND name='meta'");
    if (!has.step()) return out;
  }
  Statement s(db_, path_, "SELECT key, value FROM meta");
  while (s.step()) out[s.text(0)] = s.text(1);
  return out;
}

void ResultsDb::set_meta(const Meta& meta) {
  exec("BEGIN IMMEDIATE");
  try {
    Statement s(db_, path_, "INSERT OR REPLACE INTO meta (key, value) VALUES (?1, ?2)");
    for (const auto& [key, value] : meta) {
      s.bind(1, key);
      s.bind(2, value);
      s.step();
      s.reset();
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void ResultsDb::insert(const std::vector<RunRecord>& rows) {
  std::vector<std::string> names;
  std::string params;
  for (const RunField& f : schema_) {
    names.push_back(f.name);
    params += (params.empty() ? "?" : ", ?") + std::to_string(names.size());
  }
  const std::string sql = "INSERT INTO runs (" + join_names(names) + ") VALUES (" + params + ")";
  exec("BEGIN IMMEDIATE");
  try {
    Statement s(db_, path_, sql.c_str());
    for (const RunRecord& r : rows) {
      int index = 1;
      for (const RunField& f : schema_) {
        bind_value(s, index, f.get(r));
        ++index;
      }
      s.step();
      s.reset();
    }
    Statement series(db_, path_,
                     "INSERT INTO series (environment, strategy, test, time, completeness, "
                     "accuracy, coverage, variant) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
    for (const RunRecord& r : rows) {
      for (const MapSample& m : r.series) {
        series.bind(1, r.environment);
        series.bind(2, r.strategy);
        series.bind(3, r.test);
        series.bind(4, m.time);
        series.bind(5, m.completeness);
        series.bind(6, m.accuracy);
        series.bind(7, m.coverage);
        series.bind(8, r.variant);
        series.step();
        series.reset();
      }
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<SeriesRow> ResultsDb::series() {
  std::vector<SeriesRow> out;
  {
    Statement has(db_, path_,
                  "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'series'");
    has.step();
    if (has.int64(0) == 0) return out;
  }
  // A database before version 3 has no variant: its rows are of the variant ''.
  const bool variant = has_column(db_, path_, "main", "series", "variant");
  const std::string sql =
      std::string("SELECT environment, strategy, test, time, completeness, accuracy, coverage, ") +
      (variant ? "variant" : "''") + " FROM series ORDER BY " + (variant ? "variant, " : "") +
      "environment, strategy, test, time";
  Statement s(db_, path_, sql.c_str());
  while (s.step()) {
    SeriesRow r{
        s.text(0), s.text(1), s.int64(2), {s.real(3), s.real(4), s.real(5), s.real(6)}, s.text(7)};
    const MapSample& m = r.sample;
    const auto fraction = [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; };
    if (!std::isfinite(m.time) || m.time < 0.0 || !fraction(m.completeness) ||
        !fraction(m.accuracy) || !fraction(m.coverage)) {
      throw DbError(path_, "series row (" + (r.variant.empty() ? "" : r.variant + ", ") +
                               r.environment + ", " + r.strategy + ", test " +
                               std::to_string(r.test) +
                               "): time must be a non-negative number and completeness, "
                               "accuracy and coverage numbers in [0, 1]");
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<RunRecord> ResultsDb::rows(const std::vector<std::string>& fields) {
  const RunSchema& schema = schema_;
  // The fields to read: the identity first (for messages), then the others in schema order.
  std::vector<const RunField*> read;
  for (const char* name : {"environment", "strategy", "test"})
    read.push_back(find_field(schema, name));
  for (const RunField& f : schema) {
    if (std::find(read.begin(), read.end(), &f) != read.end()) continue;
    if (fields.empty() || std::find(fields.begin(), fields.end(), f.name) != fields.end()) {
      read.push_back(&f);
    }
  }
  // A column added by a later version than the file's reads as NULL; any other missing column is
  // an error of SQLite's ("no such column").
  std::string select;
  for (const RunField* f : read) {
    const bool present = std::find(columns_.begin(), columns_.end(), f->name) != columns_.end();
    select += std::string(select.empty() ? "" : ", ") +
              (present || f->since <= 1 ? f->name : "NULL AS " + f->name);
  }
  const bool variant = std::find(columns_.begin(), columns_.end(), "variant") != columns_.end();
  const std::string sql = "SELECT " + select + " FROM runs ORDER BY " +
                          (variant ? "variant, " : "") + "environment, strategy, test";
  Statement s(db_, path_, sql.c_str());
  std::vector<RunRecord> out;
  std::vector<FieldValue> values(read.size());
  while (s.step()) {
    RunRecord r;
    const std::string where = "runs row (" + s.text(0) + ", " + s.text(1) + ", test " +
                              std::to_string(s.int64(2)) + "): ";
    for (std::size_t i = 0; i < read.size(); ++i) {
      const RunField& f = *read[i];
      values[i] = read_value(s, static_cast<int>(i), f, path_, where);
      if (!f.present_iff.empty()) {
        const auto flag = std::find_if(read.begin(), read.begin() + static_cast<long>(i),
                                       [&](const RunField* g) { return g->name == f.present_iff; });
        if (flag != read.begin() + static_cast<long>(i)) {
          const bool set = std::get<bool>(values[static_cast<std::size_t>(flag - read.begin())]);
          const bool present = !std::holds_alternative<std::monostate>(values[i]);
          if (set && !present)
            throw DbError(path_, where + f.name + " is NULL for " + f.present_doc);
          if (!set && present) {
            throw DbError(path_, where + f.name + " is set but " + f.present_iff + " is 0");
          }
        }
      }
      f.set(r, values[i]);
      if (!f.nullable && std::holds_alternative<std::monostate>(values[i])) {
        r.unknown.push_back(f.name);
      }
    }
    if (r.environment.empty() || r.strategy.empty()) {
      throw DbError(path_, where + "empty environment or strategy");
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<std::string> ResultsDb::suites() {
  Statement s(db_, path_, "SELECT DISTINCT suite FROM runs WHERE suite IS NOT NULL ORDER BY 1");
  std::vector<std::string> out;
  while (s.step()) out.push_back(s.text(0));
  return out;
}

std::int64_t ResultsDb::count() {
  Statement s(db_, path_, "SELECT count(*) FROM runs");
  s.step();
  return s.int64(0);
}

std::optional<std::string> ResultsDb::damage() {
  try {
    Statement s(db_, path_, "PRAGMA quick_check(1)");
    if (!s.step()) return "the integrity check returned nothing";
    const std::string first = s.text(0);
    if (first == "ok") return std::nullopt;
    return first;
  } catch (const DbError& e) {
    return std::string(e.what());
  }
}

std::optional<std::string> meta_mismatch(const Meta& have, const Meta& want) {
  std::string diff;
  for (const char* key : kIdentityKeys) {
    const auto h = have.find(key);
    const auto w = want.find(key);
    const std::string hv = h == have.end() ? "(none)" : h->second;
    const std::string wv = w == want.end() ? "(none)" : w->second;
    if (hv == wv) continue;
    diff += std::string(diff.empty() ? "" : ", ") + key + " " + hv + " instead of " + wv;
  }
  if (diff.empty()) return std::nullopt;
  return diff;
}

std::int64_t merge_databases(const std::string& output, const std::vector<std::string>& inputs,
                             const RunSchema& schema) {
  if (inputs.empty()) throw DbError(output, "merge needs at least one input database");
  Meta meta;
  std::vector<std::vector<std::string>> copied;  // per input: the schema's columns it has
  for (const std::string& in : inputs) {
    if (!fs::exists(in)) throw DbError(in, "no such results database");
    ResultsDb db(in, ResultsDb::Mode::read_only, schema);
    Meta m = db.meta();
    if (m.empty())
      throw DbError(in, "the database has no meta table entries (never used by batch)");
    if (meta.empty()) {
      meta = std::move(m);
    } else if (const std::optional<std::string> why = meta_mismatch(m, meta)) {
      throw DbError(in, "results of another configuration than " + inputs.front() + ": " + *why);
    }
    std::vector<std::string> names;
    for (const RunField& f : schema) {
      const auto& have = db.columns();
      if (std::find(have.begin(), have.end(), f.name) != have.end()) names.push_back(f.name);
    }
    copied.push_back(std::move(names));
  }

  // Write beside the output, then rename: a failure leaves the output as it was. The temporary
  // is a fresh random name (O_EXCL), so nothing planted at a predictable name is written.
  const fs::path out_path(output);
  io::TemporaryFile temporary(output, "merge");
  const fs::path temp(temporary.path());
  std::error_code ec;
  std::int64_t total = 0;
  try {
    {
      ResultsDb out(temp.string(), ResultsDb::Mode::create, schema);
      if (!temporary.unchanged()) {
        throw DbError(output, "the temporary " + temp.string() + " was replaced while merging");
      }
      out.exec("PRAGMA journal_mode=DELETE");
      out.set_meta(meta);
      // One input at a time (SQLite attaches at most 10 databases); the temporary file and
      // the rename make the whole merge atomic.
      for (std::size_t k = 0; k < inputs.size(); ++k) {
        const std::string& in = inputs[k];
        {
          Statement attach(out.handle(), output, "ATTACH DATABASE ?1 AS input");
          attach.bind(1, in);
          attach.step();
        }
        out.exec("BEGIN IMMEDIATE");
        {
          // An input before version 3 holds rows of the variant ''.
          const bool variant = has_column(out.handle(), in, "input", "runs", "variant");
          const std::string dup_sql =
              std::string(
                  "SELECT i.environment, i.strategy, i.test, m.variant FROM input.runs i "
                  "JOIN main.runs m ON m.environment = i.environment AND m.strategy = "
                  "i.strategy AND m.test = i.test AND m.variant = ") +
              (variant ? "i.variant" : "''") + " LIMIT 1";
          Statement dup(out.handle(), in, dup_sql.c_str());
          if (dup.step()) {
            const std::string v = dup.text(3);
            throw DbError(in, "duplicate row (" + (v.empty() ? "" : "variant " + v + ", ") +
                                  "environment " + dup.text(0) + ", strategy " + dup.text(1) +
                                  ", test " + std::to_string(dup.int64(2)) +
                                  ") already in an earlier input");
          }
          const std::string columns = join_names(copied[k]);
          const std::string copy =
              "INSERT INTO main.runs (" + columns + ") SELECT " + columns + " FROM input.runs";
          Statement insert(out.handle(), in, copy.c_str());
          insert.step();
          // The series, when the input has them (a database before version 2 has none).
          Statement has(out.handle(), in,
                        "SELECT count(*) FROM input.sqlite_master WHERE type = 'table' AND "
                        "name = 'series'");
          has.step();
          if (has.int64(0) == 1) {
            const std::string names =
                std::string(has_column(out.handle(), in, "input", "series", "variant") ? "variant, "
                                                                                       : "") +
                "environment, strategy, test, time, completeness, "
                "accuracy, coverage";
            const std::string copy_series =
                "INSERT INTO main.series (" + names + ") SELECT " + names + " FROM input.series";
            Statement series(out.handle(), in, copy_series.c_str());
            series.step();
          }
        }
        out.exec("COMMIT");
        out.exec("DETACH DATABASE input");
      }
      total = out.count();
    }
    // A write-ahead log left by an earlier database of that name must not replay onto this one.
    fs::remove(output + "-wal", ec);
    fs::remove(output + "-shm", ec);
    fs::rename(temp, out_path, ec);
    if (ec) throw DbError(output, "cannot rename the merged database into place: " + ec.message());
    temporary.keep();
  } catch (...) {
    fs::remove(temp.string() + "-journal", ec);
    throw;
  }
  return total;
}

}  // namespace scout::results
