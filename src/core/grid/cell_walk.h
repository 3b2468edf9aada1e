#pragma once

#include <vector>

#include "core/geometry/vec2.h"
#include "core/grid/grid.h"

namespace scout {

/// A cell a ray passes through, and the ray parameter at which it enters (0 for the first).
struct CellVisit {
  CellIndex cell;
  double t = 0.0;
};

/// The digital differential analyser of thesis 4.1 (fig. 4.1): the cells of the lattice of size
/// `g` (cell (i, j) = [i·g, (i+1)·g) × [j·g, (j+1)·g), as the grid's) that the segment
/// origin + t·direction, 0 ≤ t ≤ max_t, passes through for a positive length, in order along
/// the ray. Replaces `out`. `direction` must be a unit vector (or any non-zero vector, t then in
/// its units); `g` > 0.
///
/// Each boundary crossing is computed afresh as (edge − origin)/direction from the exact edge
/// i·g, so nothing drifts along long rays. Where the ray passes exactly through a lattice
/// vertex it steps diagonally: the two side cells are met only in that point.
void walk_cells(Vec2 origin, Vec2 direction, double g, double max_t, std::vector<CellVisit>& out);

}  // namespace scout
