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

/// The Kaplan–Meier summary of a survival column.
FieldStats survival_stats(const Runs& runs, std::size_t index, const std::vector<RunRow>& rows) {
  FieldStats f;
  f.key = runs.columns[index].key;
  f.summary = Summary::survival;
  const std::vector<SurvivalTime> times = survival_times(runs, index, rows);
  if (times.empty()) return f;
  const KaplanMeier km = kaplan_meier(times);
  f.count = static_cast<int>(km.events);
  f.frac = km.fraction_reached;
  f.median = km.median;
  f.median_low = km.median_lower;
  f.median_high = km.median_upper;
  return f;
}

/// The counts of an outcome column's categories.
FieldStats outcome_stats(const Column& column, std::size_t index, const std::vector<RunRow>& rows) {
  FieldStats f;
  f.key = column.key;
  f.summary = Summary::outcome;
  f.categories = column.categories;
  f.counts.assign(column.categories.size(), 0);
  for (const RunRow& r : rows) {
    const std::optional<double>& v = r.values.at(index);
    if (!v) continue;
    const double k = *v;
    SCOUT_CHECK(k >= 0.0 && k < static_cast<double>(f.counts.size()) && k == std::floor(k));
    ++f.counts[static_cast<std::size_t>(k)];
    ++f.count;
  }
  for (const int c : f.counts) {
    f.fracs.push_back(f.count > 0 ? static_cast<double>(c) / f.count : 0.0);
    f.frac_cis.push_back(f.count > 0 ? wilson_interval(c, f.count) : Interval{0.0, 1.0});
  }
  return f;
}

FieldStats field_stats(const Runs& runs, std::size_t index, const std::vector<RunRow>& rows) {
  const Column& column = runs.columns[index];
  if (column.summary == Summary::survival) return survival_stats(runs, index, rows);
  if (column.summary == Summary::outcome) return outcome_stats(column, index, rows);
  FieldStats f;
  f.key = column.key;
  f.summary = column.summary;
  std::vector<double> present;
  int nonzero = 0;
  for (const RunRow& r : rows) {
    const std::optional<double>& v = r.values.at(index);
    if (!v) continue;
    present.push_back(*v);
    if (*v != 0.0) ++nonzero;
  }
  const int n = static_cast<int>(rows.size());
  f.count = static_cast<int>(present.size());
  if (column.summary != Summary::fraction && !present.empty()) {
    const MeanVar mv = mean_var(present);
    f.mean = mv.mean;
    f.var = mv.var;
    f.ci = mean_interval(mv, f.count);
  }
  const int k = column.summary == Summary::fraction ? nonzero : f.count;
  f.frac = static_cast<double>(k) / n;
  f.frac_ci = wilson_interval(k, n);
  return f;
}

PairStats pair_stats(const std::string& environment, const std::string& strategy, const Runs& runs,
                     const std::vector<RunRow>& rows) {
  const std::vector<Column>& columns = runs.columns;
  SCOUT_CHECK(!rows.empty());
  PairStats s;
  s.environment = environment;
  s.strategy = strategy;
  s.n = static_cast<int>(rows.size());
  s.variant = rows.front().variant;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].summary != Summary::none) s.fields.push_back(field_stats(runs, i, rows));
  }
  set_criteria(s);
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

std::vector<SurvivalTime> survival_times(const Runs& runs, std::size_t column,
                                         const std::vector<RunRow>& rows) {
  const std::optional<std::size_t> censor = runs.columns.at(column).censored_at;
  std::vector<SurvivalTime> out;
  for (const RunRow& r : rows) {
    if (const std::optional<double>& v = r.values.at(column)) {
      out.push_back({*v, true});
    } else if (censor && r.values.at(*censor)) {
      out.push_back({*r.values.at(*censor), false});
    }
  }
  return out;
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

std::optional<std::size_t> Runs::column(const std::string& key) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].key == key) return i;
  }
  return std::nullopt;
}

const FieldStats* PairStats::field(const std::string& key) const {
  for (const FieldStats& f : fields) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

void set_criteria(PairStats& s) {
  if (const FieldStats* c = s.field("c")) {
    s.c_mean = c->mean.value_or(0.0);
    s.c_var = c->var;
    s.c_ci = c->ci;
  }
  if (const FieldStats* a = s.field("a")) {
    s.a_mean = a->mean.value_or(0.0);
    s.a_var = a->var;
    s.a_ci = a->ci;
  }
  if (const FieldStats* e = s.field("e")) {
    s.e_mean = e->mean;
    s.e_ci = e->ci;
    s.e_frac = e->frac;
    s.e_frac_ci = e->frac_ci;
    s.early_exits = e->count;
  }
}

std::vector<PairStats> summarise(const Runs& runs) {
  std::vector<std::string> environments;
  std::vector<std::string> strategies;
  for (const RunRow& r : runs.rows) {
    add_unique(environments, r.environment);
    add_unique(strategies, r.strategy);
  }
  std::vector<PairStats> out;
  for (const std::string& e : environments) {
    for (const std::string& s : strategies) {
      std::vector<RunRow> pair = select(runs.rows, e, s);
      if (!pair.empty()) out.push_back(pair_stats(e, s, runs, pair));
    }
  }
  return out;
}

std::vector<PairStats> summarise_combined(const Runs& runs) {
  std::vector<std::string> strategies;
  for (const RunRow& r : runs.rows) add_unique(strategies, r.strategy);
  std::vector<PairStats> out;
  for (const std::string& s : strategies) {
    out.push_back(pair_stats(kCombined, s, runs, select_strategy(runs.rows, s)));
    out.back().pooled = true;
  }
  return out;
}

}  // namespace scout::stats
