#include "core/random/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace scout {
namespace {

// The first outputs of pcg32 seeded with (42, 54), as printed by the reference pcg32-demo of the
// PCG paper's C implementation: an independent check of the generator and its seeding.
TEST(Rng, Pcg32MatchesReferenceSequence) {
  Rng rng(42, static_cast<Stream>(54));
  const std::uint32_t expected[] = {0xa15c02b7, 0x7b47f409, 0xba1d3330,
                                    0x83d2f293, 0xbfa4784b, 0xcbed606e};
  for (std::uint32_t e : expected) EXPECT_EQ(rng.next_u32(), e);
}

TEST(Rng, UniformIsInHalfOpenUnitIntervalFrom53Bits) {
  Rng a(7, Stream::motion), raw(7, Stream::motion);
  for (int i = 0; i < 1000; ++i) {
    const double u = a.uniform();
    const std::uint64_t hi = raw.next_u32(), lo = raw.next_u32();
    const std::uint64_t k = ((hi << 32) | lo) >> 11;
    EXPECT_EQ(u, std::ldexp(static_cast<double>(k) + 1.0, -53));
    EXPECT_GT(u, 0.0);
    EXPECT_LE(u, 1.0);
  }
}

// Box–Muller recomputed from the raw uniforms in long double: the pair comes out in order
// (cos branch, then sin branch) and matches to rounding.
TEST(Rng, GaussianIsBoxMullerOfTwoUniforms) {
  Rng g(99, Stream::sensor), u(99, Stream::sensor);
  for (int i = 0; i < 500; ++i) {
    const long double u1 = u.uniform(), u2 = u.uniform();
    const long double r = std::sqrt(-2.0L * std::log(u1));
    const long double a = 2.0L * 3.141592653589793238462643383279L * u2;
    const double z0 = g.gaussian(), z1 = g.gaussian();
    EXPECT_NEAR(z0, static_cast<double>(r * std::cos(a)), 1e-12);
    EXPECT_NEAR(z1, static_cast<double>(r * std::sin(a)), 1e-12);
  }
}

// Moments of 200k normals: with n = 200000 the sample mean has sd 1/√n ≈ 0.0022 and the sample
// variance sd √(2/n) ≈ 0.0032; bounds of 5 sd fail by chance with probability < 1e-6.
TEST(Rng, GaussianHasStandardMoments) {
  Rng g(2024, Stream::motion);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = g.gaussian();
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 5 * 0.0023);
  EXPECT_NEAR(var, 1.0, 5 * 0.0032);
  EXPECT_NEAR(sum4 / n, 3.0, 0.1);  // kurtosis of a normal; sd of the estimate ≈ 0.022
}

TEST(Rng, StreamsAreIndependentSequences) {
  Rng a(5, Stream::motion), b(5, Stream::strategy), c(5, Stream::motion);
  int equal = 0;
  for (int i = 0; i < 100; ++i) {
    const std::uint32_t x = a.next_u32();
    equal += x == b.next_u32();
    EXPECT_EQ(x, c.next_u32());
  }
  EXPECT_LT(equal, 3);
}

// FNV-1a 64 test vectors from the algorithm's published reference ("" and "a", "foobar").
TEST(Seeds, Fnv1aMatchesPublishedVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

// SplitMix64 with state 0: the first output of the reference generator (state += golden gamma,
// then the finaliser) is 0xe220a8397b1dcdaf.
TEST(Seeds, SplitMixMatchesReference) {
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
}

TEST(Seeds, TestSeedIsTheDocumentedHash) {
  // Recompute the documented byte string by hand.
  std::string bytes;
  auto le = [&](std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  le(1);
  bytes += "one";
  bytes.push_back('\0');
  bytes += "random-walk";
  bytes.push_back('\0');
  le(3);
  EXPECT_EQ(test_seed(1, "one", "random-walk", 3), splitmix64(fnv1a64(bytes)));
  // Every input matters, and the separators keep "ab"+"c" apart from "a"+"bc".
  EXPECT_NE(test_seed(1, "ab", "c", 0), test_seed(1, "a", "bc", 0));
  EXPECT_NE(test_seed(1, "one", "random-walk", 3), test_seed(2, "one", "random-walk", 3));
  EXPECT_NE(test_seed(1, "one", "random-walk", 3), test_seed(1, "one", "random-walk", 4));
}

}  // namespace
}  // namespace scout
