#include "core/behaviour/localisation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random/rng.h"

namespace scout {
namespace {

TEST(Fuse, HandComputedCases) {
  // Equal variances: the midpoint, half the variance.
  Estimate f = fuse({0, 1}, {10, 1});
  EXPECT_DOUBLE_EQ(f.mean, 5);
  EXPECT_DOUBLE_EQ(f.var, 0.5);
  // μ = 3/4·2 + 1/4·8 = 3.5, σ² = 1·3/4 = 0.75.
  f = fuse({2, 1}, {8, 3});
  EXPECT_DOUBLE_EQ(f.mean, 3.5);
  EXPECT_DOUBLE_EQ(f.var, 0.75);
  // A certain input wins and the result is certain, on either side.
  f = fuse({1, 0}, {5, 2});
  EXPECT_EQ(f.mean, 1);
  EXPECT_EQ(f.var, 0);
  f = fuse({5, 2}, {1, 0});
  EXPECT_EQ(f.mean, 1);
  EXPECT_EQ(f.var, 0);
  // Two certain inputs: their midpoint.
  f = fuse({1, 0}, {3, 0});
  EXPECT_EQ(f.mean, 2);
  EXPECT_EQ(f.var, 0);
}

TEST(Fuse, VarianceObeysEq35AndNeverExceedsEitherInput) {
  Rng rng(35, Stream::motion);
  for (int i = 0; i < 10000; ++i) {
    const Estimate a{rng.uniform(-10, 10), rng.uniform(1e-6, 5)};
    const Estimate b{rng.uniform(-10, 10), rng.uniform(1e-6, 5)};
    const Estimate f = fuse(a, b);
    EXPECT_LE(f.var, std::min(a.var, b.var));
    EXPECT_NEAR(1 / f.var, 1 / a.var + 1 / b.var, 1e-12 * (1 / f.var));
    EXPECT_GE(f.mean, std::min(a.mean, b.mean) - 1e-12);
    EXPECT_LE(f.mean, std::max(a.mean, b.mean) + 1e-12);
  }
}

Motion moved(double r) {
  return {r, r, false};
}

TEST(Localisation, DeadReckoningUsesRequestedAmounts) {
  Localisation loc({{1, 2}, 0}, 0.1);
  loc.step(1, Command::forward(0.5), {0.5, 0.7, false}, 3.0, 0.0);  // noisy actual is unknown
  EXPECT_EQ(loc.current().position, (Vec2{1.5, 2}));
  EXPECT_DOUBLE_EQ(loc.current().var_x, 0.05);
  EXPECT_DOUBLE_EQ(loc.current().var_y, 0.05);
  loc.step(2, Command::left(kPi / 2), {kPi / 2, 1.6, false}, std::nullopt, 0.0);
  EXPECT_DOUBLE_EQ(loc.current().heading, kPi / 2);
  EXPECT_DOUBLE_EQ(loc.current().var_x, 0.05);  // turns add no positional variance
  loc.step(3, Command::backward(1.0), moved(1.0), std::nullopt, 0.0);
  EXPECT_NEAR(loc.current().position.x, 1.5, 1e-15);
  EXPECT_NEAR(loc.current().position.y, 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(loc.current().var_x, 0.15);
  // A collided move is sensed: nothing changes.
  const BeliefRecord before = loc.current();
  loc.step(4, Command::forward(0.5), {0.5, 0.5, true}, std::nullopt, 0.0);
  EXPECT_EQ(loc.current().position, before.position);
  EXPECT_EQ(loc.current().var_x, before.var_x);
  EXPECT_EQ(loc.current().increment, 0.0);
  // A zero-length move adds no variance.
  loc.step(5, Command::forward(0.0), moved(0.0), std::nullopt, 0.0);
  EXPECT_EQ(loc.current().var_x, before.var_x);
}

TEST(Localisation, MeasuredPointIsAlongTheBelievedBeam) {
  Localisation loc({{0, 0}, kPi / 2}, 0.0);
  loc.step(1, Command::none(), {}, 2.0, kPi / 2);  // beam at θ̂ + φ = π
  const auto p = loc.current().measured_point();
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, -2.0, 1e-15);
  EXPECT_NEAR(p->y, 0.0, 1e-15);
  loc.step(2, Command::none(), {}, std::nullopt, 0.0);
  EXPECT_FALSE(loc.current().measured_point());
}

// A straight run of N steps of length r between two fixes. Forward variance k·ηr, backward
// (N−k)·ηr, so the fused variance is ηr·k(N−k)/N, largest mid-way, and the fused position is the
// forward belief corrected by k/N of the error found at the second fix.
TEST(Localisation, StraightRunBetweenTwoFixesPeaksMidway) {
  const double eta = 0.05, r = 0.1;
  const int n = 40;
  Localisation loc({{0, 0}, 0}, eta);
  loc.step(1, Command::none(), {}, 5.0, 0.0);
  loc.fix({{0, 0}, 0});  // first fix at the start
  for (int k = 1; k <= n; ++k) loc.step(1 + k, Command::forward(r), moved(r), 5.0, 0.0);
  const Vec2 believed = loc.current().position;  // (4, 0)
  const Vec2 truth{4.3, -0.2};
  const auto [first, last] = loc.fix({truth, 0.1});
  EXPECT_EQ(first, 2u);  // the records after the first fix
  EXPECT_EQ(last, static_cast<std::size_t>(n + 2));
  const auto recs = loc.records();
  double peak = 0;
  int peak_k = -1;
  for (int k = 1; k < n; ++k) {
    const BeliefRecord& rec = recs[1 + k];
    const double expected_var = eta * r * k * (n - k) / n;
    EXPECT_NEAR(rec.var_x, expected_var, 1e-12);
    EXPECT_NEAR(rec.var_y, expected_var, 1e-12);
    EXPECT_LE(rec.var_x, eta * r * k + 1e-15);  // never above the forward variance
    const double w = static_cast<double>(k) / n;
    EXPECT_NEAR(rec.position.x, k * r + w * (truth.x - believed.x), 1e-12);
    EXPECT_NEAR(rec.position.y, w * (truth.y - believed.y), 1e-12);
    if (rec.var_x > peak) {
      peak = rec.var_x;
      peak_k = k;
    }
  }
  EXPECT_EQ(peak_k, n / 2);
  EXPECT_EQ(recs.back().var_x, 0.0);
  EXPECT_EQ(recs.back().position, truth);
  EXPECT_TRUE(recs.back().fix);
  EXPECT_DOUBLE_EQ(recs.back().heading, 0.1);
}

TEST(Localisation, EdgeCases) {
  // A fix on the very first step smooths nothing before it.
  Localisation a({{1, 1}, 0}, 0.05);
  a.step(1, Command::forward(0.2), moved(0.2), 3.0, 0.5);
  const auto [f1, l1] = a.fix({{1.25, 1.0}, 0.0});
  EXPECT_EQ(f1, 1u);
  EXPECT_EQ(l1, 2u);
  EXPECT_EQ(a.records()[0].position, (Vec2{1, 1}));  // the start is never touched
  // Two fixes in a row: the second smooths only itself.
  a.step(2, Command::forward(0.2), moved(0.2), 3.0, 0.6);
  const auto [f2, l2] = a.fix({{1.4, 1.0}, 0.0});
  EXPECT_EQ(f2, 2u);
  EXPECT_EQ(l2, 3u);
  // The fixed record's beam keeps its phase relative to the (now true) heading.
  a.step(3, Command::left(0.3), moved(0.3), 3.0, 0.7);
  a.fix({{1.4, 1.0}, 1.0});
  EXPECT_NEAR(a.current().beam_angle, 1.7, 1e-15);
  // No beacon ever: variance is the running sum of η·r.
  Localisation b({{0, 0}, 0}, 0.05);
  double sum = 0;
  for (int k = 1; k <= 100; ++k) {
    const double r = 0.01 * k;
    b.step(k, Command::forward(r), moved(r), std::nullopt, 0.0);
    sum += 0.05 * r;
  }
  EXPECT_NEAR(b.current().var_x, sum, 1e-12);
  // Turns only between fixes: nothing moves, the fused records stay exact and certain.
  Localisation c({{3, 3}, 0}, 0.05);
  c.step(1, Command::left(0.1), moved(0.1), 1.0, 0.0);
  c.step(2, Command::left(0.1), moved(0.1), 1.0, 0.0);
  c.fix({{3, 3}, 0.2});
  EXPECT_EQ(c.records()[1].position, (Vec2{3, 3}));
  EXPECT_EQ(c.records()[1].var_x, 0.0);
}

}  // namespace
}  // namespace scout

namespace scout {
namespace {

TEST(LocalisationMemory, TrimmedHistorySmoothsItsKeptRecordsExactlyAsTheFullOne) {
  Localisation full({{0, 0}, 0}, 0.01);
  Localisation kept({{0, 0}, 0}, 0.01);
  const std::size_t steps = Localisation::kMaxRecords + Localisation::kMaxRecords / 4;
  std::size_t dropped = 0;
  for (std::size_t k = 1; k <= steps; ++k) {
    const Command c = k % 7 == 0 ? Command::left(0.1) : Command::forward(0.02);
    const Motion m{c.amount, c.amount, false};
    full.step(k, c, m, 1.0, 0.0);
    kept.step(k, c, m, 1.0, 0.0);
    dropped += kept.trim();
  }
  // Trimmed once, on reaching kMaxRecords · 5/4 records (the start included), back to
  // kMaxRecords; the last step added one more.
  EXPECT_EQ(dropped, Localisation::kMaxRecords / 4);
  EXPECT_EQ(kept.records().size(), Localisation::kMaxRecords + 1);
  EXPECT_EQ(kept.first_record(), dropped);
  const auto [full_first, full_last] = full.fix({{3, 4}, 1});
  const auto [kept_first, kept_last] = kept.fix({{3, 4}, 1});
  EXPECT_EQ(full_first, 1u);  // back to the start, the only certain record
  EXPECT_EQ(kept_first, 1u);  // back to the oldest kept record
  EXPECT_EQ(full_last, kept_last + dropped);
  for (std::size_t k = 0; k < kept.records().size(); ++k) {
    const BeliefRecord& a = kept.records()[k];
    const BeliefRecord& b = full.records()[k + dropped];
    ASSERT_EQ(a.step, b.step);
    if (k == 0) continue;  // the oldest kept record anchors the smoothing: not fused
    ASSERT_EQ(a.position, b.position) << k;
    ASSERT_EQ(a.var_x, b.var_x) << k;
  }
  EXPECT_NE(kept.records()[0].position, full.records()[dropped].position);
}

}  // namespace
}  // namespace scout
