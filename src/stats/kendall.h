#pragma once

#include <optional>
#include <string>
#include <vector>

// Agreement between two orderings of the same strategies (docs/statistics.md, "Comparing with a
// reference").

namespace scout::stats {

/// Kendall's τ-b between two scorings of the same items (a[i] and b[i] score item i, higher is
/// better in both): (concordant − discordant) / √((n₀ − t_a)(n₀ − t_b)) over the n₀ = n(n − 1)/2
/// pairs, t_a and t_b the pairs tied in a and in b. Nullopt when the sizes differ, or when either
/// scoring ties every pair (the coefficient is undefined).
std::optional<double> kendall_tau_b(const std::vector<double>& a, const std::vector<double>& b);

/// The items ordered by score, highest first, joined by '>' and equal scores by '='
/// ("b>a=c"); equal scores keep their order in `names`.
std::string ordering(const std::vector<std::string>& names, const std::vector<double>& scores);

/// The names sharing the highest score, in their order in `names`.
std::vector<std::string> best_of(const std::vector<std::string>& names,
                                 const std::vector<double>& scores);

}  // namespace scout::stats
