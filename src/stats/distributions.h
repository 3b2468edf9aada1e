#pragma once

namespace scout::stats {

/// Regularised incomplete beta function I_x(a, b) for a, b > 0 and 0 ≤ x ≤ 1, by its continued
/// fraction (evaluated with the modified Lentz method) and the symmetry I_x(a,b) = 1 −
/// I_{1−x}(b,a); relative error about 1e-14.
double incomplete_beta(double a, double b, double x);

/// Standard normal cumulative distribution Φ(z).
double normal_cdf(double z);

/// Student t cumulative distribution P(T ≤ t) with `df` > 0 degrees of freedom (real-valued df,
/// as Welch–Satterthwaite gives).
double student_t_cdf(double t, double df);

/// Student t quantile: the t with P(T ≤ t) = p, for 0 < p < 1 and df > 0. Found by bisection on
/// the cdf to full double precision.
double student_t_quantile(double p, double df);

/// Upper tail P(F > f) of the F distribution with (d1, d2) degrees of freedom.
double f_upper_tail(double f, double d1, double d2);

}  // namespace scout::stats
