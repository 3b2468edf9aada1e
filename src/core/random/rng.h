#pragma once

#include <cstdint>
#include <string_view>

#include <pcg_random.hpp>

namespace scout {

/// The independent random streams of one run (docs/overview.md#robot-and-noise): motion noise,
/// strategy decisions and sensor noise never share a generator, so a change in one leaves the
/// others' draws unchanged.
enum class Stream : std::uint64_t { motion = 1, strategy = 2, sensor = 3 };

/// A seeded PCG32 generator with portable conversions: uniform doubles and Box–Muller normals
/// computed here, not by <random> distributions, so every standard library gives the same bits.
class Rng {
 public:
  Rng(std::uint64_t seed, Stream stream) : engine_(seed, static_cast<std::uint64_t>(stream)) {}

  /// The next raw 32-bit output of PCG32.
  std::uint32_t next_u32() { return engine_(); }

  /// Uniform on (0, 1] with 53 random bits: (k + 1) / 2^53 for k from two 32-bit draws.
  double uniform() {
    const std::uint64_t hi = next_u32();
    const std::uint64_t lo = next_u32();
    const std::uint64_t k = ((hi << 32) | lo) >> 11;
    return static_cast<double>(k + 1) * 0x1.0p-53;
  }

  /// Uniform on (lo, hi].
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// A standard normal sample by the Box–Muller transform (thesis 2.2). Each pair of uniforms
  /// (u1, u2) yields √(−2 ln u1)·cos(2πu2), returned now, and √(−2 ln u1)·sin(2πu2), returned
  /// by the next call.
  double gaussian();

 private:
  pcg32 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

/// 64-bit FNV-1a over bytes, continuing from `hash`.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = 0xcbf29ce484222325ULL);

/// The SplitMix64 finaliser: a bijective 64-bit mix.
std::uint64_t splitmix64(std::uint64_t x);

/// The seed of one test (docs/overview.md#seeds-and-determinism): SplitMix64 of FNV-1a over the
/// base seed (8 bytes, little endian), the environment name, a NUL, the strategy name, a NUL, and
/// the test index (8 bytes, little endian).
std::uint64_t test_seed(std::uint64_t base_seed, std::string_view environment,
                        std::string_view strategy, std::uint64_t test_index);

}  // namespace scout
