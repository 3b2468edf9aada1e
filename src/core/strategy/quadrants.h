#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/grid/grid.h"
#include "core/strategy/strategy.h"

namespace scout {

/// The quadrant structure of thesis 4.3: `columns` × `rows` counts of the steps ("turns") the
/// robot has spent in each section of the grid model, laid over the grid's extent as it is now.
/// The extent grows as the map does, so a quadrant covers more world as exploration goes on; the
/// counts stay where they are (as in the seed).
class QuadrantCounts {
 public:
  QuadrantCounts(int columns, int rows);

  /// Eq. 4.5: the quadrant (qx + qy·columns) holding `position`: qx = ⌊w'(x)·Qw/Gw⌋ with w'(x)
  /// the column of the cell containing x counted from the extent's first, Gw the extent's
  /// columns (likewise y). Positions outside the extent map to the nearest edge quadrant;
  /// nullopt while the grid is empty.
  std::optional<int> index_of(const GridModel& grid, Vec2 position) const;
  /// Eq. 4.7: the centre of quadrant q in world units, w((m + 0.5)·G/Q) per axis.
  Vec2 centre(const GridModel& grid, int q) const;
  /// The world rectangle the quadrants cover: the grid's extent.
  static Aabb frame(const GridModel& grid);
  /// Eq. 4.6.
  void count(int q) { ++counts_[static_cast<std::size_t>(q)]; }
  /// The quadrants next to q inside the structure: 4 (edge-sharing) or 8 (with the diagonals),
  /// fewer at the boundary; in order of increasing index. Replaces `out`.
  void neighbours(int q, bool diagonal, std::vector<int>& out) const;

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  std::span<const std::uint32_t> counts() const { return counts_; }

 private:
  int columns_;
  int rows_;
  std::vector<std::uint32_t> counts_;
};

/// How ties between the neighbours with fewest turns are broken.
enum class SecondOrdering {
  angular_offset,  ///< direct quadrants (eqs. 4.8–4.9): least turning from the heading
  distance,        ///< implied quadrants (eq. 4.10): the nearest centre
};

/// The neighbour to head for: fewest counts, then the second ordering, then the other ordering,
/// then the lowest index. `candidates` must not be empty.
int choose_quadrant(const QuadrantCounts& counts, const GridModel& grid, const Pose& belief,
                    std::span<const int> candidates, SecondOrdering ordering);

/// The colours of the quadrants layer (outlines, the neighbours considered, the chosen one's
/// fill, the counts) and of the seek layer.
inline constexpr Rgba kQuadrantLineColour{120, 120, 200, 160};
inline constexpr Rgba kQuadrantNeighbourColour{240, 140, 0, 230};
inline constexpr Rgba kQuadrantChosenColour{40, 200, 80, 90};
inline constexpr Rgba kQuadrantCountColour{20, 20, 60, 255};
inline constexpr Rgba kSeekColour{20, 150, 40, 255};

/// `direct-quadrants` (thesis 4.3, strategy 3) and `implied-quadrants` (4.4, strategy 4). Both
/// draw two layers: "quadrants" (the structure, the neighbours considered and the chosen one,
/// the counts) and "seek" (the vector from the belief to the chosen quadrant's centre).
StrategyInfo direct_quadrants_info();
StrategyInfo implied_quadrants_info();

}  // namespace scout
