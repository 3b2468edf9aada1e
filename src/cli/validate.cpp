// `scout validate CONFIG`: load and check a config; exit 0 or 2.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/command.h"
#include "io/config.h"

namespace scout::cli {

Subcommand add_validate(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("validate", "Load and check a config; exit 0 or 2.");
  cmd->add_option("CONFIG", *path, "configuration file (XML)")->required();
  return {cmd, [path] {
            const io::Config config = io::load_config(*path);
            const ScenarioSpec& s = config.scenario;
            std::string map;  // a map world says so, with its frame
            if (const ObstacleBitmap* m = s.environment.map.get()) {
              char buf[160];
              std::snprintf(buf, sizeof buf, " (map %d × %d pixels of %g from (%g, %g))",
                            m->columns, m->rows, m->resolution, m->origin.x, m->origin.y);
              map = buf;
            }
            std::printf(
                "%s: ok: environment \"%s\" %g × %g%s with %zu obstacles, strategy %s, %d test%s "
                "× %g s\n",
                path->c_str(), s.environment.name.c_str(), s.environment.width,
                s.environment.height, map.c_str(), s.environment.obstacles.size(),
                s.strategy.c_str(), config.tests, config.tests == 1 ? "" : "s", s.runtime);
            if (config.results_file.empty()) {
              std::printf("results: none (no <results>; run --results FILE names one)\n");
            } else {
              std::printf("results: a run of every test appends one line per test to %s\n",
                          config.results_file.c_str());
            }
            return 0;
          }};
}

}  // namespace scout::cli
