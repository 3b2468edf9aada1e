#include "report/reference.h"

#include <algorithm>
#include <charconv>
#include <limits>

#include "report/stats_csv.h"
#include "stats/kendall.h"
#include "stats/ranking.h"

namespace scout::report {
namespace {

/// A criterion's value as a score, higher better; no early exit scores best on e_mean.
double score(const stats::PairStats& s, stats::Criterion c) {
  const std::optional<double> v = stats::criterion_value(s, c);
  if (!v) return std::numeric_limits<double>::infinity();
  return stats::higher_is_better(c) ? *v : -*v;
}

const stats::PairStats* find(const std::vector<stats::PairStats>& rows, const std::string& env,
                             const std::string& strategy) {
  for (const stats::PairStats& s : rows) {
    if (s.environment == env && s.strategy == strategy) return &s;
  }
  return nullptr;
}

/// The rows of one environment of both tables, over the strategies both have.
void compare_environment(const std::vector<stats::PairStats>& reference,
                         const std::vector<stats::PairStats>& ours, const std::string& env,
                         const std::string& variant, std::vector<ReferenceRow>& out) {
  std::vector<std::string> names;
  std::vector<const stats::PairStats*> ref_rows;
  std::vector<const stats::PairStats*> our_rows;
  for (const stats::PairStats& s : ours) {
    if (s.environment != env) continue;
    const stats::PairStats* r = find(reference, env, s.strategy);
    if (r == nullptr) continue;
    names.push_back(s.strategy);
    ref_rows.push_back(r);
    our_rows.push_back(&s);
  }
  if (names.empty()) return;
  // The thesis's six criteria: a reference table in the thesis's format has no others.
  for (int k = 0; k < stats::kThesisCriterionCount; ++k) {
    const stats::Criterion c = stats::kCriteria[k];
    std::vector<double> ref_scores;
    std::vector<double> our_scores;
    for (std::size_t i = 0; i < names.size(); ++i) {
      ref_scores.push_back(score(*ref_rows[i], c));
      our_scores.push_back(score(*our_rows[i], c));
    }
    out.push_back({variant, env, std::string(stats::criterion_name(c)),
                   stats::ordering(names, ref_scores), stats::ordering(names, our_scores),
                   stats::kendall_tau_b(ref_scores, our_scores),
                   stats::best_of(names, ref_scores) == stats::best_of(names, our_scores)});
  }
}

}  // namespace

std::string matching_environment(const std::vector<std::string>& reference_names,
                                 const std::string& ours) {
  if (std::find(reference_names.begin(), reference_names.end(), ours) != reference_names.end()) {
    return ours;
  }
  std::string found;
  for (const std::string& r : reference_names) {
    const std::string suffix = "-" + r;
    if (ours.size() > suffix.size() &&
        ours.compare(ours.size() - suffix.size(), suffix.size(), suffix) == 0) {
      if (!found.empty()) return "";  // ambiguous
      found = r;
    }
  }
  return found;
}

std::vector<stats::PairStats> pool_environments(
    const std::vector<stats::PairStats>& per_environment) {
  std::vector<stats::PairStats> out;
  std::vector<std::string> strategies;
  for (const stats::PairStats& s : per_environment) {
    if (std::find(strategies.begin(), strategies.end(), s.strategy) == strategies.end()) {
      strategies.push_back(s.strategy);
    }
  }
  for (const std::string& st : strategies) {
    stats::PairStats p;
    p.environment = stats::kCombined;
    p.strategy = st;
    p.pooled = true;
    double n = 0, c_sum = 0, a_sum = 0, exits = 0, e_sum = 0;
    for (const stats::PairStats& s : per_environment) {
      if (s.strategy != st) continue;
      p.variant = s.variant;
      n += s.n;
      c_sum += s.n * s.c_mean;
      a_sum += s.n * s.a_mean;
      const double k = s.e_frac * s.n;
      exits += k;
      if (s.e_mean) e_sum += k * *s.e_mean;
    }
    p.n = static_cast<int>(n);
    p.c_mean = c_sum / n;
    p.a_mean = a_sum / n;
    // Total sum of squares = within (Σ (nₑ − 1) vₑ) + between (Σ nₑ (mₑ − m)²).
    double c_ss = 0, a_ss = 0;
    for (const stats::PairStats& s : per_environment) {
      if (s.strategy != st) continue;
      c_ss += (s.n - 1) * s.c_var + s.n * (s.c_mean - p.c_mean) * (s.c_mean - p.c_mean);
      a_ss += (s.n - 1) * s.a_var + s.n * (s.a_mean - p.a_mean) * (s.a_mean - p.a_mean);
    }
    p.c_var = n > 1 ? c_ss / (n - 1) : 0.0;
    p.a_var = n > 1 ? a_ss / (n - 1) : 0.0;
    p.e_frac = exits / n;
    if (exits > 0) p.e_mean = e_sum / exits;
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<ReferenceRow> compare_with_reference(const std::vector<stats::PairStats>& reference,
                                                 const std::vector<stats::PairStats>& ours,
                                                 const std::string& variant) {
  std::vector<ReferenceRow> out;
  std::vector<std::string> environments;
  for (const stats::PairStats& s : ours) {
    if (std::find(environments.begin(), environments.end(), s.environment) == environments.end()) {
      environments.push_back(s.environment);
    }
  }
  std::vector<std::string> reference_names;
  for (const stats::PairStats& r : reference) {
    if (std::find(reference_names.begin(), reference_names.end(), r.environment) ==
        reference_names.end()) {
      reference_names.push_back(r.environment);
    }
  }
  // Combined: both tables pooled over the environments both have, so that they pool alike.
  std::vector<stats::PairStats> ref_shared;
  std::vector<stats::PairStats> our_shared;
  for (const std::string& e : environments) {
    const std::string match = matching_environment(reference_names, e);
    if (match.empty()) continue;
    std::vector<stats::PairStats> ref_env;  // under our name
    for (stats::PairStats r : reference) {
      if (r.environment != match) continue;
      r.environment = e;
      ref_env.push_back(r);
    }
    ref_shared.insert(ref_shared.end(), ref_env.begin(), ref_env.end());
    for (const stats::PairStats& s : ours) {
      if (s.environment == e) our_shared.push_back(s);
    }
    compare_environment(ref_env, ours, e, variant, out);
  }
  compare_environment(pool_environments(ref_shared), pool_environments(our_shared),
                      stats::kCombined, variant, out);
  return out;
}

std::string format_reference_csv(const std::vector<ReferenceRow>& rows) {
  std::string out =
      "variant,environment,criterion,reference_order,our_order,kendall_tau,same_best\n";
  for (const ReferenceRow& r : rows) {
    std::string tau;
    if (r.kendall_tau) {
      char buf[64];
      const auto end = std::to_chars(buf, buf + sizeof buf, *r.kendall_tau).ptr;
      tau.assign(buf, end);
    }
    out += csv_field(r.variant) + "," + csv_field(r.environment) + "," + r.criterion + "," +
           csv_field(r.reference_order) + "," + csv_field(r.our_order) + "," + tau + "," +
           (r.same_best ? "1" : "0") + "\n";
  }
  return out;
}

}  // namespace scout::report
