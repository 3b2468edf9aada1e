#include "stats/significance.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/check.h"
#include "stats/hypothesis.h"

namespace scout::stats {
namespace {

/// The values a criterion is tested on: the present values of its column (c_…, a_…, e_mean and
/// the ground truth's means), or whether each test's value is present (e_frac).
std::vector<double> column(const Runs& runs, const std::vector<RunRow>& rows, Criterion c) {
  const std::optional<std::size_t> index = runs.column(std::string(criterion_key(c)));
  SCOUT_CHECK(index.has_value());
  std::vector<double> out;
  for (const RunRow& r : rows) {
    const std::optional<double>& v = r.values.at(*index);
    if (c == Criterion::e_frac) {
      out.push_back(v ? 1.0 : 0.0);
    } else if (v) {
      out.push_back(*v);
    }
  }
  return out;
}

/// Whether every value of `v` is the same.
bool constant(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [&](double x) { return x == v.front(); });
}

/// |x − median(x)| for each value.
std::vector<double> deviations(std::vector<double> v) {
  std::vector<double> s = v;
  std::sort(s.begin(), s.end());
  const std::size_t n = s.size();
  const double m = n % 2 == 1 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
  for (double& x : v) x = std::fabs(x - m);
  return v;
}

/// Whether the Brown–Forsythe test's within-group spread is non-zero: not every sample's
/// deviations from its median constant.
bool deviations_spread(const std::vector<double>& x, const std::vector<double>& y) {
  return !constant(deviations(x)) || !constant(deviations(y));
}

}  // namespace

std::vector<Lead> leads(const std::vector<PairStats>& stats, const Runs& runs) {
  std::vector<Lead> out;
  for (const Criterion c : criteria_of(stats)) {
    Lead lead;
    lead.criterion = c;
    std::vector<int> ranks(stats.size(), 1);
    for (std::size_t i = 0; i < stats.size(); ++i) {
      for (std::size_t j = 0; j < stats.size(); ++j) {
        if (ranks_better(stats[j], stats[i], c)) ++ranks[i];
      }
    }
    // Strategies in rank order, stable in listing order among equals.
    std::vector<std::size_t> order(stats.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return ranks[a] < ranks[b]; });
    if (order.empty()) {
      out.push_back(lead);
      continue;
    }
    const PairStats& best = stats[order[0]];
    lead.best = best.strategy;
    if (order.size() < 2) {
      out.push_back(lead);
      continue;
    }
    const PairStats& second = stats[order[1]];
    lead.second = second.strategy;
    lead.tied = ranks[order[0]] == ranks[order[1]];
    if (lead.tied) {
      out.push_back(lead);
      continue;
    }
    const std::vector<RunRow> rb = rows_of(runs.rows, best);
    const std::vector<RunRow> rs = rows_of(runs.rows, second);
    SCOUT_CHECK(static_cast<int>(rb.size()) == best.n && static_cast<int>(rs.size()) == second.n);
    std::optional<TestResult> result;
    if (c == Criterion::t90) {
      lead.test = "log-rank";
      const std::size_t index = runs.column(std::string(criterion_key(c))).value();
      const std::vector<SurvivalTime> tb = survival_times(runs, index, rb);
      const std::vector<SurvivalTime> ts = survival_times(runs, index, rs);
      if (tb.empty() || ts.empty()) {
        lead.untestable = "no times in a sample";
      } else {
        lead.p = log_rank(tb, ts).p_value;
        lead.significant = *lead.p < kAlpha;
      }
      out.push_back(lead);
      continue;
    }
    const std::vector<double> xb = column(runs, rb, c);
    const std::vector<double> xs = column(runs, rs, c);
    switch (c) {
      case Criterion::c_mean:
      case Criterion::a_mean:
      case Criterion::e_mean:
      case Criterion::coverage:
      case Criterion::ate:
      case Criterion::map_f1:
        lead.test = "Welch t";
        if (xb.size() < 2 || xs.size() < 2) {
          lead.untestable = "fewer than 2 values in a sample";
        } else if (constant(xb) && constant(xs)) {
          lead.untestable = "both samples constant";
        } else {
          result = welch_t_test(xb, xs);
          lead.p_mann_whitney = mann_whitney_test(xb, xs).p;
        }
        break;
      case Criterion::c_var:
      case Criterion::a_var:
        lead.test = "Brown–Forsythe";
        if (xb.size() < 3 || xs.size() < 3) {
          lead.untestable = "fewer than 3 values in a sample";
        } else if (!deviations_spread(xb, xs)) {
          lead.untestable = "no spread in the deviations from the median";
        } else {
          result = brown_forsythe_test(xb, xs);
        }
        break;
      case Criterion::e_frac:
        lead.test = "Fisher exact";
        result = fisher_exact_test(best.early_exits, best.n, second.early_exits, second.n);
        break;
      case Criterion::t90:
        break;
    }
    if (result) {
      lead.p = result->p;
      lead.significant = result->p < kAlpha;
    }
    out.push_back(lead);
  }
  return out;
}

std::vector<SurvivalComparison> survival_comparisons(const std::vector<PairStats>& stats,
                                                     const Runs& runs, const std::string& key) {
  const std::optional<std::size_t> index = runs.column(key);
  if (stats.size() < 2 || !index) return {};
  // The t90 criterion's order on the column's estimates.
  const auto better = [&key](const PairStats& a, const PairStats& b) {
    const FieldStats* fa = a.field(key);
    const FieldStats* fb = b.field(key);
    if (fa == nullptr || fb == nullptr) return false;
    if (fa->median && fb->median) return *fa->median < *fb->median;
    if (fa->median || fb->median) return fa->median.has_value();
    return fa->frac > fb->frac;
  };
  std::size_t best = 0;
  for (std::size_t i = 1; i < stats.size(); ++i) {
    if (better(stats[i], stats[best])) best = i;
  }
  const std::vector<SurvivalTime> tb =
      survival_times(runs, *index, rows_of(runs.rows, stats[best]));
  std::vector<SurvivalComparison> out;
  for (std::size_t i = 0; i < stats.size(); ++i) {
    if (i == best) continue;
    const std::vector<SurvivalTime> to = survival_times(runs, *index, rows_of(runs.rows, stats[i]));
    if (tb.empty() || to.empty()) continue;
    out.push_back({stats[best].strategy, stats[i].strategy, log_rank(tb, to)});
  }
  return out;
}

}  // namespace scout::stats
