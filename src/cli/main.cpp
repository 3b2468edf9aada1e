// The `scout` command line (docs/cli.md). Exit codes: 0 success, 2 bad input or usage, 1 a
// failure of the machine (disk full, lock held), 128 + n when stopped by signal n.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/command.h"
#include "io/atomic_file.h"
#include "io/error.h"

namespace scout::cli {
namespace {

/// The Levenshtein distance between `a` and `b` (insertions, deletions, substitutions).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The message for an unknown command: the nearest command within two edits (the first of
/// equals, in the order of `names`), else the list of commands.
std::string unknown_command_message(const std::string& given,
                                    const std::vector<std::string>& names) {
  std::string nearest;
  std::size_t best = 3;
  for (const std::string& n : names) {
    if (const std::size_t d = edit_distance(given, n); d < best) {
      best = d;
      nearest = n;
    }
  }
  std::string message = "unknown command " + io::quote(given);
  if (!nearest.empty()) return message + "; did you mean " + io::quote(nearest) + "?";
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return message + "; the commands are " + list + " (scout --help)";
}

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

  // An unknown command is named, with the nearest one (CLI11 would only say "not expected").
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const Subcommand& c : commands) names.push_back(c.app->get_name());
    const std::string given = argv[1];
    if (std::find(names.begin(), names.end(), given) == names.end()) {
      usage_error(unknown_command_message(given, names));
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ExtrasError&) {
    // CLI11 lists the unexpected arguments last to first; they are listed as given.
    std::vector<std::string> extras = app.remaining();
    for (const Subcommand& c : commands) {
      if (extras.empty()) extras = c.app->remaining();
    }
    std::string joined;
    for (const std::string& a : extras) joined += (joined.empty() ? "" : " ") + a;
    std::fprintf(stderr, "scout: error: The following argument%s not expected: %s\n",
                 extras.size() == 1 ? " was" : "s were", joined.c_str());
    return 2;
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
