#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "core/occupancy/occupancy.h"
#include "core/strategy/frontier_map.h"
#include "core/strategy/strategy.h"

namespace scout {

/// The frontier explorer's tunables (docs/strategies.md, "Frontier exploration").
struct FrontierParams {
  double potential_scale = 3.0;     ///< Weight of a frontier's path distance, per unit.
  double gain_scale = 1.0;          ///< Weight of a frontier's size, per unit.
  double min_frontier_size = 0.75;  ///< Smallest frontier kept: cells × cell, units.
  double progress_timeout = 30.0;   ///< Seconds a goal may go without getting nearer.
  double inflation = 1.0;           ///< The robot's half-diagonal, units.
  double reached = 0.5;             ///< A goal this near (path distance, units) is reached.
};

/// The decision state of frontier exploration, apart from the driving: frontiers of the
/// occupancy map, the best one by cost, the path to it, the blacklist and the progress clock.
class FrontierExplorer {
 public:
  explicit FrontierExplorer(const FrontierParams& params) : params_(params) {}

  /// Replans at `time` (seconds) from `position` (the believed one) on `map`: finds and
  /// clusters the frontiers (those within `inflation` of a blacklisted goal left out), plans to
  /// every cell from the position, and chooses the reachable frontier of least cost
  /// potential_scale · distance − gain_scale · size, its goal the frontier's nearest cell. A goal
  /// reached is blacklisted; so is the current goal when it has not got nearer for
  /// progress_timeout. No frontier left on a map with a free cell: complete(). Frontiers none
  /// of which is reachable: no goal, not complete (the strategy looks round and plans again).
  void plan(const OccupancyGrid& map, Vec2 position, double time);

  /// Marks the cell containing `p` occupied in every later plan: an obstacle the robot bumped
  /// into that the map does not show (nav2's bumper layer idea).
  void add_obstacle(Vec2 p) { bumps_.push_back(p); }
  /// Gives up `goal`: the frontier cells within the approach radius of it are left out of every
  /// later plan, as for a goal blacklisted by a plan.
  void give_up(Vec2 goal) { blacklist_.push_back(goal); }
  /// The bumped points, oldest first.
  const std::vector<Vec2>& obstacles() const { return bumps_; }

  /// The chosen goal, when there is one.
  const std::optional<Vec2>& goal() const { return goal_; }
  /// The planned path's cell centres from the position's cell to the goal (empty without one).
  const std::vector<Vec2>& path() const { return path_; }
  /// The path distance to the goal at the last plan, units.
  double goal_distance() const { return goal_distance_; }
  /// The goals given up, oldest first.
  const std::vector<Vec2>& blacklist() const { return blacklist_; }
  /// Whether the last plan found no frontier left to explore (none at all, blacklisted ones
  /// aside).
  bool complete() const { return complete_; }
  /// The centres of the frontier cells of the last plan (clusters kept, blacklisted ones not).
  const std::vector<Vec2>& frontier_cells() const { return frontier_cells_; }
  /// The number of frontiers (clusters) of the last plan.
  std::size_t frontier_count() const { return frontier_count_; }
  /// The cell side of the last plan's map, units.
  double cell() const { return cell_; }
  /// Searches run so far (an attempt whose inputs equal those of the last one that found no
  /// reachable frontier runs none, nor does one whose flood finds no kept frontier reachable).
  std::size_t searches() const { return searches_; }
  /// Floods run so far: after an attempt that found no reachable frontier, whether any is.
  std::size_t floods() const { return floods_; }

 private:
  /// One attempt: returns false when it blacklisted a goal (plan() then tries again).
  bool attempt(const OccupancyGrid& map, Vec2 position, double time);
  /// Marks in blacklisted_ the cells of `m` (the layers' map) whose centre lies within the
  /// approach radius of a blacklisted goal: the goals added since the last call, or all of them
  /// after the layers rebuilt.
  void mark_blacklist(const CellMap& m);
  /// How near a cell must be to a frontier's cell to approach it (and to a blacklisted goal to
  /// be left out), units: the inflation plus a cell.
  double approach_radius(double cell) const;

  FrontierParams params_;
  FrontierLayers layers_;
  GridPlanner planner_;
  // Per-plan arrays kept for reuse: the frontier cells left after the blacklist (ascending),
  // clustering's scratch, each kept frontier cell's frontier (−1 for other cells) and the cells
  // set.
  std::vector<std::size_t> sorted_;
  std::vector<std::int32_t> scratch_;
  std::vector<std::int32_t> owner_;
  std::vector<std::size_t> owned_;
  // 1 for each cell near a blacklisted goal: the first marked_ goals marked, on the layers'
  // map as of their marked_rebuild_-th rebuild.
  std::vector<std::uint8_t> blacklisted_;
  std::size_t marked_ = 0;
  std::size_t marked_rebuild_ = 0;
  // The search's stopping rule: each frontier's lower bound of distance, the frontiers by bound,
  // and the least bound cost of each suffix of that order.
  std::vector<double> bounds_;
  std::vector<std::size_t> order_;
  std::vector<double> rest_;
  /// What an attempt's outcome depends on when it finds no goal (attempt()).
  struct Inputs {
    std::uint64_t map, generation;
    std::size_t bumps, blacklisted;
    std::ptrdiff_t start;
    bool operator==(const Inputs&) const = default;
  };
  /// The inputs of the last attempt when it found no reachable frontier, and its completeness.
  std::optional<Inputs> unreached_;
  bool unreached_complete_ = false;
  std::size_t searches_ = 0;
  std::size_t floods_ = 0;
  std::optional<Vec2> goal_;
  std::optional<Vec2> previous_goal_;  ///< The goal of the last successful plan.
  std::vector<Vec2> path_;
  double goal_distance_ = 0.0;
  double best_distance_ = 0.0;  ///< The nearest the current goal has been, units.
  double progress_time_ = 0.0;  ///< When it last got nearer (or was chosen), seconds.
  std::vector<Vec2> blacklist_;
  std::vector<Vec2> bumps_;
  bool complete_ = false;
  std::vector<Vec2> frontier_cells_;
  std::size_t frontier_count_ = 0;
  double cell_ = 0.0;
};

/// `frontier` (docs/strategies.md): frontier-based exploration on the occupancy map, driven with
/// the robot's own turn and forward commands along the planned path.
StrategyInfo frontier_info();

}  // namespace scout
