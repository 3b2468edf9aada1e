#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stats/summary.h"

namespace scout::stats {

/// The ranking criteria: the thesis's six (Tables 5.1–5.5), in docs/formats.md#rank-json order,
/// then the ground truth's four (docs/truth.md): coverage_mean, the Kaplan–Meier median of t90,
/// ate_mean and f1_mean.
enum class Criterion { c_mean, c_var, a_mean, a_var, e_mean, e_frac, coverage, t90, ate, map_f1 };
inline constexpr int kCriterionCount = 10;
inline constexpr std::array<Criterion, kCriterionCount> kCriteria = {
    Criterion::c_mean, Criterion::c_var,    Criterion::a_mean, Criterion::a_var, Criterion::e_mean,
    Criterion::e_frac, Criterion::coverage, Criterion::t90,    Criterion::ate,   Criterion::map_f1};
/// The thesis's criteria: the first six of kCriteria.
inline constexpr int kThesisCriterionCount = 6;

/// "c_mean", "c_var", …, "coverage", "t90", "ate", "map_f1": the JSON key and weight name.
std::string_view criterion_name(Criterion c);
/// The key of the statistics column a criterion summarises: "c", "a", "e", "coverage", "t90",
/// "ate", "f1".
std::string_view criterion_key(Criterion c);
/// The criterion called `name`, if any.
std::optional<Criterion> find_criterion(std::string_view name);
/// Whether a higher value is better (c_mean, a_mean, e_mean, coverage, map_f1) or a lower one
/// (the variances, e_frac, t90, ate).
bool higher_is_better(Criterion c);
/// The value a pair scores on a criterion; none for e_mean with no early exit, for t90 when its
/// median is not reached, and for a ground-truth criterion the pair has no statistics of.
std::optional<double> criterion_value(const PairStats& s, Criterion c);
/// Whether `a` ranks strictly better than `b` on `c`: by criterion_value, a missing e_mean
/// ranking best; on t90 a missing median ranks worst, and between two missing ones the higher
/// fraction reached is better.
bool ranks_better(const PairStats& a, const PairStats& b, Criterion c);
/// The criteria `stats` can be ranked on: the thesis's six, and the ground truth's four when
/// every pair has their statistics (a statistics table of version 2 or later).
std::vector<Criterion> criteria_of(const std::vector<PairStats>& stats);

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
  std::vector<Criterion> criteria;        ///< criteria_of the table, in kCriteria order
  /// ranks[e][s][c]: rank of strategy s in environment e on criteria[c].
  std::vector<std::vector<std::vector<int>>> ranks;
  /// sums[s][c]: Σ_e ranks[e][s][c].
  std::vector<std::vector<int>> sums;
};

/// Ranks a complete table: every environment must have exactly one row per strategy (checked).
RankTable rank(const std::vector<PairStats>& stats);

/// Criterion weights in kCriteria order (an application of the thesis weights only the first six).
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

/// score_s = Σ_c sums[s][c] · w_c over the table's criteria (eq. 5.2); lower is better. Rounded to
/// 1e-9 so that decimal weights give the decimal scores they should (0.3·9 + 0.3·8 + 0.4·8 = 8.3,
/// not 8.299…). A criterion the table lacks must have weight 0 (checked; see unranked()).
std::vector<double> scores(const RankTable& table, const Weights& weights);

/// The first criterion with a non-zero weight that `table` does not rank, if any.
std::optional<Criterion> unranked(const RankTable& table, const Weights& weights);

}  // namespace scout::stats
