#include "stats/summary.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "stats/distributions.h"

namespace scout::stats {
namespace {

/// z_{0.975}, the two-sided 95 % normal quantile.
constexpr double kZ975 = 1.959963984540054;

/// Wilson score interval for k successes out of n.
Interval wilson_interval(int k, int n) {
  const double nn = n;
  const double p = k / nn;
  const double z2 = kZ975 * kZ975;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half =
      kZ975 * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / (1.0 + z2 / nn);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

PairStats pair_stats(const std::string& environment, const std::string& strategy,
                     const std::vector<RunRow>& rows) {
  SCOUT_CHECK(!rows.empty());
  std::vector<double> c;
  std::vector<double> a;
  std::vector<double> e;
  for (const RunRow& r : rows) {
    c.push_back(r.completeness);
    a.push_back(r.accuracy);
    if (r.early_exit) e.push_back(r.exit_time);
  }
  PairStats s;
  s.environment = environment;
  s.strategy = strategy;
  s.n = static_cast<int>(rows.size());
  const MeanVar cm = mean_var(c);
  const MeanVar am = mean_var(a);
  s.c_mean = cm.mean;
  s.c_var = cm.var;
  s.a_mean = am.mean;
  s.a_var = am.var;
  s.c_ci = mean_interval(cm, s.n);
  s.a_ci = mean_interval(am, s.n);
  s.early_exits = static_cast<int>(e.size());
  s.e_frac = static_cast<double>(s.early_exits) / s.n;
  s.e_frac_ci = wilson_interval(s.early_exits, s.n);
  if (!e.empty()) {
    const MeanVar em = mean_var(e);
    s.e_mean = em.mean;
    s.e_ci = mean_interval(em, s.early_exits);
  }
  return s;
}

void add_unique(std::vector<std::string>& names, const std::string& name) {
  if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
}

}  // namespace

MeanVar mean_var(const std::vector<double>& values) {
  SCOUT_CHECK(!values.empty());
  // Two passes: the mean, then the squared deviations from it (no cancellation).
  double sum = 0.0;
  for (const double v : values) sum += v;
  const double n = static_cast<double>(values.size());
  const double mean = sum / n;
  if (values.size() == 1) return {mean, 0.0};
  double squares = 0.0;
  for (const double v : values) squares += (v - mean) * (v - mean);
  return {mean, squares / (n - 1.0)};
}

std::optional<Interval> mean_interval(const MeanVar& mv, int n) {
  if (n < 2) return std::nullopt;
  const double half = student_t_quantile(0.975, n - 1.0) * std::sqrt(mv.var / n);
  return Interval{mv.mean - half, mv.mean + half};
}

std::vector<RunRow> select(const std::vector<RunRow>& rows, const std::string& environment,
                           const std::string& strategy) {
  std::vector<RunRow> out;
  for (const RunRow& r : rows) {
    if (r.strategy == strategy && r.environment == environment) out.push_back(r);
  }
  return out;
}

std::vector<RunRow> select_strategy(const std::vector<RunRow>& rows, const std::string& strategy) {
  std::vector<RunRow> out;
  for (const RunRow& r : rows) {
    if (r.strategy == strategy) out.push_back(r);
  }
  return out;
}

std::vector<RunRow> rows_of(const std::vector<RunRow>& rows, const PairStats& s) {
  return s.pooled ? select_strategy(rows, s.strategy) : select(rows, s.environment, s.strategy);
}

std::vector<PairStats> summarise(const std::vector<RunRow>& rows) {
  std::vector<std::string> environments;
  std::vector<std::string> strategies;
  for (const RunRow& r : rows) {
    add_unique(environments, r.environment);
    add_unique(strategies, r.strategy);
  }
  std::vector<PairStats> out;
  for (const std::string& e : environments) {
    for (const std::string& s : strategies) {
      std::vector<RunRow> pair;
      for (const RunRow& r : rows) {
        if (r.environment == e && r.strategy == s) pair.push_back(r);
      }
      if (!pair.empty()) out.push_back(pair_stats(e, s, pair));
    }
  }
  return out;
}

std::vector<PairStats> summarise_combined(const std::vector<RunRow>& rows) {
  std::vector<std::string> strategies;
  for (const RunRow& r : rows) add_unique(strategies, r.strategy);
  std::vector<PairStats> out;
  for (const std::string& s : strategies) {
    out.push_back(pair_stats(kCombined, s, select_strategy(rows, s)));
    out.back().pooled = true;
  }
  return out;
}

}  // namespace scout::stats
