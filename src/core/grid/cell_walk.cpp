#include "core/grid/cell_walk.h"

#include <cmath>
#include <limits>

#include "core/check.h"

namespace scout {

namespace {

/// The first cell index along one axis: the cell holding origin + ε·direction.
int first_index(double p, double d, double g) {
  int i = static_cast<int>(std::floor(p / g));
  // Division rounds: settle on the i with i·g ≤ p < (i+1)·g exactly.
  while (static_cast<double>(i) * g > p) --i;
  while (static_cast<double>(i + 1) * g <= p) ++i;
  // On a boundary and heading down, the ray is in the cell below at once.
  if (d < 0.0 && static_cast<double>(i) * g == p) --i;
  return i;
}

/// The parameter at which the ray leaves cell `i` along one axis (∞ when parallel to it), from
/// the exact edge and the reciprocal of the direction's component.
double exit_t(double p, double d, double inverse, double g, int i) {
  if (d > 0.0) return (static_cast<double>(i + 1) * g - p) * inverse;
  if (d < 0.0) return (static_cast<double>(i) * g - p) * inverse;
  return std::numeric_limits<double>::infinity();
}

}  // namespace

void walk_cells(Vec2 origin, Vec2 direction, double g, double max_t, std::vector<CellVisit>& out) {
  SCOUT_CHECK(g > 0.0 && (direction.x != 0.0 || direction.y != 0.0));
  out.clear();
  if (!(max_t > 0.0)) return;
  int i = first_index(origin.x, direction.x, g);
  int j = first_index(origin.y, direction.y, g);
  const int di = direction.x > 0.0 ? 1 : -1;
  const int dj = direction.y > 0.0 ? 1 : -1;
  const double inverse_x = direction.x != 0.0 ? 1.0 / direction.x : 0.0;
  const double inverse_y = direction.y != 0.0 ? 1.0 / direction.y : 0.0;
  double t = 0.0;
  for (;;) {
    out.push_back({{i, j}, t});
    const double tx = exit_t(origin.x, direction.x, inverse_x, g, i);
    const double ty = exit_t(origin.y, direction.y, inverse_y, g, j);
    t = std::min(tx, ty);
    if (!(t < max_t)) return;  // the next cell would start at or beyond the end
    if (tx <= ty) i += di;
    if (ty <= tx) j += dj;
  }
}

}  // namespace scout
