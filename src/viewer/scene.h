#pragma once

#include <array>
#include <string>
#include <vector>

#include "viewer/canvas.h"
#include "viewer/controls.h"
#include "viewer/overlays.h"
#include "viewer/replay.h"

namespace scout::viewer {

/// What the scene needs of an environment that never changes during a run, computed once.
struct SceneCache {
  /// Per obstacle (Environment::obstacles() order), its triangles.
  std::vector<std::vector<std::array<Vec2, 3>>> triangles;
  /// A map world's obstacle pixels as images, the bitmap cut into tiles of at most
  /// kMapTileSide pixels a side, left to right and bottom to top (empty in a polygon world).
  std::vector<MapTile> map_tiles;
  explicit SceneCache(const Environment& env);
};

/// Draws the world and every overlay that is on, back to front (grid shading first, the robot
/// last so nothing hides it), reading the controller's simulation and never changing it.
void draw_world(const SimController& controller, const OverlaySet& overlays,
                const SceneCache& cache, Canvas& canvas);

/// What a replay shows at its step (docs/viewer.md#replay): draw_world's drawing of the overlays a
/// trace holds (obstacles, beacons, vertices, paths, ellipses, lidar, detector, robot), the same
/// calls in the same order as the live run's at that step; the others draw nothing.
void draw_replay(const ReplayController& replay, const Environment& env, const ScenarioSpec& spec,
                 const OverlaySet& on, const SceneCache& cache, Canvas& canvas);

/// The overlays of `on` that a replay draws: those a trace holds, the panels and annotations.
OverlaySet replay_drawn(const OverlaySet& on);

/// The ground truth's observed cells (docs/truth.md), row by row in runs of observed cells, each
/// run one rectangle in palette::kTruthCell; unobserved and unreachable cells are not drawn.
void draw_truth(const TruthGrid& truth, Canvas& canvas);

/// The cells the collision query sums for the next forward step of the strategy's size from the
/// believed pose (docs/overview.md#collision-query): overlay(after) \ overlay(before).
std::vector<CellIndex> collision_cells(const Simulation& sim);

/// The debug panel's lines: test and seed, time and step, true pose, belief, variances,
/// metrics, the strategy's status line ("strategy: …", one "; "-separated clause a line, the
/// later ones indented under the first), speed and rates.
std::vector<std::string> debug_lines(const SimController& controller);

/// The replay panel's lines: the trace and its seed, time and step (of the trace's last),
/// true pose, belief, the step's variances and events, its metrics, speed and rates.
std::vector<std::string> replay_lines(const ReplayController& replay);

/// The graph window's x-axis (thesis 3.5): it rescales as samples arrive so the data spans the
/// whole width: [0, max(1, latest sample time)] seconds, with ticks every `tick` seconds.
struct GraphAxis {
  double max = 1.0;
  double tick = 1.0;
};
GraphAxis graph_x_axis(double latest_time);
/// The smallest of 1, 2, 5 × 10^k that divides `span` into at most `max_ticks` intervals.
double nice_tick(double span, int max_ticks);

}  // namespace scout::viewer
