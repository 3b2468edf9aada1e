#include "core/strategy/quadrants.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/behaviour/behaviour.h"
#include "core/check.h"
#include "core/strategy/random_avoidance.h"

namespace scout {

QuadrantCounts::QuadrantCounts(int columns, int rows)
    : columns_(columns), rows_(rows), counts_(static_cast<std::size_t>(columns * rows), 0) {
  SCOUT_CHECK(columns >= 1 && rows >= 1);
}

std::optional<int> QuadrantCounts::index_of(const GridModel& grid, Vec2 position) const {
  if (grid.columns() == 0) return std::nullopt;
  const CellIndex c = grid.cell_containing(position);
  const auto axis = [](int cell, int first, int cells, int quadrants) {
    const long long w = std::clamp(cell - first, 0, cells - 1);  // w'(r), clamped to the extent
    return static_cast<int>(w * quadrants / cells);
  };
  const int qx = axis(c.i, grid.i0(), grid.columns(), columns_);
  const int qy = axis(c.j, grid.j0(), grid.rows(), rows_);
  return qx + qy * columns_;
}

Vec2 QuadrantCounts::centre(const GridModel& grid, int q) const {
  const double g = grid.cell_size();
  const double mx = q % columns_ + 0.5;
  const double my = q / columns_ + 0.5;
  return {(grid.i0() + mx * grid.columns() / columns_) * g,
          (grid.j0() + my * grid.rows() / rows_) * g};
}

Aabb QuadrantCounts::frame(const GridModel& grid) {
  const double g = grid.cell_size();
  return {{grid.i0() * g, grid.j0() * g},
          {(grid.i0() + grid.columns()) * g, (grid.j0() + grid.rows()) * g}};
}

void QuadrantCounts::neighbours(int q, bool diagonal, std::vector<int>& out) const {
  out.clear();
  const int x = q % columns_;
  const int y = q / columns_;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if ((dx == 0 && dy == 0) || (!diagonal && dx != 0 && dy != 0)) continue;
      const int nx = x + dx, ny = y + dy;
      if (nx >= 0 && nx < columns_ && ny >= 0 && ny < rows_) out.push_back(nx + ny * columns_);
    }
  }
}

int choose_quadrant(const QuadrantCounts& counts, const GridModel& grid, const Pose& belief,
                    std::span<const int> candidates, SecondOrdering ordering) {
  SCOUT_CHECK(!candidates.empty());
  const Vec2 heading = direction(belief.heading);
  // Keys compared lexicographically, smaller first. The angular offset |θ − atan2(u)| of eq. 4.9
  // is least where cos of it, u·heading for the unit vector u of eq. 4.8, is greatest; so −cos.
  struct Key {
    std::uint32_t count;
    double first, second;
  };
  const auto key_of = [&](int q) {
    const Vec2 v = counts.centre(grid, q) - belief.position;
    const double d2 = dot(v, v);
    const double offset = d2 > 0.0 ? -dot(v, heading) / std::sqrt(d2) : -1.0;
    const std::uint32_t n = counts.counts()[static_cast<std::size_t>(q)];
    return ordering == SecondOrdering::angular_offset ? Key{n, offset, d2} : Key{n, d2, offset};
  };
  int best = candidates.front();
  Key best_key = key_of(best);
  for (int q : candidates.subspan(1)) {
    const Key k = key_of(q);
    const bool better = k.count != best_key.count     ? k.count < best_key.count
                        : k.first != best_key.first   ? k.first < best_key.first
                        : k.second != best_key.second ? k.second < best_key.second
                                                      : q < best;
    if (better) {
      best = q;
      best_key = k;
    }
  }
  return best;
}

namespace {

/// Both quadrant strategies: count, choose a neighbour, and steer the avoidance movement
/// towards it (`turn` when the centre is more than the tolerance off the heading).
class Quadrants final : public Strategy {
 public:
  Quadrants(const StrategyParams& p, SecondOrdering ordering, bool alternate)
      : counts_(static_cast<int>(p.at("columns")), static_cast<int>(p.at("rows"))),
        ordering_(ordering),
        diagonal_(p.at("neighbours") == 8),
        cos_tolerance_(std::cos(degrees_to_radians(p.at("turnTolerance")))),
        motion_(with_alternation(avoidance_from(p), alternate)) {}

  Command decide(const StrategyView& view, Rng& random) override {
    const GridModel& grid = view.behaviour.grid();
    const Pose belief = view.behaviour.belief();
    Steer steer;
    chosen_ = -1;
    seek_.reset();
    if (const std::optional<int> q = counts_.index_of(grid, belief.position)) {
      counts_.count(*q);
      counts_.neighbours(*q, diagonal_, neighbours_);
      frame_ = QuadrantCounts::frame(grid);
      if (!neighbours_.empty()) {  // a 1 × 1 structure has none
        chosen_ = choose_quadrant(counts_, grid, belief, neighbours_, ordering_);
        const Vec2 v = counts_.centre(grid, chosen_) - belief.position;
        seek_ = v;
        const Vec2 h = direction(belief.heading);
        const double len = length(v);
        // Eq. 4.9's flags: turn when the offset exceeds the tolerance, left when the centre is
        // counter-clockwise of the heading.
        steer.turn = len > 0.0 && dot(v, h) < cos_tolerance_ * len;
        steer.left = cross(h, v) > 0.0;
      }
    }
    return motion_.next(view, random, steer);
  }

  void draw(DebugDraw& draw, const Behaviour& behaviour, LayerSet layers,
            DrawStage stage) const override {
    const int cells = counts_.columns() * counts_.rows();
    const bool chosen = chosen_ >= 0 && chosen_ < cells;
    if (stage == DrawStage::map && layers.on(kQuadrantsLayer)) {
      if (chosen) {
        const auto r = rect(chosen_);
        draw.fill_rect(r[0], r[2], kQuadrantChosenColour);
      }
      for (int k = 0; k < cells; ++k) draw.polyline(rect(k), kQuadrantLineColour, 1.0f, true);
      for (int k : neighbours_) {
        if (k >= 0 && k < cells) draw.polyline(rect(k), kQuadrantNeighbourColour, 2.0f, true);
      }
    }
    if (stage != DrawStage::top) return;
    if (layers.on(kSeekLayer) && seek_) {
      // The vector was taken from the belief decided from, a step before the one drawn from;
      // ending it at the chosen quadrant's centre points at what the strategy seeks from where
      // the robot now believes it is.
      const Vec2 from = behaviour.belief().position;
      const Vec2 tip = chosen ? centre_of(rect(chosen_)) : from + *seek_;
      const std::array<Vec2, 2> arrow = {from, tip};
      draw.polyline(arrow, kSeekColour, 2.0f, false);
      draw.dot(tip, 3.0f, kSeekColour);
    }
    // Each count on a tag just above its quadrant's centre, over the seek arrow (which ends just
    // below the chosen one's tag): the centre is on screen even where the frame (the grid's
    // extent) overhangs the world, and a tag reads over obstacles and paths.
    if (layers.on(kQuadrantsLayer)) {
      const auto counts = counts_.counts();
      for (int k = 0; k < cells && static_cast<std::size_t>(k) < counts.size(); ++k) {
        draw.label(centre_of(rect(k)), std::to_string(counts[static_cast<std::size_t>(k)]),
                   kQuadrantCountColour);
      }
    }
  }

  std::string status() const override {
    std::string out = motion_.status();
    if (chosen_ >= 0) {
      char s[64];
      std::snprintf(s, sizeof s, "; heading for quadrant (%d, %d)", chosen_ % counts_.columns(),
                    chosen_ / counts_.columns());
      out += s;
    }
    return out;
  }

 private:
  static constexpr std::size_t kQuadrantsLayer = 0;  ///< quadrant_layers()'s order
  static constexpr std::size_t kSeekLayer = 1;

  /// Quadrant k's rectangle over the frame of the last decision, counter-clockwise from its
  /// lowest corner.
  std::array<Vec2, 4> rect(int k) const {
    const double w = (frame_.max.x - frame_.min.x) / counts_.columns();
    const double h = (frame_.max.y - frame_.min.y) / counts_.rows();
    const int c = k % counts_.columns(), row = k / counts_.columns();
    const Vec2 lo{frame_.min.x + c * w, frame_.min.y + row * h};
    return {lo, Vec2{lo.x + w, lo.y}, Vec2{lo.x + w, lo.y + h}, Vec2{lo.x, lo.y + h}};
  }
  static Vec2 centre_of(const std::array<Vec2, 4>& r) {
    return {(r[0].x + r[2].x) / 2, (r[0].y + r[2].y) / 2};
  }

  static Avoidance::Params with_alternation(Avoidance::Params p, bool alternate) {
    p.alternate = alternate;
    return p;
  }

  QuadrantCounts counts_;
  SecondOrdering ordering_;
  bool diagonal_;
  double cos_tolerance_;
  Avoidance motion_;
  std::vector<int> neighbours_;
  int chosen_ = -1;
  std::optional<Vec2> seek_;
  Aabb frame_;
};

std::vector<StrategyParam> quadrant_params() {
  std::vector<StrategyParam> p = {
      {"columns", 5, 1, 1000, "quadrant columns Qw over the grid's extent (an integer)"},
      {"rows", 5, 1, 1000, "quadrant rows Qh over the grid's extent (an integer)"},
      {"neighbours", 8, 4, 8, "neighbours considered: 4 (edge-sharing) or 8 (with diagonals)"},
      {"turnTolerance", 15, 0, 180,
       "turn towards the chosen quadrant when its centre is more than this off the heading, "
       "degrees"},
  };
  for (StrategyParam& a : avoidance_params()) p.push_back(std::move(a));
  return p;
}

std::vector<DrawLayer> quadrant_layers() {
  using Mark = DrawLayer::Mark;
  return {{"quadrants",
           "Quadrants",
           'Q',
           {{Mark::outline, kQuadrantLineColour, "quadrant cells"},
            {Mark::outline, kQuadrantNeighbourColour, "neighbours considered"},
            {Mark::fill, kQuadrantChosenColour, "chosen quadrant"}}},
          {"seek", "Seek vector", 'K', {{Mark::line, kSeekColour, "seek vector"}}}};
}

std::optional<std::string> check_quadrant_params(const StrategyParams& p) {
  for (const char* name : {"columns", "rows"}) {
    if (p.at(name) != std::floor(p.at(name))) return std::string(name) + " must be an integer";
  }
  if (p.at("neighbours") != 4 && p.at("neighbours") != 8) return "neighbours must be 4 or 8";
  if (p.at("minTurn") > p.at("maxTurn")) return "minTurn must not exceed maxTurn";
  return std::nullopt;
}

}  // namespace

StrategyInfo direct_quadrants_info() {
  StrategyInfo info;
  info.name = "direct-quadrants";
  info.number = 3;
  info.summary =
      "random avoidance steered towards the neighbouring quadrant with fewest visits, ties to "
      "the least turning (thesis 4.3)";
  info.params = quadrant_params();
  info.layers = quadrant_layers();
  info.check = check_quadrant_params;
  info.make = [](const StrategyParams& p) -> std::unique_ptr<Strategy> {
    return std::make_unique<Quadrants>(p, SecondOrdering::angular_offset, false);
  };
  return info;
}

StrategyInfo implied_quadrants_info() {
  StrategyInfo info;
  info.name = "implied-quadrants";
  info.number = 4;
  info.summary =
      "direct quadrants in arcs (forward and turning alternate), ties to the nearest quadrant "
      "(thesis 4.4)";
  info.params = quadrant_params();
  info.layers = quadrant_layers();
  info.check = check_quadrant_params;
  info.make = [](const StrategyParams& p) -> std::unique_ptr<Strategy> {
    return std::make_unique<Quadrants>(p, SecondOrdering::distance, true);
  };
  return info;
}

}  // namespace scout
