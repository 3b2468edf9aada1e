#include "stats/ranking.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace scout::stats {

namespace {

/// Standard competition ranks of `n` items under the strict order `better(i, j)`.
template <typename Better>
std::vector<int> ranks_by(std::size_t n, Better better) {
  std::vector<int> ranks(n);
  for (std::size_t i = 0; i < n; ++i) {
    // 1 + the number of strictly better items: ties share the best rank, the next one skips.
    int r = 1;
    for (std::size_t j = 0; j < n; ++j) {
      if (better(j, i)) ++r;
    }
    ranks[i] = r;
  }
  return ranks;
}

}  // namespace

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
    case Criterion::coverage:
      return "coverage";
    case Criterion::t90:
      return "t90";
    case Criterion::ate:
      return "ate";
    case Criterion::map_f1:
      return "map_f1";
  }
  return "";
}

std::string_view criterion_key(Criterion c) {
  switch (c) {
    case Criterion::c_mean:
    case Criterion::c_var:
      return "c";
    case Criterion::a_mean:
    case Criterion::a_var:
      return "a";
    case Criterion::e_mean:
    case Criterion::e_frac:
      return "e";
    case Criterion::coverage:
      return "coverage";
    case Criterion::t90:
      return "t90";
    case Criterion::ate:
      return "ate";
    case Criterion::map_f1:
      return "f1";
  }
  return "";
}

std::optional<Criterion> find_criterion(std::string_view name) {
  for (const Criterion c : kCriteria) {
    if (criterion_name(c) == name) return c;
  }
  return std::nullopt;
}

bool higher_is_better(Criterion c) {
  return c == Criterion::c_mean || c == Criterion::a_mean || c == Criterion::e_mean ||
         c == Criterion::coverage || c == Criterion::map_f1;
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
    case Criterion::t90: {
      const FieldStats* f = s.field(std::string(criterion_key(c)));
      return f ? f->median : std::nullopt;
    }
    case Criterion::coverage:
    case Criterion::ate:
    case Criterion::map_f1: {
      const FieldStats* f = s.field(std::string(criterion_key(c)));
      return f ? f->mean : std::nullopt;
    }
  }
  return std::nullopt;
}

bool ranks_better(const PairStats& a, const PairStats& b, Criterion c) {
  const std::optional<double> va = criterion_value(a, c);
  const std::optional<double> vb = criterion_value(b, c);
  if (c == Criterion::t90) {
    if (va && vb) return *va < *vb;
    if (va || vb) return va.has_value();
    // Neither reached its median: the higher fraction reached is better.
    const FieldStats* fa = a.field(std::string(criterion_key(c)));
    const FieldStats* fb = b.field(std::string(criterion_key(c)));
    return fa && fb && fa->frac > fb->frac;
  }
  // A missing value (e_mean: never exited early) beats any present one.
  if (!va) return vb.has_value();
  if (!vb) return false;
  return higher_is_better(c) ? *va > *vb : *va < *vb;
}

std::vector<Criterion> criteria_of(const std::vector<PairStats>& stats) {
  std::vector<Criterion> out(kCriteria.begin(), kCriteria.begin() + kThesisCriterionCount);
  const bool truth = !stats.empty() && std::all_of(stats.begin(), stats.end(), [](const auto& s) {
    return std::all_of(
        kCriteria.begin() + kThesisCriterionCount, kCriteria.end(),
        [&s](Criterion c) { return s.field(std::string(criterion_key(c))) != nullptr; });
  });
  if (truth) out.insert(out.end(), kCriteria.begin() + kThesisCriterionCount, kCriteria.end());
  return out;
}

std::vector<int> competition_ranks(const std::vector<std::optional<double>>& values,
                                   bool higher_better) {
  // a is strictly better than b: a missing value beats any present one.
  return ranks_by(values.size(), [&](std::size_t i, std::size_t j) {
    const std::optional<double>& a = values[i];
    const std::optional<double>& b = values[j];
    if (!a) return b.has_value();
    if (!b) return false;
    return higher_better ? *a > *b : *a < *b;
  });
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
  t.criteria = criteria_of(stats);
  t.sums.assign(t.strategies.size(), std::vector<int>(t.criteria.size(), 0));
  for (const std::string& env : t.environments) {
    std::vector<const PairStats*> row(t.strategies.size(), nullptr);
    for (const PairStats& s : stats) {
      if (s.environment != env) continue;
      const auto k = std::find(t.strategies.begin(), t.strategies.end(), s.strategy);
      const std::size_t i = static_cast<std::size_t>(k - t.strategies.begin());
      SCOUT_CHECK(row[i] == nullptr);
      row[i] = &s;
    }
    for (const PairStats* s : row) SCOUT_CHECK(s != nullptr);
    std::vector<std::vector<int>> env_ranks(t.strategies.size(),
                                            std::vector<int>(t.criteria.size(), 0));
    for (std::size_t c = 0; c < t.criteria.size(); ++c) {
      const std::vector<int> r = ranks_by(row.size(), [&](std::size_t i, std::size_t j) {
        return ranks_better(*row[i], *row[j], t.criteria[c]);
      });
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

std::optional<Criterion> unranked(const RankTable& table, const Weights& weights) {
  for (const Criterion c : kCriteria) {
    if (weights[static_cast<std::size_t>(c)] != 0.0 &&
        std::find(table.criteria.begin(), table.criteria.end(), c) == table.criteria.end()) {
      return c;
    }
  }
  return std::nullopt;
}

std::vector<double> scores(const RankTable& table, const Weights& weights) {
  SCOUT_CHECK(!unranked(table, weights).has_value());
  std::vector<double> out;
  for (const std::vector<int>& sums : table.sums) {
    double score = 0.0;
    for (std::size_t c = 0; c < table.criteria.size(); ++c) {
      score += sums[c] * weights[static_cast<std::size_t>(table.criteria[c])];
    }
    // Large scores keep their value: rounding them to 1e-9 would overflow or change nothing.
    out.push_back(std::fabs(score) < 1e6 ? std::round(score * 1e9) / 1e9 : score);
  }
  return out;
}

}  // namespace scout::stats
