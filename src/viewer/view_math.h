#pragma once

#include "core/geometry/vec2.h"

namespace scout::viewer {

/// A rectangle of pixels: left and top edges from the window's top-left corner, y down.
struct PixelRect {
  double x = 0.0;
  double y = 0.0;
  double width = 0.0;
  double height = 0.0;
  friend constexpr bool operator==(const PixelRect&, const PixelRect&) = default;
};

/// Whether the interiors of two pixel rectangles meet (touching edges do not; an empty rectangle
/// meets nothing).
bool overlaps(const PixelRect& a, const PixelRect& b);

/// The side a floating panel (debug, graph) stands on so it does not hide the robot: given the
/// panel's rectangle on the left and on the right of the window, the side it is on now and the
/// robot's pixel box, true for the right. It stays where it is unless it covers the robot there
/// and would not on the other side.
bool panel_on_right(bool on_right, const PixelRect& left, const PixelRect& right,
                    const PixelRect& robot);

/// The largest rectangle of the world's aspect ratio (world_width : world_height) that fits in a
/// window of window_width × window_height pixels, centred, the rest left as letterbox bars.
/// An empty window (either side ≤ 0) gives an empty rectangle.
PixelRect fit_aspect(double window_width, double window_height, double world_width,
                     double world_height);

/// A window's size in pixels.
struct WindowSize {
  int width = 0;
  int height = 0;
  friend constexpr bool operator==(const WindowSize&, const WindowSize&) = default;
};

/// The window for a requested <display> size within the largest the display and the GL
/// implementation support (`limit`): the request when it fits, else scaled down by one factor
/// (keeping its aspect ratio, each side at least 1 pixel) to fit. A limit side ≤ 0 is unknown
/// and does not constrain.
WindowSize clamp_window(WindowSize requested, WindowSize limit);

/// What the user did to the view: a zoom factor about the world's centre (1 = the whole world
/// fits) and a pan, in world units, of the point shown at the viewport's centre.
struct Camera {
  double zoom = 1.0;
  Vec2 pan;

  static constexpr double kMinZoom = 0.25;
  static constexpr double kMaxZoom = 64.0;
  /// Multiplies the zoom by `factor` (clamped to [kMinZoom, kMaxZoom]) keeping the world point
  /// under `anchor` where it is on screen.
  void zoom_about(double factor, Vec2 anchor, Vec2 world_centre);
};

/// The affine map from world coordinates (x right, y up) to window pixels (x right, y down) for a
/// world [lower_left, lower_left + (world_width, world_height)] shown in `viewport` through
/// `camera`.
class WorldToPixel {
 public:
  WorldToPixel(const PixelRect& viewport, double world_width, double world_height,
               const Camera& camera = {}, Vec2 lower_left = {});

  /// The pixel position (fractional; pixel (c, r) covers [c, c+1) × [r, r+1)) of a world point.
  Vec2 to_pixel(Vec2 world) const {
    return {origin_.x + (world.x - centre_.x) * scale_, origin_.y - (world.y - centre_.y) * scale_};
  }
  /// The world point at a pixel position (the inverse of to_pixel).
  Vec2 to_world(Vec2 pixel) const {
    return {centre_.x + (pixel.x - origin_.x) / scale_, centre_.y - (pixel.y - origin_.y) / scale_};
  }
  /// Pixels per world unit.
  double scale() const { return scale_; }

 private:
  Vec2 origin_;  ///< The viewport's centre, pixels.
  Vec2 centre_;  ///< The world point shown there.
  double scale_ = 1.0;
};

}  // namespace scout::viewer
