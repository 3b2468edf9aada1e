#include "eval/db.h"

#include <sqlite3.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace scout::eval {

namespace {

namespace fs = std::filesystem;

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta (
  key TEXT PRIMARY KEY NOT NULL,
  value TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS runs (
  suite TEXT NOT NULL,
  environment TEXT NOT NULL,
  strategy TEXT NOT NULL,
  test INTEGER NOT NULL,
  seed INTEGER NOT NULL,
  runtime REAL NOT NULL,
  sim_time REAL NOT NULL,
  completeness REAL NOT NULL,
  accuracy REAL NOT NULL,
  early_exit INTEGER NOT NULL CHECK (early_exit IN (0, 1)),
  exit_time REAL,
  steps INTEGER NOT NULL,
  collisions INTEGER NOT NULL,
  path_length REAL NOT NULL,
  wall_seconds REAL NOT NULL,
  PRIMARY KEY (environment, strategy, test)
);
)sql";

constexpr const char* kColumns =
    "suite, environment, strategy, test, seed, runtime, sim_time, completeness, accuracy, "
    "early_exit, exit_time, steps, collisions, path_length, wall_seconds";

[[noreturn]] void fail(sqlite3* db, const std::string& file, const std::string& doing) {
  throw DbError(file, doing + ": " + (db != nullptr ? sqlite3_errmsg(db) : "out of memory"));
}

}  // namespace

Statement::Statement(sqlite3* db, const std::string& file, const char* sql) : db_(db), file_(file) {
  if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
    fail(db, file, "cannot prepare a statement");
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

ResultsDb::ResultsDb(std::string path, Mode mode) : path_(std::move(path)) {
  const int flags =
      mode == Mode::create ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE : SQLITE_OPEN_READONLY;
  if (sqlite3_open_v2(path_.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
    const std::string why = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw DbError(path_, "cannot open the results database: " + why);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, 10'000);
  try {
    // A file that is not SQLite fails here, on its first read.
    if (mode == Mode::create) {
      exec("PRAGMA journal_mode=WAL");
      exec("PRAGMA synchronous=NORMAL");
      exec(kSchema);
    }
    Statement check(db_, path_,
                    "SELECT count(*) FROM sqlite_master WHERE type='table' AND name IN ('runs', "
                    "'meta')");
    check.step();
    if (check.int64(0) != 2) throw DbError(path_, "not a Scout results database (no runs/meta)");
  } catch (const DbError& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw DbError(path_, std::string("not a Scout results database: ") + e.what());
  }
}

ResultsDb::~ResultsDb() {
  sqlite3_close(db_);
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

void ResultsDb::insert(const std::vector<RunRow>& rows) {
  exec("BEGIN IMMEDIATE");
  try {
    Statement s(db_, path_,
                "INSERT INTO runs (suite, environment, strategy, test, seed, runtime, sim_time, "
                "completeness, accuracy, early_exit, exit_time, steps, collisions, path_length, "
                "wall_seconds) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, "
                "?14, ?15)");
    for (const RunRow& r : rows) {
      s.bind(1, r.suite);
      s.bind(2, r.environment);
      s.bind(3, r.strategy);
      s.bind(4, r.test);
      s.bind(5, static_cast<std::int64_t>(r.seed));
      s.bind(6, r.runtime);
      s.bind(7, r.sim_time);
      s.bind(8, r.completeness);
      s.bind(9, r.accuracy);
      s.bind(10, std::int64_t{r.early_exit ? 1 : 0});
      if (r.exit_time) {
        s.bind(11, *r.exit_time);
      } else {
        s.bind_null(11);
      }
      s.bind(12, r.steps);
      s.bind(13, r.collisions);
      s.bind(14, r.path_length);
      s.bind(15, r.wall_seconds);
      s.step();
      s.reset();
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<RunRow> ResultsDb::rows() {
  std::vector<RunRow> out;
  const std::string sql =
      std::string("SELECT ") + kColumns + " FROM runs ORDER BY environment, strategy, test";
  Statement s(db_, path_, sql.c_str());
  while (s.step()) {
    RunRow r;
    r.suite = s.text(0);
    r.environment = s.text(1);
    r.strategy = s.text(2);
    r.test = s.int64(3);
    r.seed = static_cast<std::uint64_t>(s.int64(4));
    r.runtime = s.real(5);
    r.sim_time = s.real(6);
    r.completeness = s.real(7);
    r.accuracy = s.real(8);
    r.early_exit = s.int64(9) != 0;
    if (!s.is_null(10)) r.exit_time = s.real(10);
    r.steps = s.int64(11);
    r.collisions = s.int64(12);
    r.path_length = s.real(13);
    r.wall_seconds = s.real(14);
    out.push_back(std::move(r));
  }
  return out;
}

std::int64_t ResultsDb::count() {
  Statement s(db_, path_, "SELECT count(*) FROM runs");
  s.step();
  return s.int64(0);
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

std::int64_t merge_databases(const std::string& output, const std::vector<std::string>& inputs) {
  if (inputs.empty()) throw DbError(output, "merge needs at least one input database");
  Meta meta;
  for (const std::string& in : inputs) {
    if (!fs::exists(in)) throw DbError(in, "no such results database");
    ResultsDb db(in, ResultsDb::Mode::read_only);
    Meta m = db.meta();
    if (m.empty())
      throw DbError(in, "the database has no meta table entries (never used by batch)");
    if (meta.empty()) {
      meta = std::move(m);
    } else if (const std::optional<std::string> why = meta_mismatch(m, meta)) {
      throw DbError(in, "results of another configuration than " + inputs.front() + ": " + *why);
    }
  }

  // Write beside the output, then rename: a failure leaves the output as it was.
  const fs::path out_path(output);
  std::string temp_name = out_path.filename().string();
  temp_name.insert(0, 1, '.');
  temp_name.append(".merge-");
  temp_name.append(std::to_string(::getpid()));
  const fs::path temp = out_path.parent_path() / temp_name;
  std::error_code ec;
  fs::remove(temp, ec);
  std::int64_t total = 0;
  try {
    {
      ResultsDb out(temp.string(), ResultsDb::Mode::create);
      out.exec("PRAGMA journal_mode=DELETE");
      out.set_meta(meta);
      // One input at a time (SQLite attaches at most 10 databases); the temporary file and
      // the rename make the whole merge atomic.
      for (const std::string& in : inputs) {
        {
          Statement attach(out.handle(), output, "ATTACH DATABASE ?1 AS input");
          attach.bind(1, in);
          attach.step();
        }
        out.exec("BEGIN IMMEDIATE");
        {
          Statement dup(out.handle(), in,
                        "SELECT i.environment, i.strategy, i.test FROM input.runs i JOIN "
                        "main.runs m USING (environment, strategy, test) LIMIT 1");
          if (dup.step()) {
            throw DbError(in, "duplicate row (environment " + dup.text(0) + ", strategy " +
                                  dup.text(1) + ", test " + std::to_string(dup.int64(2)) +
                                  ") already in an earlier input");
          }
          const std::string copy = std::string("INSERT INTO main.runs (") + kColumns + ") SELECT " +
                                   kColumns + " FROM input.runs";
          Statement insert(out.handle(), in, copy.c_str());
          insert.step();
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
  } catch (...) {
    fs::remove(temp, ec);
    fs::remove(temp.string() + "-journal", ec);
    throw;
  }
  return total;
}

}  // namespace scout::eval
