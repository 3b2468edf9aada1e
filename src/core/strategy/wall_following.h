#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/grid/cell_walk.h"
#include "core/strategy/strategy.h"

namespace scout {

/// The wall sensor of thesis 4.1 (eqs. 4.1–4.3): the cells a ray from the footprint's
/// front-right corner at θ − 45° passes through (a DDA walk, fig. 4.1), out to `max_t`, and the
/// distance d from the robot's centre to the centre of the nearest of them with p > 0.
struct WallSensor {
  std::optional<double> distance;  ///< d; nullopt when no cell on the ray has p > 0
  /// The walked cells up to d (all of them when nothing was found): the tracker overlay.
  std::vector<CellIndex> tracker;
};

/// Measures `out` for the footprint at `belief` (width × height) on `grid`, walking the ray
/// out to `max_t` units from the corner. Reuses `scratch` and `out`'s storage.
void sense_wall(const GridModel& grid, const Pose& belief, double width, double height,
                double max_t, std::vector<CellVisit>& scratch, WallSensor& out);

/// The colour of the tracker layer's cell outlines.
inline constexpr Rgba kTrackerColour{0, 190, 220, 200};

/// `wall-following` (thesis 4.1, strategy 1); draws the tracker layer (its wall sensor's cells).
StrategyInfo wall_following_info();

}  // namespace scout
