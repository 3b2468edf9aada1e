// `scout rank --stats CSV [--application NAME | --weights w1,…,w6 | --weights NAME=W,…] [--json]`:
// rank sums and application scores from a statistics table (docs/formats.md#statistics-csv,
// #rank-json; docs/statistics.md).
#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>

#include "cli/command.h"
#include "report/rank_output.h"
#include "report/stats_csv.h"
#include "stats/ranking.h"

namespace scout::cli {
namespace {

struct RankOptions {
  std::string stats;
  std::string application;
  std::string weights;
  std::string variant;
  bool json = false;
};

std::string application_names() {
  std::string out;
  for (const stats::Application& a : stats::builtin_applications()) {
    out += (out.empty() ? "" : ", ") + a.name;
  }
  return out;
}

}  // namespace

Subcommand add_rank(CLI::App& app) {
  auto o = std::make_shared<RankOptions>();
  CLI::App* cmd = app.add_subcommand(
      "rank", "Rank strategies and score applications from a statistics table (CSV).");
  cmd->add_option("--stats", o->stats,
                  "statistics CSV: environment,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac")
      ->required();
  auto* application = cmd->add_option("--application", o->application,
                                      "score one built-in application: " + application_names());
  auto* weights = cmd->add_option("--weights", o->weights,
                                  "score custom weights: w1,…,w6 for c_mean, c_var, a_mean, a_var, "
                                  "e_mean, e_frac, or NAME=W,… over those and coverage, t90, ate, "
                                  "map_f1 (the rest 0)");
  application->excludes(weights);
  cmd->add_option("--variant", o->variant,
                  "rank the rows of this variant (the CSV's variant column); needed when the "
                  "table holds several");
  cmd->add_flag("--json", o->json,
                "print the JSON object of docs/formats.md#rank-json instead of text");
  cmd->footer(
      "Ranks: 1 is best within each environment; ties share the best rank. Scores are "
      "rank sums times weights; lower is better.");
  return {cmd, [o] {
            std::optional<report::Selection> selection;
            if (!o->application.empty()) {
              const auto a = stats::find_application(o->application);
              if (!a) {
                usage_error("--application: unknown \"" + o->application + "\" (one of " +
                            application_names() + ")");
              }
              selection = report::Selection{a->name, a->weights};
            } else if (!o->weights.empty()) {
              selection = report::Selection{"custom", report::parse_weights(o->weights)};
            }
            std::vector<stats::PairStats> rows = report::read_stats_csv(o->stats);
            std::vector<std::string> variants;
            for (const stats::PairStats& r : rows) {
              if (std::find(variants.begin(), variants.end(), r.variant) == variants.end()) {
                variants.push_back(r.variant);
              }
            }
            if (!o->variant.empty() || variants.size() > 1) {
              if (std::find(variants.begin(), variants.end(), o->variant) == variants.end()) {
                std::string list;
                for (const std::string& v : variants) list += (list.empty() ? "" : " ") + v;
                throw io::InputError(
                    o->stats, 0,
                    (o->variant.empty()
                         ? std::string("the table holds ") + std::to_string(variants.size()) +
                               " variants; choose one with "
                               "--variant: "
                         : "no variant " + o->variant + "; it holds: ") +
                        list);
              }
              std::erase_if(rows,
                            [&](const stats::PairStats& r) { return r.variant != o->variant; });
            }
            const stats::RankTable table = stats::rank(rows);
            if (selection) {
              if (const auto c = stats::unranked(table, selection->weights)) {
                throw io::InputError(o->stats, 0,
                                     "--weights: " + std::string(stats::criterion_name(*c)) +
                                         " is not in this statistics table (it has no "
                                         "ground-truth columns)");
              }
            }
            const std::string out =
                o->json ? report::rank_json(table, selection) : report::rank_text(table, selection);
            std::fwrite(out.data(), 1, out.size(), stdout);
            return 0;
          }};
}

}  // namespace scout::cli
