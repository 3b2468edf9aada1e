// The ground truth of whole runs (docs/truth.md) against computations written separately here:
// the observed cells by an exact rational segment–square test over every beam of the run, the
// reachable cells by a flood fill with its own point-in-polygon test, the localisation errors
// from the step records, the map score from a cell-by-cell overlap count.
#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <deque>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "core/sim/simulation.h"

namespace scout {
namespace {

using Cell = std::pair<int, int>;
using Rational = boost::multiprecision::cpp_rational;

/// A world of concave and nested obstacles, every vertex a multiple of 1/4 (so cell centres and
/// edges at c = 0.25 are exact in double): a U, an L, a closed ring of four bars with a box
/// inside its hole (unreachable), and a beacon.
std::shared_ptr<ScenarioSpec> nested_world() {
  auto s = std::make_shared<ScenarioSpec>();
  s->environment.name = "nested";
  s->environment.width = 16;
  s->environment.height = 12;
  s->environment.obstacles = {
      // A U opening upwards.
      {{{2, 7}, {5, 7}, {5, 10}, {4.25, 10}, {4.25, 7.75}, {2.75, 7.75}, {2.75, 10}, {2, 10}},
       false},
      // An L.
      {{{8, 1}, {11, 1}, {11, 1.75}, {8.75, 1.75}, {8.75, 4}, {8, 4}}, false},
      // A ring of four bars around [11.5, 14.5] × [6.5, 9.5], and a box in its hole.
      {{{11, 6}, {15, 6}, {15, 6.5}, {11, 6.5}}, false},
      {{{11, 9.5}, {15, 9.5}, {15, 10}, {11, 10}}, false},
      {{{11, 6.5}, {11.5, 6.5}, {11.5, 9.5}, {11, 9.5}}, false},
      {{{14.5, 6.5}, {15, 6.5}, {15, 9.5}, {14.5, 9.5}}, false},
      {{{12.5, 7.5}, {13.5, 7.5}, {13.5, 8.5}, {12.5, 8.5}}, false},
      // A beacon.
      {{{6, 4}, {6.5, 4}, {6.5, 4.5}, {6, 4.5}}, true},
  };
  s->start = {{4, 3}, 0.7};
  s->truth_cell = 0.25;
  s->detector.max_range = 6;  // some beams end in free space
  s->runtime = 40;
  s->stuck_time = 1e6;
  return s;
}

/// The sign of the orientation of c against the line a → b, exactly in rationals (every double
/// is a rational).
int orientation_exact(Vec2 a, Vec2 b, Vec2 c) {
  const Rational o = (Rational(b.x) - Rational(a.x)) * (Rational(c.y) - Rational(a.y)) -
                     (Rational(b.y) - Rational(a.y)) * (Rational(c.x) - Rational(a.x));
  return o > 0 ? 1 : (o < 0 ? -1 : 0);
}

/// Whether the closed segment [a, b] meets the open square (x0, x1) × (y0, y1): no separating
/// axis among x, y and the segment's normal (the corners all on one closed side of its line).
bool segment_meets_open_square(Vec2 a, Vec2 b, double x0, double y0, double x1, double y1) {
  if (std::max(a.x, b.x) <= x0 || std::min(a.x, b.x) >= x1) return false;
  if (std::max(a.y, b.y) <= y0 || std::min(a.y, b.y) >= y1) return false;
  if (a == b) return true;  // a point strictly inside on both axes
  int above = 0, below = 0;
  for (const Vec2 c : {Vec2{x0, y0}, Vec2{x1, y0}, Vec2{x0, y1}, Vec2{x1, y1}}) {
    const int o = orientation_exact(a, b, c);
    above += o > 0;
    below += o < 0;
  }
  return above > 0 && below > 0;
}

/// Whether p lies strictly inside the simple polygon `v`: a crossing count, with p on an edge
/// (exact here: dyadic coordinates) counted as outside.
bool inside_polygon(const std::vector<Vec2>& v, Vec2 p) {
  bool inside = false;
  for (std::size_t k = 0, m = v.size() - 1; k < v.size(); m = k++) {
    const Vec2 a = v[m], b = v[k];
    const double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    if (cross == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
        std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y)) {
      return false;  // on the boundary
    }
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      inside = !inside;
    }
  }
  return inside;
}

/// The reachable cells of a spec's world at cell c: centres outside every obstacle, flooded
/// over 4-neighbours from the start's cell.
std::set<Cell> flood(const ScenarioSpec& s, double c) {
  const int nx = static_cast<int>(std::ceil(s.environment.width / c));
  const int ny = static_cast<int>(std::ceil(s.environment.height / c));
  const auto free = [&](int i, int j) {
    const Vec2 centre{(i + 0.5) * c, (j + 0.5) * c};
    for (const ObstacleSpec& o : s.environment.obstacles) {
      if (inside_polygon(o.vertices, centre)) return false;
    }
    return true;
  };
  std::set<Cell> seen;
  std::deque<Cell> queue{
      {static_cast<int>(s.start.position.x / c), static_cast<int>(s.start.position.y / c)}};
  seen.insert(queue.front());
  while (!queue.empty()) {
    const auto [i, j] = queue.front();
    queue.pop_front();
    for (const Cell& n : {Cell{i - 1, j}, Cell{i + 1, j}, Cell{i, j - 1}, Cell{i, j + 1}}) {
      if (n.first < 0 || n.second < 0 || n.first >= nx || n.second >= ny) continue;
      if (seen.contains(n) || !free(n.first, n.second)) continue;
      seen.insert(n);
      queue.push_back(n);
    }
  }
  return seen;
}

TEST(TruthRun, ReachableCellsMatchAFloodFill) {
  const auto spec = nested_world();
  const auto env = build_environment(spec->environment);
  const Simulation sim(spec, env, 3);
  const TruthGrid& g = sim.truth();
  const std::set<Cell> want = flood(*spec, 0.25);
  std::set<Cell> got;
  for (int j = 0; j < g.rows(); ++j) {
    for (int i = 0; i < g.columns(); ++i) {
      if (g.reachable(i, j)) got.insert({i, j});
    }
  }
  EXPECT_EQ(got, want);
  EXPECT_FALSE(g.reachable(47, 27));  // inside the ring, beside the box: free, not reachable
  EXPECT_TRUE(g.free(47, 27));
  EXPECT_FALSE(g.free(52, 32));  // the box itself
}

TEST(TruthRun, ObservedCellsMatchAnExactPassOverEveryBeam) {
  for (const std::uint64_t seed : {1u, 2u}) {
    const auto spec = nested_world();
    const auto env = build_environment(spec->environment);
    Simulation sim(spec, env, seed);
    const double c = 0.25;
    const std::set<Cell> reachable = flood(*spec, c);
    std::set<Cell> seen;
    std::size_t beams = 0;
    while (!sim.finished()) {
      const StepRecord& r = sim.step();
      for (const Beam& b : sim.beams()) {
        ++beams;
        // The segment exactly as the run forms it, from the beam's own fields.
        const Vec2 from = b.origin, to = b.origin + b.reach * direction(b.angle);
        EXPECT_EQ(from, r.pose.position);
        const int i0 = std::max(0, static_cast<int>(std::floor(std::min(from.x, to.x) / c)) - 1);
        const int i1 = static_cast<int>(std::floor(std::max(from.x, to.x) / c)) + 1;
        const int j0 = std::max(0, static_cast<int>(std::floor(std::min(from.y, to.y) / c)) - 1);
        const int j1 = static_cast<int>(std::floor(std::max(from.y, to.y) / c)) + 1;
        for (int i = i0; i <= i1; ++i) {
          for (int j = j0; j <= j1; ++j) {
            if (!reachable.contains({i, j}) || seen.contains({i, j})) continue;
            if (segment_meets_open_square(from, to, i * c, j * c, (i + 1) * c, (j + 1) * c)) {
              seen.insert({i, j});
            }
          }
        }
      }
      if (r.step % 600 == 0) {
        ASSERT_EQ(r.coverage,
                  static_cast<double>(seen.size()) / static_cast<double>(reachable.size()))
            << "seed " << seed << " step " << r.step;
      }
    }
    std::set<Cell> got;
    const TruthGrid& g = sim.truth();
    for (int j = 0; j < g.rows(); ++j) {
      for (int i = 0; i < g.columns(); ++i) {
        if (g.observed(i, j)) got.insert({i, j});
      }
    }
    EXPECT_EQ(got, seen) << "seed " << seed;
    EXPECT_EQ(beams, sim.metrics().steps);
    EXPECT_EQ(sim.metrics().coverage,
              static_cast<double>(seen.size()) / static_cast<double>(reachable.size()));
    EXPECT_GT(sim.metrics().coverage, 0.2);
    EXPECT_LT(sim.metrics().coverage, 1.0);
  }
}

TEST(TruthRun, PassageTimesAndSeriesFollowTheSteps) {
  const auto spec = nested_world();
  spec->runtime = 120;
  const auto env = build_environment(spec->environment);
  Simulation sim(spec, env, 5);
  std::optional<double> t50;
  while (!sim.finished()) {
    const StepRecord& r = sim.step();
    if (!t50 && r.coverage >= 0.5) t50 = r.time;
  }
  ASSERT_TRUE(t50.has_value());
  EXPECT_EQ(sim.metrics().t50, t50);
  // One sample per whole second, each the coverage of that second's step.
  ASSERT_EQ(sim.samples().size(), 120u);
  EXPECT_EQ(sim.samples().back().coverage, sim.metrics().coverage);
  for (std::size_t k = 1; k < sim.samples().size(); ++k) {
    EXPECT_GE(sim.samples()[k].coverage, sim.samples()[k - 1].coverage);
  }
}

TEST(TruthRun, LocalisationErrorsMatchTheStepRecords) {
  const auto spec = nested_world();
  spec->runtime = 60;
  const auto env = build_environment(spec->environment);
  Simulation sim(spec, env, 11);
  double online = 0;
  std::vector<Vec2> truths;
  while (!sim.finished()) {
    const StepRecord& r = sim.step();
    const Vec2 d = r.belief.position - r.pose.position;
    online += d.x * d.x + d.y * d.y;
    truths.push_back(r.pose.position);
  }
  const auto n = static_cast<double>(truths.size());
  EXPECT_NEAR(sim.metrics().ate, std::sqrt(online / n), 1e-12 * std::sqrt(online / n));
  // The smoothed error: the beliefs as the localisation holds them at the end.
  const auto records = sim.behaviour().localisation().records();
  ASSERT_EQ(records.size(), truths.size() + 1);  // the start record first
  double smoothed = 0;
  for (std::size_t k = 0; k < truths.size(); ++k) {
    const Vec2 d = records[k + 1].position - truths[k];
    smoothed += d.x * d.x + d.y * d.y;
  }
  EXPECT_GT(sim.metrics().fixes, 0u);
  EXPECT_NEAR(sim.metrics().ate_smoothed, std::sqrt(smoothed / n), 1e-12 * std::sqrt(smoothed / n));
  EXPECT_LT(sim.metrics().ate_smoothed, sim.metrics().ate);  // smoothing helps
}

TEST(TruthRun, MapScoreCountsTheGridsClaimsCellByCell) {
  const auto spec = nested_world();
  spec->runtime = 60;
  const auto env = build_environment(spec->environment);
  Simulation sim(spec, env, 4);
  while (!sim.finished()) sim.step();
  const GridModel& grid = sim.behaviour().grid();
  std::vector<double> p;
  grid.copy_values(p);
  const double g = grid.cell_size();
  // Truly occupied by area: a cell overlaps an obstacle's interior when their intersection has
  // positive area, counted here on a 1/64-cell sub-lattice of sample points strictly inside
  // the cell (every obstacle here is a union of rectangles on the 1/4 lattice, so a sample
  // point decides exactly which rectangles a cell overlaps when g is a multiple of 1/4).
  ASSERT_EQ(std::fmod(g, 0.25), 0.0);
  std::size_t tp = 0, fp = 0, fn = 0;
  for (int j = 0; j < grid.rows(); ++j) {
    for (int i = 0; i < grid.columns(); ++i) {
      const double x0 = (grid.i0() + i) * g, y0 = (grid.j0() + j) * g;
      if (x0 >= 16 || y0 >= 12 || x0 + g <= 0 || y0 + g <= 0) continue;
      bool occupied = x0 < 0 || y0 < 0 || x0 + g > 16 || y0 + g > 12;  // the walls
      for (double u = 0.125; u < g && !occupied; u += 0.25) {
        for (double v = 0.125; v < g && !occupied; v += 0.25) {
          for (const ObstacleSpec& o : spec->environment.obstacles) {
            if (inside_polygon(o.vertices, {x0 + u, y0 + v})) occupied = true;
          }
        }
      }
      const bool claimed = p[static_cast<std::size_t>(j * grid.columns() + i)] >= 0.5;
      tp += claimed && occupied;
      fp += claimed && !occupied;
      fn += !claimed && occupied;
    }
  }
  ASSERT_GT(tp, 0u);
  const double precision = static_cast<double>(tp) / static_cast<double>(tp + fp);
  const double recall = static_cast<double>(tp) / static_cast<double>(tp + fn);
  EXPECT_DOUBLE_EQ(sim.metrics().map_precision, precision);
  EXPECT_DOUBLE_EQ(sim.metrics().map_recall, recall);
  EXPECT_DOUBLE_EQ(sim.metrics().map_f1,
                   2.0 * static_cast<double>(tp) / static_cast<double>(2 * tp + fp + fn));
}

TEST(TruthRun, ASharedPrebuiltGridGivesTheSameRun) {
  const auto spec = nested_world();
  const auto env = build_environment(spec->environment);
  const auto truth = build_truth(*spec, *env);
  Simulation a(spec, env, 8), b(spec, env, 8, truth);
  while (!a.finished()) {
    ASSERT_EQ(a.step().coverage, b.step().coverage);
  }
  EXPECT_EQ(truth->observed_count(), 0u);  // the shared grid itself is never observed into
}

}  // namespace
}  // namespace scout
