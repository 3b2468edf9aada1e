// The `scout` command line (SPEC 4). Exit codes: 0 success, 2 bad input or usage, 1 otherwise.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "core/random/rng.h"
#include "core/sim/simulation.h"
#include "io/atomic_file.h"
#include "io/config.h"
#include "io/error.h"
#include "io/json.h"
#include "io/map.h"
#include "io/trace.h"

namespace scout {
namespace {

struct RunOptions {
  std::string config;
  bool headless = false;
  std::optional<std::uint64_t> seed;
  std::optional<int> test;
  std::optional<double> runtime;
  std::string trace;
  std::string map_out;
  bool json = false;
};

/// A usage error found after parsing: reported like a bad flag.
[[noreturn]] void usage_error(const std::string& message) {
  throw io::InputError("", 0, message);
}

std::string result_json(const Simulation& sim) {
  const RunMetrics& m = sim.metrics();
  std::string s = R"({"completeness":)";
  io::append_number(s, m.completeness);
  s += R"(,"accuracy":)";
  io::append_number(s, m.accuracy);
  s += R"(,"sim_time":)";
  io::append_number(s, m.sim_time);
  s += R"(,"steps":)";
  io::append_number(s, m.steps);
  s += R"(,"collisions":)";
  io::append_number(s, m.collisions);
  s += R"(,"path_length":)";
  io::append_number(s, m.path_length);
  s += R"(,"seed":)";
  io::append_number(s, sim.seed());
  s += "}";
  return s;
}

int run_command(const RunOptions& opt) {
  io::Config config = io::load_config(opt.config);
  ScenarioSpec& spec = config.scenario;
  if (opt.seed) spec.base_seed = *opt.seed;
  if (opt.runtime) {
    if (!std::isfinite(*opt.runtime) || *opt.runtime <= 0)
      usage_error("--runtime must be a finite number of seconds > 0");
    spec.runtime = *opt.runtime;
  }
  if (opt.test && (*opt.test < 0 || *opt.test >= config.tests)) {
    usage_error("--test " + std::to_string(*opt.test) + " is out of range: " + opt.config +
                " has tests 0.." + std::to_string(config.tests - 1));
  }
  // --trace and --map-out describe one test: test 0 unless --test says otherwise.
  const bool one_test = opt.test || !opt.trace.empty() || !opt.map_out.empty();
  int first = opt.test.value_or(0);
  int last = one_test ? first : config.tests - 1;

  const auto shared_spec = std::make_shared<const ScenarioSpec>(spec);
  const auto env = build_environment(spec.environment);
  std::unique_ptr<io::AtomicFile> trace;
  if (!opt.trace.empty()) trace = std::make_unique<io::AtomicFile>(opt.trace);

  if (!opt.json) {
    std::printf("%s: %s in \"%s\" (%g × %g), %d test%s × %g s at %g Hz\n", opt.config.c_str(),
                spec.strategy.c_str(), spec.environment.name.c_str(), spec.environment.width,
                spec.environment.height, last - first + 1, last > first ? "s" : "", spec.runtime,
                spec.step_rate);
  }
  for (int test = first; test <= last; ++test) {
    const std::uint64_t seed = test_seed(spec.base_seed, spec.environment.name, spec.strategy,
                                         static_cast<std::uint64_t>(test));
    Simulation sim(shared_spec, env, seed);
    const auto start = std::chrono::steady_clock::now();
    std::string line;
    if (trace) {
      line = io::trace_header(spec, seed);
      line += '\n';
      trace->write(line);
    }
    while (!sim.finished()) {
      const StepRecord& r = sim.step();
      if (trace) {
        line = io::trace_line(r);
        line += '\n';
        trace->write(line);
      }
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const RunMetrics& m = sim.metrics();
    if (opt.json) {
      std::printf("%s\n", result_json(sim).c_str());
    } else {
      std::printf(
          "test %d: seed %llu, completeness %.4f, accuracy %.4f, %llu steps, %llu collisions,"
          " %llu fixes, path %.3f units, %.4f s wall (%.0f× real time)\n",
          test, static_cast<unsigned long long>(seed), m.completeness, m.accuracy,
          static_cast<unsigned long long>(m.steps), static_cast<unsigned long long>(m.collisions),
          static_cast<unsigned long long>(m.fixes), m.path_length, wall,
          wall > 0 ? m.sim_time / wall : 0.0);
    }
    if (!opt.map_out.empty()) io::write_map(opt.map_out, sim);
    std::fflush(stdout);
  }
  if (trace) trace->commit();
  return 0;
}

int validate_command(const std::string& path) {
  const io::Config config = io::load_config(path);
  const ScenarioSpec& s = config.scenario;
  std::printf(
      "%s: ok: environment \"%s\" %g × %g with %zu obstacles, strategy %s, %d test%s × %g s\n",
      path.c_str(), s.environment.name.c_str(), s.environment.width, s.environment.height,
      s.environment.obstacles.size(), s.strategy.c_str(), config.tests,
      config.tests == 1 ? "" : "s", s.runtime);
  return 0;
}

int main_impl(int argc, char** argv) {
  CLI::App app{"Scout: simulate and evaluate autonomous exploration strategies.", "scout"};
  app.set_version_flag("--version", std::string("scout ") + SCOUT_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success, 2 bad input or usage, 1 any other failure.\n"
      "Run 'scout COMMAND --help' for a command's options.");

  RunOptions run;
  CLI::App* run_cmd =
      app.add_subcommand("run", "Run a config's tests (headless until the viewer lands).");
  run_cmd->add_option("CONFIG", run.config, "configuration file (XML)")->required();
  run_cmd->add_flag("--headless", run.headless, "no viewer (the only mode for now)");
  run_cmd->add_option("--seed", run.seed, "base seed (default: the config's, else 1)");
  run_cmd->add_option("--test", run.test, "run only test I (0-based)");
  run_cmd->add_option("--runtime", run.runtime,
                      "simulated seconds per test (overrides the config)");
  run_cmd->add_option("--trace", run.trace, "write a JSON Lines trace of one test to FILE");
  run_cmd->add_option("--map-out", run.map_out,
                      "write the final grid map of one test to PREFIX.json");
  run_cmd->add_flag("--json", run.json, "print one JSON object per test on stdout");

  std::string validate_path;
  CLI::App* validate_cmd = app.add_subcommand("validate", "Load and check a config; exit 0 or 2.");
  validate_cmd->add_option("CONFIG", validate_path, "configuration file (XML)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::string what = e.what();
    while (!what.empty() && (what.back() == '\n' || what.back() == ' ')) what.pop_back();
    std::fprintf(stderr, "scout: error: %s\n", what.c_str());
    return 2;
  }
  if (run_cmd->parsed()) return run_command(run);
  return validate_command(validate_path);
}

}  // namespace
}  // namespace scout

int main(int argc, char** argv) {
  try {
    return scout::main_impl(argc, argv);
  } catch (const scout::io::InputError& e) {
    std::fprintf(stderr, "scout: error: %s\n", e.located().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scout: error: %s\n", e.what());
    return 1;
  }
}
