// `scout slurm SUITE --array N --db-dir DIR`: print an sbatch script for a job array (docs/cli.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <regex>
#include <string>
#include <system_error>

#include "cli/command.h"
#include "io/config.h"
#include "io/suite.h"

namespace scout::cli {
namespace {

namespace fs = std::filesystem;

struct SlurmOptions {
  std::string suite;
  int array = 0;
  std::string db_dir;
  std::optional<int> jobs;
  std::optional<int> tests;
  std::optional<std::string> runtime;
  std::vector<std::string> sets;
  std::string time;
  std::string partition;
};

/// `path` made absolute; refused when the script could not carry it safely.
std::string script_path(const std::string& what, const fs::path& path) {
  std::error_code ec;
  const std::string abs = fs::absolute(path, ec).lexically_normal().string();
  if (ec) usage_error(what + ": " + ec.message());
  for (const char c : abs) {
    if (c == '\'' || c == '"' || c == '$' || c == '`' || c == '\\' || c == ' ' || c == '\n' ||
        c == '\t') {
      usage_error(what + " " + abs +
                  ": a path in a Slurm script must not contain spaces, quotes, $, ` or \\");
    }
  }
  return abs;
}

/// This binary's own path, for the script to run.
std::string self_path() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) usage_error("cannot find the scout binary's path: " + ec.message());
  return script_path("the scout binary", self);
}

bool plain_word(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' ||
          c == '.' || c == ',')) {
      return false;
    }
  }
  return true;
}

/// Whether `s` is a Slurm time limit: minutes, minutes:seconds, hours:minutes:seconds,
/// days-hours, days-hours:minutes, days-hours:minutes:seconds, or UNLIMITED / INFINITE.
bool slurm_time(const std::string& s) {
  static const std::regex kTime(
      R"(^([0-9]{1,9}(:[0-9]{1,2}){0,2}|[0-9]{1,6}-[0-9]{1,2}(:[0-9]{1,2}){0,2}|UNLIMITED|INFINITE)$)");
  return std::regex_match(s, kTime);
}

/// `path` for a Slurm filename pattern, where '%' starts a replacement: each written as "%%".
std::string slurm_pattern_literal(const std::string& path) {
  std::string out;
  for (const char c : path) out += c == '%' ? std::string("%%") : std::string(1, c);
  return out;
}

int slurm_command(const SlurmOptions& opt) {
  if (opt.array < 1 || opt.array > 1'000'000) usage_error("--array must be 1 to 1000000");
  if (opt.jobs && (*opt.jobs < 1 || *opt.jobs > 1024)) usage_error("--jobs must be 1 to 1024");
  if (opt.tests && (*opt.tests < 1 || *opt.tests > io::kMaxTests)) {
    usage_error("--tests must be an integer from 1 to " + std::to_string(io::kMaxTests));
  }
  const std::vector<io::Setting> settings = io::parse_settings(opt.sets, opt.runtime);
  if (!opt.time.empty() && !slurm_time(opt.time)) {
    usage_error(
        "--time must be a Slurm time limit (minutes, M:S, H:M:S, D-H, D-H:M, D-H:M:S or "
        "UNLIMITED), got " +
        io::quote(opt.time));
  }
  if (!opt.partition.empty() && !plain_word(opt.partition)) {
    usage_error("--partition must be a partition name");
  }
  io::Suite suite = io::load_suite_or_config(opt.suite);  // refuse a bad suite now
  io::apply_settings(suite, settings);
  if (opt.tests) suite.tests = static_cast<int>(*opt.tests);
  const std::uint64_t tests = suite.total_tests();  // variants × pairs × tests
  if (std::uint64_t(opt.array) > tests) {
    std::fprintf(stderr,
                 "scout slurm: warning: --array %d is more than the suite's %llu test%s; tasks "
                 "%llu to %d will have nothing to do\n",
                 opt.array, static_cast<unsigned long long>(tests), tests == 1 ? "" : "s",
                 static_cast<unsigned long long>(tests), opt.array - 1);
  }
  const std::string suite_path = script_path("suite", opt.suite);
  const std::string scout = self_path();
  const std::string dir = script_path("--db-dir", opt.db_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw io::InputError(dir, 0, "cannot create the database folder: " + ec.message());
  const int jobs = opt.jobs.value_or(1);

  std::string passed;
  if (opt.tests) passed += " --tests " + std::to_string(*opt.tests);
  for (const io::Setting& s : settings) {
    if (s.label != "--runtime") continue;
    char buf[64];
    std::snprintf(buf, sizeof buf, " --runtime %.17g", s.value);
    passed += buf;
  }
  passed += io::settings_arguments(settings);
  std::string name;
  for (const char c : suite.name) name += plain_word(std::string(1, c)) ? c : '_';

  std::printf("#!/bin/bash\n");
  std::printf("# Scout: suite \"%s\" as a Slurm job array of %d task%s (scout slurm).\n",
              name.c_str(), opt.array, opt.array == 1 ? "" : "s");
  std::printf("# Task K runs shard K/%d into %s/task-K.db. When all are done:\n", opt.array,
              dir.c_str());
  std::printf("#   %s merge RESULTS.db %s/task-*.db\n", scout.c_str(), dir.c_str());
  std::printf("#SBATCH --job-name=scout-%s\n", name.c_str());
  std::printf("#SBATCH --array=0-%d\n", opt.array - 1);
  std::printf("#SBATCH --ntasks=1\n");
  std::printf("#SBATCH --cpus-per-task=%d\n", jobs);
  std::printf("#SBATCH --output=%s/slurm-%%A_%%a.out\n", slurm_pattern_literal(dir).c_str());
  if (!opt.time.empty()) std::printf("#SBATCH --time=%s\n", opt.time.c_str());
  if (!opt.partition.empty()) std::printf("#SBATCH --partition=%s\n", opt.partition.c_str());
  std::printf("set -euo pipefail\n");
  std::printf(
      "# scout batch takes its shard from SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT.\n");
  std::printf(
      "exec '%s' batch '%s' --db \"%s/task-${SLURM_ARRAY_TASK_ID}.db\" "
      "--jobs \"${SLURM_CPUS_PER_TASK:-%d}\"%s\n",
      scout.c_str(), suite_path.c_str(), dir.c_str(), jobs, passed.c_str());
  return 0;
}

}  // namespace

Subcommand add_slurm(CLI::App& app) {
  auto opt = std::make_shared<SlurmOptions>();
  CLI::App* cmd = app.add_subcommand(
      "slurm",
      "Print an sbatch script that runs a suite as a Slurm job array: task K runs shard K/N "
      "into DIR/task-K.db (DIR is created); merge them afterwards with scout merge.");
  cmd->add_option("SUITE", opt->suite, "suite file (or config file)")->required();
  cmd->add_option("--array", opt->array, "number of array tasks (shards)")
      ->transform(decimal(1, 1'000'000))
      ->required();
  cmd->add_option("--db-dir", opt->db_dir, "folder for the tasks' databases and logs")->required();
  cmd->add_option("--jobs", opt->jobs, "threads per task (its --cpus-per-task; default 1)")
      ->transform(decimal(1, 1024));
  cmd->add_option("--tests", opt->tests, "passed on to scout batch")
      ->transform(decimal(1, io::kMaxTests));
  cmd->add_option("--runtime", opt->runtime, "passed on to scout batch");
  cmd->add_option("--set", opt->sets, "NAME=VALUE, passed on to scout batch (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_option("--time", opt->time, "the tasks' Slurm time limit (#SBATCH --time)");
  cmd->add_option("--partition", opt->partition, "Slurm partition (#SBATCH --partition)");
  return {cmd, [opt] { return slurm_command(*opt); }};
}

}  // namespace scout::cli
