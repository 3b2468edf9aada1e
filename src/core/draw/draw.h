#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/vec2.h"

namespace scout {

/// A colour with straight (not premultiplied) alpha.
struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend constexpr bool operator==(Rgba, Rgba) = default;
};

/// What the core draws on, in world coordinates (Box2D's b2DebugDraw idea): the core declares it
/// and never implements it; the viewer's canvas does, and tests record the calls. Widths and radii
/// are in pixels so lines stay visible at any zoom.
class DebugDraw {
 public:
  virtual ~DebugDraw() = default;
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

/// Something a part of the core can draw, switched on and off by the user: the viewer lists it
/// in its overlay menu and binds its key, and the config's <default> names it `name` + "V".
struct DrawLayer {
  /// How a legend line's sample is drawn.
  enum class Mark { fill, outline, line, dot };
  /// One line of the viewer's legend for the layer: a sample of a colour it draws and what it
  /// means.
  struct Key {
    Mark mark = Mark::fill;
    Rgba colour;
    std::string label;
  };
  std::string name;   ///< e.g. "quadrants"; unique among all overlays, a C identifier.
  std::string label;  ///< For the viewer's menu, e.g. "Quadrants".
  char key = 0;       ///< Its keyboard shortcut: an upper-case letter no other overlay uses.
  /// Its legend lines; none: one line, the label, without a sample.
  std::vector<Key> keys = {};
};

/// Where a layer's shapes go in the scene's back-to-front order.
enum class DrawStage {
  map,    ///< over the grid's shading, under the obstacles
  cells,  ///< with the cell overlays, under the paths and the beam
  top,    ///< over everything but the robot
};

/// Which of a drawer's declared layers (by index into its list) are on.
class LayerSet {
 public:
  /// Whether layer `k` is on (false beyond the 64 a set holds).
  bool on(std::size_t k) const { return k < 64 && ((bits_ >> k) & 1u) != 0; }
  /// Switches layer `k` (< 64) on or off.
  void set(std::size_t k, bool value) {
    if (k >= 64) return;
    const std::uint64_t bit = std::uint64_t{1} << k;
    bits_ = value ? bits_ | bit : bits_ & ~bit;
  }
  /// Whether any layer is on.
  bool any() const { return bits_ != 0; }

 private:
  std::uint64_t bits_ = 0;
};

}  // namespace scout
