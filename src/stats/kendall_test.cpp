#include "stats/kendall.h"

#include <gtest/gtest.h>

#include <cmath>

namespace scout::stats {
namespace {

// Every expected value below is counted by hand over the n(n − 1)/2 pairs.

TEST(KendallTauB, TheSameOrderIsOneAndTheReversedMinusOne) {
  EXPECT_EQ(kendall_tau_b({4, 3, 2, 1}, {40, 30, 20, 10}), 1.0);
  EXPECT_EQ(kendall_tau_b({4, 3, 2, 1}, {1, 2, 3, 4}), -1.0);
}

TEST(KendallTauB, TiesOnBothSides) {
  // a = 1 2 2 3, b = 1 2 3 3: pairs (0,1) (0,2) (0,3) (1,3) concordant, (1,2) tied in a,
  // (2,3) tied in b: 4 / √((6 − 1)(6 − 1)) = 0.8.
  EXPECT_DOUBLE_EQ(*kendall_tau_b({1, 2, 2, 3}, {1, 2, 3, 3}), 0.8);
  // a = 3 1 2, b = 2 1 1: two concordant, (1,2) tied in b: 2 / √(3 · 2).
  EXPECT_DOUBLE_EQ(*kendall_tau_b({3, 1, 2}, {2, 1, 1}), 2.0 / std::sqrt(6.0));
  // a = 1 1 2 2, b = 2 1 1 2: one concordant (1,3), one discordant (0,2), two ties each: 0.
  EXPECT_EQ(*kendall_tau_b({1, 1, 2, 2}, {2, 1, 1, 2}), 0.0);
  // A tie in both at the same pair is neither concordant nor discordant and counts in both:
  // a = 1 1 2, b = 5 5 9: (0,2) (1,2) concordant, (0,1) tied in both: 2 / √(2 · 2) = 1.
  EXPECT_EQ(*kendall_tau_b({1, 1, 2}, {5, 5, 9}), 1.0);
}

TEST(KendallTauB, UndefinedWhenEveryPairIsTiedOrTheSizesDiffer) {
  EXPECT_FALSE(kendall_tau_b({1, 1, 1}, {1, 2, 3}));
  EXPECT_FALSE(kendall_tau_b({1}, {1}));
  EXPECT_FALSE(kendall_tau_b({1, 2}, {1, 2, 3}));
}

TEST(Ordering, BestFirstTiesJoinedByEquals) {
  EXPECT_EQ(ordering({"a", "b", "c", "d"}, {2, 3, 3, 1}), "b=c>a>d");
  EXPECT_EQ(ordering({"a", "b"}, {1, 1}), "a=b");
  EXPECT_EQ(ordering({"x"}, {0}), "x");
  EXPECT_EQ(best_of({"a", "b", "c", "d"}, {2, 3, 3, 1}), (std::vector<std::string>{"b", "c"}));
}

}  // namespace
}  // namespace scout::stats
