#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "core/geometry/vec2.h"

namespace scout::viewer {

/// A colour with straight (not premultiplied) alpha.
struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend constexpr bool operator==(Rgba, Rgba) = default;
};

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
inline constexpr Rgba kTracker{0, 190, 220, 200};
inline constexpr Rgba kQuadrantLine{120, 120, 200, 160};
inline constexpr Rgba kQuadrantNeighbour{240, 140, 0, 230};
inline constexpr Rgba kQuadrantChosen{40, 200, 80, 90};
inline constexpr Rgba kSeek{20, 150, 40, 255};
inline constexpr Rgba kText{20, 20, 60, 255};
inline constexpr Rgba kLabelBox{255, 255, 255, 190};
inline constexpr Rgba kCompleteness{40, 100, 230, 255};
inline constexpr Rgba kAccuracy{230, 110, 20, 255};
}  // namespace palette

/// The grid's colour map (thesis fig. 3.4): p = 0 is transparent, then from a pale to a deep
/// violet with opacity rising linearly in p, so shading shows the probability. p is clamped to
/// [0, 1].
Rgba probability_shade(double p);

/// What the scene draws on, in world coordinates (Box2D's debug-draw idea): the viewer's ImGui
/// canvas implements it, and tests record the calls. Widths and radii are in pixels so lines stay
/// visible at any zoom.
class Canvas {
 public:
  virtual ~Canvas() = default;
  /// A filled convex polygon (either orientation).
  virtual void fill_convex(std::span<const Vec2> vertices, Rgba colour) = 0;
  /// A filled axis-aligned rectangle [lo, hi].
  virtual void fill_rect(Vec2 lo, Vec2 hi, Rgba colour) = 0;
  /// Connected line segments, the last joined to the first when `closed`.
  virtual void polyline(std::span<const Vec2> points, Rgba colour, float width_px, bool closed) = 0;
  /// A filled disc of `radius_px` pixels.
  virtual void dot(Vec2 centre, float radius_px, Rgba colour) = 0;
  /// Text with its top-left corner at `at`.
  virtual void text(Vec2 at, std::string_view text, Rgba colour) = 0;
  /// A short tag that reads over anything: text centred horizontally on `at` with its bottom
  /// edge there, on a pale translucent box.
  virtual void label(Vec2 at, std::string_view text, Rgba colour) = 0;
};

/// Splits a simple polygon (either orientation, ≥ 3 vertices) into triangles by ear clipping,
/// O(n²). The triangles cover the polygon exactly: their areas sum to its area.
std::vector<std::array<Vec2, 3>> triangulate(std::span<const Vec2> polygon);

}  // namespace scout::viewer
