#include "report/report.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <tuple>

#include "io/atomic_file.h"
#include "io/error.h"
#include "report/plots.h"
#include "report/rank_output.h"
#include "report/reference.h"
#include "report/stats_csv.h"
#include "stats/ranking.h"
#include "stats/significance.h"

namespace scout::report {
namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string significant(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string with_ci(double mean, const std::optional<stats::Interval>& ci, int decimals) {
  std::string s = fixed(mean, decimals);
  if (ci) s += " (" + fixed(ci->low, decimals) + "–" + fixed(ci->high, decimals) + ")";
  return s;
}

/// Markdown table cell text: pipes escaped.
std::string cell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string p_text(double p) {
  if (p < 1e-6) return "< 1e-6";
  return significant(p, 3);
}

/// A file name stem from a label: letters, digits, '-', '_' and '.' kept, others '_'; made
/// unique among `used`.
std::string stem_for(const std::string& prefix, const std::string& label,
                     std::set<std::string>& used) {
  std::string s = prefix;
  for (const char c : label) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_' || c == '.';
    s += keep ? c : '_';
  }
  std::string unique = s;
  for (int k = 2; used.count(unique); ++k) unique = s + "-" + std::to_string(k);
  used.insert(unique);
  return unique;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  io::AtomicFile f(path.string());
  f.write(text);
  f.commit();
}

std::string stats_table(const std::vector<stats::PairStats>& group) {
  std::string md =
      "| strategy | n | c_mean (95 % CI) | c_var | a_mean (95 % CI) | a_var | e_mean s (95 % CI) "
      "| e_frac (95 % CI) |\n|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const stats::PairStats& s : group) {
    md += "| " + cell(s.strategy) + " | " + std::to_string(s.n) + " | " +
          with_ci(s.c_mean, s.c_ci, 4) + " | " + significant(s.c_var, 4) + " | " +
          with_ci(s.a_mean, s.a_ci, 4) + " | " + significant(s.a_var, 4) + " | " +
          (s.e_mean ? with_ci(*s.e_mean, s.e_ci, 2) : std::string("—")) + " | " +
          with_ci(s.e_frac, s.e_frac_ci, 3) + " |\n";
  }
  return md;
}

std::string leads_table(const std::vector<stats::PairStats>& group, const stats::Runs& runs) {
  std::string md =
      "| criterion | best | runner-up | test | p | Mann–Whitney p | lead significant (α = 0.05) "
      "|\n|---|---|---|---|---:|---:|---|\n";
  for (const stats::Lead& l : stats::leads(group, runs)) {
    std::string verdict;
    if (l.second.empty()) {
      verdict = "— (one strategy)";
    } else if (l.tied) {
      verdict = "no: tied for first";
    } else if (!l.untestable.empty()) {
      verdict = "not testable: " + l.untestable;
    } else if (!l.p) {
      verdict = "untested";
    } else {
      verdict = l.significant ? "**yes**" : "no";
    }
    md += "| " + std::string(stats::criterion_name(l.criterion)) + " | " + cell(l.best) + " | " +
          cell(l.second) + " | " + (l.test.empty() ? "—" : l.test) + " | " +
          (l.p ? p_text(*l.p) : "—") + " | " +
          (l.p_mann_whitney ? p_text(*l.p_mann_whitney) : "—") + " | " + verdict + " |\n";
  }
  return md;
}

/// A category of how a test ended, as a table's column head.
std::string outcome_label(const std::string& category) {
  return category == "end" ? "ran to the end" : category;
}

/// How the tests ended (the `exit` outcome: complete, stuck, ran to the end): per strategy the
/// count and the fraction of the tests, with its 95 % Wilson interval. Empty when the input has
/// no such column (a database before version 3).
std::string exits_table(const std::vector<stats::PairStats>& group) {
  if (group.empty() || group.front().field("exit") == nullptr) return "";
  const std::vector<std::string>& categories = group.front().field("exit")->categories;
  std::string md = "| strategy | n |";
  std::string rule = "|---|---:|";
  for (const std::string& c : categories) {
    md += " " + outcome_label(c) + " (fraction, 95 % CI) |";
    rule += "---:|";
  }
  md += "\n" + rule + "\n";
  for (const stats::PairStats& s : group) {
    const stats::FieldStats* f = s.field("exit");
    md += "| " + cell(s.strategy) + " | " + std::to_string(s.n) + " |";
    for (std::size_t c = 0; c < categories.size(); ++c) {
      if (f == nullptr || c >= f->counts.size()) {
        md += " — |";
        continue;
      }
      md += " " + std::to_string(f->counts[c]) + " · " + fixed(f->fracs[c], 3) + " (" +
            fixed(f->frac_cis[c].low, 3) + "–" + fixed(f->frac_cis[c].high, 3) + ") |";
    }
    md += "\n";
  }
  return md;
}

/// Whether the input holds the ground truth (a database of version 2 or later).
bool has_truth(const stats::Runs& runs) {
  return runs.column("coverage") && runs.column("t90");
}

std::string mean_text(const stats::PairStats& s, const std::string& key, int decimals) {
  const stats::FieldStats* f = s.field(key);
  if (f == nullptr || !f->mean) return "—";
  return with_ci(*f->mean, f->ci, decimals);
}

/// A Kaplan–Meier median with its interval, "not reached" when S stays above 1/2; a limit the
/// band never reaches shows as "open".
std::string median_text(const stats::PairStats& s, const std::string& key) {
  const stats::FieldStats* f = s.field(key);
  if (f == nullptr) return "—";
  const auto limit = [](const std::optional<double>& v) { return v ? fixed(*v, 1) : "open"; };
  const std::string ci = " (" + limit(f->median_low) + "–" + limit(f->median_high) + ")";
  return (f->median ? fixed(*f->median, 1) : std::string("not reached")) + ci;
}

std::string reached_text(const stats::PairStats& s, const std::string& key) {
  const stats::FieldStats* f = s.field(key);
  return f == nullptr ? "—" : fixed(100.0 * f->frac, 1) + " %";
}

std::string truth_table(const std::vector<stats::PairStats>& group) {
  std::string md =
      "| strategy | n | coverage (95 % CI) | t50 median s (95 % CI) | t90 median s (95 % CI) | "
      "t90 reached | ate (95 % CI) | ate_smoothed (95 % CI) | map_f1 (95 % CI) |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const stats::PairStats& s : group) {
    md += "| " + cell(s.strategy) + " | " + std::to_string(s.n) + " | " +
          mean_text(s, "coverage", 4) + " | " + median_text(s, "t50") + " | " +
          median_text(s, "t90") + " | " + reached_text(s, "t90") + " | " + mean_text(s, "ate", 3) +
          " | " + mean_text(s, "ates", 3) + " | " + mean_text(s, "f1", 4) + " |\n";
  }
  return md;
}

/// The log-rank tests of the best strategy on `key` against each other; a sentence instead when
/// no run of the group reached it.
std::string survival_table(const std::vector<stats::PairStats>& group, const stats::Runs& runs,
                           const std::string& key, const std::string& what) {
  const std::vector<stats::SurvivalComparison> tests =
      stats::survival_comparisons(group, runs, key);
  if (tests.empty()) return "";
  const bool none = std::all_of(tests.begin(), tests.end(), [](const auto& c) {
    return c.test.observed_a + c.test.observed_b == 0.0;
  });
  if (none) return "No run reached " + what + ": no " + key + " to compare.\n";
  std::string md = "| best on " + key + " | against | reached / expected (best) | " +
                   "reached / expected (other) | χ² | log-rank p | significant (α = 0.05) |\n" +
                   "|---|---|---:|---:|---:|---:|---|\n";
  for (const stats::SurvivalComparison& c : tests) {
    const stats::LogRank& r = c.test;
    md += "| " + cell(c.best) + " | " + cell(c.other) + " | " + fixed(r.observed_a, 0) + " / " +
          fixed(r.expected_a, 1) + " | " + fixed(r.observed_b, 0) + " / " + fixed(r.expected_b, 1) +
          " | " + fixed(r.chi_square, 2) + " | " + p_text(r.p_value) + " | " +
          (r.variance == 0.0           ? "not testable: no variance"
           : r.p_value < stats::kAlpha ? "**yes**"
                                       : "no") +
          " |\n";
  }
  return md;
}

/// The log-rank tables of t90 and t50 (the second answers "how fast" where 90 % is out of reach).
std::string survival_tables(const std::vector<stats::PairStats>& group, const stats::Runs& runs) {
  std::string md;
  for (const auto& [key, what] :
       {std::pair<std::string, std::string>{"t90", "90 % coverage"}, {"t50", "50 % coverage"}}) {
    const std::string t = survival_table(group, runs, key, what);
    if (!t.empty()) md += t + "\n";
  }
  return md;
}

/// The Kaplan–Meier estimate of the t90 times of `rows`; none when there are none.
std::optional<stats::KaplanMeier> t90_estimate(const stats::Runs& runs,
                                               const std::vector<stats::RunRow>& rows) {
  const std::vector<stats::SurvivalTime> times =
      stats::survival_times(runs, runs.column("t90").value(), rows);
  if (times.empty()) return std::nullopt;
  return stats::kaplan_meier(times);
}

std::vector<stats::PairStats> of_environment(const std::vector<stats::PairStats>& all,
                                             const std::string& env) {
  std::vector<stats::PairStats> out;
  for (const stats::PairStats& s : all) {
    if (s.environment == env) out.push_back(s);
  }
  return out;
}

bool complete(const std::vector<stats::PairStats>& all, std::size_t environments,
              std::size_t strategies) {
  return all.size() == environments * strategies;
}

}  // namespace

namespace {

/// Where a variant's sections go: heading level, file-name prefix, the files and stems so far.
struct Sink {
  std::filesystem::path dir;
  std::string heading;  ///< "##" for a report of one variant, "###" under a variant's heading.
  std::string prefix;   ///< The variant, in the figures' names ("" for one variant).
  std::vector<std::string>& written;
  std::set<std::string>& stems;
};

/// The sections of one variant's tests (docs/evaluation.md, "The report"): the tables per
/// environment and combined, the figures, the ranking and the application scores.
std::string variant_sections(const stats::Runs& runs, Sink& sink,
                             const std::vector<stats::PairStats>& per_env,
                             const std::vector<stats::PairStats>& combined,
                             const std::vector<CoveragePoint>& coverage,
                             const std::optional<Selection>& selection) {
  const std::filesystem::path& dir = sink.dir;
  const std::string& h = sink.heading;
  std::vector<std::string> environments;
  for (const stats::PairStats& s : per_env) {
    if (std::find(environments.begin(), environments.end(), s.environment) == environments.end()) {
      environments.push_back(s.environment);
    }
  }
  std::vector<std::string> strategies;
  for (const stats::PairStats& s : combined) strategies.push_back(s.strategy);

  std::vector<std::string>& written = sink.written;
  std::set<std::string>& stems = sink.stems;
  const std::size_t completeness = runs.column("c").value();
  const std::size_t accuracy = runs.column("a").value();
  // environment empty: every environment pooled.
  const auto scatter = [&](const std::string& title, const std::string& name,
                           const std::string& environment) {
    std::vector<ScatterSeries> series;
    for (const std::string& st : strategies) {
      ScatterSeries s{st, {}, {}};
      for (const stats::RunRow& r : environment.empty()
                                        ? stats::select_strategy(runs.rows, st)
                                        : stats::select(runs.rows, environment, st)) {
        const std::optional<double>& c = r.values.at(completeness);
        const std::optional<double>& a = r.values.at(accuracy);
        if (!c || !a) continue;
        s.x.push_back(*c);
        s.y.push_back(*a);
      }
      series.push_back(std::move(s));
    }
    const std::string stem =
        stem_for("scatter-", sink.prefix.empty() ? name : sink.prefix + "-" + name, stems);
    scatter_plot((dir / stem).string(),
                 {title + ": completeness vs accuracy", "completeness", "accuracy"}, series);
    written.push_back(stem + ".svg");
    written.push_back(stem + ".png");
    return stem;
  };
  std::vector<std::string> env_stems;
  for (const std::string& e : environments) env_stems.push_back(scatter("Environment " + e, e, e));
  const std::string combined_stem = scatter("All environments", stats::kCombined, "");

  // The ground truth's figures per environment: coverage against time, t90 survival.
  const bool truth = has_truth(runs);
  std::vector<std::string> coverage_stems(environments.size());
  std::vector<std::string> survival_stems(environments.size());
  for (std::size_t i = 0; truth && i < environments.size(); ++i) {
    const std::string& e = environments[i];
    if (!coverage.empty()) {
      std::vector<BandCurve> curves;
      for (const std::string& st : strategies) {
        curves.push_back(coverage_band(coverage, e, st));
      }
      coverage_stems[i] =
          stem_for("coverage-", sink.prefix.empty() ? e : sink.prefix + "-" + e, stems);
      band_plot(
          (dir / coverage_stems[i]).string(),
          {e + ": coverage (mean, 95 % CI)", "simulated time (s)", "coverage of the true world"},
          curves);
      written.push_back(coverage_stems[i] + ".svg");
      written.push_back(coverage_stems[i] + ".png");
    }
    std::vector<BandCurve> curves;
    for (const std::string& st : strategies) {
      const std::optional<stats::KaplanMeier> km =
          t90_estimate(runs, stats::select(runs.rows, e, st));
      curves.push_back(km ? survival_steps(st, *km) : BandCurve{st, {}, {}, {}, {}});
    }
    survival_stems[i] = stem_for("t90-", sink.prefix.empty() ? e : sink.prefix + "-" + e, stems);
    band_plot((dir / survival_stems[i]).string(),
              {e + ": T90 survival (Kaplan–Meier, 95 % band)", "simulated time (s)",
               "runs not yet at 90 % coverage"},
              curves);
    written.push_back(survival_stems[i] + ".svg");
    written.push_back(survival_stems[i] + ".png");
  }

  BarData exits{environments, strategies, {}, "%.0f"};
  BarData times{environments, strategies, {}, "%.1f"};
  for (const std::string& st : strategies) {
    std::vector<std::optional<double>> e_frac;
    std::vector<std::optional<double>> e_mean;
    for (const std::string& e : environments) {
      std::optional<double> f;
      std::optional<double> m;
      for (const stats::PairStats& s : per_env) {
        if (s.environment == e && s.strategy == st) {
          f = 100.0 * s.e_frac;
          m = s.e_mean;
        }
      }
      e_frac.push_back(f);
      e_mean.push_back(m);
    }
    exits.values.push_back(e_frac);
    times.values.push_back(e_mean);
  }
  const std::string exits_stem =
      stem_for(sink.prefix.empty() ? "early-exits" : "early-exits-", sink.prefix, stems);
  const std::string times_stem =
      stem_for(sink.prefix.empty() ? "exit-times" : "exit-times-", sink.prefix, stems);
  bar_chart((dir / exits_stem).string(),
            {"Tests that exited early (stuck)", "environment", "tests exited early (%)"}, exits);
  written.insert(written.end(), {exits_stem + ".svg", exits_stem + ".png"});
  bar_chart((dir / times_stem).string(),
            {"Mean time of the early exits", "environment", "mean exit time (s)"}, times);
  written.insert(written.end(), {times_stem + ".svg", times_stem + ".png"});

  std::string md;
  for (std::size_t i = 0; i < environments.size(); ++i) {
    const std::vector<stats::PairStats> group = of_environment(per_env, environments[i]);
    md += h + " Environment " + cell(environments[i]) + "\n\n" + stats_table(group) + "\n";
    if (const std::string t = exits_table(group); !t.empty()) md += t + "\n";
    if (truth) md += truth_table(group) + "\n";
    md += leads_table(group, runs) + "\n";
    if (truth) md += survival_tables(group, runs);
    md +=
        "![" + cell(environments[i]) + ": completeness vs accuracy](" + env_stems[i] + ".png)\n\n";
    if (!coverage_stems[i].empty()) {
      md += "![" + cell(environments[i]) + ": coverage against time](" + coverage_stems[i] +
            ".png)\n\n";
    }
    if (!survival_stems[i].empty()) {
      md += "![" + cell(environments[i]) + ": t90 survival](" + survival_stems[i] + ".png)\n\n";
    }
  }
  md += h +
        " All environments combined\n\nEvery test of a strategy pooled (thesis Table 5.4).\n\n" +
        stats_table(combined) + "\n";
  if (const std::string t = exits_table(combined); !t.empty()) md += t + "\n";
  if (truth) md += truth_table(combined) + "\n";
  md += leads_table(combined, runs) + "\n";
  if (truth) md += survival_tables(combined, runs);
  md += "![All environments: completeness vs accuracy](" + combined_stem + ".png)\n\n";
  md += h + " Early exits\n\n![Tests that exited early](" + exits_stem +
        ".png)\n\n![Mean time of the early exits](" + times_stem + ".png)\n\n";
  md += h + " Ranking\n\n";
  if (!complete(per_env, environments.size(), strategies.size())) {
    md += "Not ranked: not every strategy was run in every environment.\n";
  } else {
    const stats::RankTable table = stats::rank(per_env);
    std::string order;
    for (const stats::Criterion c : table.criteria) {
      order += (order.empty() ? "" : ", ") + std::string(stats::criterion_name(c));
    }
    md += "Within each environment the strategies are ranked 1 … " +
          std::to_string(strategies.size()) +
          " per criterion (ties share the best rank; no early exit ranks best on e_mean";
    if (table.criteria.size() > stats::kThesisCriterionCount) {
      md +=
          "; on t90 the lower Kaplan–Meier median is better, a median not reached ranks after "
          "any reached, and between two not reached the higher fraction reached is better";
    }
    md +=
        "); the table sums the ranks over the environments (thesis Table 5.5, eq. 5.2). Lower is "
        "better.\n\n| criterion |";
    std::string rule = "|---|";
    for (const std::string& st : table.strategies) {
      md += " " + cell(st) + " |";
      rule += "---:|";
    }
    md += "\n" + rule + "\n";
    for (std::size_t c = 0; c < table.criteria.size(); ++c) {
      md += "| " + std::string(stats::criterion_name(table.criteria[c])) + " |";
      for (const auto& sums : table.sums) md += " " + std::to_string(sums[c]) + " |";
      md += "\n";
    }
    md += "\nThe ranks per environment, criteria in the order " + order + ":\n\n| environment |";
    rule = "|---|";
    for (const std::string& st : table.strategies) {
      md += " " + cell(st) + " |";
      rule += "---|";
    }
    md += "\n" + rule + "\n";
    for (std::size_t e = 0; e < table.environments.size(); ++e) {
      md += "| " + cell(table.environments[e]) + " |";
      for (const auto& r : table.ranks[e]) {
        std::string list;
        for (const int x : r) list += (list.empty() ? "" : ", ") + std::to_string(x);
        md += " " + list + " |";
      }
      md += "\n";
    }
    md += "\n" + h +
          " Application scores\n\nScore = rank sums · weights (six weights: the criteria "
          "c_mean, c_var, a_mean, a_var, e_mean, e_frac in order; NAME=W: the criteria named); "
          "lower is better (thesis 5.5.2).\n\n"
          "| application | weights |";
    rule = "|---|---|";
    for (const std::string& st : table.strategies) {
      md += " " + cell(st) + " |";
      rule += "---:|";
    }
    md += " best |\n" + rule + "---|\n";
    std::vector<stats::Application> apps = stats::builtin_applications();
    if (selection && !stats::unranked(table, selection->weights)) {
      apps.push_back({selection->name, selection->weights});
    }
    for (const stats::Application& a : apps) {
      const std::vector<double> s = stats::scores(table, a.weights);
      std::string w;
      const bool thesis_only = weights_text(a.weights).find('=') == std::string::npos;
      for (int c = 0; thesis_only && c < stats::kThesisCriterionCount; ++c) {
        w += (w.empty() ? "" : ", ") + format_score(a.weights[static_cast<std::size_t>(c)]);
      }
      if (!thesis_only) w = weights_text(a.weights);

      md += "| " + a.name + " | " + w + " |";
      const double best = *std::min_element(s.begin(), s.end());
      std::string winners;
      for (std::size_t i = 0; i < s.size(); ++i) {
        md += " " + format_score(s[i]) + " |";
        if (s[i] == best) winners += (winners.empty() ? "" : ", ") + cell(table.strategies[i]);
      }
      md += " " + winners + " |\n";
    }
  }
  return md;
}

/// Position of `name` in `order`, or order.size() for a name it lacks.
std::size_t position(const std::vector<std::string>& order, const std::string& name) {
  return static_cast<std::size_t>(std::find(order.begin(), order.end(), name) - order.begin());
}

/// The value of `parameter` in a variant's name ("a=1,b=2"), if it sweeps it.
std::optional<double> swept_value(const std::string& variant, const std::string& parameter) {
  std::size_t i = 0;
  while (i <= variant.size()) {
    const std::size_t comma = std::min(variant.find(',', i), variant.size());
    const std::string part = variant.substr(i, comma - i);
    const std::size_t eq = part.find('=');
    if (eq != std::string::npos && part.substr(0, eq) == parameter) {
      double v = 0.0;
      const std::string text = part.substr(eq + 1);
      const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
      if (r.ec == std::errc() && r.ptr == text.data() + text.size()) return v;
      return std::nullopt;
    }
    i = comma + 1;
  }
  return std::nullopt;
}

/// The variant's name without `parameter`'s part: the other sweeps' values it fixes.
std::string without(const std::string& variant, const std::string& parameter) {
  std::string out;
  std::size_t i = 0;
  while (i <= variant.size()) {
    const std::size_t comma = std::min(variant.find(',', i), variant.size());
    const std::string part = variant.substr(i, comma - i);
    if (part.substr(0, part.find('=')) != parameter) out += (out.empty() ? "" : ",") + part;
    i = comma + 1;
  }
  return out;
}

/// The swept parameters named in the variants, in order of first appearance.
std::vector<std::string> swept_parameters(const std::vector<std::string>& variants) {
  std::vector<std::string> out;
  for (const std::string& v : variants) {
    std::size_t i = 0;
    while (i < v.size()) {
      const std::size_t comma = std::min(v.find(',', i), v.size());
      const std::string name = v.substr(i, v.find('=', i) - i);
      if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
      i = comma + 1;
    }
  }
  return out;
}

/// The sweep figures: per swept parameter (and values of the other sweeps), each criterion's
/// combined mean with its 95 % interval against the parameter's values, per strategy.
std::string sweep_sections(const std::vector<std::string>& variants,
                           const std::vector<std::vector<stats::PairStats>>& combined, Sink& sink) {
  struct Plotted {
    const char* key;
    const char* label;
  };
  const Plotted criteria[] = {{"c_mean", "completeness (mean)"},
                              {"a_mean", "accuracy (mean)"},
                              {"e_frac", "fraction of tests that exited early"},
                              {"e_mean", "mean exit time of the early exits (s)"}};
  std::string md =
      "## Sweeps\n\nEach criterion of all environments combined against a swept parameter, per "
      "strategy: the mean with its 95 % interval (Student-t for means, Wilson for e_frac). "
      "Variants share their tests' seeds (common random numbers).\n\n";
  for (const std::string& parameter : swept_parameters(variants)) {
    std::vector<std::string> others;
    for (const std::string& v : variants) {
      if (!swept_value(v, parameter)) continue;
      const std::string o = without(v, parameter);
      if (std::find(others.begin(), others.end(), o) == others.end()) others.push_back(o);
    }
    for (const std::string& other : others) {
      md += "### " + cell(parameter) + (other.empty() ? "" : " at " + cell(other)) + "\n\n";
      // The variants of this line, by the parameter's value.
      std::vector<std::pair<double, std::size_t>> points;
      for (std::size_t k = 0; k < variants.size(); ++k) {
        const std::optional<double> x = swept_value(variants[k], parameter);
        if (x && without(variants[k], parameter) == other) points.emplace_back(*x, k);
      }
      std::sort(points.begin(), points.end());
      bool log_x = !points.empty() && points.front().first > 0.0 &&
                   points.back().first >= 10.0 * points.front().first;
      for (const Plotted& c : criteria) {
        std::vector<LineSeries> lines;
        for (const stats::PairStats& first : combined[points.front().second]) {
          LineSeries line{first.strategy, {}, {}, {}};
          for (const auto& [x, k] : points) {
            for (const stats::PairStats& s : combined[k]) {
              if (s.strategy != first.strategy) continue;
              std::optional<double> y;
              std::optional<stats::Interval> ci;
              const std::string key = c.key;
              if (key == "c_mean") y = s.c_mean, ci = s.c_ci;
              if (key == "a_mean") y = s.a_mean, ci = s.a_ci;
              if (key == "e_frac") y = s.e_frac, ci = s.e_frac_ci;
              if (key == "e_mean") y = s.e_mean, ci = s.e_ci;
              if (!y) continue;
              line.x.push_back(x);
              line.y.push_back(*y);
              line.interval.push_back(ci ? std::optional(std::pair(ci->low, ci->high))
                                         : std::nullopt);
            }
          }
          lines.push_back(std::move(line));
        }
        const std::string stem = stem_for(
            "sweep-", parameter + (other.empty() ? "" : "-" + other) + "-" + c.key, sink.stems);
        line_plot((sink.dir / stem).string(),
                  {std::string(c.key) + " against " + parameter +
                       (other.empty() ? "" : " (" + other + ")"),
                   parameter + (log_x ? " (log scale)" : ""), c.label},
                  lines, log_x);
        sink.written.insert(sink.written.end(), {stem + ".svg", stem + ".png"});
        md += "![" + std::string(c.key) + " against " + cell(parameter) + "](" + stem + ".png)\n";
      }
      md += "\n";
    }
  }
  return md;
}

/// Removes the figures a report writes (scatter-*, sweep-*, early-exits*, exit-times*) that
/// this one did not write: a reused folder keeps no figure of an environment no longer present.
void remove_stale_figures(const std::filesystem::path& dir,
                          const std::vector<std::string>& written) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const std::string ext = e.path().extension().string();
    if (ext != ".svg" && ext != ".png") continue;
    const bool ours = name.rfind("scatter-", 0) == 0 || name.rfind("sweep-", 0) == 0 ||
                      name.rfind("early-exits", 0) == 0 || name.rfind("exit-times", 0) == 0 ||
                      name.rfind("coverage-", 0) == 0 || name.rfind("t90-", 0) == 0;
    if (!ours || !e.is_regular_file(ec)) continue;
    if (std::find(written.begin(), written.end(), name) == written.end()) stale.push_back(e.path());
  }
  for (const fs::path& p : stale) fs::remove(p, ec);
}

}  // namespace

std::vector<std::string> write_report(const ReportInput& input, const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir)) {
    throw io::InputError(out_dir, 0, "cannot create the output directory");
  }
  const fs::path dir(out_dir);

  // Suite order (docs/evaluation.md, "The report"): variants, environments and strategies as the
  // suite lists them; names the order lacks follow, in their order in the database.
  stats::Runs runs = input.runs;
  const auto appearance = [&](auto member) {
    std::vector<std::string> seen;
    for (const stats::RunRow& r : runs.rows) {
      if (std::find(seen.begin(), seen.end(), r.*member) == seen.end()) seen.push_back(r.*member);
    }
    return seen;
  };
  const auto ordered = [&](const std::vector<std::string>& order, auto member) {
    std::vector<std::string> out;
    const std::vector<std::string> seen = appearance(member);
    for (const std::string& n : order) {
      if (std::find(seen.begin(), seen.end(), n) != seen.end()) out.push_back(n);
    }
    for (const std::string& n : seen) {
      if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    }
    return out;
  };
  const std::vector<std::string> variants = ordered(input.order.variants, &stats::RunRow::variant);
  const std::vector<std::string> environments =
      ordered(input.order.environments, &stats::RunRow::environment);
  const std::vector<std::string> strategies =
      ordered(input.order.strategies, &stats::RunRow::strategy);
  std::stable_sort(
      runs.rows.begin(), runs.rows.end(), [&](const stats::RunRow& a, const stats::RunRow& b) {
        const auto key = [&](const stats::RunRow& r) {
          return std::tuple(position(variants, r.variant), position(environments, r.environment),
                            position(strategies, r.strategy), r.test);
        };
        return key(a) < key(b);
      });

  std::vector<std::string> written;
  std::set<std::string> stems;
  std::vector<stats::PairStats> all_per_env;
  std::vector<stats::PairStats> all_combined;
  std::vector<std::vector<stats::PairStats>> combined_of;  // per variant
  std::vector<ReferenceRow> reference_rows;
  std::string sections;
  for (const std::string& variant : variants) {
    stats::Runs subset{runs.columns, {}};
    for (const stats::RunRow& r : runs.rows) {
      if (r.variant == variant) subset.rows.push_back(r);
    }
    const std::vector<stats::PairStats> per_env = stats::summarise(subset);
    const std::vector<stats::PairStats> combined = stats::summarise_combined(subset);
    const bool one = variants.size() == 1;
    Sink sink{dir, one ? "##" : "###", one ? "" : variant, written, stems};
    if (!one) sections += "## Variant " + cell(variant) + "\n\n";
    std::vector<CoveragePoint> coverage;
    for (const CoveragePoint& p : input.coverage) {
      if (p.variant == variant) coverage.push_back(p);
    }
    sections += variant_sections(subset, sink, per_env, combined, coverage, input.selection);
    all_per_env.insert(all_per_env.end(), per_env.begin(), per_env.end());
    all_combined.insert(all_combined.end(), combined.begin(), combined.end());
    combined_of.push_back(combined);
    if (input.reference) {
      const std::vector<ReferenceRow> rows =
          compare_with_reference(*input.reference, per_env, variant);
      reference_rows.insert(reference_rows.end(), rows.begin(), rows.end());
    }
  }
  if (variants.size() > 1) {
    Sink sink{dir, "###", "", written, stems};
    sections += sweep_sections(variants, combined_of, sink);
  }

  // The columns of the criteria the input has (an older database has fewer).
  RunSchema schema;
  for (const RunField& f : run_schema()) {
    if (f.summary == Summary::none || runs.column(f.key)) schema.push_back(f);
  }
  write_file(dir / "stats.csv", format_stats_csv(all_per_env, schema));
  write_file(dir / "stats-combined.csv", format_stats_csv(all_combined, schema));
  written.insert(written.end(), {"stats.csv", "stats-combined.csv"});

  std::string md = "# Scout evaluation report\n\n";
  std::string suites;
  for (const std::string& s : input.suites) suites += (suites.empty() ? "" : ", ") + s;
  md += "Database `" + input.source + "`" + (suites.empty() ? "" : ", suite " + suites) + ": " +
        std::to_string(runs.rows.size()) + " tests, " +
        (variants.size() > 1 ? std::to_string(variants.size()) + " variants, " : "") +
        std::to_string(environments.size()) + " environment" +
        (environments.size() == 1 ? "" : "s") + ", " + std::to_string(strategies.size()) +
        " strateg" + (strategies.size() == 1 ? "y" : "ies") + ".\n\n";
  md +=
      "Per (environment, strategy): means with 95 % Student-t confidence intervals, sample "
      "variances (n − 1; 0 for a single test), e_mean the mean time of the tests that exited "
      "early (— when none did) and e_frac the fraction that did, with a 95 % Wilson interval. "
      "The lead of the best strategy over the runner-up is tested with Welch's t-test (means, "
      "e_mean on the exit times), the Brown–Forsythe test (variances) and Fisher's exact test "
      "(e_frac). A test whose assumptions fail is reported as not testable: " +
      std::string(stats::kTestRequirements) +
      ". The numbers are also in [stats.csv](stats.csv) and "
      "[stats-combined.csv](stats-combined.csv); `docs/statistics.md` defines them.\n\n";
  if (runs.column("exit")) {
    md +=
        "How the tests ended: complete (the strategy found nothing left to explore and ended "
        "the test), stuck (the stuck detector ended it: the early exits above) or ran to the "
        "end of the runtime; each as the number of tests · their fraction (95 % Wilson "
        "interval).\n\n";
  }
  if (has_truth(runs)) {
    md +=
        "The ground truth (`docs/truth.md`) measures each run against the true world: coverage, "
        "the fraction of the reachable cells some beam observed, as a mean with its 95 % CI; "
        "t50 and t90, the first times coverage reached 0.5 and 0.9, by the Kaplan–Meier "
        "estimator, since a run that never got there is right-censored at its end or early "
        "exit: its median with a 95 % CI (open: a limit the confidence band never reaches; not "
        "reached: "
        "more than half the runs never got there) and the estimated fraction that reached 0.9 by "
        "the longest run; "
        "ate and ate_smoothed, the RMS distance between the online and the smoothed belief and "
        "the true position (environment units, lower is better); map_f1, the F1 score of the "
        "grid's obstacle cells against the truth. The strategy first on t90 (lowest median; "
        "without medians, highest fraction reached) is compared with each other one by the "
        "log-rank test, and likewise on t50.\n\n";
  }
  md += sections;
  if (input.reference) {
    write_file(dir / "reference.csv", format_reference_csv(reference_rows));
    written.push_back("reference.csv");
    md +=
        "## Against the reference\n\nThe orderings of the strategies (best first, `=` for a "
        "tie) in `" +
        input.reference_source +
        "` and here, per environment and combined (both pooled over the environments both "
        "have), with Kendall's τ-b between them (1: the same order, −1: reversed; — when "
        "either ties every strategy) and whether the same strategies are best. Also in "
        "[reference.csv](reference.csv).\n\n"
        "| variant | environment | criterion | reference | ours | τ-b | same best |\n"
        "|---|---|---|---|---|---:|---|\n";
    for (const ReferenceRow& r : reference_rows) {
      md += "| " + (r.variant.empty() ? "—" : cell(r.variant)) + " | " + cell(r.environment) +
            " | " + r.criterion + " | " + cell(r.reference_order) + " | " + cell(r.our_order) +
            " | " + (r.kendall_tau ? fixed(*r.kendall_tau, 3) : std::string("—")) + " | " +
            (r.same_best ? "yes" : "**no**") + " |\n";
    }
    md += "\n";
  } else {
    std::filesystem::remove(dir / "reference.csv", ec);
  }
  write_file(dir / "report.md", md);
  written.push_back("report.md");
  remove_stale_figures(dir, written);
  return written;
}

}  // namespace scout::report
