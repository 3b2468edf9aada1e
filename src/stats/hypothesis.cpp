#include "stats/hypothesis.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/check.h"
#include "stats/distributions.h"

namespace scout::stats {
namespace {

double mean_of(std::span<const double> v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double variance_of(std::span<const double> v, double mean) {
  double sum = 0.0;
  for (const double x : v) sum += (x - mean) * (x - mean);
  return sum / static_cast<double>(v.size() - 1);
}

double median_of(std::span<const double> v) {
  std::vector<double> s(v.begin(), v.end());
  std::sort(s.begin(), s.end());
  const std::size_t n = s.size();
  return n % 2 == 1 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

/// log C(n, k).
double log_choose(int n, int k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}

}  // namespace

TestResult welch_t_test(double mean_x, double var_x, int n_x, double mean_y, double var_y,
                        int n_y) {
  SCOUT_CHECK(n_x >= 2 && n_y >= 2 && var_x >= 0.0 && var_y >= 0.0);
  const double vx = var_x / n_x;
  const double vy = var_y / n_y;
  const double se2 = vx + vy;
  if (se2 == 0.0) {
    // Both samples constant: the means either agree (no evidence) or differ with certainty.
    if (mean_x == mean_y) return {0.0, n_x + n_y - 2.0, 1.0};
    return {mean_x > mean_y ? HUGE_VAL : -HUGE_VAL, n_x + n_y - 2.0, 0.0};
  }
  const double t = (mean_x - mean_y) / std::sqrt(se2);
  const double df = se2 * se2 / (vx * vx / (n_x - 1) + vy * vy / (n_y - 1));
  const double p = 2.0 * student_t_cdf(-std::fabs(t), df);
  return {t, df, std::min(1.0, p)};
}

TestResult welch_t_test(std::span<const double> x, std::span<const double> y) {
  SCOUT_CHECK(x.size() >= 2 && y.size() >= 2);
  const double mx = mean_of(x);
  const double my = mean_of(y);
  return welch_t_test(mx, variance_of(x, mx), static_cast<int>(x.size()), my, variance_of(y, my),
                      static_cast<int>(y.size()));
}

TestResult brown_forsythe_test(std::span<const double> x, std::span<const double> y) {
  SCOUT_CHECK(x.size() >= 2 && y.size() >= 2);
  const auto deviations = [](std::span<const double> v) {
    const double m = median_of(v);
    std::vector<double> z;
    z.reserve(v.size());
    for (const double a : v) z.push_back(std::fabs(a - m));
    return z;
  };
  const std::vector<double> zx = deviations(x);
  const std::vector<double> zy = deviations(y);
  const double nx = static_cast<double>(zx.size());
  const double ny = static_cast<double>(zy.size());
  const double mx = mean_of(zx);
  const double my = mean_of(zy);
  const double grand = (nx * mx + ny * my) / (nx + ny);
  // One-way ANOVA with two groups: F = between-group mean square / within-group mean square.
  const double between = nx * (mx - grand) * (mx - grand) + ny * (my - grand) * (my - grand);
  double within = 0.0;
  for (const double z : zx) within += (z - mx) * (z - mx);
  for (const double z : zy) within += (z - my) * (z - my);
  const double d2 = nx + ny - 2.0;
  if (within == 0.0) return {between == 0.0 ? 0.0 : HUGE_VAL, d2, between == 0.0 ? 1.0 : 0.0};
  const double f = between / (within / d2);
  return {f, d2, f_upper_tail(f, 1.0, d2)};
}

TestResult fisher_exact_test(int k_x, int n_x, int k_y, int n_y) {
  SCOUT_CHECK(n_x >= 1 && n_y >= 1 && k_x >= 0 && k_x <= n_x && k_y >= 0 && k_y <= n_y);
  // With the margins fixed (n_x, n_y and K = k_x + k_y), the count in the x row is
  // hypergeometric: P(a) = C(n_x, a) C(n_y, K − a) / C(n_x + n_y, K).
  const int total = k_x + k_y;
  const auto log_p = [&](int a) {
    return log_choose(n_x, a) + log_choose(n_y, total - a) - log_choose(n_x + n_y, total);
  };
  const double observed = log_p(k_x);
  double p = 0.0;
  for (int a = std::max(0, total - n_y); a <= std::min(n_x, total); ++a) {
    const double lp = log_p(a);
    if (lp <= observed + 1e-7) p += std::exp(lp);
  }
  return {std::exp(observed), 0.0, std::min(1.0, p)};
}

TestResult mann_whitney_test(std::span<const double> x, std::span<const double> y) {
  SCOUT_CHECK(!x.empty() && !y.empty());
  struct Item {
    double value;
    bool from_x;
  };
  std::vector<Item> all;
  all.reserve(x.size() + y.size());
  for (const double v : x) all.push_back({v, true});
  for (const double v : y) all.push_back({v, false});
  std::sort(all.begin(), all.end(), [](const Item& a, const Item& b) { return a.value < b.value; });
  // Midranks for tied groups; Σ(t³ − t) over tie groups for the variance correction.
  const double n = static_cast<double>(all.size());
  double rank_sum_x = 0.0;
  double ties = 0.0;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j].value == all[i].value) ++j;
    const double midrank = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 … j
    const double t = static_cast<double>(j - i);
    ties += t * t * t - t;
    for (std::size_t k = i; k < j; ++k) {
      if (all[k].from_x) rank_sum_x += midrank;
    }
    i = j;
  }
  const double nx = static_cast<double>(x.size());
  const double ny = static_cast<double>(y.size());
  const double u = rank_sum_x - nx * (nx + 1.0) / 2.0;
  const double var = nx * ny / 12.0 * ((n + 1.0) - ties / (n * (n - 1.0)));
  if (var <= 0.0) return {u, 0.0, 1.0};
  const double z = (u - nx * ny / 2.0) / std::sqrt(var);
  return {u, 0.0, std::min(1.0, 2.0 * normal_cdf(-std::fabs(z)))};
}

}  // namespace scout::stats
