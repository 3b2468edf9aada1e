#pragma once

// Independent reference computations for the end-to-end tests, written apart from the core's
// production paths (long double, different formulations).

#include <optional>
#include <vector>

#include "core/geometry/vec2.h"

namespace scout::oracle {

using Ring = std::vector<Vec2>;

/// Nearest t ≥ 0 with o + t·d on any edge of any ring (Cramer's rule in long double), or nullopt.
std::optional<long double> brute_ray(const std::vector<Ring>& rings, Vec2 o, Vec2 d);

/// True when the closed segments share a point (long double orientation tests).
bool closed_segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

/// Winding number of ring around p (0 = outside), by the signed-crossing method.
int winding_number(const Ring& ring, Vec2 p);

/// True when the closed regions of a convex ring and a simple ring share a point: any two edges
/// meet, or a vertex of one lies inside the other.
bool closed_regions_meet(const Ring& convex, const Ring& ring);

/// The footprint rectangle at (x, y, heading) with the given extents, as a ring.
Ring rectangle(Vec2 centre, double heading, double along, double across);

}  // namespace scout::oracle
