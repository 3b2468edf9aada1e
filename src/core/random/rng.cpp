#include "core/random/rng.h"

#include <cmath>

#include "core/geometry/vec2.h"

namespace scout {

double Rng::gaussian() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = uniform();
  const double u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * kPi * u2;
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

namespace {
std::uint64_t fnv1a64_u64(std::uint64_t value, std::uint64_t hash) {
  char bytes[8];
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>((value >> (8 * i)) & 0xff);
  return fnv1a64(std::string_view(bytes, 8), hash);
}
}  // namespace

std::uint64_t test_seed(std::uint64_t base_seed, std::string_view environment,
                        std::string_view strategy, std::uint64_t test_index) {
  std::uint64_t h = fnv1a64_u64(base_seed, 0xcbf29ce484222325ULL);
  h = fnv1a64(environment, h);
  h = fnv1a64(std::string_view("\0", 1), h);
  h = fnv1a64(strategy, h);
  h = fnv1a64(std::string_view("\0", 1), h);
  h = fnv1a64_u64(test_index, h);
  return splitmix64(h);
}

}  // namespace scout
