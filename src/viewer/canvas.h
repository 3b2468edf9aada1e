#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/draw/draw.h"
#include "core/geometry/vec2.h"

namespace scout::viewer {

/// The viewer's colours.
namespace palette {
inline constexpr Rgba kBackground{250, 250, 247, 255};
inline constexpr Rgba kLetterbox{40, 40, 44, 255};
inline constexpr Rgba kObstacle{70, 70, 78, 255};
inline constexpr Rgba kBeacon{235, 150, 20, 255};
inline constexpr Rgba kVertex{20, 20, 20, 255};
inline constexpr Rgba kRobot{40, 100, 230, 255};
inline constexpr Rgba kRobotFront{10, 30, 110, 255};
inline constexpr Rgba kBelief{200, 30, 160, 255};
inline constexpr Rgba kLidar{230, 40, 40, 200};
inline constexpr Rgba kDetector{230, 40, 40, 255};
inline constexpr Rgba kTruePath{30, 160, 60, 255};
inline constexpr Rgba kBeliefPath{200, 30, 160, 200};
inline constexpr Rgba kEllipse{0, 150, 160, 160};
inline constexpr Rgba kMapping{0, 0, 0, 220};
inline constexpr Rgba kOverlayCell{230, 200, 0, 230};
inline constexpr Rgba kCollisionCell{230, 30, 30, 140};
inline constexpr Rgba kFreeCell{90, 190, 120, 70};
inline constexpr Rgba kOccupiedCell{25, 25, 35, 210};
inline constexpr Rgba kText{20, 20, 60, 255};
inline constexpr Rgba kLabelBox{255, 255, 255, 190};
inline constexpr Rgba kCompleteness{40, 100, 230, 255};
inline constexpr Rgba kAccuracy{230, 110, 20, 255};
inline constexpr Rgba kCoverage{30, 150, 60, 255};
inline constexpr Rgba kTruthCell{0, 170, 200, 80};
inline constexpr Rgba kAnnotationBox{255, 255, 255, 225};
inline constexpr Rgba kAnnotationText{20, 20, 30, 255};
}  // namespace palette

/// The grid's colour map (thesis fig. 3.4): p = 0 is transparent, then from a pale to a deep
/// violet with opacity rising linearly in p, so shading shows the probability. p is clamped to
/// [0, 1].
Rgba probability_shade(double p);

/// Side of the largest map tile in pixels: within the texture size every OpenGL 3.3 driver
/// supports.
inline constexpr int kMapTileSide = 4096;

/// Part of a map world's obstacle pixels as an image, for the viewer to upload as a texture
/// once: at most kMapTileSide × kMapTileSide pixels and the world rectangle they cover, in the
/// map's frame.
struct MapTile {
  int columns = 0;
  int rows = 0;
  Vec2 lo;  ///< The world rectangle's lower-left corner.
  Vec2 hi;  ///< Its upper-right corner.
  /// columns · rows RGBA pixels, top row first as an image is stored: opaque white on an
  /// obstacle pixel, transparent elsewhere.
  std::vector<std::uint8_t> rgba;
};

/// What the scene draws on: the core's draw interface (core/draw/draw.h), which the strategies
/// draw their overlays through, and a map's tiles. The viewer's ImGui canvas implements it and
/// tests record it (recording_canvas.h).
class Canvas : public DebugDraw {
 public:
  /// Map tile `index` (of SceneCache::map_tiles) stretched over its world rectangle, its white
  /// drawn in `colour`, each of its pixels a sharp-edged square however far it is zoomed.
  virtual void map_tile(std::size_t index, const MapTile& tile, Rgba colour) = 0;
};

/// Splits a simple polygon (either orientation, ≥ 3 vertices) into triangles by ear clipping,
/// O(n²). The triangles cover the polygon exactly: their areas sum to its area.
std::vector<std::array<Vec2, 3>> triangulate(std::span<const Vec2> polygon);

}  // namespace scout::viewer
