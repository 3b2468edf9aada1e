// `scout validate FILE`: load and check a config, a suite or a map YAML, and say what a run of it
// would do; exit 0 or 2.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli/command.h"
#include "io/config.h"
#include "io/map_yaml.h"
#include "io/suite.h"

namespace scout::cli {
namespace {

/// The names of `items` (anything with a `name`), comma-separated.
template <typename Items>
std::string names_of(const Items& items) {
  std::string list;
  for (const auto& item : items) list += (list.empty() ? "" : ", ") + item.name;
  return list;
}

/// Steps of one test that runs to the end, as the simulation counts them (docs/model.md).
std::uint64_t steps_per_test(const ScenarioSpec& s) {
  return static_cast<std::uint64_t>(std::clamp(std::round(s.runtime * s.step_rate), 1.0, 0x1p53));
}

int validate_config(const std::string& path) {
  const io::Config config = io::load_config(path);
  const ScenarioSpec& s = config.scenario;
  std::string map;  // a map world says so, with its frame
  if (const ObstacleBitmap* m = s.environment.map.get()) {
    char buf[160];
    std::snprintf(buf, sizeof buf, " (map %d × %d pixels of %g from (%g, %g))", m->columns, m->rows,
                  m->resolution, m->origin.x, m->origin.y);
    map = buf;
  }
  std::printf("%s: ok: environment \"%s\" %g × %g%s with %s, strategy %s, %s × %g s\n",
              path.c_str(), s.environment.name.c_str(), s.environment.width, s.environment.height,
              map.c_str(), counted(s.environment.obstacles.size(), "obstacle").c_str(),
              s.strategy.c_str(), counted(config.tests, "test").c_str(), s.runtime);
  std::printf(
      "run: %s in sequence, each %g s (%s at %g Hz) unless stuck, seeds from base seed %llu; a "
      "line per test on stdout (--json: a JSON object); --trace FILE and --map-out PREFIX record "
      "test 0 (or --test I)\n",
      counted(config.tests, "test").c_str(), s.runtime, counted(steps_per_test(s), "step").c_str(),
      s.step_rate, static_cast<unsigned long long>(s.base_seed));
  if (config.results_file.empty()) {
    std::printf("results: none (no <results>; run --results FILE names one)\n");
  } else {
    std::printf("results: a run of every test appends one line per test to %s\n",
                config.results_file.c_str());
  }
  return 0;
}

int validate_suite(const io::Suite& suite) {
  std::printf("%s: ok: suite \"%s\": %s (%s) × %s (%s) × %s × %g s\n", suite.path.c_str(),
              suite.name.c_str(), counted(suite.environments.size(), "environment").c_str(),
              names_of(suite.environments).c_str(),
              counted(suite.strategies.size(), "strategy", "strategies").c_str(),
              names_of(suite.strategies).c_str(), counted(suite.tests, "test").c_str(),
              suite.base.runtime);
  std::printf(
      "batch: %s, each %g s (%s at %g Hz) unless stuck, seeds from base seed %llu; scout batch "
      "%s --db FILE adds a row per test to the SQLite database FILE, skipping those already "
      "there\n",
      counted(suite.total_tests(), "test").c_str(), suite.base.runtime,
      counted(steps_per_test(suite.base), "step").c_str(), suite.base.step_rate,
      static_cast<unsigned long long>(suite.base.base_seed), suite.path.c_str());
  return 0;
}

int validate_map(const std::string& path) {
  const io::MapYaml yaml = io::read_map_yaml(path);
  const ObstacleBitmap map = io::load_map(path, io::UnknownPixels::obstacle);
  std::printf(
      "%s: ok: map %d × %d pixels of %g from (%g, %g), %g × %g units, %s (unknown pixels "
      "counted as obstacles), image %s\n",
      path.c_str(), map.columns, map.rows, map.resolution, map.origin.x, map.origin.y, map.width(),
      map.height(), counted(map.obstacle_pixels(), "obstacle pixel").c_str(), yaml.image.c_str());
  std::printf(
      "run: a config names it as <environment file=\"%s\" start=\"X Y YAW\"/> "
      "(docs/config.md#map-environments)\n",
      std::filesystem::path(path).filename().string().c_str());
  return 0;
}

int validate_command(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".yaml" || extension == ".yml") return validate_map(path);
  // A suite or a config, checked as `scout batch` reads them; a config gets its own summary.
  const io::Suite suite = io::load_suite_or_config(path);
  try {
    io::load_config(path);
  } catch (const io::InputError&) {
    return validate_suite(suite);
  }
  return validate_config(path);
}

}  // namespace

Subcommand add_validate(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "Load and check a config, a suite or a map YAML, and say what a run of it would do (tests, "
      "runtime, outputs, where results go); exit 0 or 2. Nothing is run or written.");
  cmd->add_option("FILE", *path, "config (<root>), suite (<suite>) or map YAML (.yaml)")
      ->required();
  return {cmd, [path] { return validate_command(*path); }};
}

}  // namespace scout::cli
