// The whole seed protocol (docs/overview.md#performance-targets): configs/seed-suite.xml, 4
// strategies × 3 environments × 100 tests × 120 s, through scout's batch runner into an SQLite
// database, at 1 and 2 jobs.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "eval/batch.h"
#include "io/suite.h"

namespace {

namespace fs = std::filesystem;

const fs::path kConfigs = fs::path(SCOUT_SOURCE_DIR) / "configs";

/// CPU seconds this process has used, all threads.
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void BM_SeedProtocol(benchmark::State& state) {
  const scout::io::Suite suite = scout::io::load_suite((kConfigs / "seed-suite.xml").string());
  const fs::path db =
      fs::temp_directory_path() / ("scout-protocol-" + std::to_string(::getpid()) + ".db");
  double cpu = 0;
  double wall = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove(db);
    state.ResumeTiming();
    const double cpu0 = process_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    const scout::eval::BatchSummary s =
        scout::eval::run_batch(suite, db.string(), {static_cast<int>(state.range(0)), {}});
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += process_cpu_seconds() - cpu0;
    if (s.ran != suite.total_tests()) state.SkipWithError("not every test ran");
  }
  // CPU seconds of all threads, and how many cores they kept busy on average: on an idle
  // machine the wall time at J jobs is about cpu_s / J when cores_busy ≈ J.
  state.counters["cpu_s"] = benchmark::Counter(cpu, benchmark::Counter::kAvgIterations);
  state.counters["cores_busy"] = wall > 0 ? cpu / wall : 0;
  fs::remove(db);
  state.counters["tests"] = static_cast<double>(suite.total_tests());
  state.counters["tests/s"] = benchmark::Counter(static_cast<double>(suite.total_tests()),
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SeedProtocol)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(false);

}  // namespace

BENCHMARK_MAIN();
