#pragma once

#include <cmath>

#include "core/geometry/vec2.h"

namespace scout {

/// The exact sign of orient(a, b, c) = (a − c) × (b − c) for finite doubles: +1 when c lies to
/// the left of the directed line a → b, −1 to its right, 0 on it. Computed without rounding as
/// an expansion of the six exact products (fma two-product, Knuth two-sum); exact as long as no
/// product overflows or underflows.
int orientation_sign_exact(Vec2 a, Vec2 b, Vec2 c);

/// The exact sign of orient(a, b, c), as orientation_sign_exact, but decided by the rounded
/// determinant whenever its error bound allows (Shewchuk's first filter), which is almost always.
inline int orientation_sign(Vec2 a, Vec2 b, Vec2 c) {
  const double left = (a.x - c.x) * (b.y - c.y);
  const double right = (a.y - c.y) * (b.x - c.x);
  const double det = left - right;
  // (3 + 16ε)ε with ε = 2⁻⁵³ bounds the rounding error of det relative to |left| + |right|.
  const double bound = 3.3306690738754716e-16 * (std::abs(left) + std::abs(right));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return orientation_sign_exact(a, b, c);
}

}  // namespace scout
