#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "io/error.h"
#include "io/values.h"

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

/// A CLI11 transform that checks an option's value is a decimal integer in [lo, hi], the way the
/// config loader reads them (io::parse_uint64): no sign tricks, octal or hex ("010" is ten, "0x10"
/// and "-1" for a count are refused), exact range. It rewrites the value in canonical form so
/// CLI11's own conversion cannot read it differently.
inline CLI::Validator decimal(std::uint64_t lo, std::uint64_t hi) {
  const std::string range = "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const std::optional<std::uint64_t> v = io::parse_uint64(text);
        if (!v || *v < lo || *v > hi) return "must be " + range + ", got " + io::quote(text);
        text = std::to_string(*v);
        return "";
      },
      "INT", "decimal");
}

/// A path in double quotes for a message, whole (io::quote shortens long values).
inline std::string quoted(const std::string& path) {
  return "\"" + path + "\"";
}

/// `n` and the noun, singular for one ("1 test", "2 tests"; `plural` when not noun + "s").
inline std::string counted(std::uint64_t n, const std::string& noun,
                           const std::string& plural = "") {
  return std::to_string(n) + " " + (n == 1 ? noun : plural.empty() ? noun + "s" : plural);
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
