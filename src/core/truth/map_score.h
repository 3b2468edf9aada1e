#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/world/environment.h"

namespace scout {

/// A map to score: nx × ny square cells of side `cell` from `origin`, cell (i, j) covering
/// [origin + (i, j)·cell, origin + (i + 1, j + 1)·cell], with occupancy probabilities row-major
/// from the lowest row (the thesis grid's logical extent: docs/formats.md).
struct MapView {
  Vec2 origin;
  double cell = 1.0;
  int columns = 0;
  int rows = 0;
  std::span<const double> p;  ///< columns × rows values in [0, 1].
};

/// Per cell of the lattice of `columns` × `rows` square cells of side `cell` from `origin`,
/// row-major from the lowest row: 1 when its interior overlaps the interior of an obstacle of
/// `env` (walls and a map world's obstacle pixels included), else 0. Exact. Per obstacle, the
/// cells its boundary touches are decided by an exact polygon overlap test and all others, wholly
/// inside or wholly outside it, by the parity of the boundary's crossings of their row's centre
/// line: O(Σ over obstacles of (rows of its box × its edges + the cells its edges touch × its
/// vertices)), not cells × vertices.
std::vector<char> truly_occupied(const Environment& env, Vec2 origin, double cell, int columns,
                                 int rows);

/// How a map's occupied claims compare with the truth (docs/truth.md), over the map's cells whose
/// interior overlaps the environment's extent.
struct MapScore {
  std::size_t cells = 0;           ///< Cells scored.
  std::size_t true_positive = 0;   ///< Claimed occupied, truly occupied.
  std::size_t false_positive = 0;  ///< Claimed occupied, truly free.
  std::size_t false_negative = 0;  ///< Claimed free, truly occupied.
  double precision = 1.0;          ///< TP / (TP + FP); 1 when nothing is claimed.
  double recall = 1.0;             ///< TP / (TP + FN); 1 when nothing is occupied.
  double f1 = 1.0;                 ///< 2·TP / (2·TP + FP + FN); 1 when all three are 0.
};

/// An occupancy map to score (docs/truth.md): nx × ny cells as in MapView, each 0 (unknown),
/// 1 (free) or 2 (occupied), row-major from the lowest row.
struct OccupancyView {
  Vec2 origin;
  double cell = 1.0;
  int columns = 0;
  int rows = 0;
  std::span<const std::uint8_t> classes;  ///< columns × rows values in {0, 1, 2}.
};

/// An occupancy map's two scores: its occupied claims against the truly occupied cells, and its
/// free claims against the truly free cells (unknown cells claim neither).
struct OccupancyScore {
  MapScore occupied;
  MapScore free;
};

/// Scores `map` against `env` as score_map does (the same cells, the same truth), for both
/// classes.
OccupancyScore score_occupancy(const Environment& env, Vec2 extent_origin, double width,
                               double height, const OccupancyView& map);

/// Scores `map` against `env`, whose extent is [extent_origin, extent_origin + (width,
/// height)]: a cell is truly occupied when its interior overlaps the interior of an obstacle
/// (walls and a map world's obstacle pixels included, so a cell straddling the border is
/// occupied), claimed occupied when p ≥
/// `threshold`. Requires p to hold columns × rows values and a positive, finite cell.
MapScore score_map(const Environment& env, Vec2 extent_origin, double width, double height,
                   const MapView& map, double threshold = 0.5);

}  // namespace scout
