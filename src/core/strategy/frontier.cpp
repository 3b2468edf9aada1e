#include "core/strategy/frontier.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/behaviour/behaviour.h"
#include "core/strategy/spin.h"

namespace scout {

namespace {
constexpr int kMaxAttempts = 8;  ///< Goals one plan may blacklist before it gives up this time.
}  // namespace

double FrontierExplorer::approach_radius(double cell) const {
  return params_.inflation + cell;
}

void FrontierExplorer::mark_blacklist(const CellMap& m) {
  // The layers' cell indices change only when they rebuild: then every goal is marked again.
  if (blacklisted_.size() != m.cells.size() || marked_rebuild_ != layers_.rebuilds()) {
    blacklisted_.assign(m.cells.size(), 0);
    marked_ = 0;
    marked_rebuild_ = layers_.rebuilds();
  }
  const double r = approach_radius(m.cell), r2 = r * r;
  const auto first = [&](double lo, double origin, int n) {
    return std::clamp(static_cast<int>(std::floor((lo - origin) / m.cell)) - 1, 0, n);
  };
  for (; marked_ < blacklist_.size(); ++marked_) {
    const Vec2 b = blacklist_[marked_];
    // The cells whose centre may lie within r of b (a cell of margin each way), then the test.
    const int i0 = first(b.x - r, m.origin.x, m.columns),
              i1 = first(b.x + r, m.origin.x, m.columns);
    const int j0 = first(b.y - r, m.origin.y, m.rows), j1 = first(b.y + r, m.origin.y, m.rows);
    for (int j = j0; j < std::min(j1 + 3, m.rows); ++j) {
      for (int i = i0; i < std::min(i1 + 3, m.columns); ++i) {
        const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(m.columns) +
                              static_cast<std::size_t>(i);
        const Vec2 d = m.centre(k) - b;
        if (dot(d, d) <= r2) blacklisted_[k] = 1;
      }
    }
  }
}

void FrontierExplorer::plan(const OccupancyGrid& map, Vec2 position, double time) {
  for (int k = 0; k < kMaxAttempts; ++k) {
    if (attempt(map, position, time)) return;
  }
  goal_.reset();
  path_.clear();
  complete_ = false;
}

bool FrontierExplorer::attempt(const OccupancyGrid& map, Vec2 position, double time) {
  goal_.reset();
  path_.clear();
  complete_ = false;
  cell_ = map.cell_size();
  if (map.known_cells() == 0) {
    frontier_cells_.clear();
    frontier_count_ = 0;
    unreached_.reset();
    return true;
  }
  // The layers (classes with the bumps, frontier cells, clearance) are kept from plan to plan
  // and updated from the map's changes: the same as cell_map_of(), frontier_mask() and
  // clearance() of the map with the bumped cells occupied.
  layers_.sync(map, bumps_, params_.inflation, approach_radius(cell_));
  const CellMap& m = layers_.map();
  const std::ptrdiff_t start = m.index_of(position);
  // An attempt that finds no reachable frontier depends on nothing but the classes, the bumps,
  // the blacklist and the start's cell (time and the previous goal matter only once there is a
  // goal). The same inputs again give the same outcome, left as it was: no goal, the same
  // frontiers and completeness. (A robot looking round plans every step, and the map changes
  // only when a scan shows it something new.)
  const Inputs inputs{map.identity(), map.class_generation(), bumps_.size(), blacklist_.size(),
                      start};
  const bool after_unreached = unreached_.has_value();  // the last attempt found no goal
  if (unreached_ && *unreached_ == inputs) {
    complete_ = unreached_complete_;
    return true;
  }
  unreached_.reset();
  frontier_cells_.clear();
  frontier_count_ = 0;
  sorted_.clear();
  // Those within the approach radius of a blacklisted goal left out.
  mark_blacklist(m);
  for (std::size_t k : layers_.frontier_cells()) {
    if (blacklisted_[k] == 0) sorted_.push_back(k);
  }
  std::sort(sorted_.begin(), sorted_.end());
  // Kept: cells × cell ≥ minFrontierSize (a small epsilon so 0.75 / 0.25 keeps 3 cells).
  const auto min_cells =
      static_cast<std::size_t>(std::max(1.0, std::ceil(params_.min_frontier_size / m.cell - 1e-9)));
  const std::vector<Frontier> frontiers = cluster_cells(m, sorted_, min_cells, scratch_);
  frontier_count_ = frontiers.size();
  for (const Frontier& f : frontiers) {
    for (std::size_t k : f.cells) frontier_cells_.push_back(m.centre(k));
  }
  if (start < 0) return true;  // the belief is off the map: nothing to plan from yet

  // A frontier is approached from any cell within `radius` of one of its cells: one along a
  // wall lies in the inflated band, and the robot sees it from the band's edge. The cells of the
  // kept frontiers know their frontier (owner_, reset at the next attempt); the layers count for
  // each cell the frontier cells it approaches (kept or not), and a settled cell with a count
  // looks round itself for the kept frontiers it approaches.
  const std::vector<double>& clear = layers_.clearance();
  const double radius = approach_radius(m.cell);
  const std::vector<std::pair<int, int>>& offsets = layers_.approach();
  const std::vector<std::uint32_t>& approaching = layers_.approaching();
  if (owner_.size() != m.cells.size()) {
    owner_.assign(m.cells.size(), -1);
  } else {
    for (std::size_t k : owned_) owner_[k] = -1;
  }
  owned_.clear();
  const int w = m.columns, h = m.rows;
  for (std::size_t c = 0; c < frontiers.size(); ++c) {
    for (std::size_t f : frontiers[c].cells) {
      owner_[f] = static_cast<std::int32_t>(c);
      owned_.push_back(f);
    }
  }

  // One search from the position settles cells nearest first; a frontier's distance is that of
  // the first cell settled that approaches it (its goal). The search stops once no frontier
  // still unsettled can beat the best cost: one settled later is at least d away, and at least
  // its lower bound (below), so its cost is at least potential · max(d, bound) − gain · size.
  // (A frontier already settled has a cost no less than the best, and that bound is above its
  // cost: so the rule needs no list of the unsettled.) Frontiers ordered by bound: those within
  // d count with the largest size among them, the rest with their least bound cost.
  //
  // A frontier's lower bound: a path of steps of 1 and √2 cells is no shorter than the straight
  // line between its ends, and a frontier is approached from within `radius` of one of its
  // cells, so its distance is at least (nearest cell's straight-line distance − radius), less a
  // margin far above the rounding of the search's sums.
  const double potential = params_.potential_scale, gain = params_.gain_scale;
  const Vec2 from = m.centre(static_cast<std::size_t>(start));
  order_.resize(frontiers.size());
  bounds_.resize(frontiers.size());
  for (std::size_t c = 0; c < frontiers.size(); ++c) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t f : frontiers[c].cells) {
      nearest = std::min(nearest, length(m.centre(f) - from));
    }
    bounds_[c] = std::max(0.0, (nearest / m.cell - radius / m.cell - 1e-6) * m.cell * (1.0 - 1e-9));
    order_[c] = c;
  }
  std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    return bounds_[a] < bounds_[b] || (bounds_[a] == bounds_[b] && a < b);
  });
  // rest_[i]: the least potential · bound − gain · size over order_[i…].
  rest_.assign(frontiers.size() + 1, std::numeric_limits<double>::infinity());
  for (std::size_t i = frontiers.size(); i-- > 0;) {
    const std::size_t c = order_[i];
    const double size = static_cast<double>(frontiers[c].cells.size()) * m.cell;
    rest_[i] = std::min(rest_[i + 1], potential * bounds_[c] - gain * size);
  }
  std::size_t within = 0;  // frontiers order_[0, within) have bounds ≤ d
  double within_largest = -1.0;
  std::vector<std::uint8_t> seen(frontiers.size(), 0);
  double best_cost = std::numeric_limits<double>::infinity();
  std::ptrdiff_t best_cell = -1;
  // The owners (kept frontiers, ≥ 0; −1 for other cells) of the cells within the approach radius
  // of cell k, each given to `f` until it returns true; whether one did.
  const auto owners_near = [&](std::size_t k, auto&& f) {
    if (approaching[k] == 0) return false;  // no frontier cell near, kept or not
    const int ki = static_cast<int>(k % static_cast<std::size_t>(w));
    const int kj = static_cast<int>(k / static_cast<std::size_t>(w));
    const int reach = layers_.approach_reach();
    if (ki >= reach && kj >= reach && ki + reach < w && kj + reach < h) {
      // The disk inside the rectangle: by index (it is symmetric, so k − step covers it).
      for (const std::ptrdiff_t step : layers_.approach_steps()) {
        if (f(owner_[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(k) - step)])) return true;
      }
      return false;
    }
    for (const auto& [di, dj] : offsets) {
      const int i = ki - di, j = kj - dj;
      if (i < 0 || j < 0 || i >= w || j >= h) continue;
      if (f(owner_[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                   static_cast<std::size_t>(i)])) {
        return true;
      }
    }
    return false;
  };
  // After an attempt that found no reachable frontier (a look round), the next is likely the
  // same: a flood first asks whether any cell approaching a kept frontier is reachable at all,
  // which costs a fraction of the search. If none is, the search would find none either: with a
  // kept frontier left it stops only once it has one (and with none it stops at once).
  floods_ += after_unreached ? 1 : 0;
  const bool reachable =
      !after_unreached ||
      planner_.reaches(m, clear, layers_.passable(), static_cast<std::size_t>(start),
                       [&](std::size_t k) {
                         return owners_near(k, [](std::int32_t owner) { return owner >= 0; });
                       });
  if (reachable) {
    ++searches_;
    planner_.search_with(
        m, clear, layers_.passable(), static_cast<std::size_t>(start),
        [&](std::size_t k, double d) {
          for (; within < frontiers.size() && bounds_[order_[within]] <= d; ++within) {
            within_largest =
                std::max(within_largest,
                         static_cast<double>(frontiers[order_[within]].cells.size()) * m.cell);
          }
          const double near = within > 0 ? potential * d - gain * within_largest
                                         : std::numeric_limits<double>::infinity();
          if (std::min(near, rest_[within]) >= best_cost) return false;
          owners_near(k, [&](std::int32_t owner) {
            if (owner < 0) return false;
            const auto c = static_cast<std::size_t>(owner);
            if (seen[c] != 0) return false;
            seen[c] = 1;
            const double size = static_cast<double>(frontiers[c].cells.size()) * m.cell;
            const double cost = potential * d - gain * size;
            if (cost < best_cost) {
              best_cost = cost;
              best_cell = static_cast<std::ptrdiff_t>(k);
            }
            return false;
          });
          return true;
        });
  }
  if (best_cell < 0) {
    complete_ = frontiers.empty() && layers_.free_cells() > 0;
    unreached_ = inputs;
    unreached_complete_ = complete_;
    return true;
  }
  const auto goal_cell = static_cast<std::size_t>(best_cell);
  const Vec2 g = m.centre(goal_cell);
  const double d = planner_.distance(goal_cell);
  if (d <= params_.reached) {
    blacklist_.push_back(g);  // reached, yet still a frontier: the sensor cannot resolve it
    return false;
  }
  const bool same = previous_goal_ && length(g - *previous_goal_) <= radius;
  if (!same) {
    best_distance_ = d;
    progress_time_ = time;
  } else if (d < best_distance_ - m.cell) {
    best_distance_ = d;
    progress_time_ = time;
  } else if (time - progress_time_ >= params_.progress_timeout) {
    blacklist_.push_back(g);
    previous_goal_.reset();
    return false;
  }
  goal_ = g;
  previous_goal_ = g;
  goal_distance_ = d;
  for (std::size_t k : planner_.path_to(goal_cell)) path_.push_back(m.centre(k));
  return true;
}

namespace {

constexpr std::size_t kFrontiersLayer = 0;
constexpr std::size_t kPlanLayer = 1;
constexpr std::size_t kBlacklistLayer = kPlanLayer;  // one layer: the viewer has no key left
constexpr Rgba kFrontierColour{0, 170, 200, 150};
constexpr Rgba kPathColour{230, 120, 0, 255};
constexpr Rgba kGoalColour{230, 60, 0, 255};
constexpr Rgba kBlacklistColour{200, 0, 0, 255};

class FrontierStrategy final : public Strategy {
 public:
  FrontierStrategy(const FrontierParams& params, double replan, double look_ahead,
                   double turn_tolerance)
      : params_(params),
        replan_(replan),
        look_ahead_widths_(look_ahead),
        turn_tolerance_(turn_tolerance),
        explorer_(params) {}

  Command decide(const StrategyView& view, Rng&) override {
    if (!configured_) {
      // The inflation and the goal tolerance come from the robot's size, known only now.
      params_.inflation = 0.5 * std::hypot(view.robot.width, view.robot.height);
      params_.reached = 0.5 * view.robot.width;
      look_ahead_ = look_ahead_widths_ * view.robot.width;
      explorer_ = FrontierExplorer(params_);
      configured_ = true;
    }
    const double time = static_cast<double>(view.step) * view.dt;
    const Pose belief = view.behaviour.belief();
    const bool at_end = explorer_.goal() && waypoint_ + 1 >= explorer_.path().size() &&
                        length(explorer_.path().back() - belief.position) <= params_.reached;
    if (view.bumped &&
        (last_.kind == CommandKind::forward || last_.kind == CommandKind::backward)) {
      // What undid the move is just beyond the footprint's front (or back) edge.
      const double ahead = 0.5 * view.robot.width + 0.5 * view.behaviour.occupancy().cell_size();
      const double sign = last_.kind == CommandKind::forward ? 1.0 : -1.0;
      explorer_.add_obstacle(belief.position + sign * ahead * direction(belief.heading));
    }
    if (!planned_ || time >= next_plan_ || at_end || view.bumped || !explorer_.goal()) {
      explorer_.plan(view.behaviour.occupancy(), belief.position, time);
      planned_ = true;
      next_plan_ = time + replan_;
      waypoint_ = 0;
    }
    Command c;
    if (explorer_.complete()) {
      complete_ = true;
      c = Command::none();
    } else if (view.bumped) {
      // The move was undone: something the map does not show (or the belief has drifted). Back
      // off half a robot width, or when backing off was undone, turn; then follow the new plan.
      backing_ = last_.kind == CommandKind::backward ? 0.0 : 0.5 * view.robot.width;
      c = backing_ > 0.0 ? Command::backward(view.max_move()) : Command::right(view.max_turn());
      backing_ = std::max(0.0, backing_ - view.max_move());
    } else if (backing_ > 0.0) {
      c = Command::backward(view.max_move());
      backing_ = std::max(0.0, backing_ - view.max_move());
    } else if (!explorer_.goal()) {
      // Nothing to go to: look round. Frontiers none of which is reachable (a doorway the map
      // shows narrower than the robot, say) may open as the sensor updates the map; when they
      // have not after a whole turn on the spot, nothing reachable is left: complete.
      if (explorer_.frontier_count() > 0) looked_round_ += view.max_turn();
      if (looked_round_ >= 2 * kPi) {
        complete_ = true;
        c = Command::none();
      } else {
        c = Command::left(view.max_turn());
      }
    } else {
      looked_round_ = 0.0;
      c = follow(view, belief);
    }
    last_ = c;
    return c;
  }

  bool complete() const override { return complete_; }

  void draw(DebugDraw& draw, const Behaviour&, LayerSet layers, DrawStage stage) const override {
    if (stage == DrawStage::cells && layers.on(kFrontiersLayer)) {
      const double h = 0.5 * explorer_.cell();
      for (Vec2 p : explorer_.frontier_cells()) {
        draw.fill_rect(p - Vec2{h, h}, p + Vec2{h, h}, kFrontierColour);
      }
    }
    if (stage != DrawStage::top) return;
    if (layers.on(kPlanLayer) && explorer_.goal()) {
      if (explorer_.path().size() >= 2) draw.polyline(explorer_.path(), kPathColour, 2.0f, false);
      draw.dot(*explorer_.goal(), 5.0f, kGoalColour);
    }
    if (layers.on(kBlacklistLayer)) {
      const double a = 0.4;
      for (Vec2 b : explorer_.blacklist()) {
        const std::array<Vec2, 2> one = {b - Vec2{a, a}, b + Vec2{a, a}};
        const std::array<Vec2, 2> two = {b - Vec2{a, -a}, b + Vec2{a, -a}};
        draw.polyline(one, kBlacklistColour, 2.0f, false);
        draw.polyline(two, kBlacklistColour, 2.0f, false);
      }
    }
  }

  std::string status() const override {
    char line[160];
    if (complete_) return "complete: no frontier left that it can reach";
    if (const auto& g = explorer_.goal()) {
      std::snprintf(line, sizeof line, "goal (%.1f, %.1f) at %.1f; frontiers %zu; blacklisted %zu",
                    g->x, g->y, explorer_.goal_distance(), explorer_.frontier_count(),
                    explorer_.blacklist().size());
    } else {
      std::snprintf(line, sizeof line, "no goal; frontiers %zu; blacklisted %zu",
                    explorer_.frontier_count(), explorer_.blacklist().size());
    }
    return line;
  }

 private:
  /// Turn toward the path's next waypoint past the look-ahead, or drive at it when it is
  /// within the turn tolerance of the heading.
  Command follow(const StrategyView& view, const Pose& belief) {
    const std::vector<Vec2>& path = explorer_.path();
    while (waypoint_ + 1 < path.size() && length(path[waypoint_] - belief.position) < look_ahead_) {
      ++waypoint_;
    }
    const Vec2 to = path[waypoint_] - belief.position;
    const double distance = length(to);
    if (distance == 0.0) return Command::left(view.max_turn());
    const double bearing = std::atan2(to.y, to.x);
    const double off = wrap_two_pi(bearing - belief.heading);
    const double error = off > kPi ? 2 * kPi - off : off;
    if (error > turn_tolerance_) return turn_towards(belief.heading, bearing);
    const bool last = waypoint_ + 1 == path.size();
    return Command::forward(last ? std::min(distance, view.max_move()) : view.max_move());
  }

  FrontierParams params_;
  double replan_;             ///< seconds
  double look_ahead_widths_;  ///< robot widths
  double look_ahead_ = 0.0;   ///< units (the widths times the robot's width)
  double turn_tolerance_;     ///< radians
  FrontierExplorer explorer_;
  bool configured_ = false;
  bool planned_ = false;
  double next_plan_ = 0.0;
  std::size_t waypoint_ = 0;
  bool complete_ = false;
  double backing_ = 0.0;  ///< Units still to back off after a bump.
  /// Radians turned on the spot since the plans last had a goal while frontiers were left.
  double looked_round_ = 0.0;
  Command last_;
};

}  // namespace

StrategyInfo frontier_info() {
  StrategyInfo info;
  info.name = "frontier";
  info.number = 0;
  info.summary =
      "frontier-based exploration (Yamauchi 1997, explore_lite's costs) on the occupancy map: "
      "plan to the best frontier over inflated free cells and follow the path";
  info.params = {
      {"potentialScale", 3.0, 0.0, 1000.0, "weight of a frontier's path distance, per unit"},
      {"gainScale", 1.0, 0.0, 1000.0, "weight of a frontier's size, per unit"},
      {"minFrontierSize", 0.75, 0.0, 1000.0, "smallest frontier kept (cells × cell), units"},
      {"progressTimeout", 30.0, 0.1, 1e6,
       "seconds a goal may go without getting nearer before it is blacklisted"},
      {"replan", 1.0, 0.0, 1e6, "seconds between plans (at least this often; 0: every step)"},
      {"lookAhead", 0.5, 0.005, 50.0,
       "distance along the path to the waypoint steered at, robot widths"},
      {"turnTolerance", 20.0, 1.0, 180.0,
       "turn on the spot while the waypoint is further off the heading, degrees"},
  };
  using Mark = DrawLayer::Mark;
  info.layers = {
      {"frontiers", "Frontier cells", 'Y', {{Mark::fill, kFrontierColour, "frontier cells"}}},
      {"frontierPlan",
       "Frontier goal, path and blacklisted goals",
       'A',
       {{Mark::line, kPathColour, "planned path"},
        {Mark::dot, kGoalColour, "frontier goal"},
        {Mark::line, kBlacklistColour, "blacklisted goal (cross)"}}}};
  info.needs_occupancy = true;
  info.check = [](const StrategyParams&) -> std::optional<std::string> { return std::nullopt; };
  info.make = [](const StrategyParams& p) -> std::unique_ptr<Strategy> {
    FrontierParams f;
    f.potential_scale = p.at("potentialScale");
    f.gain_scale = p.at("gainScale");
    f.min_frontier_size = p.at("minFrontierSize");
    f.progress_timeout = p.at("progressTimeout");
    return std::make_unique<FrontierStrategy>(f, p.at("replan"), p.at("lookAhead"),
                                              degrees_to_radians(p.at("turnTolerance")));
  };
  return info;
}

}  // namespace scout
