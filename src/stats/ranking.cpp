#include "stats/ranking.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace scout::stats {

std::string_view criterion_name(Criterion c) {
  switch (c) {
    case Criterion::c_mean:
      return "c_mean";
    case Criterion::c_var:
      return "c_var";
    case Criterion::a_mean:
      return "a_mean";
    case Criterion::a_var:
      return "a_var";
    case Criterion::e_mean:
      return "e_mean";
    case Criterion::e_frac:
      return "e_frac";
  }
  return "";
}

bool higher_is_better(Criterion c) {
  return c == Criterion::c_mean || c == Criterion::a_mean || c == Criterion::e_mean;
}

std::optional<double> criterion_value(const PairStats& s, Criterion c) {
  switch (c) {
    case Criterion::c_mean:
      return s.c_mean;
    case Criterion::c_var:
      return s.c_var;
    case Criterion::a_mean:
      return s.a_mean;
    case Criterion::a_var:
      return s.a_var;
    case Criterion::e_mean:
      return s.e_mean;
    case Criterion::e_frac:
      return s.e_frac;
  }
  return std::nullopt;
}

std::vector<int> competition_ranks(const std::vector<std::optional<double>>& values,
                                   bool higher_better) {
  // a is strictly better than b: a missing value beats any present one.
  const auto better = [higher_better](const std::optional<double>& a,
                                      const std::optional<double>& b) {
    if (!a) return b.has_value();
    if (!b) return false;
    return higher_better ? *a > *b : *a < *b;
  };
  std::vector<int> ranks(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    // 1 + the number of strictly better values: ties share the best rank, the next one skips.
    int r = 1;
    for (std::size_t j = 0; j < values.size(); ++j) {
      if (better(values[j], values[i])) ++r;
    }
    ranks[i] = r;
  }
  return ranks;
}

RankTable rank(const std::vector<PairStats>& stats) {
  RankTable t;
  for (const PairStats& s : stats) {
    if (std::find(t.environments.begin(), t.environments.end(), s.environment) ==
        t.environments.end()) {
      t.environments.push_back(s.environment);
    }
    if (std::find(t.strategies.begin(), t.strategies.end(), s.strategy) == t.strategies.end()) {
      t.strategies.push_back(s.strategy);
    }
  }
  SCOUT_CHECK(stats.size() == t.environments.size() * t.strategies.size());
  t.sums.assign(t.strategies.size(), {});
  for (const std::string& env : t.environments) {
    std::vector<const PairStats*> row(t.strategies.size(), nullptr);
    for (const PairStats& s : stats) {
      if (s.environment != env) continue;
      const auto k = std::find(t.strategies.begin(), t.strategies.end(), s.strategy);
      const std::size_t i = static_cast<std::size_t>(k - t.strategies.begin());
      SCOUT_CHECK(row[i] == nullptr);
      row[i] = &s;
    }
    std::vector<std::array<int, kCriterionCount>> env_ranks(t.strategies.size());
    for (int c = 0; c < kCriterionCount; ++c) {
      const Criterion criterion = kCriteria[c];
      std::vector<std::optional<double>> values;
      for (const PairStats* s : row) {
        SCOUT_CHECK(s != nullptr);
        values.push_back(criterion_value(*s, criterion));
      }
      const std::vector<int> r = competition_ranks(values, higher_is_better(criterion));
      for (std::size_t i = 0; i < r.size(); ++i) {
        env_ranks[i][c] = r[i];
        t.sums[i][c] += r[i];
      }
    }
    t.ranks.push_back(std::move(env_ranks));
  }
  return t;
}

const std::vector<Application>& builtin_applications() {
  static const std::vector<Application> apps = {
      {"path-finding", {0.3, 0.3, 0, 0, 0, 0.4}},
      {"hazardous-materials", {0, 0, 0.4, 0.4, 0.1, 0.1}},
      {"cleaning", {0.1, 0.1, 0.1, 0.1, 0.1, 0.5}},
      {"safety-critical", {0, 0.4, 0.2, 0.4, 0, 0}},
  };
  return apps;
}

std::optional<Application> find_application(std::string_view name) {
  for (const Application& a : builtin_applications()) {
    if (a.name == name) return a;
  }
  return std::nullopt;
}

std::vector<double> scores(const RankTable& table, const Weights& weights) {
  std::vector<double> out;
  for (const auto& sums : table.sums) {
    double score = 0.0;
    for (int c = 0; c < kCriterionCount; ++c) score += sums[c] * weights[c];
    // Large scores keep their value: rounding them to 1e-9 would overflow or change nothing.
    out.push_back(std::fabs(score) < 1e6 ? std::round(score * 1e9) / 1e9 : score);
  }
  return out;
}

}  // namespace scout::stats
