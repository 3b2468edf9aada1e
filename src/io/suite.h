#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/sim/scenario.h"
#include "io/error.h"

namespace scout::io {

/// One strategy of a suite, with its tunables resolved (defaults filled in).
struct SuiteStrategy {
  std::string name;  ///< Canonical registered name.
  StrategyParams params;
};

/// The unit of batch evaluation (SPEC 3): environments × strategies × tests, every value
/// checked. Test `t` of (environment `e`, strategy `s`) runs `scenario(e, s)` with the seed
/// test_seed(base.base_seed, environments[e].name, strategies[s].name, t).
struct Suite {
  std::string path;  ///< As given to the loader.
  std::string name;  ///< The suite's name (the file's stem unless it names itself).
  /// Robot, start, detector, grid, collision threshold, step rate, stuck detection, runtime and
  /// base seed shared by every test; its environment and strategy are not used.
  ScenarioSpec base;
  std::vector<EnvironmentSpec> environments;  ///< Distinct names, in file order.
  std::vector<SuiteStrategy> strategies;      ///< Distinct names, in file order.
  int tests = 1;                              ///< Tests per (environment, strategy), ≥ 1.

  /// The scenario of one (environment, strategy) pair.
  ScenarioSpec scenario(std::size_t environment, std::size_t strategy) const;
  /// Pairs × tests.
  std::uint64_t total_tests() const {
    return std::uint64_t{environments.size()} * strategies.size() * std::uint64_t(tests);
  }
};

/// Loads a suite file (document element <suite>, docs/evaluation.md): its base config, its
/// environment files, strategies and overrides. Throws InputError naming file, line and problem.
Suite load_suite(const std::string& path);

/// What `scout batch` accepts: a suite file, or a config (document element <root>) read as a
/// suite of its one environment and strategy, named after the config's stem.
Suite load_suite_or_config(const std::string& path);

/// The suite file's DTD declarations (docs/evaluation.md). Every Scout XML file is validated
/// against config_dtd() followed by these.
std::string_view suite_dtd();

}  // namespace scout::io
