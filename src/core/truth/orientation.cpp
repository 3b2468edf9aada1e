#include "core/truth/orientation.h"

#include <array>
#include <cstddef>

namespace scout {
namespace {

/// s + e = a + b exactly, |e| ≤ ulp(s)/2 (Knuth's two-sum, no ordering required).
void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}

}  // namespace

int orientation_sign_exact(Vec2 a, Vec2 b, Vec2 c) {
  // (a − c) × (b − c) = ax·by − ay·bx + bx·cy − by·cx + cx·ay − cy·ax: six products, each split
  // exactly into a rounded product and its error by fma.
  const std::array<std::array<double, 3>, 6> products{{{a.x, b.y, 1.0},
                                                       {a.y, b.x, -1.0},
                                                       {b.x, c.y, 1.0},
                                                       {b.y, c.x, -1.0},
                                                       {c.x, a.y, 1.0},
                                                       {c.y, a.x, -1.0}}};
  std::array<double, 12> terms{};
  std::size_t n = 0;
  for (const auto& [u, v, sign] : products) {
    const double p = u * v;
    terms[n++] = sign * p;
    terms[n++] = sign * std::fma(u, v, -p);
  }
  // Grow a nonoverlapping expansion (components in increasing magnitude) one term at a time;
  // its sign is the sign of its largest non-zero component, the last one.
  std::array<double, 12> expansion{};
  std::size_t size = 0;
  for (double t : terms) {
    double q = t;
    for (std::size_t k = 0; k < size; ++k) {
      double s = 0.0, e = 0.0;
      two_sum(q, expansion[k], s, e);
      expansion[k] = e;
      q = s;
    }
    expansion[size++] = q;
  }
  for (std::size_t k = size; k-- > 0;) {
    if (expansion[k] > 0.0) return 1;
    if (expansion[k] < 0.0) return -1;
  }
  return 0;
}

}  // namespace scout
