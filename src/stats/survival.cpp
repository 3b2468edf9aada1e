#include "stats/survival.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"
#include "stats/distributions.h"

namespace scout::stats {
namespace {

/// The standard normal quantile for 0 < p < 1, by bisection on normal_cdf to full precision.
double normal_quantile(double p) {
  double lo = -40.0, hi = 40.0;
  for (int k = 0; k < 200 && lo < hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (normal_cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void check_times(std::span<const SurvivalTime> times) {
  SCOUT_CHECK(!times.empty());
  for (const SurvivalTime& t : times) SCOUT_CHECK(std::isfinite(t.time) && t.time >= 0.0);
}

std::vector<SurvivalTime> sorted(std::span<const SurvivalTime> times) {
  std::vector<SurvivalTime> s(times.begin(), times.end());
  std::sort(s.begin(), s.end(),
            [](const SurvivalTime& a, const SurvivalTime& b) { return a.time < b.time; });
  return s;
}

}  // namespace

KaplanMeier kaplan_meier(std::span<const SurvivalTime> times, double confidence,
                         SurvivalBand band) {
  check_times(times);
  SCOUT_CHECK(confidence > 0.0 && confidence < 1.0);
  const double z = normal_quantile(0.5 + 0.5 * confidence);
  const std::vector<SurvivalTime> s = sorted(times);
  KaplanMeier km;
  km.runs = s.size();
  km.last_time = s.back().time;
  double survival = 1.0;
  double greenwood = 0.0;  // Σ d / (n (n − d)) over the event times so far
  for (std::size_t k = 0; k < s.size();) {
    // The runs tied at this time: its events, and the runs still at risk (those from k on).
    std::size_t end = k, events = 0;
    while (end < s.size() && s[end].time == s[k].time) events += s[end++].reached;
    const std::size_t at_risk = s.size() - k;
    if (events > 0) {
      const auto n = static_cast<double>(at_risk);
      const auto d = static_cast<double>(events);
      survival *= 1.0 - d / n;
      greenwood = events == at_risk ? std::numeric_limits<double>::infinity()
                                    : greenwood + d / (n * (n - d));
      SurvivalStep step{s[k].time, at_risk, events, survival, 0.0, survival, survival};
      if (survival > 0.0) {
        step.std_error = survival * std::sqrt(greenwood);
        if (band == SurvivalBand::log) {
          step.lower = survival * std::exp(-z * std::sqrt(greenwood));
          step.upper = std::min(1.0, survival * std::exp(z * std::sqrt(greenwood)));
        } else if (survival < 1.0) {
          // θ = log(−log S) has se √G / |log S|; back-transformed, S^exp(±z·se).
          const double se = std::sqrt(greenwood) / std::abs(std::log(survival));
          step.lower = std::pow(survival, std::exp(z * se));
          step.upper = std::pow(survival, std::exp(-z * se));
        }
      }
      km.events += events;
      km.steps.push_back(step);
      if (!km.median && step.survival <= 0.5) km.median = step.time;
      if (!km.median_lower && step.lower <= 0.5) km.median_lower = step.time;
      if (!km.median_upper && step.upper <= 0.5) km.median_upper = step.time;
    }
    k = end;
  }
  km.fraction_reached = 1.0 - survival;
  return km;
}

LogRank log_rank(std::span<const SurvivalTime> a, std::span<const SurvivalTime> b) {
  check_times(a);
  check_times(b);
  const std::vector<SurvivalTime> sa = sorted(a), sb = sorted(b);
  LogRank r;
  std::size_t ka = 0, kb = 0;  // the first runs of each group not yet past the current time
  while (ka < sa.size() || kb < sb.size()) {
    const double t =
        std::min(ka < sa.size() ? sa[ka].time : std::numeric_limits<double>::infinity(),
                 kb < sb.size() ? sb[kb].time : std::numeric_limits<double>::infinity());
    const double na = static_cast<double>(sa.size() - ka);
    const double nb = static_cast<double>(sb.size() - kb);
    double da = 0.0, db = 0.0;
    while (ka < sa.size() && sa[ka].time == t) da += sa[ka++].reached;
    while (kb < sb.size() && sb[kb].time == t) db += sb[kb++].reached;
    const double d = da + db;
    if (d == 0.0) continue;
    const double n = na + nb;
    r.observed_a += da;
    r.observed_b += db;
    r.expected_a += d * na / n;
    r.expected_b += d * nb / n;
    if (n > 1.0) r.variance += na * nb * d * (n - d) / (n * n * (n - 1.0));
  }
  if (r.variance > 0.0) {
    const double diff = r.observed_a - r.expected_a;
    r.chi_square = diff * diff / r.variance;
    r.p_value = std::erfc(std::sqrt(0.5 * r.chi_square));
  }
  return r;
}

}  // namespace scout::stats
