// `scout batch CONFIG_OR_SUITE --db FILE`: every test into the results database (docs/cli.md,
// docs/formats.md#results-database).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/command.h"
#include "eval/batch.h"
#include "eval/batch_lock.h"
#include "io/atomic_file.h"
#include "io/config.h"
#include "io/suite.h"
#include "io/values.h"

namespace scout::cli {
namespace {

struct BatchCliOptions {
  std::string input;
  std::string db;
  std::optional<int> jobs;
  std::string shard;
  std::string maps_dir;
  std::optional<int> tests;
  std::optional<std::string> runtime;
  std::vector<std::string> sets;
};

/// The shard from --shard, else from a Slurm job array's environment, else the whole batch.
eval::Shard resolve_shard(const std::string& flag) {
  if (!flag.empty()) {
    const std::optional<eval::Shard> s = eval::parse_shard(flag);
    if (!s) usage_error("--shard must be K/N with 0 ≤ K < N ≤ 1000000, got \"" + flag + "\"");
    return *s;
  }
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id == nullptr || count == nullptr) return {};
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  const std::optional<std::uint64_t> k = io::parse_uint64(id);
  const std::optional<std::uint64_t> n = io::parse_uint64(count);
  const std::optional<std::uint64_t> lo = min != nullptr ? io::parse_uint64(min) : 0;
  if (!k || !n || !lo || *k < *lo || *k - *lo >= *n) {
    usage_error(std::string("SLURM_ARRAY_TASK_ID=") + id + " and SLURM_ARRAY_TASK_COUNT=" + count +
                " do not make a shard (task IDs must be consecutive)");
  }
  return {*k - *lo, *n};
}

/// Progress on stderr (docs/cli.md): a refreshing line on a terminal, else a line per 5 %.
class ProgressPrinter {
 public:
  ProgressPrinter() : terminal_(::isatty(STDERR_FILENO) == 1) {}

  void operator()(const eval::BatchProgress& p) {
    if (p.preparing) {
      prepare(p);
      return;
    }
    const double fraction = p.total > 0 ? double(p.done) / double(p.total) : 1.0;
    const std::uint64_t ran = p.done - p.resumed;
    const double rate = p.elapsed_seconds > 0 ? double(ran) / p.elapsed_seconds : 0.0;
    char eta[32] = "?";
    if (rate > 0) std::snprintf(eta, sizeof eta, "%.0f s", double(p.total - p.done) / rate);
    char line[160];
    std::snprintf(line, sizeof line, "batch: %llu/%llu tests (%.1f%%), %.1f tests/s, ETA %s",
                  static_cast<unsigned long long>(p.done), static_cast<unsigned long long>(p.total),
                  100.0 * fraction, rate, eta);
    if (terminal_) {
      std::fprintf(stderr, "\r%s\033[K", line);
      if (p.done == p.total) std::fputc('\n', stderr);
    } else {
      const int step = static_cast<int>(std::floor(fraction * 20.0));
      if (step <= last_step_) return;
      last_step_ = step;
      std::fprintf(stderr, "%s\n", line);
    }
    std::fflush(stderr);
  }

 private:
  bool terminal_;
  int last_step_ = -1;
  bool announced_ = false;

  /// Says what it is doing once building the environments and truth grids has taken a second
  /// (a terminal sees the count; a log gets one line).
  void prepare(const eval::BatchProgress& p) {
    if (p.elapsed_seconds < 1.0) return;
    if (terminal_) {
      std::fprintf(stderr, "\rbatch: building environments and ground-truth grids: %llu/%llu\033[K",
                   static_cast<unsigned long long>(p.done),
                   static_cast<unsigned long long>(p.total));
      if (p.done == p.total) std::fputs("\r\033[K", stderr);
    } else if (!announced_) {
      std::fprintf(stderr, "batch: building environments and ground-truth grids (%llu)…\n",
                   static_cast<unsigned long long>(p.total));
    }
    announced_ = true;
    std::fflush(stderr);
  }
};

int batch_command(const BatchCliOptions& opt) {
  if (opt.jobs && (*opt.jobs < 1 || *opt.jobs > 1024)) usage_error("--jobs must be 1 to 1024");
  if (opt.tests && (*opt.tests < 1 || *opt.tests > io::kMaxTests)) {
    usage_error("--tests must be an integer from 1 to " + std::to_string(io::kMaxTests));
  }
  const std::vector<io::Setting> settings = io::parse_settings(opt.sets, opt.runtime);
  const eval::Shard shard = resolve_shard(opt.shard);
  io::Suite suite = io::load_suite_or_config(opt.input);
  if (opt.tests) suite.tests = *opt.tests;
  io::apply_settings(suite, settings);

  eval::BatchOptions options;
  options.jobs = opt.jobs.value_or(eval::available_cores());
  options.shard = shard;
  if (!opt.maps_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(opt.maps_dir, ec);
    if (ec || !std::filesystem::is_directory(opt.maps_dir)) {
      throw io::SystemError(opt.maps_dir, std::string("cannot create the maps folder: ") +
                                              (ec ? ec.message() : "not a directory"));
    }
    options.maps_dir = opt.maps_dir;
  }
  // SIGINT and SIGTERM stop the batch after committing what is done (a second one at once).
  io::install_cooperative_stop();
  options.stop = &io::stop_signal();
  const eval::BatchLock lock(opt.db);
  eval::prepare_database(suite, opt.db);
  const std::size_t variants = suite.variants().size();
  const std::string variant_text =
      variants > 1 ? std::to_string(variants) + " variants × " : std::string();
  std::fprintf(stderr,
               "batch: suite \"%s\": %s%zu environment%s × %zu strateg%s × %s × %g s, "
               "shard %llu/%llu, %d job%s, into %s\n",
               suite.name.c_str(), variant_text.c_str(), suite.environments.size(),
               suite.environments.size() == 1 ? "" : "s", suite.strategies.size(),
               suite.strategies.size() == 1 ? "y" : "ies", counted(suite.tests, "test").c_str(),
               suite.base.runtime, static_cast<unsigned long long>(shard.index),
               static_cast<unsigned long long>(shard.count), options.jobs,
               options.jobs == 1 ? "" : "s", opt.db.c_str());
  ProgressPrinter printer;
  const eval::BatchSummary s =
      eval::run_batch(suite, opt.db, options, [&](const eval::BatchProgress& p) { printer(p); });
  std::printf("%s: %s in this shard: %llu already done, %llu run in %.2f s\n", opt.db.c_str(),
              counted(s.total, "test").c_str(), static_cast<unsigned long long>(s.resumed),
              static_cast<unsigned long long>(s.ran), s.wall_seconds);
  if (s.stopped) {
    std::fprintf(stderr, "stopped: %llu of %llu tests done; run the same command to resume\n",
                 static_cast<unsigned long long>(s.resumed + s.ran),
                 static_cast<unsigned long long>(s.total));
    return 128 + io::stop_signal().load();
  }
  return 0;
}

}  // namespace

Subcommand add_batch(CLI::App& app) {
  auto opt = std::make_shared<BatchCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "Run every test of a suite (or a config) in parallel into an SQLite results database. "
      "Resumable: run again on the same database, it does only the tests that are missing.");
  cmd->add_option("CONFIG_OR_SUITE", opt->input, "suite file (<suite>) or config file (<root>)")
      ->required();
  cmd->add_option("--db", opt->db, "results database (SQLite), created when missing")->required();
  cmd->add_option("--maps-dir", opt->maps_dir,
                  "write each test's maps (as run --map-out) to DIR/ENVIRONMENT-STRATEGY-TEST.*");
  cmd->add_option("--jobs", opt->jobs, "worker threads (default: every available core)")
      ->transform(decimal(1, 1024));
  cmd->add_option("--shard", opt->shard,
                  "K/N: only every N-th test from K (0-based); default: from "
                  "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT when set, else all tests");
  cmd->add_option("--tests", opt->tests, "tests per (environment, strategy), overriding the suite")
      ->transform(decimal(1, io::kMaxTests));
  cmd->add_option("--runtime", opt->runtime, "simulated seconds per test, overriding the suite");
  cmd->add_option("--set", opt->sets,
                  "NAME=VALUE: set a scenario parameter after the suite's own <set>s "
                  "(repeatable; docs/config.md)")
      ->take_all()
      ->allow_extra_args(false);
  cmd->footer(
      "Each test's seed comes from the base seed, environment, strategy and test index, so the "
      "rows are the same whatever --jobs, --shard or interruptions. See docs/evaluation.md.");
  return {cmd, [opt] { return batch_command(*opt); }};
}

}  // namespace scout::cli
