#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/draw/draw.h"
#include "core/geometry/vec2.h"
#include "core/grid/grid.h"
#include "core/random/rng.h"
#include "core/robot/robot.h"

namespace scout {
class Behaviour;
}

namespace scout {

/// The read-only view of the behaviour a strategy decides from (docs/overview.md#strategies): the
/// robot's static properties, the step, the bump sensor and the behaviour (belief, variances, grid,
/// collision query; core/behaviour/behaviour.h). It never shows the true pose or the world.
struct StrategyView {
  const RobotParams& robot;
  double dt = 0.0;         ///< Seconds per step.
  std::uint64_t step = 0;  ///< Steps completed before this one.
  bool bumped = false;     ///< The previous command collided and was undone (bump sensor).
  const Behaviour& behaviour;
  double collision_threshold = 0.0;  ///< A move is blocked when its collision exceeds this.

  /// The largest translation one step may request, units.
  double max_move() const { return robot.move_rate * dt; }
  /// The largest turn one step may request, radians.
  double max_turn() const { return robot.turn_rate * dt; }
  /// Whether the collision query (docs/overview.md#collision-query) says `move`, from the believed
  /// pose, is blocked.
  bool blocked(const Command& move) const;
};

/// An exploration strategy: one instance per run, holding that run's decision state.
class Strategy {
 public:
  virtual ~Strategy() = default;
  /// Exactly one command for this step. Its amount is clamped to the step's maximum.
  virtual Command decide(const StrategyView& view, Rng& random) = 0;
  /// Draws the strategy's decision state (docs/strategies.md) for the shapes of `stage` of its
  /// declared layers (StrategyInfo::layers, by index) that are on, read-only. `behaviour` is the
  /// one it decides from, as it is now (a step after the last decision). The default draws nothing.
  virtual void draw(DebugDraw& draw, const Behaviour& behaviour, LayerSet layers,
                    DrawStage stage) const;
  /// One line of decision state for the debug panel, e.g. "turning left, remaining 2.4"; clauses
  /// separated by "; ". Empty by default.
  virtual std::string status() const { return {}; }
  /// Whether the strategy has nothing left to explore (docs/strategies.md): the simulation then
  /// ends the test with exit reason `complete`. False by default.
  virtual bool complete() const { return false; }
};

/// A numeric tunable of a strategy, set in the config with <param name=… value=…/>.
struct StrategyParam {
  std::string name;
  double default_value;
  double min;  ///< Inclusive bounds checked at load.
  double max;
  std::string doc;
};

/// Resolved tunables: every declared parameter, defaults filled in.
using StrategyParams = std::map<std::string, double, std::less<>>;

/// How a strategy is found, documented and built.
struct StrategyInfo {
  std::string name;     ///< e.g. "random-walk"
  int number = 0;       ///< numeric alias (1–4 for the seed's strategies), 0 for none
  std::string summary;  ///< one line for --help and docs
  std::vector<StrategyParam> params;
  /// What it draws (its overlays), in the order of the indices its draw() receives; the viewer's
  /// overlay list, its keys and the config's <default> names include them.
  std::vector<DrawLayer> layers;
  /// Whether it reads the occupancy map (the simulation builds the map only when something
  /// needs it, docs/sensors.md).
  bool needs_occupancy = false;
  /// Checks relations between parameters; returns what is wrong, or nullopt.
  std::function<std::optional<std::string>(const StrategyParams&)> check;
  std::function<std::unique_ptr<Strategy>(const StrategyParams&)> make;
};

/// Every built-in strategy, in registration order.
std::span<const StrategyInfo> strategies();

/// Adds a strategy at run time (the Python module's, docs/python.md): find_strategy finds it by
/// name from then on; registering a name again replaces the earlier entry for later lookups
/// (entries are never freed, so a pointer find_strategy returned stays valid). Returns what is
/// wrong instead (an empty name, a built-in's name, a numeric alias, a default outside its
/// bounds, no factory), or nullopt. Thread-safe.
std::optional<std::string> register_strategy(StrategyInfo info);

/// The built-in or run-time strategy with this name or numeric alias, or nullptr.
const StrategyInfo* find_strategy(std::string_view name_or_number);

/// The declared defaults of a strategy's parameters.
StrategyParams default_params(const StrategyInfo& info);
/// `given` with every parameter it lacks at its default: the one place a strategy's defaults are
/// merged (the config and suite loaders start from default_params, a scenario built in code may
/// give only some).
StrategyParams resolve_params(const StrategyInfo& info, const StrategyParams& given);

/// "wall-following (1), …, random-walk": every registered strategy (run-time ones last), for
/// messages.
std::string strategy_names();
/// Every registered strategy's layers, each name once (the first declaration), in registration
/// order: the strategy part of the viewer's overlays and of the config's <default> names.
std::vector<DrawLayer> strategy_layers();

/// "minTurn, maxTurn": a strategy's parameter names, for messages (empty when it has none).
std::string parameter_names(const StrategyInfo& info);

}  // namespace scout
