#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/sim/parameters.h"
#include "core/sim/scenario.h"
#include "io/error.h"

namespace scout::io {

/// One strategy of a suite, with its tunables resolved (defaults filled in).
struct SuiteStrategy {
  std::string name;  ///< Canonical registered name.
  StrategyParams params;
};

/// One `<sweep>` of a suite (docs/evaluation.md, "Sweeps"): a parameter and its values.
struct Sweep {
  const Parameter* parameter = nullptr;
  std::vector<double> values;  ///< In the parameter's user units, distinct, in file order.
};

/// One combination of the sweeps' values: the base with these values set.
struct Variant {
  /// "name=value,…" in sweep order, values in shortest round-trip form; "" without sweeps.
  std::string name;
  std::vector<std::pair<const Parameter*, double>> values;  ///< User units.
};

/// The most variants a suite may sweep (the product of its sweeps' value counts).
inline constexpr std::size_t kMaxVariants = 1000;

/// The unit of batch evaluation (docs/overview.md#configuration): variants × environments ×
/// strategies × tests, every value checked. Test `t` of (variant `v`, environment `e`, strategy
/// `s`) runs `scenario(v, e, s)` with the seed test_seed(base.base_seed, environments[e].name,
/// strategies[s].name, t): every variant uses the same seeds (common random numbers).
struct Suite {
  std::string path;  ///< As given to the loader.
  std::string name;  ///< The suite's name (the file's stem unless it names itself).
  /// Robot, start, detector, grid, collision threshold, step rate, stuck detection, runtime and
  /// base seed shared by every test; its environment and strategy are not used.
  ScenarioSpec base;
  std::vector<EnvironmentSpec> environments;  ///< Distinct names, in file order.
  std::vector<SuiteStrategy> strategies;      ///< Distinct names, in file order.
  int tests = 1;                              ///< Tests per (environment, strategy), ≥ 1.
  std::vector<Sweep> sweeps;                  ///< In file order; empty: one unnamed variant.

  /// The cartesian product of the sweeps, the first sweep's value changing slowest; one variant
  /// named "" without sweeps.
  std::vector<Variant> variants() const;
  /// The scenario of one (environment, strategy) pair of the unnamed variant (the base).
  ScenarioSpec scenario(std::size_t environment, std::size_t strategy) const;
  /// The scenario of one (environment, strategy) pair of `variant`.
  ScenarioSpec scenario(const Variant& variant, std::size_t environment,
                        std::size_t strategy) const;
  /// Variants × pairs × tests.
  std::uint64_t total_tests() const {
    return std::uint64_t{variants().size()} * environments.size() * strategies.size() *
           std::uint64_t(tests);
  }
};

/// Loads a suite file (document element <suite>, docs/evaluation.md): its base config, its
/// environment files, strategies and overrides. Throws InputError naming file, line and problem.
Suite load_suite(const std::string& path);

/// What `scout batch` accepts: a suite file, or a config (document element <root>) read as a
/// suite of its one environment and strategy, named after the config's stem.
Suite load_suite_or_config(const std::string& path);

/// One scenario parameter set on the command line (`--set NAME=VALUE`, `--runtime SECONDS`),
/// checked against the parameter table with the messages of a suite's <set>.
struct Setting {
  const Parameter* parameter = nullptr;
  std::string label;   ///< How messages name it: "--set robot.noise", "--runtime".
  std::string text;    ///< The value as written.
  double value = 0.0;  ///< In the parameter's user units, within its bounds.
};

/// Parses `--set NAME=VALUE` arguments (and --runtime, when given) into settings, refusing an
/// unknown name, a name given twice, or a value out of bounds. Throws InputError without a file.
std::vector<Setting> parse_settings(const std::vector<std::string>& sets,
                                    const std::optional<std::string>& runtime = std::nullopt);

/// Applies settings to a config's scenario, then validates it; throws InputError naming the
/// setting (or the parameter a relation failed on).
void apply_settings(ScenarioSpec& scenario, const std::vector<Setting>& settings);

/// Applies settings to a suite's base, then validates it with each of the suite's
/// environments; throws InputError.
void apply_settings(Suite& suite, const std::vector<Setting>& settings);

/// The settings as `scout batch` arguments (" --set NAME=VALUE …"), each value in shortest
/// round-trip form; --runtime is left to the caller.
std::string settings_arguments(const std::vector<Setting>& settings);

/// The suite file's DTD declarations (docs/evaluation.md). Every Scout XML file is validated
/// against config_dtd() followed by these.
std::string_view suite_dtd();

}  // namespace scout::io
