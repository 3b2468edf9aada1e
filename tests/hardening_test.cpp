// Output paths that are not regular files, inputs that are not regular files, and stop signals,
// through the scout binary (docs/overview.md#reliability).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "support.h"

namespace scout {
namespace {

namespace fs = std::filesystem;
using testing::run_scout;
using testing::source_path;
using testing::TempDir;

std::size_t lines_of(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Hardening, ATraceToACharacterDeviceWritesIntoItAndLeavesItADevice) {
  if (::geteuid() != 0) GTEST_SKIP() << "mknod needs root";
  TempDir dir;
  const std::string device = dir.file("null");
  ASSERT_EQ(::mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
  const auto o = run_scout({"run", source_path("configs/example.xml"), "--headless", "--runtime",
                            "2", "--trace", device, "--map-out", dir.file("map")});
  EXPECT_EQ(o.exit_code, 0) << o.err;
  struct stat st {};
  ASSERT_EQ(::lstat(device.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(st.st_rdev, makedev(1, 3));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  // The map export's three files (docs/formats.md), no temporary left.
  EXPECT_EQ(names, (std::vector<std::string>{"map.json", "map.pgm", "map.yaml", "null"}));
}

TEST(Hardening, ATraceToDevStdoutStreamsAndDevStdoutStaysALink) {
  const auto o = run_scout({"run", source_path("configs/example.xml"), "--json", "--runtime", "1",
                            "--trace", "/dev/stdout"});
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find(R"({"format":"scout-trace")"), std::string::npos);
  // A header, 60 steps and the --json line.
  EXPECT_EQ(lines_of(o.out), 62u) << o.out.substr(0, 300);
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
}

TEST(Hardening, AConfigThatIsAFifoIsRefusedAtOnce) {
  TempDir dir;
  const std::string fifo = dir.file("config.xml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto o = run_scout({"validate", fifo});
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "scout: error: " + fifo + ": is a FIFO; only regular files are read\n");
}

TEST(Hardening, AnEnvironmentFileThatIsADeviceIsRefused) {
  TempDir dir;
  const std::string config = dir.file("config.xml");
  std::string text = testing::read_file(source_path("configs/referenced.xml"));
  const std::size_t at = text.find("environments/open.xml");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("environments/open.xml").size(), "/dev/zero");
  testing::write_file(config, text);
  const auto o = run_scout({"validate", config});
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("environment file /dev/zero: is a character device; only regular files "
                       "are read"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(lines_of(o.err), 1u);
}

/// Runs scout with `args` in a child whose SIGINT/SIGTERM dispositions are the default, waits
/// until `folder` holds a file, sends `signal` and returns the exit status.
int stop_when_writing(const std::vector<std::string>& args, const fs::path& folder, int signal) {
  const pid_t child = ::fork();
  if (child == 0) {
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    std::vector<char*> argv;
    std::string binary = SCOUT_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(SCOUT_BINARY, argv.data());
    ::_exit(127);
  }
  // Wait (bounded) for the output's temporary to appear: the run is then mid-write.
  for (int k = 0; k < 200'000 && fs::is_empty(folder); ++k) {
    const timespec pause{0, 100'000};
    ::nanosleep(&pause, nullptr);
  }
  ::kill(child, signal);
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(Hardening, SigintAndSigtermDuringATraceLeaveNoTemporary) {
  for (const int signal : {SIGINT, SIGTERM}) {
    TempDir dir;
    fs::create_directory(dir.path() / "out");
    const int status =
        stop_when_writing({"run", source_path("configs/example.xml"), "--headless", "--runtime",
                           "100000", "--trace", dir.file("out/trace.jsonl")},
                          dir.path() / "out", signal);
    EXPECT_EQ(status, 128 + signal);
    EXPECT_TRUE(fs::is_empty(dir.path() / "out")) << "signal " << signal;
  }
}

/// A config whose document element carries `n` attributes a0="0" a1="1" …, on line 2.
std::string config_with_attributes(int n) {
  std::string text = "<?xml version=\"1.0\"?>\n<root";
  for (int k = 0; k < n; ++k) text += " a" + std::to_string(k) + "=\"" + std::to_string(k) + "\"";
  return text + ">\n<tests>1</tests>\n</root>\n";
}

TEST(Hardening, AnElementWithTooManyAttributesIsRefusedBeforeParsing) {
  TempDir dir;
  for (const int n : {65, 100'000, 150'000}) {
    const std::string config = dir.file("many.xml");
    testing::write_file(config, config_with_attributes(n));
    const auto o = run_scout({"validate", config});
    EXPECT_EQ(o.exit_code, 2);
    EXPECT_EQ(o.err, "scout: error: " + config + ":2: an element has " + std::to_string(n) +
                         " attributes; at most 64 are allowed\n");
  }
  // 64 pass the scan and reach the DTD, which names the first undeclared one.
  const std::string config = dir.file("64.xml");
  testing::write_file(config, config_with_attributes(64));
  const auto o = run_scout({"validate", config});
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err.find("attributes; at most"), std::string::npos) << o.err;
}

TEST(Hardening, CommandLineIntegersAreDecimalWithExactRanges) {
  const std::string config = source_path("configs/example.xml");
  const auto refused = [&](const std::vector<std::string>& args, const std::string& message) {
    const auto o = run_scout(args);
    EXPECT_EQ(o.exit_code, 2) << args.back();
    EXPECT_EQ(o.err, "scout: error: " + message + "\n");
  };
  refused({"run", config, "--json", "--seed", "-1"},
          "--seed: must be an integer from 0 to 18446744073709551615, got \"-1\"");
  refused({"run", config, "--json", "--seed", "18446744073709551616"},
          "--seed: must be an integer from 0 to 18446744073709551615, got "
          "\"18446744073709551616\"");
  refused({"run", config, "--json", "--seed", "0x10"},
          "--seed: must be an integer from 0 to 18446744073709551615, got \"0x10\"");
  refused({"batch", config, "--db", "/nonexistent/x.db", "--tests", "-3"},
          "--tests: must be an integer from 1 to 1000000000, got \"-3\"");
  refused({"run", config, "--json", "--runtime", "1e10"},
          "--runtime must be a finite number > 0 and ≤ 1000000000, got \"1e10\"");
  // "010" is ten, as in a config, not octal eight.
  const auto ten = run_scout({"run", config, "--json", "--runtime", "1", "--seed", "10"});
  const auto padded = run_scout({"run", config, "--json", "--runtime", "1", "--seed", "010"});
  const auto eight = run_scout({"run", config, "--json", "--runtime", "1", "--seed", "8"});
  ASSERT_EQ(ten.exit_code, 0) << ten.err;
  EXPECT_EQ(padded.out, ten.out);
  EXPECT_NE(eight.out, ten.out);
}

TEST(Hardening, SlurmEscapesPercentRefusesABadTimeAndWarnsOfIdleTasks) {
  TempDir dir;
  const std::string suite = source_path("configs/seed-suite.xml");
  const std::string dbs = dir.file("100%done");
  const auto o = run_scout(
      {"slurm", suite, "--array", "20", "--tests", "1", "--db-dir", dbs, "--time", "1-12:30:00"});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  // '%' starts a replacement in a Slurm filename pattern: a literal one is "%%".
  EXPECT_NE(o.out.find("#SBATCH --output=" + dir.file("100%%done") + "/slurm-%A_%a.out\n"),
            std::string::npos)
      << o.out;
  EXPECT_NE(o.out.find("#SBATCH --time=1-12:30:00\n"), std::string::npos);
  // 4 strategies × 3 environments × 1 test = 12 tests for 20 tasks.
  EXPECT_EQ(o.err,
            "scout slurm: warning: --array 20 is more than the suite's 12 tests; tasks 12 to 19 "
            "will have nothing to do\n");
  for (const std::string time : {"nonsense", "1:2:3:4", "-5", "1-", "12:"}) {
    const auto bad = run_scout({"slurm", suite, "--array", "2", "--db-dir", dbs, "--time", time});
    EXPECT_EQ(bad.exit_code, 2) << time;
    EXPECT_EQ(bad.err,
              "scout: error: --time must be a Slurm time limit (minutes, M:S, H:M:S, D-H, "
              "D-H:M, D-H:M:S or UNLIMITED), got \"" +
                  time + "\"\n");
  }
  for (const std::string time : {"30", "90:00", "2:00:00", "3-0", "3-4:05", "UNLIMITED"}) {
    EXPECT_EQ(
        run_scout({"slurm", suite, "--array", "2", "--db-dir", dbs, "--time", time}).exit_code, 0)
        << time;
  }
}

TEST(Hardening, MergeNeverReplacesAnExistingDatabaseUnlessAskedToAddToIt) {
  TempDir dir;
  const std::string config = source_path("configs/example.xml");
  std::vector<std::string> shards;
  for (int k = 0; k < 4; ++k) {
    std::string name = "s";
    name += std::to_string(k);
    name += ".db";
    shards.push_back(dir.file(name));
    ASSERT_EQ(run_scout({"batch", config, "--db", shards.back(), "--tests", "8", "--runtime", "1",
                         "--shard", std::to_string(k) + "/4", "--jobs", "1"})
                  .exit_code,
              0);
  }
  const std::string out = dir.file("all.db");
  const auto first = run_scout({"merge", out, shards[0], shards[1]});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.out, out + ": 4 rows from 2 databases\n");
  const std::string before = testing::read_file(out);
  // A second merge of the other shards into the same name used to replace it (4 of 8 rows).
  const auto again = run_scout({"merge", out, shards[2], shards[3]});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_EQ(again.err, "scout: error: " + out +
                           " exists: merge would replace it; add --into to add the inputs to it, "
                           "or name a new database\n");
  EXPECT_EQ(testing::read_file(out), before);
  const auto into = run_scout({"merge", "--into", out, shards[2], shards[3]});
  ASSERT_EQ(into.exit_code, 0) << into.err;
  EXPECT_EQ(into.out, out + ": 8 rows from 3 databases\n");
  // A shard already in it is a duplicate: refused, the database as it was.
  const std::string merged = testing::read_file(out);
  const auto twice = run_scout({"merge", "--into", out, shards[0]});
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("duplicate row"), std::string::npos) << twice.err;
  EXPECT_EQ(testing::read_file(out), merged);
}

TEST(Hardening, BatchRefusesADamagedDatabase) {
  TempDir dir;
  const std::string db = dir.file("runs.db");
  const std::string config = source_path("configs/example.xml");
  ASSERT_EQ(
      run_scout({"batch", config, "--db", db, "--tests", "300", "--runtime", "0.5"}).exit_code, 0);
  std::string bytes = testing::read_file(db);
  ASSERT_GT(bytes.size(), 6u * 4096u);
  // Garbage over the middle of the file, past the header and the schema's first page.
  for (std::size_t k = 3 * 4096 + 16; k < 5 * 4096; ++k) bytes[k] = static_cast<char>(k * 37);
  testing::write_file(db, bytes);
  const auto o = run_scout({"batch", config, "--db", db, "--tests", "300", "--runtime", "0.5"});
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err.rfind("scout: error: " + db + ": the database is damaged (", 0), 0u) << o.err;
  EXPECT_NE(o.err.find("); restore it, or start a new one with another --db\n"), std::string::npos)
      << o.err;
}

/// A scout process whose stderr the test reads line by line through a pipe (stdout goes to
/// /dev/null), with SIGINT and SIGTERM at their default dispositions, as from a shell.
class Child {
 public:
  explicit Child(const std::vector<std::string>& args) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe");
    pid_ = ::fork();
    if (pid_ == 0) {
      ::signal(SIGINT, SIG_DFL);
      ::signal(SIGTERM, SIG_DFL);
      ::close(fds[0]);
      ::dup2(fds[1], STDERR_FILENO);
      const int null = ::open("/dev/null", O_RDWR);
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDIN_FILENO);
      std::vector<std::string> copy = args;
      std::string binary = SCOUT_BINARY;
      std::vector<char*> argv{binary.data()};
      for (std::string& a : copy) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(SCOUT_BINARY, argv.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    err_ = ::fdopen(fds[0], "r");
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (err_ != nullptr) std::fclose(err_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  /// The next line of its stderr (without the newline), or nullopt at its end.
  std::optional<std::string> line() {
    char* text = nullptr;
    std::size_t size = 0;
    const ssize_t n = ::getline(&text, &size, err_);
    std::optional<std::string> out;
    if (n >= 0) out = std::string(text, static_cast<std::size_t>(n));
    std::free(text);
    if (out && !out->empty() && out->back() == '\n') out->pop_back();
    if (out) lines_.push_back(*out);
    return out;
  }
  /// Reads stderr up to the first line starting with `prefix`; false at its end.
  bool wait_for(const std::string& prefix) {
    return wait_until([&](const std::string& l) { return l.rfind(prefix, 0) == 0; });
  }
  /// Reads stderr up to the first line for which `accept` is true; false at its end.
  template <class Predicate>
  bool wait_until(Predicate accept) {
    while (const std::optional<std::string> l = line()) {
      if (accept(*l)) return true;
    }
    return false;
  }
  /// Reads the rest of stderr, then the exit status (128 + n when killed by signal n).
  int finish() {
    while (line()) {
    }
    int status = 0;
    ::waitpid(pid_, &status, 0);
    reaped_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::FILE* err_ = nullptr;
  std::vector<std::string> lines_;
};

/// Rows of `runs` in the database at `path`, and whether SQLite's quick check finds it sound.
std::pair<std::int64_t, bool> rows_and_soundness(const std::string& path) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  std::int64_t rows = -1;
  bool sound = false;
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, "SELECT count(*) FROM runs", -1, &s, nullptr) == SQLITE_OK &&
      sqlite3_step(s) == SQLITE_ROW) {
    rows = sqlite3_column_int64(s, 0);
  }
  sqlite3_finalize(s);
  if (sqlite3_prepare_v2(db, "PRAGMA quick_check", -1, &s, nullptr) == SQLITE_OK &&
      sqlite3_step(s) == SQLITE_ROW) {
    sound = std::string(reinterpret_cast<const char*>(sqlite3_column_text(s, 0))) == "ok";
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
  return {rows, sound};
}

TEST(Hardening, ASecondBatchOnADatabaseInUseRefusesAtOnce) {
  TempDir dir;
  const std::string db = dir.file("runs.db");
  const std::string config = source_path("configs/example.xml");
  Child first(
      {"batch", config, "--db", db, "--tests", "1000000", "--runtime", "120", "--jobs", "1"});
  // Its banner comes after it has claimed the database.
  ASSERT_TRUE(first.wait_for("batch: suite")) << ::testing::PrintToString(first.lines());
  const auto second = run_scout({"batch", config, "--db", db, "--tests", "10", "--jobs", "1"});
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_EQ(second.err, "scout: error: " + db + ": in use by another batch (pid " +
                            std::to_string(first.pid()) + ")\n");
  ::kill(first.pid(), SIGTERM);
  EXPECT_EQ(first.finish(), 143);
  // Stopped, it let go: the next batch runs, and no lock file is left.
  const auto third = run_scout({"batch", config, "--db", db, "--tests", "1", "--jobs", "1"});
  EXPECT_EQ(third.exit_code, 0) << third.err;
  EXPECT_FALSE(fs::exists(db + ".lock"));
}

TEST(Hardening, SigintAndSigtermStopABatchCleanlyWithItsFinishedTestsCommitted) {
  for (const int signal : {SIGINT, SIGTERM}) {
    TempDir dir;
    const std::string db = dir.file("runs.db");
    Child batch({"batch", source_path("configs/example.xml"), "--db", db, "--tests", "2000",
                 "--runtime", "120", "--jobs", "2"});
    // The first progress line past 0 % ("batch: 100/2000 tests (5.0%), …" or later).
    std::int64_t progressed = 0;
    ASSERT_TRUE(batch.wait_until([&](const std::string& l) {
      if (l.rfind("batch: ", 0) != 0 || l.find("/2000 tests") == std::string::npos) return false;
      progressed = std::stoll(l.substr(7));
      return progressed > 0;
    })) << ::testing::PrintToString(batch.lines());
    ::kill(batch.pid(), signal);
    EXPECT_EQ(batch.finish(), 128 + signal);
    ASSERT_FALSE(batch.lines().empty());
    const std::string last = batch.lines().back();
    const std::string prefix = "stopped: ";
    const std::string suffix = " of 2000 tests done; run the same command to resume";
    ASSERT_EQ(last.rfind(prefix, 0), 0u) << last;
    ASSERT_GT(last.size(), prefix.size() + suffix.size());
    ASSERT_EQ(last.substr(last.size() - suffix.size()), suffix) << last;
    const std::int64_t done =
        std::stoll(last.substr(prefix.size(), last.size() - prefix.size() - suffix.size()));
    EXPECT_GE(done, progressed);
    EXPECT_LT(done, 2000);
    const auto [rows, sound] = rows_and_soundness(db);
    EXPECT_EQ(rows, done) << "signal " << signal;
    EXPECT_TRUE(sound);
    EXPECT_FALSE(fs::exists(db + ".lock"));
  }
}

TEST(Hardening, NamesWithControlCharactersAreRefusedNamingTheAttribute) {
  TempDir dir;
  std::string text = testing::read_file(source_path("configs/example.xml"));
  const std::size_t at = text.find("<environment");
  ASSERT_NE(at, std::string::npos);
  struct Case {
    const char* written;
    const char* shown;
    const char* code;
  };
  for (const Case c : {Case{"a&#10;b", "a\\nb", "U+000A"}, Case{"tab&#9;x", "tab\\tx", "U+0009"},
                       Case{"c1&#133;", "c1\xC2\x85", "U+0085"}}) {
    std::string named = text;
    named.insert(at + std::string("<environment").size(),
                 std::string(" name=\"") + c.written + "\"");
    const std::string config = dir.file("named.xml");
    testing::write_file(config, named);
    const auto o = run_scout({"validate", config});
    EXPECT_EQ(o.exit_code, 2) << c.written;
    const long line = std::count(named.begin(), named.begin() + static_cast<long>(at), '\n') + 1;
    EXPECT_EQ(o.err, "scout: error: " + config + ":" + std::to_string(line) +
                         ": <environment> name must not contain control characters, got \"" +
                         c.shown + "\" (" + c.code + ")\n");
  }
  // A suite's name too, and a name taken from a file's name.
  const std::string suite = dir.file("suite.xml");
  fs::copy_file(source_path("configs/example.xml"), dir.file("example.xml"));
  testing::write_file(suite,
                      "<?xml version=\"1.0\"?>\n<suite name=\"s&#127;x\">\n"
                      "<base file=\"example.xml\"/>\n"
                      "<environments><environment width=\"50\" height=\"50\"/></environments>\n"
                      "<strategies><strategy>random-walk</strategy></strategies>\n</suite>\n");
  const auto o = run_scout({"batch", suite, "--db", dir.file("x.db")});
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "scout: error: " + suite +
                       ":2: <suite> name must not contain control characters, got "
                       "\"s\\x7Fx\" (U+007F)\n");
  const std::string odd = dir.file("new\nline.xml");
  fs::copy_file(source_path("configs/example.xml"), odd);
  const auto stem = run_scout({"batch", odd, "--db", dir.file("y.db")});
  EXPECT_EQ(stem.exit_code, 2);
  EXPECT_NE(stem.err.find("must not contain control characters, got \"new\\nline\" (U+000A)"),
            std::string::npos)
      << stem.err;
  EXPECT_FALSE(fs::exists(dir.file("x.db")));
  EXPECT_FALSE(fs::exists(dir.file("y.db")));
}

TEST(Hardening, ResultsFilesStayInsideTheConfigsFolderAndValidateSaysWhere) {
  TempDir dir;
  fs::create_directory(dir.path() / "configs");
  fs::create_directory(dir.path() / "elsewhere");
  fs::create_directory_symlink(dir.path() / "elsewhere", dir.path() / "configs" / "link");
  const std::string text = testing::read_file(source_path("configs/example.xml"));
  const std::string config = dir.file("configs/c.xml");
  const auto with_results = [&](const std::string& target) {
    std::string t = text;
    t.insert(t.find("</root>"), "<results>" + target + "</results>\n");
    testing::write_file(config, t);
    return static_cast<long>(
        std::count(t.begin(), t.begin() + static_cast<long>(t.find("<results>")), '\n') + 1);
  };
  const std::string folder = fs::weakly_canonical(dir.path() / "configs").string();
  for (const std::string& target :
       {std::string("/etc/scout-results"), std::string("../elsewhere/r.txt"),
        std::string("link/r.txt"), std::string("sub/../../r.txt")}) {
    const long line = with_results(target);
    const auto o = run_scout({"validate", config});
    EXPECT_EQ(o.exit_code, 2) << target;
    EXPECT_EQ(o.err, "scout: error: " + config + ":" + std::to_string(line) +
                         ": <results> must name a file inside the config's folder (" + folder +
                         "), got \"" + target + "\"; name another file with run --results FILE\n");
    EXPECT_EQ(run_scout({"run", config, "--headless", "--runtime", "1"}).exit_code, 2);
  }
  EXPECT_TRUE(fs::is_empty(dir.path() / "elsewhere"));
  with_results("out/../r.txt");
  const auto ok = run_scout({"validate", config});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("\nresults: a run of every test appends one line per test to " +
                        dir.file("configs/r.txt") + "\n"),
            std::string::npos)
      << ok.out;
  // A file named on the command line may be anywhere; it wins over the config's.
  const std::string named = dir.file("elsewhere/named.txt");
  const auto run = run_scout({"run", config, "--headless", "--runtime", "1", "--results", named});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(lines_of(testing::read_file(named)), 1u);
  EXPECT_FALSE(fs::exists(dir.file("configs/r.txt")));
}

/// Runs scout with `args` (output discarded) and returns its exit status and peak resident
/// memory, kB.
std::pair<int, long> status_and_peak_kb(const std::vector<std::string>& args) {
  const pid_t child = ::fork();
  if (child == 0) {
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    std::vector<std::string> copy = args;
    std::string binary = SCOUT_BINARY;
    std::vector<char*> argv{binary.data()};
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(SCOUT_BINARY, argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(child, &status, 0, &usage);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), usage.ru_maxrss};
}

TEST(Hardening, HugeNoiseWithALongStuckTimeRunsInBoundedMemory) {
  // The seed config with noise 10⁶ and no early exit: each step's variance grows by 10⁶ · r,
  // and every measured point's 3σ box used to claim millions of cells (3.5 GB in one test).
  TempDir dir;
  std::string text = testing::read_file(source_path("configs/example.xml"));
  const std::size_t from = text.find("<noise>");
  ASSERT_NE(from, std::string::npos);
  text.replace(from, text.find("</noise>") - from, "<noise>1000000");
  const std::string config = dir.file("noisy.xml");
  testing::write_file(config, text);
  const auto [status, peak_kb] = status_and_peak_kb(
      {"run", config, "--headless", "--runtime", "120", "--set", "stuckTime=1000000"});
  EXPECT_EQ(status, 0);
  EXPECT_LT(peak_kb, 256 * 1024);
}

}  // namespace
}  // namespace scout
