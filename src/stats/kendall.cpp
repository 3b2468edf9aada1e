#include "stats/kendall.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace scout::stats {

std::optional<double> kendall_tau_b(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return std::nullopt;
  const std::size_t n = a.size();
  double concordant = 0.0;
  double discordant = 0.0;
  double tied_a = 0.0;
  double tied_b = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const int sa = (a[i] > a[j]) - (a[i] < a[j]);
      const int sb = (b[i] > b[j]) - (b[i] < b[j]);
      if (sa == 0) tied_a += 1.0;
      if (sb == 0) tied_b += 1.0;
      if (sa * sb > 0) concordant += 1.0;
      if (sa * sb < 0) discordant += 1.0;
    }
  }
  const double pairs = static_cast<double>(n) * static_cast<double>(n - (n > 0 ? 1 : 0)) / 2.0;
  const double denominator = std::sqrt((pairs - tied_a) * (pairs - tied_b));
  if (!(denominator > 0.0)) return std::nullopt;
  return (concordant - discordant) / denominator;
}

std::string ordering(const std::vector<std::string>& names, const std::vector<double>& scores) {
  std::vector<std::size_t> order(names.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return scores[x] > scores[y]; });
  std::string out;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k > 0) out += scores[order[k]] == scores[order[k - 1]] ? '=' : '>';
    out += names[order[k]];
  }
  return out;
}

std::vector<std::string> best_of(const std::vector<std::string>& names,
                                 const std::vector<double>& scores) {
  std::vector<std::string> out;
  if (scores.empty()) return out;
  const double top = *std::max_element(scores.begin(), scores.end());
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (scores[i] == top) out.push_back(names[i]);
  }
  return out;
}

}  // namespace scout::stats
