#include "core/truth/orientation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "core/random/rng.h"

namespace scout {
namespace {

__extension__ typedef __int128 Int128;

/// The exact orientation of doubles in [1, 2) (all multiples of 2⁻⁵²) in 128-bit integers.
int integer_orientation(Vec2 a, Vec2 b, Vec2 c) {
  const auto scaled = [](double v) { return static_cast<Int128>(std::ldexp(v, 52)); };
  const Int128 ax = scaled(a.x) - scaled(c.x), ay = scaled(a.y) - scaled(c.y);
  const Int128 bx = scaled(b.x) - scaled(c.x), by = scaled(b.y) - scaled(c.y);
  const Int128 det = ax * by - ay * bx;
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

TEST(Orientation, SmallIntegerCases) {
  EXPECT_EQ(orientation_sign({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(orientation_sign({0, 0}, {1, 0}, {0, -1}), -1);
  EXPECT_EQ(orientation_sign({0, 0}, {2, 2}, {1, 1}), 0);
  EXPECT_EQ(orientation_sign_exact({0, 0}, {2, 2}, {5, 5}), 0);
  EXPECT_EQ(orientation_sign_exact({3, 1}, {-1, 7}, {1, 4}), 0);
  // (b − a) × (c − a) = (−4)(3.5) − (6)(−2) = −2: to the right.
  EXPECT_EQ(orientation_sign_exact({3, 1}, {-1, 7}, {1, 4.5}), -1);
}

TEST(Orientation, NearCollinearDoublesMatchIntegerArithmetic) {
  // c is the rounded midpoint of a and b moved by a few ulps: the rounded determinant is
  // unreliable there, the filtered and the exact predicate must both agree with the integers.
  Rng rng(11, Stream::motion);
  int disagreements = 0, zeros = 0, checked = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2 a{rng.uniform(1, 2), rng.uniform(1, 2)};
    const Vec2 b{rng.uniform(1, 2), rng.uniform(1, 2)};
    Vec2 c = 0.5 * (a + b);
    const int steps = static_cast<int>(rng.next_u32() % 7) - 3;
    for (int s = 0; s < std::abs(steps); ++s) c.y = std::nextafter(c.y, steps > 0 ? 3.0 : 0.0);
    const int expected = integer_orientation(a, b, c);
    zeros += expected == 0;
    ++checked;
    disagreements += orientation_sign(a, b, c) != expected;
    disagreements += orientation_sign_exact(a, b, c) != expected;
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(zeros, 100);  // the family includes exactly collinear triples
  EXPECT_EQ(checked, 20000);
}

}  // namespace
}  // namespace scout
