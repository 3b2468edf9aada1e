#pragma once

#include <string>

#include "core/sim/simulation.h"

namespace scout::io {

/// The map export of docs/formats.md#map-export for a run as it stands: the grid over its logical
/// extent (`p` row-major from the lowest row) and the mapped points after smoothing, in step order.
std::string map_json(const Simulation& sim);

/// The cells an occupancy map export covers: the tightest rectangle of known cells (one unknown
/// cell at the storage's origin when none is known), in lattice indices.
struct ExportWindow {
  int i0 = 0, j0 = 0, columns = 1, rows = 1;
};
ExportWindow export_window(const OccupancyGrid& grid);

/// The occupancy map as map_saver writes it (docs/formats.md#occupancy-map-export): a binary PGM
/// (P5) of the export window, top row first, occupied 0, free 254, unknown 205.
std::string occupancy_pgm(const OccupancyGrid& grid);

/// Its map_server YAML naming `image` (beside it): resolution the cell, origin the window's
/// lower-left corner [x, y, 0], negate 0, occupied_thresh 0.65, free_thresh 0.196.
std::string occupancy_yaml(const OccupancyGrid& grid, const std::string& image);

/// Writes map_json to PREFIX.json and the occupancy map to PREFIX.pgm and PREFIX.yaml, each
/// atomically (temporary name, then rename).
void write_map(const std::string& prefix, const Simulation& sim);

}  // namespace scout::io
