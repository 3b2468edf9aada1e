#pragma once

namespace scout {

inline constexpr int kHalfErfcIntervals = 26;
extern const double kHalfErfcTable[kHalfErfcIntervals][12];

/// ½·erfc(x) = P(Z > x·√2) for a standard normal Z, within 2.5e-16 absolute of the exact value
/// for every x, and decided by these few lines alone: the same bits on every platform, build type
/// and C library (no libm call). On [0, 6.5) a table of degree-11 polynomials over intervals of
/// 1/4 (see half_erfc.cpp); beyond 6.5 it returns 0 (the exact value is below 2e-20); for x < 0,
/// 1 − ½·erfc(−x). About a quarter cheaper than std::erfc, whose exp calls dominate beyond 1.25.
inline double half_erfc(double x) {
  const double a = x < 0.0 ? -x : x;
  double r = 0.0;
  if (a < 6.5) {
    const int k = static_cast<int>(a * 4.0);
    const double u = a * 8.0 - static_cast<double>(2 * k + 1);  // exact
    const double* c = kHalfErfcTable[k];
    // Estrin's scheme: the products of Horner's rule in a dependency chain of depth 4, not 11.
    const double u2 = u * u, u4 = u2 * u2, u8 = u4 * u4;
    const double p01 = c[0] + c[1] * u, p23 = c[2] + c[3] * u, p45 = c[4] + c[5] * u;
    const double p67 = c[6] + c[7] * u, p89 = c[8] + c[9] * u, pab = c[10] + c[11] * u;
    r = ((p01 + p23 * u2) + (p45 + p67 * u2) * u4) + (p89 + pab * u2) * u8;
  }
  return x < 0.0 ? 1.0 - r : r;
}

}  // namespace scout
