#include "core/truth/ate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/check.h"

namespace scout {
namespace {

TEST(Ate, HandComputed) {
  // Errors of lengths 3 (3-4-5 less 4), 5 and 0: RMS = √((9 + 25 + 0) / 3) = √(34/3).
  AteAccumulator ate;
  EXPECT_EQ(ate.rms(), 0.0);
  ate.add({4, 1}, {1, 1});
  ate.add({3, 4}, {0, 0});
  ate.add({-2, 7}, {-2, 7});
  EXPECT_EQ(ate.steps(), 3u);
  EXPECT_DOUBLE_EQ(ate.rms(), std::sqrt(34.0 / 3.0));
}

TEST(Ate, SmoothedFromArrays) {
  const std::vector<Vec2> beliefs{{1, 1}, {2, 2}, {0, 0}, {6, 8}};
  const std::vector<Vec2> truths{{1, 2}, {2, 2}, {0, 2}, {0, 0}};
  // Distances 1, 0, 2, 10: RMS = √(105 / 4).
  EXPECT_DOUBLE_EQ(rms_distance(beliefs, truths), std::sqrt(105.0 / 4.0));
  EXPECT_EQ(rms_distance({}, {}), 0.0);
  EXPECT_THROW(rms_distance(beliefs, std::span<const Vec2>(truths).first(3)), InvariantError);
}

}  // namespace
}  // namespace scout
