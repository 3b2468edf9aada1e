#pragma once

#include <optional>
#include <string>
#include <vector>

#include "stats/summary.h"

// `scout report --reference CSV` (docs/statistics.md, "Comparing with a reference"): how the
// strategies' orderings agree with those of a reference statistics table.

namespace scout::report {

/// One (variant, environment, criterion) comparison: a line of reference.csv.
struct ReferenceRow {
  std::string variant;
  std::string environment;  ///< Or stats::kCombined.
  std::string criterion;    ///< c_mean, …, e_frac.
  std::string reference_order;
  std::string our_order;
  std::optional<double> kendall_tau;  ///< None when either ordering ties every strategy.
  bool same_best = false;             ///< The same strategies share first place.
};

/// The reference's environment that `ours` is compared with: the one of the same name, else the
/// one whose name is the last part of ours after a '-' ("one" for "seed-one") when exactly one
/// is; "" when none is.
std::string matching_environment(const std::vector<std::string>& reference_names,
                                 const std::string& ours);

/// Statistics per strategy with every environment of `per_environment` pooled, as a pooled
/// table of the tests would give them: n summed, means weighted by n (e_mean by the early
/// exits), variances from the within- and between-environment sums of squares.
std::vector<stats::PairStats> pool_environments(
    const std::vector<stats::PairStats>& per_environment);

/// Compares one variant's per-environment statistics with the reference's, over the
/// environments and strategies both have (in the order of `ours`): one row per environment and
/// criterion, then the combined rows, both tables pooled over those environments by
/// pool_environments.
std::vector<ReferenceRow> compare_with_reference(const std::vector<stats::PairStats>& reference,
                                                 const std::vector<stats::PairStats>& ours,
                                                 const std::string& variant);

/// reference.csv: the header variant,environment,criterion,reference_order,our_order,
/// kendall_tau,same_best, then the rows (τ empty when undefined, same_best 1 or 0).
std::string format_reference_csv(const std::vector<ReferenceRow>& rows);

}  // namespace scout::report
