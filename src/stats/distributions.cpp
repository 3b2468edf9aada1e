#include "stats/distributions.h"

#include <cmath>
#include <limits>

#include "core/check.h"

namespace scout::stats {
namespace {

/// The continued fraction of I_x(a, b) (Abramowitz & Stegun 26.5.8): with
/// d_{2m+1} = −(a+m)(a+b+m)x / ((a+2m)(a+2m+1)) and d_{2m} = m(b−m)x / ((a+2m−1)(a+2m)),
/// I_x = x^a (1−x)^b / (a B(a,b)) · 1/(1+ d_1/(1+ d_2/(1+ …))). It converges fast for
/// x < (a+1)/(a+b+2); the caller uses the symmetry otherwise.
double beta_continued_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  constexpr double eps = 1e-16;
  // Modified Lentz: f = C·D products, with C and D kept away from zero.
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double f = d;
  for (int m = 1; m <= 10000; ++m) {
    const double md = m;
    const double even = md * (b - md) * x / ((a + 2.0 * md - 1.0) * (a + 2.0 * md));
    d = 1.0 + even * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + even / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    f *= d * c;
    const double odd = -(a + md) * (a + b + md) * x / ((a + 2.0 * md) * (a + 2.0 * md + 1.0));
    d = 1.0 + odd * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + odd / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    f *= delta;
    if (std::fabs(delta - 1.0) < eps) break;
  }
  return f;
}

}  // namespace

double incomplete_beta(double a, double b, double x) {
  SCOUT_CHECK(a > 0.0 && b > 0.0 && x >= 0.0 && x <= 1.0);
  if (x == 0.0) return 0.0;
  if (x == 1.0) return 1.0;
  // x^a (1−x)^b / B(a, b), in logarithms so that large a, b do not overflow; in long double
  // because log Γ(a + b) − log Γ(b) cancels badly when b is large (a t with huge df).
  const long double la = a;
  const long double lb = b;
  const long double log_front = std::lgamma(la + lb) - std::lgamma(la) - std::lgamma(lb) +
                                la * std::log(static_cast<long double>(x)) +
                                lb * std::log1p(-static_cast<long double>(x));
  const double front = static_cast<double>(std::exp(log_front));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

namespace {

/// P(T > t) for t ≥ 0: P(|T| > t) = I_{df/(df+t²)}(df/2, 1/2), halved. For t² < df the
/// complementary form 1 − I_{t²/(df+t²)}(1/2, df/2) is the one whose argument is accurate.
double student_t_upper_tail(double t, double df) {
  if (std::isinf(t)) return 0.0;
  const double t2 = t * t;
  if (t2 < df) return 0.5 * (1.0 - incomplete_beta(0.5, 0.5 * df, t2 / (df + t2)));
  return 0.5 * incomplete_beta(0.5 * df, 0.5, df / (df + t2));
}

}  // namespace

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

double student_t_cdf(double t, double df) {
  SCOUT_CHECK(df > 0.0 && !std::isnan(t));
  const double tail = student_t_upper_tail(std::fabs(t), df);
  return t > 0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double df) {
  SCOUT_CHECK(p > 0.0 && p < 1.0 && df > 0.0);
  if (p == 0.5) return 0.0;
  // Solve P(T > t) = q for t ≥ 0 with q = min(p, 1 − p), then restore the sign. The tail is
  // decreasing in t: bracket by doubling, then bisect until the bracket is a few ulps wide.
  const double q = p < 0.5 ? p : 1.0 - p;
  double lo = 0.0;
  double hi = 1.0;
  while (student_t_upper_tail(hi, df) > q) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e300) return p < 0.5 ? -hi : hi;
  }
  for (int i = 0; i < 2000 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (student_t_upper_tail(mid, df) > q) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const double t = 0.5 * (lo + hi);
  return p < 0.5 ? -t : t;
}

double f_upper_tail(double f, double d1, double d2) {
  SCOUT_CHECK(d1 > 0.0 && d2 > 0.0 && !std::isnan(f));
  if (f <= 0.0) return 1.0;
  if (std::isinf(f)) return 0.0;
  // P(F > f) = I_{d2/(d2 + d1 f)}(d2/2, d1/2).
  return incomplete_beta(0.5 * d2, 0.5 * d1, d2 / (d2 + d1 * f));
}

}  // namespace scout::stats
