#include "report/rank_output.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include <charconv>
#include <cmath>

#include "io/error.h"
#include "io/json.h"

namespace scout::report {
namespace {

/// Left-aligned first column, right-aligned others, two spaces apart.
std::string aligned(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    if (width.size() < row.size()) width.resize(row.size(), 0);
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
      const std::string pad(width[i] - row[i].size(), ' ');
      line += i == 0 ? row[i] + pad : "  " + pad + row[i];
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

/// Names of the strategies with the lowest score.
std::string best_of(const stats::RankTable& table, const std::vector<double>& scores) {
  const double best = *std::min_element(scores.begin(), scores.end());
  std::string out;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    if (scores[i] == best) out += (out.empty() ? "" : ", ") + table.strategies[i];
  }
  return out;
}

void append_scores(std::string& out, const stats::RankTable& table,
                   const std::vector<double>& scores) {
  out += '{';
  for (std::size_t i = 0; i < scores.size(); ++i) {
    if (i) out += ',';
    io::append_string(out, table.strategies[i]);
    out += ':';
    io::append_number(out, scores[i]);
  }
  out += '}';
}

}  // namespace

std::string format_score(double score) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9f", score);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string weights_text(const stats::Weights& w) {
  const bool thesis_only = std::all_of(w.begin() + stats::kThesisCriterionCount, w.end(),
                                       [](double x) { return x == 0.0; });
  std::string out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (thesis_only) {
      if (i >= stats::kThesisCriterionCount) continue;
      if (i) out += ',';
      out += format_score(w[i]);
    } else if (w[i] != 0.0) {
      if (!out.empty()) out += ',';
      out += stats::criterion_name(stats::kCriteria[i]);
      out += '=';
      out += format_score(w[i]);
    }
  }
  return out;
}

stats::Weights parse_weights(const std::string& text) {
  const auto fail = [](const std::string& message) { throw io::InputError("", 0, message); };
  const auto number = [&](const std::string& item) {
    double v = 0.0;
    const char* end = item.data() + item.size();
    const auto r = std::from_chars(item.data(), end, v);
    if (item.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v) || v < 0) {
      fail("--weights: \"" + item + "\" is not a finite non-negative number");
    }
    return v;
  };
  std::vector<std::string> items;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    items.push_back(
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  stats::Weights w{};
  const bool named = text.find('=') != std::string::npos;
  if (!named) {
    for (std::size_t i = 0; i < items.size(); ++i) {
      const double v = number(items[i]);
      if (i < stats::kThesisCriterionCount) w[i] = v;
    }
    if (items.size() != stats::kThesisCriterionCount) {
      fail(
          "--weights needs 6 numbers (c_mean, c_var, a_mean, a_var, e_mean, e_frac) or "
          "NAME=W items, got " +
          std::to_string(items.size()));
    }
    return w;
  }
  std::vector<bool> seen(w.size(), false);
  for (const std::string& item : items) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) fail("--weights: \"" + item + "\" is not NAME=W");
    const std::optional<stats::Criterion> c = stats::find_criterion(item.substr(0, eq));
    if (!c) {
      std::string names;
      for (const stats::Criterion k : stats::kCriteria) {
        names += (names.empty() ? "" : ", ") + std::string(stats::criterion_name(k));
      }
      fail("--weights: unknown criterion \"" + item.substr(0, eq) + "\" (one of " + names + ")");
    }
    const auto i = static_cast<std::size_t>(*c);
    if (seen[i]) fail("--weights: " + item.substr(0, eq) + " given twice");
    seen[i] = true;
    w[i] = number(item.substr(eq + 1));
  }
  return w;
}

std::string rank_text(const stats::RankTable& table, const std::optional<Selection>& selection) {
  std::string envs;
  for (const std::string& e : table.environments) envs += (envs.empty() ? "" : ", ") + e;
  std::string out = "Rank sums over " + std::to_string(table.environments.size()) + " environment" +
                    (table.environments.size() == 1 ? "" : "s") + " (" + envs +
                    "); rank 1 is best in each, so lower sums are better.\n\n";
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> head = {"criterion"};
  head.insert(head.end(), table.strategies.begin(), table.strategies.end());
  rows.push_back(head);
  for (std::size_t c = 0; c < table.criteria.size(); ++c) {
    std::vector<std::string> row = {std::string(stats::criterion_name(table.criteria[c]))};
    for (const auto& sums : table.sums) row.push_back(std::to_string(sums[c]));
    rows.push_back(row);
  }
  out += aligned(rows);
  out += "\nApplication scores (rank sums · weights; lower is better).\n\n";
  rows.clear();
  head[0] = "application";
  head.push_back("best");
  rows.push_back(head);
  std::vector<stats::Application> apps = stats::builtin_applications();
  if (selection && !stats::find_application(selection->name)) {
    apps.push_back(
        {selection->name + " (" + weights_text(selection->weights) + ")", selection->weights});
  }
  for (const stats::Application& a : apps) {
    const std::vector<double> s = stats::scores(table, a.weights);
    std::vector<std::string> row = {a.name};
    for (const double v : s) row.push_back(format_score(v));
    row.push_back(best_of(table, s));
    rows.push_back(row);
  }
  out += aligned(rows);
  if (selection) {
    const std::vector<double> s = stats::scores(table, selection->weights);
    out += "\n" + selection->name + ": best " + best_of(table, s) + "\n";
  }
  return out;
}

std::string rank_json(const stats::RankTable& table, const std::optional<Selection>& selection) {
  std::string out = "{\"criteria\":[";
  for (std::size_t c = 0; c < table.criteria.size(); ++c) {
    if (c) out += ',';
    io::append_string(out, stats::criterion_name(table.criteria[c]));
  }
  out += "],\"environments\":[";
  for (std::size_t e = 0; e < table.environments.size(); ++e) {
    if (e) out += ',';
    io::append_string(out, table.environments[e]);
  }
  out += "],\"ranks\":{";
  for (std::size_t s = 0; s < table.strategies.size(); ++s) {
    if (s) out += ',';
    io::append_string(out, table.strategies[s]);
    out += ":{";
    for (std::size_t c = 0; c < table.criteria.size(); ++c) {
      if (c) out += ',';
      io::append_string(out, stats::criterion_name(table.criteria[c]));
      out += ':' + std::to_string(table.sums[s][c]);
    }
    out += '}';
  }
  out += "},\"applications\":{";
  bool first = true;
  for (const stats::Application& a : stats::builtin_applications()) {
    if (!first) out += ',';
    first = false;
    io::append_string(out, a.name);
    out += ':';
    append_scores(out, table, stats::scores(table, a.weights));
  }
  out += '}';
  if (selection) {
    out += ",\"scores\":";
    append_scores(out, table, stats::scores(table, selection->weights));
  }
  return out + "}\n";
}

}  // namespace scout::report
