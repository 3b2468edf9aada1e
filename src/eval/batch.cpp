#include "eval/batch.h"

#include <malloc.h>
#include <sched.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/random/rng.h"
#include "core/sim/parameters.h"
#include "core/sim/simulation.h"
#include "io/map.h"
#include "io/values.h"

namespace scout::eval {

namespace {

using Clock = std::chrono::steady_clock;

/// Rows a transaction gathers at most, and how long a finished row may wait for its commit.
constexpr std::size_t kCommitRows = 64;
constexpr auto kCommitDelay = std::chrono::milliseconds(200);
/// Finished rows waiting for the writer before workers pause (keeps memory bounded).
constexpr std::size_t kQueueCapacity = 1024;
/// Test indices whose done/missing state the work source reads from the database at once.
constexpr std::int64_t kChunk = 4096;

void append(std::string& out, double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, ec == std::errc() ? end : buf);
}

void field(std::string& out, const char* name, double v) {
  out += name;
  out += '=';
  append(out, v);
  out += '\n';
}

/// The first exception any thread raised; the others stop when it is set.
class Failure {
 public:
  void set(std::exception_ptr e) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = std::move(e);
    failed_.store(true);
  }
  bool failed() const { return failed_.load(); }
  void rethrow() {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr error_;
  std::atomic<bool> failed_{false};
};

/// One test to run: pair p = (variant × environments + environment) × strategies + strategy,
/// test index.
struct Item {
  std::size_t pair = 0;
  std::int64_t test = 0;
};

/// Hands out the shard's missing tests in order, reading which are done from the database a
/// chunk at a time (memory does not grow with the number of tests).
class WorkSource {
 public:
  WorkSource(const io::Suite& suite, const std::string& db_path, Shard shard)
      : suite_(suite),
        db_(db_path, ResultsDb::Mode::create),  // read-write: the last to close ends the WAL
        shard_(shard),
        variants_(suite.variants()),
        pairs_(variants_.size() * suite.environments.size() * suite.strategies.size()),
        done_query_(db_.handle(), db_path,
                    "SELECT test FROM runs WHERE environment=?1 AND strategy=?2 AND test>=?3 "
                    "AND test<?4 AND variant=?5") {
    start_pair(0);
  }

  /// Tests of this shard the database already holds.
  std::uint64_t count_done() {
    Statement s(db_.handle(), db_.path(),
                "SELECT count(*) FROM runs WHERE environment=?1 AND strategy=?2 AND test>=0 AND "
                "test<?3 AND (?4 + test) % ?5 = ?6 AND variant=?7");
    std::uint64_t n = 0;
    for (std::size_t p = 0; p < pairs_; ++p) {
      s.bind(1, environment(p));
      s.bind(2, strategy(p));
      s.bind(3, std::int64_t{suite_.tests});
      s.bind(4, static_cast<std::int64_t>(p) * suite_.tests);
      s.bind(5, static_cast<std::int64_t>(shard_.count));
      s.bind(6, static_cast<std::int64_t>(shard_.index));
      s.bind(7, variant(p));
      s.step();
      n += static_cast<std::uint64_t>(s.int64(0));
      s.reset();
    }
    return n;
  }

  /// The next missing test, or nullopt when there is none.
  std::optional<Item> next() {
    std::lock_guard lock(mutex_);
    while (pair_ < pairs_) {
      if (test_ >= suite_.tests) {
        start_pair(pair_ + 1);
        continue;
      }
      if (test_ < chunk_lo_ || test_ >= chunk_lo_ + kChunk) load_chunk(test_);
      const std::int64_t t = test_;
      test_ += static_cast<std::int64_t>(shard_.count);
      if (!done_[static_cast<std::size_t>(t - chunk_lo_)]) return Item{pair_, t};
    }
    return std::nullopt;
  }

  const std::string& environment(std::size_t pair) const {
    return suite_.environments[(pair / suite_.strategies.size()) % suite_.environments.size()].name;
  }
  const std::string& variant(std::size_t pair) const {
    return variants_[pair / (suite_.strategies.size() * suite_.environments.size())].name;
  }
  const std::string& strategy(std::size_t pair) const {
    return suite_.strategies[pair % suite_.strategies.size()].name;
  }

 private:
  void start_pair(std::size_t p) {
    pair_ = p;
    chunk_lo_ = -kChunk - 1;  // nothing loaded
    if (p >= pairs_) return;
    // The first test t of pair p with (p × tests + t) mod count = index.
    const std::uint64_t n = shard_.count;
    const std::uint64_t base = (static_cast<std::uint64_t>(p) * std::uint64_t(suite_.tests)) % n;
    test_ = static_cast<std::int64_t>((shard_.index + n - base) % n);
  }

  void load_chunk(std::int64_t lo) {
    chunk_lo_ = lo;
    done_.assign(kChunk, false);
    done_query_.bind(1, environment(pair_));
    done_query_.bind(2, strategy(pair_));
    done_query_.bind(3, lo);
    done_query_.bind(4, lo + kChunk);
    done_query_.bind(5, variant(pair_));
    while (done_query_.step()) done_[static_cast<std::size_t>(done_query_.int64(0) - lo)] = true;
    done_query_.reset();
  }

  const io::Suite& suite_;
  ResultsDb db_;
  Shard shard_;
  std::vector<io::Variant> variants_;
  std::size_t pairs_;
  Statement done_query_;
  std::mutex mutex_;
  std::size_t pair_ = 0;
  std::int64_t test_ = 0;
  std::int64_t chunk_lo_ = 0;
  std::vector<bool> done_;
};

/// The single database writer: finished rows queue here and are committed by one thread in
/// transactions of up to kCommitRows rows, or after kCommitDelay.
class Writer {
 public:
  Writer(const std::string& db_path, Failure& failure)
      : db_(db_path, ResultsDb::Mode::create), failure_(failure) {
    thread_ = std::thread([this] { loop(); });
  }
  ~Writer() { close(); }

  /// Queues a finished row; blocks while the queue is full. Returns false when the batch failed.
  bool push(RunRow row) {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return queue_.size() < kQueueCapacity || stopped_; });
    if (stopped_) return false;
    queue_.push_back(std::move(row));
    // The writer waits for a first row (then at most kCommitDelay) or for a full transaction.
    if (queue_.size() == 1 || queue_.size() >= kCommitRows) rows_.notify_one();
    return true;
  }

  /// Commits what is queued and ends the thread.
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    rows_.notify_one();
    if (thread_.joinable()) thread_.join();
  }

  std::uint64_t committed() const { return committed_.load(); }

 private:
  void loop() {
    std::vector<RunRow> batch;
    Clock::time_point first{};
    try {
      for (;;) {
        bool closing = false;
        {
          std::unique_lock lock(mutex_);
          if (batch.empty()) {
            rows_.wait(lock, [&] { return !queue_.empty() || closed_; });
          } else {
            rows_.wait_until(lock, first + kCommitDelay, [&] {
              return batch.size() + queue_.size() >= kCommitRows || closed_;
            });
          }
          if (batch.empty() && !queue_.empty()) first = Clock::now();
          while (!queue_.empty()) {
            batch.push_back(std::move(queue_.front()));
            queue_.pop_front();
          }
          closing = closed_;
        }
        space_.notify_all();
        if (!batch.empty() &&
            (closing || batch.size() >= kCommitRows || Clock::now() >= first + kCommitDelay)) {
          db_.insert(batch);
          committed_ += batch.size();
          batch.clear();
        }
        if (closing && batch.empty()) return;
      }
    } catch (...) {
      failure_.set(std::current_exception());
      std::lock_guard lock(mutex_);
      stopped_ = true;
      space_.notify_all();
    }
  }

  ResultsDb db_;
  Failure& failure_;
  std::mutex mutex_;
  std::condition_variable rows_;
  std::condition_variable space_;
  std::deque<RunRow> queue_;
  bool closed_ = false;
  bool stopped_ = false;
  std::atomic<std::uint64_t> committed_{0};
  std::thread thread_;
};

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

std::optional<Shard> parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const std::optional<std::uint64_t> k = io::parse_uint64(text.substr(0, slash));
  const std::optional<std::uint64_t> n = io::parse_uint64(text.substr(slash + 1));
  if (!k || !n || *n == 0 || *k >= *n || *n > 1'000'000) return std::nullopt;
  return Shard{*k, *n};
}

std::string configuration_text(const io::Suite& suite) {
  std::string out = "suite=" + suite.name + "\n";
  // The parameters this identity listed from the start are always written, in the table's
  // order; a parameter added since is written only when it differs from its default, so that an
  // existing database's identity stays the same (docs/evaluation.md).
  const ScenarioSpec& b = suite.base;
  const auto write = [&](const Parameter& p) {
    const std::optional<double> v = p.get(b);
    if (v) {
      field(out, std::string(p.identity).c_str(), *v);
    } else {
      out += std::string(p.identity) + "=" + std::string(p.unset) + "\n";
    }
  };
  for (const Parameter& p : parameters()) {
    if (p.original_identity) write(p);
  }
  out += "base_seed=" + std::to_string(b.base_seed) + "\n";
  for (const Parameter& p : parameters()) {
    if (!p.original_identity && p.get(b) != p.default_value) write(p);
  }
  for (const EnvironmentSpec& e : suite.environments) {
    out += "environment=" + e.name + "\n";
    field(out, " width", e.width);
    field(out, " height", e.height);
    for (const ObstacleSpec& o : e.obstacles) {
      out += o.beacon ? " beacon" : " obstacle";
      for (const Vec2& v : o.vertices) {
        out += ' ';
        append(out, v.x);
        out += ',';
        append(out, v.y);
      }
      out += '\n';
    }
    // Map worlds only, so a polygon world's text (and its database identity) is unchanged.
    if (e.map) {
      const ObstacleBitmap& m = *e.map;
      // FNV-1a over the obstacle flags: the pixels, not the file's bytes, are the world.
      std::uint64_t hash = 0xcbf29ce484222325ull;
      for (const std::uint8_t p : m.obstacle) hash = (hash ^ p) * 0x100000001b3ull;
      out += " map " + std::to_string(m.columns) + "x" + std::to_string(m.rows) + " pixels ";
      append(out, m.resolution);
      out += " origin ";
      append(out, m.origin.x);
      out += ',';
      append(out, m.origin.y);
      out += " fnv1a " + std::to_string(hash) + "\n";
    }
    if (e.start) {
      out += " start ";
      append(out, e.start->position.x);
      out += ',';
      append(out, e.start->position.y);
      out += ',';
      append(out, e.start->heading);
      out += '\n';
    }
  }
  for (const io::SuiteStrategy& s : suite.strategies) {
    out += "strategy=" + s.name + "\n";
    for (const auto& [name, value] : s.params) field(out, (" " + name).c_str(), value);
  }
  // Sweeps only, so a suite without them keeps its identity.
  for (const io::Sweep& sweep : suite.sweeps) {
    out += "sweep=" + std::string(sweep.parameter->name) + "\n";
    for (const double v : sweep.values) field(out, " value", v);
  }
  return out;
}

Meta suite_meta(const io::Suite& suite) {
  const std::string text = configuration_text(suite);
  std::string runtime;
  append(runtime, suite.base.runtime);
  return {
      {"format", "scout-results 1"},
      {"configuration", hex64(fnv1a64(text))},
      {"suite", suite.name},
      {"runtime", runtime},
      {"scout_version", SCOUT_VERSION},
      {"configuration_text", text},
  };
}

std::string map_file_prefix(const std::string& dir, const std::string& environment,
                            const std::string& strategy, std::int64_t test) {
  std::string name = environment + "-" + strategy + "-" + std::to_string(test);
  for (char& c : name) {
    const bool kept = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '-';
    if (!kept) c = '_';
  }
  return dir + "/" + name;
}

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

void prepare_database(const io::Suite& suite, const std::string& db_path) {
  const Meta want = suite_meta(suite);
  ResultsDb db(db_path, ResultsDb::Mode::create);
  // Garbage in the middle of the file can leave the rows readable enough to look done.
  if (const std::optional<std::string> damage = db.damage()) {
    throw DbError(db_path, "the database is damaged (" + *damage +
                               "); restore it, or start a new one with another --db");
  }
  const Meta have = db.meta();
  if (have.empty()) {
    if (db.count() != 0) throw DbError(db_path, "the database has rows but no meta table entries");
    db.set_meta(want);
  } else if (const std::optional<std::string> why = meta_mismatch(have, want)) {
    throw DbError(db_path, "the database holds results of another configuration (" + *why +
                               "); use another --db");
  }
}

BatchSummary run_batch(const io::Suite& suite, const std::string& db_path,
                       const BatchOptions& options,
                       const std::function<void(const BatchProgress&)>& progress) {
  const auto started = Clock::now();
  prepare_database(suite, db_path);
  // Every test allocates and frees the same few megabytes. glibc would hand them back to the
  // kernel each time and fault them in again on the next test (about 13 faults a test, ~5 µs
  // each on this VM: 16 % of a batch's CPU time). Keeping freed memory in the process costs
  // nothing extra at the peak.
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);

  // Immutable per-pair state, shared by every worker; building it is reported (a large map and
  // its truth grid take a while).
  const std::vector<io::Variant> variants = suite.variants();
  const std::uint64_t to_prepare =
      suite.environments.size() *
      (1 + variants.size() * static_cast<std::uint64_t>(suite.strategies.size()));
  std::uint64_t prepared = 0;
  const auto prepared_one = [&] {
    ++prepared;
    if (!progress) return;
    progress({prepared, to_prepare, 0,
              std::chrono::duration<double>(Clock::now() - started).count(), true});
  };
  std::vector<std::shared_ptr<const Environment>> environments;
  for (const EnvironmentSpec& e : suite.environments) {
    environments.push_back(build_environment(e));
    prepared_one();
  }
  std::vector<std::shared_ptr<const ScenarioSpec>> scenarios;
  std::vector<std::shared_ptr<const TruthGrid>> truths;  // built once, copied by each test
  for (const io::Variant& v : variants) {
    for (std::size_t e = 0; e < suite.environments.size(); ++e) {
      for (std::size_t s = 0; s < suite.strategies.size(); ++s) {
        ScenarioSpec spec = suite.scenario(v, e, s);
        if (!options.maps_dir.empty()) spec.build_occupancy = true;  // every test's map is written
        scenarios.push_back(std::make_shared<const ScenarioSpec>(std::move(spec)));
        truths.push_back(build_truth(*scenarios.back(), *environments[e]));
        prepared_one();
      }
    }
  }

  const std::uint64_t all = suite.total_tests();
  BatchSummary summary;
  summary.total =
      options.shard.index < all ? (all - options.shard.index - 1) / options.shard.count + 1 : 0;
  WorkSource source(suite, db_path, options.shard);
  summary.resumed = source.count_done();

  Failure failure;
  std::atomic<std::uint64_t> finished{0};
  std::mutex wait_mutex;
  std::condition_variable wake;
  int running = std::max(1, options.jobs);
  const auto stopping = [&] {
    return options.stop != nullptr && options.stop->load(std::memory_order_relaxed) != 0;
  };
  {
    Writer writer(db_path, failure);
    std::vector<std::thread> workers;
    for (int j = 0; j < std::max(1, options.jobs); ++j) {
      workers.emplace_back([&] {
        try {
          while (!failure.failed() && !stopping()) {
            const std::optional<Item> item = source.next();
            if (!item) break;
            const ScenarioSpec& spec = *scenarios[item->pair];
            const std::uint64_t seed =
                test_seed(spec.base_seed, spec.environment.name, spec.strategy,
                          static_cast<std::uint64_t>(item->test));
            const auto t0 = Clock::now();
            const std::size_t pairs = suite.environments.size() * suite.strategies.size();
            Simulation sim(scenarios[item->pair],
                           environments[(item->pair % pairs) / suite.strategies.size()], seed,
                           truths[item->pair]);
            while (!sim.finished() && !stopping()) sim.step();
            if (!sim.finished()) break;  // stopped: the test is abandoned, not recorded
            if (!options.maps_dir.empty()) {
              // A variant's maps carry its name, so that variants do not overwrite each other's.
              const std::string& variant = variants[item->pair / pairs].name;
              io::write_map(map_file_prefix(options.maps_dir,
                                            variant.empty() ? spec.environment.name
                                                            : variant + "-" + spec.environment.name,
                                            spec.strategy, item->test),
                            sim);
            }
            RunRow row = record_of(sim.metrics());
            row.series = sim.samples();
            row.suite = suite.name;
            row.variant = variants[item->pair / pairs].name;
            row.environment = spec.environment.name;
            row.strategy = spec.strategy;
            row.test = item->test;
            row.seed = seed;
            row.runtime = spec.runtime;
            row.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
            if (!writer.push(std::move(row))) break;
            ++finished;
          }
        } catch (...) {
          failure.set(std::current_exception());
        }
        {
          std::lock_guard lock(wait_mutex);
          --running;
        }
        wake.notify_all();
      });
    }
    const auto report = [&] {
      if (!progress) return;
      progress({summary.resumed + finished.load(), summary.total, summary.resumed,
                std::chrono::duration<double>(Clock::now() - started).count(), false});
    };
    {
      std::unique_lock lock(wait_mutex);
      while (running > 0) {
        wake.wait_for(lock, std::chrono::milliseconds(250), [&] { return running == 0; });
        lock.unlock();
        report();
        lock.lock();
      }
    }
    for (std::thread& w : workers) w.join();
    writer.close();
    summary.ran = writer.committed();
  }
  failure.rethrow();
  summary.stopped = summary.resumed + summary.ran < summary.total && stopping();
  summary.wall_seconds = std::chrono::duration<double>(Clock::now() - started).count();
  if (progress)
    progress({summary.resumed + summary.ran, summary.total, summary.resumed, summary.wall_seconds,
              false});
  return summary;
}

}  // namespace scout::eval
