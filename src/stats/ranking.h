#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stats/summary.h"

namespace scout::stats {

/// The six ranking criteria of the thesis (Tables 5.1–5.5), in docs/formats.md#rank-json order.
enum class Criterion { c_mean, c_var, a_mean, a_var, e_mean, e_frac };
inline constexpr int kCriterionCount = 6;
inline constexpr std::array<Criterion, kCriterionCount> kCriteria = {
    Criterion::c_mean, Criterion::c_var,  Criterion::a_mean,
    Criterion::a_var,  Criterion::e_mean, Criterion::e_frac};

/// "c_mean", "c_var", …: the CSV column and JSON key.
std::string_view criterion_name(Criterion c);
/// Whether a higher value is better (c_mean, a_mean, e_mean) or a lower one (the variances and
/// e_frac).
bool higher_is_better(Criterion c);
/// The value a pair scores on a criterion; none only for e_mean with no early exit.
std::optional<double> criterion_value(const PairStats& s, Criterion c);

/// Standard competition ranks 1…k, best first
/// (docs/overview.md#evaluation-ranking-and-applications): equal values share the best rank and the
/// next rank skips (1, 1, 3, 4); a missing value ranks best (it ties with other missing ones).
std::vector<int> competition_ranks(const std::vector<std::optional<double>>& values,
                                   bool higher_better);

/// Ranks of every strategy on every criterion within each environment, and their sums over the
/// environments (Table 5.5, the matrix of eq. 5.2).
struct RankTable {
  std::vector<std::string> environments;  ///< in order of first appearance
  std::vector<std::string> strategies;    ///< in order of first appearance
  /// ranks[e][s][c]: rank of strategy s in environment e on criterion c.
  std::vector<std::vector<std::array<int, kCriterionCount>>> ranks;
  /// sums[s][c]: Σ_e ranks[e][s][c].
  std::vector<std::array<int, kCriterionCount>> sums;
};

/// Ranks a complete table: every environment must have exactly one row per strategy (checked).
RankTable rank(const std::vector<PairStats>& stats);

/// Criterion weights in kCriteria order.
using Weights = std::array<double, kCriterionCount>;

/// A named weighting of the criteria (thesis 5.5.2).
struct Application {
  std::string name;
  Weights weights;
};

/// path-finding, hazardous-materials, cleaning, safety-critical (eqs. 5.3–5.6).
const std::vector<Application>& builtin_applications();
/// The built-in application called `name`, if any.
std::optional<Application> find_application(std::string_view name);

/// score_s = Σ_c sums[s][c] · w_c (eq. 5.2); lower is better. Rounded to 1e-9 so that decimal
/// weights give the decimal scores they should (0.3·9 + 0.3·8 + 0.4·8 = 8.3, not 8.299…).
std::vector<double> scores(const RankTable& table, const Weights& weights);

}  // namespace scout::stats
