// `scout report DB [--out DIR] [--weights W]`: statistics, significance, rankings, application
// scores and figures from a results database, as a Markdown report with CSVs and SVG/PNG plots.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/command.h"
#include "report/rank_output.h"
#include "report/report.h"
#include "report/runs_db.h"
#include "report/stats_csv.h"

#if defined(__SANITIZE_ADDRESS__)
// PLplot's cairo drivers reach fontconfig through Pango, which keeps its configuration (about
// 160 kB, the same for 12 or 140 figures) until the process ends; LeakSanitizer would report it
// at exit. Suppressed by library so that leaks of our own still fail the sanitizer tests.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\n";
}
extern "C" const char* __lsan_default_options() {
  return "print_suppressions=0";
}
#endif

namespace scout::cli {
namespace {

struct ReportOptions {
  std::string db;
  std::string out = "report";
  std::string weights;
  std::string reference;
};

/// Creates the report's folder (and its parents), or throws InputError saying why it cannot.
void create_output_folder(const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (!ec && fs::is_directory(out)) return;
  // The nearest part of the path that exists says why: a file in the way, or no permission.
  fs::path blocker = fs::path(out);
  while (!blocker.empty() && !fs::exists(fs::symlink_status(blocker)) &&
         blocker.has_parent_path() && blocker.parent_path() != blocker) {
    blocker = blocker.parent_path();
  }
  std::string why = ec ? ec.message() : "not a folder";
  if (!blocker.empty() && fs::exists(blocker) && !fs::is_directory(blocker)) {
    why = blocker.string() == out ? "it is a file, not a folder"
                                  : quoted(blocker.string()) + " is a file, not a folder";
  }
  throw io::InputError(out, 0, "cannot create the output folder: " + why);
}

}  // namespace

Subcommand add_report(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Write statistics, rankings, application scores and plots for a results database.");
  cmd->add_option("DB", o->db, "results database (SQLite) with a runs table")->required();
  cmd->add_option("--out", o->out, "output directory (created if missing)")->capture_default_str();
  cmd->add_option("--weights", o->weights,
                  "score custom weights beside the applications, as `scout rank --weights`: "
                  "w1,…,w6 or NAME=W,… (criteria c_mean … e_frac, coverage, t90, ate, map_f1)");
  cmd->add_option("--reference", o->reference,
                  "statistics CSV to compare the orderings with (e.g. "
                  "tests/data/thesis-tables.csv): writes DIR/reference.csv");
  cmd->footer(
      "Writes DIR/report.md, DIR/stats.csv, DIR/stats-combined.csv and the figures "
      "DIR/*.svg, DIR/*.png (and DIR/reference.csv with --reference).");
  return {cmd, [o] {
            report::ReportInput input;
            input.source = o->db;
            if (!o->weights.empty()) {
              input.selection = report::Selection{"custom", report::parse_weights(o->weights)};
            }
            input.runs = report::read_runs(o->db);
            input.suites = report::read_suites(o->db);
            input.coverage = report::read_coverage(o->db);
            if (input.selection && !input.runs.column("coverage")) {
              for (int c = stats::kThesisCriterionCount; c < stats::kCriterionCount; ++c) {
                if (input.selection->weights[static_cast<std::size_t>(c)] != 0.0) {
                  throw io::InputError(
                      o->db, 0,
                      "--weights: " + std::string(stats::criterion_name(stats::kCriteria[c])) +
                          " needs the ground truth, which this database (version "
                          "1) lacks");
                }
              }
            }
            input.order = report::read_suite_order(o->db);
            if (!o->reference.empty()) {
              input.reference = report::read_stats_csv(o->reference);
              input.reference_source = o->reference;
            }
            create_output_folder(o->out);
            std::fprintf(stderr, "scout report: %s from %s\n",
                         counted(input.runs.rows.size(), "test").c_str(), o->db.c_str());
            const auto files = report::write_report(input, o->out);
            std::printf("%s/report.md: %zu files written to %s\n", o->out.c_str(), files.size(),
                        o->out.c_str());
            return 0;
          }};
}

}  // namespace scout::cli
