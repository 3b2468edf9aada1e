// The `scout` command line (docs/cli.md). Exit codes: 0 success, 2 bad input or usage, 1 a
// failure of the machine (disk full, lock held), 128 + n when stopped by signal n.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/command.h"
#include "io/atomic_file.h"
#include "io/error.h"

namespace scout::cli {
namespace {

int main_impl(int argc, char** argv) {
  CLI::App app{"Scout: simulate and evaluate autonomous exploration strategies.", "scout"};
  app.set_version_flag("--version", std::string("scout ") + SCOUT_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success, 2 bad input or usage, 1 any other failure.\n"
      "Run 'scout COMMAND --help' for a command's options.");

  const std::vector<Subcommand> commands = {
      add_run(app),   add_validate(app), add_view(app),   add_batch(app),
      add_merge(app), add_slurm(app),    add_report(app), add_rank(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::string what = e.what();
    while (!what.empty() && (what.back() == '\n' || what.back() == ' ')) what.pop_back();
    std::fprintf(stderr, "scout: error: %s\n", what.c_str());
    return 2;
  }
  for (const Subcommand& c : commands) {
    if (c.app->parsed()) return c.run();
  }
  return 2;
}

}  // namespace
}  // namespace scout::cli

int main(int argc, char** argv) {
  scout::io::install_stop_handlers();
  try {
    return scout::cli::main_impl(argc, argv);
  } catch (const scout::io::InputError& e) {
    std::fprintf(stderr, "scout: error: %s\n", e.located().c_str());
    return 2;
  } catch (const scout::io::SystemError& e) {
    std::fprintf(stderr, "scout: error: %s\n", e.located().c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scout: error: %s\n", e.what());
    return 1;
  }
}
