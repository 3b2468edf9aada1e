// `scout merge OUT IN…`: combine shard databases (docs/cli.md).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.h"
#include "eval/db.h"

namespace scout::cli {

Subcommand add_merge(CLI::App& app) {
  struct Options {
    std::string output;
    std::vector<std::string> inputs;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Combine results databases of one configuration (e.g. the shards of a Slurm job array) "
      "into OUT_DB. Mismatched configurations and duplicate rows are refused; OUT_DB is written "
      "to a temporary file and renamed, so it is never left half-written.");
  cmd->add_option("OUT_DB", opt->output, "merged database (replaced when it exists)")->required();
  cmd->add_option("IN_DB", opt->inputs, "databases to combine")->required();
  return {cmd, [opt] {
            const std::int64_t rows = eval::merge_databases(opt->output, opt->inputs);
            std::printf("%s: %lld rows from %zu database%s\n", opt->output.c_str(),
                        static_cast<long long>(rows), opt->inputs.size(),
                        opt->inputs.size() == 1 ? "" : "s");
            return 0;
          }};
}

}  // namespace scout::cli
