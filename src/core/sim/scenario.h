#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/grid/grid.h"
#include "core/robot/robot.h"
#include "core/sensor/lidar.h"
#include "core/sensor/rotating_beam.h"
#include "core/strategy/strategy.h"
#include "core/world/obstacle_bitmap.h"

namespace scout {

/// One configured obstacle, before validation turns it into a Polygon.
struct ObstacleSpec {
  std::vector<Vec2> vertices;
  bool beacon = false;
};

/// The environment as configured (docs/overview.md#environment; a map world: docs/config.md).
struct EnvironmentSpec {
  std::string name;  ///< Enters the test seed (docs/overview.md#seeds-and-determinism).
  double width = 50.0;
  double height = 50.0;
  /// The extent's lower-left corner: (0, 0) for a polygon world, the map's origin for a map.
  Vec2 origin;
  std::vector<ObstacleSpec> obstacles;
  /// A map world's obstacle pixels (spanning exactly the extent), or null.
  std::shared_ptr<const ObstacleBitmap> map;
  /// The map's YAML file as the config named it (empty for a polygon world).
  std::string map_file;
  /// The environment's own start pose, which wins over the config's.
  std::optional<Pose> start;
};

/// The ground truth's cell side in a polygon world when the config does not give one, units.
inline constexpr double kDefaultTruthCell = 0.1;

/// The ground truth's cell side for `spec` (docs/truth.md).
struct ScenarioSpec;
double truth_cell_of(const ScenarioSpec& spec);

/// Everything a run needs, in plain validated values (internal units: radians).
struct ScenarioSpec {
  EnvironmentSpec environment;
  RobotParams robot;
  Pose start;
  DetectorParams detector;
  /// Beams per scan of the scanning lidar (docs/sensors.md), which replaces the rotating beam;
  /// nullopt: the rotating beam. A whole number once validated.
  std::optional<double> lidar_beams;
  /// The lidar's other parameters (its `beams` is set from lidar_beams when it is built).
  LidarParams lidar;
  /// The occupancy map's cell size (docs/sensors.md); nullopt: the grid's minGran.
  std::optional<double> occupancy_cell;
  /// Build the occupancy map even when nothing in the run reads it (an export, the viewer's
  /// overlay); see occupancy_wanted(). A run option, not a parameter: it changes no result.
  bool build_occupancy = false;
  GridParams grid;
  std::string strategy = "random-walk";  ///< Canonical registered name.
  StrategyParams strategy_params;        ///< Resolved, defaults filled in.
  double collision_threshold =
      0.0;                  ///< A move is blocked above this (docs/overview.md#collision-query).
  double step_rate = 60.0;  ///< Steps per simulated second.
  double runtime = 120.0;   ///< Simulated seconds per test.
  /// Stuck detection (docs/overview.md#stuck-detection-and-early-exit): a test exits early once the
  /// true position has stayed within `stuck_distance` units (nullopt: the robot's width) for
  /// `stuck_time` seconds.
  std::optional<double> stuck_distance;
  double stuck_time = 10.0;
  /// The ground truth's cell side (docs/truth.md); nullopt: the map's resolution in a map world,
  /// else kDefaultTruthCell.
  std::optional<double> truth_cell;
  /// A thesis-grid cell with p at least this is claimed occupied by map_f1 (docs/truth.md).
  double map_threshold = 0.5;
  std::uint64_t base_seed = 1;
};

}  // namespace scout
