#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "io/error.h"

namespace scout::cli {

/// A registered subcommand: its CLI11 app and what runs when it was the one parsed. Each
/// subcommand lives in its own file and is added to main.cpp with one line.
struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// A usage error found after parsing: reported like a bad flag (exit 2).
[[noreturn]] inline void usage_error(const std::string& message) {
  throw io::InputError("", 0, message);
}

Subcommand add_run(CLI::App& app);
Subcommand add_validate(CLI::App& app);
Subcommand add_batch(CLI::App& app);
Subcommand add_merge(CLI::App& app);
Subcommand add_slurm(CLI::App& app);
Subcommand add_report(CLI::App& app);
Subcommand add_rank(CLI::App& app);
Subcommand add_view(CLI::App& app);

}  // namespace scout::cli
