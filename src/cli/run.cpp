// `scout run CONFIG`: a config's tests in sequence (the seed's automation, thesis 3.6.2).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/command.h"
#include "core/random/rng.h"
#include "core/sim/simulation.h"
#include "io/atomic_file.h"
#include "io/config.h"
#include "io/map.h"
#include "io/results_file.h"
#include "io/suite.h"
#include "io/trace.h"
#include "results/json.h"
#ifdef SCOUT_HAVE_VIEWER
#include "viewer/viewer.h"
#endif

namespace scout::cli {
namespace {

struct RunOptions {
  std::string config;
  bool headless = false;
  std::optional<std::uint64_t> seed;
  std::optional<int> test;
  std::optional<std::string> runtime;
  std::vector<std::string> sets;
  std::optional<std::string> trace;
  std::optional<std::string> map_out;
  std::string results;
  bool json = false;
  bool quiet = false;
};

/// Refuses a --map-out PREFIX that names a folder ("/tmp", "out/", "."), which would write
/// "/tmp.json" or "out/.json", an empty one, and one in a folder that does not exist.
void check_map_prefix(const std::string& prefix) {
  namespace fs = std::filesystem;
  const std::string name = fs::path(prefix).filename().string();
  std::error_code ec;
  if (prefix.empty() || name.empty() || name == "." || name == ".." ||
      fs::is_directory(prefix, ec)) {
    usage_error("--map-out needs a file prefix, not a folder: " + quoted(prefix) + " would write " +
                quoted(prefix + ".json") + "; give e.g. --map-out " +
                (prefix.empty() ? std::string("map") : (fs::path(prefix) / "map").string()) +
                " for map.json, map.pgm and map.yaml");
  }
  // A missing folder is found now, not after the run.
  const fs::path folder = fs::path(prefix).parent_path();
  if (!folder.empty() && !fs::is_directory(folder, ec)) {
    usage_error("--map-out " + quoted(prefix) + ": no folder " + quoted(folder.string()) +
                " to write into");
  }
}

/// Progress of a run on a terminal's stderr: one line rewritten in place, as `batch` does
/// (docs/cli.md); nothing when stderr is not a terminal.
class RunProgress {
 public:
  RunProgress(bool enabled, int tests, double runtime)
      : enabled_(enabled && ::isatty(STDERR_FILENO) == 1), tests_(tests), runtime_(runtime) {}

  /// Shows that test `index` (0-based among those run) has simulated `time` seconds.
  void update(int index, double time) {
    if (!enabled_) return;
    std::fprintf(stderr, "\rrun: test %d/%d, %.0f of %g s\033[K", index + 1, tests_, time,
                 runtime_);
    std::fflush(stderr);
    shown_ = true;
  }

  /// Clears the line before a test's result is printed on stdout.
  void clear() {
    if (!shown_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
  }

 private:
  bool enabled_;
  int tests_;
  double runtime_;
  bool shown_ = false;
};

int run_command(const RunOptions& opt) {
  const std::vector<io::Setting> settings = io::parse_settings(opt.sets, opt.runtime);
  io::Config config = io::load_config(opt.config);
  ScenarioSpec& spec = config.scenario;
  if (opt.seed) spec.base_seed = *opt.seed;
  io::apply_settings(spec, settings);
  if (opt.test && (*opt.test < 0 || *opt.test >= config.tests)) {
    usage_error("--test " + std::to_string(*opt.test) + " is out of range: " + opt.config +
                " has tests 0.." + std::to_string(config.tests - 1));
  }
  // --trace and --map-out describe one test: test 0 unless --test says otherwise. Only a run of
  // the whole sequence appends to the config's results file, as the seed's automation did.
  if (opt.trace && opt.trace->empty()) usage_error("--trace needs a file name");
  if (opt.map_out) check_map_prefix(*opt.map_out);
  const bool one_test = opt.test || opt.trace || opt.map_out;
  const int first = opt.test.value_or(0);
  const int last = one_test ? first : config.tests - 1;
  const std::string results =
      one_test ? std::string() : (opt.results.empty() ? config.results_file : opt.results);
#ifdef SCOUT_HAVE_VIEWER
  // With a display and no headless output asked for (--trace, --map-out, --json imply
  // --headless), the viewer runs the tests instead (docs/cli.md).
  if (!opt.headless && !opt.trace && !opt.map_out && !opt.json && !opt.quiet &&
      viewer::display_available()) {
    viewer::ViewerOptions v;
    v.config = std::move(config);
    v.first_test = static_cast<std::uint64_t>(first);
    return viewer::run_viewer(v);
  }
#endif

  if (opt.map_out) spec.build_occupancy = true;
  const auto shared_spec = std::make_shared<const ScenarioSpec>(spec);
  const int count = last - first + 1;
  if (!opt.json && !opt.quiet) {
    std::printf("%s: %s in \"%s\" (%g × %g), %d test%s × %g s at %g Hz%s%s\n", opt.config.c_str(),
                spec.strategy.c_str(), spec.environment.name.c_str(), spec.environment.width,
                spec.environment.height, count, count == 1 ? "" : "s", spec.runtime, spec.step_rate,
                results.empty() ? "" : ", appending to ", results.c_str());
    std::fflush(stdout);
  }
  const auto env = build_environment(spec.environment);
  const auto truth = build_truth(spec, *env);
  std::unique_ptr<io::AtomicFile> trace;
  if (opt.trace) trace = std::make_unique<io::AtomicFile>(*opt.trace);
  RunProgress progress(!opt.quiet, count, spec.runtime);
  for (int test = first; test <= last; ++test) {
    const std::uint64_t seed = test_seed(spec.base_seed, spec.environment.name, spec.strategy,
                                         static_cast<std::uint64_t>(test));
    Simulation sim(shared_spec, env, seed, truth);
    const auto start = std::chrono::steady_clock::now();
    std::string line;
    if (trace) {
      line = io::trace_header(spec, seed);
      line += '\n';
      trace->write(line);
    }
    progress.update(test - first, 0.0);
    while (!sim.finished()) {
      const StepRecord& r = sim.step();
      if (r.step % 600 == 0) progress.update(test - first, r.time);
      if (trace) {
        line = io::trace_line(r);
        line += '\n';
        trace->write(line);
      }
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const RunMetrics& m = sim.metrics();
    if (!results.empty()) io::append_line(results, io::results_line(m));
    progress.clear();
    if (opt.json) {
      RunRecord record = record_of(m);
      record.seed = sim.seed();
      std::printf("%s\n", results::run_json(record).c_str());
    } else if (!opt.quiet) {
      char exit[64] = "";
      if (m.early_exit) std::snprintf(exit, sizeof exit, ", stuck at %.3f s", m.exit_time);
      std::printf(
          "test %d: seed %llu, completeness %.4f, accuracy %.4f%s, coverage %.4f, ate %.3f units,"
          " %llu steps, %llu collisions, %llu fixes, path %.3f units, %.4f s wall (%.0f× real"
          " time)\n",
          test, static_cast<unsigned long long>(seed), m.completeness, m.accuracy, exit, m.coverage,
          m.ate, static_cast<unsigned long long>(m.steps),
          static_cast<unsigned long long>(m.collisions), static_cast<unsigned long long>(m.fixes),
          m.path_length, wall, wall > 0 ? m.sim_time / wall : 0.0);
    }
    if (opt.map_out) io::write_map(*opt.map_out, sim);
    std::fflush(stdout);
  }
  if (trace) trace->commit();
  return 0;
}

}  // namespace

Subcommand add_run(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run a config's tests in sequence: in the viewer when a display is present, else (or with "
      "--headless, --trace, --map-out or --json) headless. A headless run of the whole sequence "
      "appends a line per test to the config's <results> file.");
  cmd->add_option("CONFIG", opt->config, "configuration file (XML)")->required();
  cmd->add_flag("--headless", opt->headless, "no viewer, even when a display is present");
  cmd->add_option("--seed", opt->seed, "base seed (default: the config's, else 1)")
      ->transform(decimal(0, UINT64_MAX));
  cmd->add_option("--test", opt->test, "run only test I (0-based)")
      ->transform(decimal(0, io::kMaxTests - 1));
  cmd->add_option("--runtime", opt->runtime, "simulated seconds per test (overrides the config)");
  cmd->add_option("--set", opt->sets,
                  "NAME=VALUE: set a scenario parameter, as a suite's <set> (repeatable; "
                  "docs/config.md)")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_option("--trace", opt->trace,
                  "write a JSON Lines trace of one test (test 0, or --test I) to FILE");
  cmd->add_option("--map-out", opt->map_out,
                  "write the final maps of one test (test 0, or --test I) to PREFIX.json, "
                  ".pgm and .yaml");
  cmd->add_option("--results", opt->results,
                  "append a line per test to FILE instead of the config's <results> file");
  cmd->add_flag("--json", opt->json, "print one JSON object per test on stdout");
  cmd->add_flag("--quiet", opt->quiet,
                "no header, test lines or progress (--json still prints); implies --headless");
  return {cmd, [opt] { return run_command(*opt); }};
}

}  // namespace scout::cli
