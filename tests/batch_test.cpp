// End-to-end tests of scout batch, merge and slurm: determinism across jobs and shards, resume
// after SIGKILL, refusal of mismatched databases, and the one-line errors.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/db.h"
#include "support.h"

extern char** environ;

namespace scout::testing {
namespace {

/// Every column but wall_seconds of every row, in key order, exactly (hex floats).
std::vector<std::string> rows_of(const std::string& db_path) {
  eval::ResultsDb db(db_path, eval::ResultsDb::Mode::read_only);
  std::vector<std::string> out;
  for (const eval::RunRow& r : db.rows()) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "%s|%s|%s|%lld|%llu|%a|%a|%a|%a|%d|%a|%lld|%lld|%a",
                  r.suite.c_str(), r.environment.c_str(), r.strategy.c_str(),
                  static_cast<long long>(r.test), static_cast<unsigned long long>(r.seed),
                  r.runtime, r.sim_time, r.completeness, r.accuracy, r.early_exit ? 1 : 0,
                  r.early_exit ? r.exit_time : -1.0, static_cast<long long>(r.steps),
                  static_cast<long long>(r.collisions), r.path_length);
    out.emplace_back(buf);
  }
  return out;
}

std::int64_t row_count(const std::string& db_path) {
  try {
    eval::ResultsDb db(db_path, eval::ResultsDb::Mode::read_only);
    return db.count();
  } catch (const io::InputError&) {
    return -1;  // not created yet
  }
}

/// A two-environment random-walk suite in `dir`.
std::string write_suite(const TempDir& dir, int tests, double runtime) {
  const std::string path = dir.file("suite.xml");
  std::ostringstream s;
  s << "<suite name=\"e2e\">\n<base file=\"" << source_path("configs/example.xml") << "\"/>\n"
    << "<tests>" << tests << "</tests>\n<runtime>" << runtime << "</runtime>\n"
    << "<environments>\n<environment file=\"" << source_path("configs/environments/seed-one.xml")
    << "\"/>\n<environment file=\"" << source_path("configs/environments/seed-three.xml")
    << "\"/>\n</environments>\n<strategies><strategy>random-walk</strategy></strategies>\n"
    << "</suite>\n";
  write_file(path, s.str());
  return path;
}

/// One line on stderr, starting "scout: error: ".
void expect_one_line_error(const Outcome& o, const std::string& contains) {
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(o.err.rfind("scout: error: ", 0), 0u) << o.err;
  EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << o.err;
  EXPECT_NE(o.err.find(contains), std::string::npos) << o.err;
}

TEST(BatchCli, MapsDirHoldsEveryTestsMapsTheSameWhateverTheJobs) {
  TempDir dir;
  const std::string suite = write_suite(dir, 2, 5);
  for (const char* jobs : {"1", "2"}) {
    const std::string maps = dir.file(std::string("maps-") + jobs);
    const Outcome o = run_scout({"batch", suite, "--db", dir.file(std::string("m") + jobs + ".db"),
                                 "--jobs", jobs, "--maps-dir", maps});
    ASSERT_EQ(o.exit_code, 0) << o.err;
  }
  int files = 0;
  for (const char* env : {"seed-one", "seed-three"}) {
    for (int test = 0; test < 2; ++test) {
      const std::string name = std::string(env) + "-random-walk-" + std::to_string(test);
      for (const char* ext : {".json", ".pgm", ".yaml"}) {
        const std::string one = read_file(dir.file("maps-1/" + name + ext));
        EXPECT_FALSE(one.empty()) << name << ext;
        EXPECT_EQ(one, read_file(dir.file("maps-2/" + name + ext))) << name << ext;
        ++files;
      }
    }
  }
  EXPECT_EQ(files, 12);
}

TEST(BatchCli, JobsAndShardsGiveIdenticalRows) {
  TempDir dir;
  const std::string suite = write_suite(dir, 10, 15);
  ASSERT_EQ(run_scout({"batch", suite, "--db", dir.file("j1.db"), "--jobs", "1"}).exit_code, 0);
  const Outcome two = run_scout({"batch", suite, "--db", dir.file("j2.db"), "--jobs", "2"});
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_NE(two.err.find("batch: 20/20 tests (100.0%)"), std::string::npos) << two.err;
  ASSERT_EQ(run_scout({"batch", suite, "--db", dir.file("s0.db"), "--shard", "0/2"}).exit_code, 0);
  ASSERT_EQ(run_scout({"batch", suite, "--db", dir.file("s1.db"), "--shard", "1/2"}).exit_code, 0);
  const Outcome merged =
      run_scout({"merge", dir.file("merged.db"), dir.file("s0.db"), dir.file("s1.db")});
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(merged.out, dir.file("merged.db") + ": 20 rows from 2 databases\n");

  const std::vector<std::string> reference = rows_of(dir.file("j1.db"));
  ASSERT_EQ(reference.size(), 20u);
  EXPECT_EQ(rows_of(dir.file("j2.db")), reference);
  EXPECT_EQ(rows_of(dir.file("merged.db")), reference);
  EXPECT_EQ(row_count(dir.file("s0.db")), 10);
}

TEST(BatchCli, SlurmArrayVariablesChooseTheShard) {
  TempDir dir;
  const std::string suite = write_suite(dir, 5, 10);
  ASSERT_EQ(run_scout({"batch", suite, "--db", dir.file("flag.db"), "--shard", "1/3"}).exit_code,
            0);
  ::setenv("SLURM_ARRAY_TASK_ID", "5", 1);  // an array 4-6: task 5 is shard 1/3
  ::setenv("SLURM_ARRAY_TASK_MIN", "4", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "3", 1);
  const Outcome o = run_scout({"batch", suite, "--db", dir.file("env.db")});
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("shard 1/3"), std::string::npos) << o.err;
  EXPECT_EQ(rows_of(dir.file("env.db")), rows_of(dir.file("flag.db")));
  EXPECT_EQ(row_count(dir.file("env.db")), 3);  // global indices 1, 4, 7 of 10
}

TEST(BatchCli, RowsMatchScoutRunOfTheSameConfig) {
  // Independent path: `scout run --json` runs the config's tests in sequence.
  TempDir dir;
  const std::string config = dir.file("example.xml");
  std::string text = read_file(source_path("configs/example.xml"));
  text.replace(text.find("<tests>1</tests>"), 16, "<tests>4</tests>");
  write_file(config, text);
  const Outcome batch = run_scout({"batch", config, "--db", dir.file("c.db"), "--runtime", "20"});
  ASSERT_EQ(batch.exit_code, 0) << batch.err;
  eval::ResultsDb db(dir.file("c.db"), eval::ResultsDb::Mode::read_only);
  const std::vector<eval::RunRow> rows = db.rows();
  ASSERT_EQ(rows.size(), 4u);
  for (const eval::RunRow& r : rows) {
    const Outcome run =
        run_scout({"run", config, "--json", "--test", std::to_string(r.test), "--runtime", "20"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    EXPECT_EQ(r.suite, "example");
    EXPECT_EQ(r.environment, "example");
    EXPECT_EQ(j["seed"].get<std::uint64_t>(), r.seed);
    EXPECT_EQ(j["completeness"].get<double>(), r.completeness);
    EXPECT_EQ(j["accuracy"].get<double>(), r.accuracy);
    EXPECT_EQ(j["steps"].get<std::uint64_t>(), r.steps);
    EXPECT_EQ(j["collisions"].get<std::uint64_t>(), r.collisions);
    EXPECT_EQ(j["path_length"].get<double>(), r.path_length);
    EXPECT_EQ(j["early_exit"].get<bool>(), r.early_exit);
    EXPECT_EQ(j["exit_time"].is_null(), !r.early_exit);
    if (r.early_exit) {
      EXPECT_EQ(j["exit_time"].get<double>(), r.exit_time);
    }
  }
}

TEST(BatchCli, KilledBatchResumesToExactlyTheUninterruptedRows) {
  TempDir dir;
  // Small enough for the sanitiser builds; the first commit comes after 64 rows or 0.2 s.
  const int tests = 200;
  const std::string suite = write_suite(dir, tests, 5);
  const std::string db = dir.file("killed.db");

  // Start a batch, SIGKILL it once some but not all rows are committed.
  const std::string binary = SCOUT_BINARY;
  std::vector<std::string> args = {binary, "batch", suite, "--db", db, "--jobs", "2"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  std::int64_t at_kill = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    at_kill = row_count(db);
    if (at_kill > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the batch finished before it could be killed";
  const std::int64_t after_kill = row_count(db);
  ASSERT_GT(after_kill, 0);
  ASSERT_LT(after_kill, 2 * tests) << "killed too late to test resuming";

  const Outcome resumed = run_scout({"batch", suite, "--db", db, "--jobs", "2"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find(std::to_string(after_kill) + " already done"), std::string::npos)
      << resumed.out;
  ASSERT_EQ(run_scout({"batch", suite, "--db", dir.file("whole.db"), "--jobs", "1"}).exit_code, 0);
  const std::vector<std::string> whole = rows_of(dir.file("whole.db"));
  EXPECT_EQ(whole.size(), std::size_t(2 * tests));
  EXPECT_EQ(rows_of(db), whole);
}

TEST(BatchCli, RefusesAMismatchedOrForeignDatabase) {
  TempDir dir;
  const std::string suite = write_suite(dir, 3, 10);
  ASSERT_EQ(run_scout({"batch", suite, "--db", dir.file("a.db")}).exit_code, 0);
  expect_one_line_error(
      run_scout({"batch", suite, "--db", dir.file("a.db"), "--runtime", "11"}),
      dir.file("a.db") + ": the database holds results of another configuration (configuration ");
  expect_one_line_error(run_scout({"batch", suite, "--db", dir.file("a.db"), "--runtime", "11"}),
                        "runtime 10 instead of 11); use another --db");
  write_file(dir.file("junk.db"), "this is not a database, just text that is long enough....\n");
  expect_one_line_error(run_scout({"batch", suite, "--db", dir.file("junk.db")}),
                        "not a Scout results database");
  EXPECT_EQ(read_file(dir.file("junk.db")),
            "this is not a database, just text that is long enough....\n");

  // merge: another configuration, duplicates, a missing input; the output is never written.
  ASSERT_EQ(run_scout({"batch", suite, "--db", dir.file("b.db"), "--runtime", "11"}).exit_code, 0);
  expect_one_line_error(
      run_scout({"merge", dir.file("out.db"), dir.file("a.db"), dir.file("b.db")}),
      dir.file("b.db") + ": results of another configuration");
  expect_one_line_error(
      run_scout({"merge", dir.file("out.db"), dir.file("a.db"), dir.file("a.db")}),
      "duplicate row (environment seed-one, strategy random-walk, test 0)");
  expect_one_line_error(run_scout({"merge", dir.file("out.db"), dir.file("none.db")}),
                        dir.file("none.db") + ": no such results database");
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.db")));
  // An existing output is never replaced (merge --into adds to a database).
  write_file(dir.file("out.db"), "previous");
  expect_one_line_error(run_scout({"merge", dir.file("out.db"), dir.file("a.db")}),
                        dir.file("out.db") + " exists: merge would replace it");
  EXPECT_EQ(read_file(dir.file("out.db")), "previous");
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".merge-"), std::string::npos);
  }
}

TEST(BatchCli, BadInputIsOneLineAndExitTwo) {
  TempDir dir;
  const std::string suite = write_suite(dir, 3, 10);
  expect_one_line_error(run_scout({"batch", dir.file("none.xml"), "--db", dir.file("x.db")}),
                        "none.xml: cannot open");
  expect_one_line_error(run_scout({"batch", suite, "--db", dir.file("x.db"), "--shard", "2/2"}),
                        "--shard must be K/N");
  expect_one_line_error(run_scout({"batch", suite, "--db", dir.file("x.db"), "--jobs", "0"}),
                        "--jobs: must be an integer from 1 to 1024, got \"0\"");
  expect_one_line_error(run_scout({"batch", suite, "--db", dir.file("x.db"), "--runtime", "nan"}),
                        "--runtime");
  expect_one_line_error(run_scout({"batch", suite, "--db", dir.file("x.db"), "--tests", "0"}),
                        "--tests: must be an integer from 1 to 1000000000, got \"0\"");
  expect_one_line_error(run_scout({"batch", suite}), "--db is required");
  write_file(dir.file("bad.xml"),
             "<suite>\n<base file=\"" + source_path("configs/example.xml") +
                 "\"/>\n<environments><environment file=\"" +
                 source_path("configs/environments/seed-one.xml") +
                 "\"/></environments>\n<strategies><strategy>nope</strategy></strategies>\n"
                 "</suite>\n");
  expect_one_line_error(run_scout({"batch", dir.file("bad.xml"), "--db", dir.file("x.db")}),
                        dir.file("bad.xml") + ":4: unknown strategy \"nope\"");
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.db")));
  expect_one_line_error(
      run_scout({"slurm", dir.file("bad.xml"), "--array", "2", "--db-dir", dir.file("dbs")}),
      ":4: unknown strategy");
  expect_one_line_error(run_scout({"slurm", suite, "--array", "0", "--db-dir", dir.file("dbs")}),
                        "--array");
  expect_one_line_error(run_scout({"merge", dir.file("out.db")}), "IN_DB is required");
}

TEST(BatchCli, SlurmPrintsAJobArrayScript) {
  TempDir dir;
  const std::string suite = write_suite(dir, 3, 10);
  const Outcome o =
      run_scout({"slurm", suite, "--array", "4", "--db-dir", dir.file("dbs"), "--jobs", "2",
                 "--tests", "8", "--runtime", "30", "--time", "01:00:00"});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(o.out.find("#SBATCH --array=0-3\n"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("#SBATCH --cpus-per-task=2\n"), std::string::npos);
  EXPECT_NE(o.out.find("#SBATCH --time=01:00:00\n"), std::string::npos);
  EXPECT_NE(o.out.find("#SBATCH --output=" + dir.file("dbs") + "/slurm-%A_%a.out\n"),
            std::string::npos);
  EXPECT_NE(o.out.find("exec '" + std::string(SCOUT_BINARY) + "' batch '" + suite + "' --db \"" +
                       dir.file("dbs") +
                       "/task-${SLURM_ARRAY_TASK_ID}.db\" --jobs "
                       "\"${SLURM_CPUS_PER_TASK:-2}\" --tests 8 --runtime 30\n"),
            std::string::npos)
      << o.out;
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("dbs")));
}

TEST(BatchCli, EverySubcommandHasHelp) {
  for (const char* c : {"batch", "merge", "slurm"}) {
    const Outcome o = run_scout({c, "--help"});
    EXPECT_EQ(o.exit_code, 0) << c;
    EXPECT_NE(o.out.find("Usage"), std::string::npos) << c << o.out;
  }
}

}  // namespace
}  // namespace scout::testing
