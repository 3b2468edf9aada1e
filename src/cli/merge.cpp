// `scout merge OUT IN…`: combine shard databases (docs/cli.md).
#include <cstdio>
#include <filesystem>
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
    bool into = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Combine results databases of one configuration (e.g. the shards of a Slurm job array) "
      "into OUT_DB. Mismatched configurations and duplicate rows are refused; OUT_DB is written "
      "to a temporary file and renamed, so it is never left half-written. An existing OUT_DB is "
      "refused unless --into adds the inputs to it.");
  cmd->add_option("OUT_DB", opt->output, "merged database (new, or an existing one with --into)")
      ->required();
  cmd->add_option("IN_DB", opt->inputs, "databases to combine")->required();
  cmd->add_flag("--into", opt->into,
                "add the inputs to an existing OUT_DB (same configuration, no row twice)");
  return {cmd, [opt] {
            std::vector<std::string> inputs = opt->inputs;
            std::error_code ec;
            if (std::filesystem::exists(opt->output, ec)) {
              if (!opt->into) {
                usage_error(opt->output +
                            " exists: merge would replace it; add --into to add the inputs to "
                            "it, or name a new database");
              }
              // Its rows come first and stay: the merge is written beside it and renamed.
              inputs.insert(inputs.begin(), opt->output);
            }
            const std::int64_t rows = eval::merge_databases(opt->output, inputs);
            std::printf("%s: %s from %s\n", opt->output.c_str(),
                        counted(static_cast<std::uint64_t>(rows), "row").c_str(),
                        counted(inputs.size(), "database").c_str());
            return 0;
          }};
}

}  // namespace scout::cli
