#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "eval/db.h"
#include "io/suite.h"

// Batch evaluation (docs/cli.md `batch`): every test of a suite, in parallel, into a results
// database, resumable and independent of thread count, shard split and interruption.

namespace scout::eval {

/// Every `count`-th test from `index` (0-based) of a suite's tests enumerated as (environment,
/// strategy, test) in suite order: test t of pair p has the global index p × tests + t.
struct Shard {
  std::uint64_t index = 0;
  std::uint64_t count = 1;
};

/// Parses "K/N" (0 ≤ K < N), or nullopt when `text` is not of that form.
std::optional<Shard> parse_shard(const std::string& text);

struct BatchOptions {
  int jobs = 1;  ///< Worker threads, ≥ 1.
  Shard shard;
  /// When not empty, an existing folder: each test run writes its maps there
  /// (map_file_prefix), as `run --map-out` does.
  std::string maps_dir = {};
  /// When it becomes non-zero (a stop signal, io::stop_signal()), the batch stops: tests under
  /// way are abandoned, finished ones are committed, run_batch returns with `stopped` set.
  const std::atomic<int>* stop = nullptr;
};

/// The path prefix of a test's maps in `dir`: DIR/ENVIRONMENT-STRATEGY-TEST, every character of
/// the names other than letters, digits, '.', '_' and '-' replaced by '_'.
std::string map_file_prefix(const std::string& dir, const std::string& environment,
                            const std::string& strategy, std::int64_t test);

/// How far a batch is: tests of this shard done (including those found done at the start).
struct BatchProgress {
  std::uint64_t done = 0;
  std::uint64_t total = 0;
  std::uint64_t resumed = 0;   ///< Found already in the database at the start.
  double elapsed_seconds = 0;  ///< Since the batch started.
  /// Before the first test: the environments and ground-truth grids built so far (`done`) of
  /// all to build (`total`), one report after each; `resumed` is 0 then.
  bool preparing = false;
};

struct BatchSummary {
  std::uint64_t total = 0;    ///< Tests of this shard.
  std::uint64_t resumed = 0;  ///< Already in the database, skipped.
  std::uint64_t ran = 0;      ///< Run and committed now.
  double wall_seconds = 0;
  bool stopped = false;  ///< Stopped by BatchOptions::stop before every test was done.
};

/// The canonical text of everything that determines a suite's rows except the number of tests
/// (so a batch with more --tests extends a database): environments, strategies and their
/// parameters, robot, detector, grid, stepping, stuck detection, runtime, base seed.
std::string configuration_text(const io::Suite& suite);

/// The meta entries of a suite's results (kIdentityKeys and the configuration text).
Meta suite_meta(const io::Suite& suite);

/// Opens (creating when missing) the results database at `db_path` for `suite`: records the
/// suite's meta in a new database, and throws DbError when the database holds results of
/// another configuration or is not a results database.
void prepare_database(const io::Suite& suite, const std::string& db_path);

/// Runs every test of `suite` in `options.shard` that `db_path` does not hold yet, on
/// `options.jobs` threads, committing finished tests in batched transactions from one writer
/// thread, after prepare_database. Calls `progress` from the calling thread a few times a second
/// and at the end. The caller holds the database's BatchLock (eval/batch_lock.h) when other
/// processes might use it.
BatchSummary run_batch(const io::Suite& suite, const std::string& db_path,
                       const BatchOptions& options,
                       const std::function<void(const BatchProgress&)>& progress = {});

/// Cores this process may run on (its CPU affinity), at least 1.
int available_cores();

}  // namespace scout::eval
