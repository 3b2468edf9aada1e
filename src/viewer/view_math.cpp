#include "viewer/view_math.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace scout::viewer {

bool overlaps(const PixelRect& a, const PixelRect& b) {
  if (!(a.width > 0 && a.height > 0 && b.width > 0 && b.height > 0)) return false;
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

bool panel_on_right(bool on_right, const PixelRect& left, const PixelRect& right,
                    const PixelRect& robot) {
  const PixelRect& here = on_right ? right : left;
  const PixelRect& there = on_right ? left : right;
  return overlaps(here, robot) && !overlaps(there, robot) ? !on_right : on_right;
}

PixelRect fit_aspect(double window_width, double window_height, double world_width,
                     double world_height) {
  if (window_width <= 0 || window_height <= 0 || world_width <= 0 || world_height <= 0) return {};
  // Compare the aspect ratios by cross-multiplying: the window is wider than the world when
  // W/H > w/h. Then the height is the limit and bars go left and right; else top and bottom.
  if (window_width * world_height > world_width * window_height) {
    const double width = window_height * world_width / world_height;
    return {(window_width - width) / 2, 0.0, width, window_height};
  }
  const double height = window_width * world_height / world_width;
  return {0.0, (window_height - height) / 2, window_width, height};
}

void Camera::zoom_about(double factor, Vec2 anchor, Vec2 world_centre) {
  const double next = std::clamp(zoom * factor, kMinZoom, kMaxZoom);
  // The point shown at the viewport's centre is c = world_centre + pan; a world point a sits at
  // (a − c)·s·zoom from it. Keeping that offset fixed while zoom becomes next gives
  // c' = a − (a − c)·zoom/next.
  const Vec2 c{world_centre.x + pan.x, world_centre.y + pan.y};
  const double k = zoom / next;
  const Vec2 c2{anchor.x - (anchor.x - c.x) * k, anchor.y - (anchor.y - c.y) * k};
  pan = {c2.x - world_centre.x, c2.y - world_centre.y};
  zoom = next;
}

WorldToPixel::WorldToPixel(const PixelRect& viewport, double world_width, double world_height,
                           const Camera& camera, Vec2 lower_left)
    : origin_{viewport.x + viewport.width / 2, viewport.y + viewport.height / 2},
      centre_{lower_left.x + world_width / 2 + camera.pan.x,
              lower_left.y + world_height / 2 + camera.pan.y},
      scale_(world_width > 0 ? viewport.width / world_width * camera.zoom : 1.0) {}

WindowSize clamp_window(WindowSize requested, WindowSize limit) {
  const bool wide = limit.width > 0 && requested.width > limit.width;
  const bool tall = limit.height > 0 && requested.height > limit.height;
  if (!wide && !tall) return requested;
  // In integers, so a side that fits exactly is not lost to rounding: the side whose limit
  // binds tighter (limit / requested smaller) takes its limit, the other scales with it.
  const std::int64_t rw = requested.width, rh = requested.height;
  const std::int64_t lw = limit.width, lh = limit.height;
  const bool width_binds = wide && (!tall || lw * rh <= lh * rw);
  const auto at_least_one = [](std::int64_t v) {
    return static_cast<int>(std::max<std::int64_t>(1, v));
  };
  if (width_binds) return {limit.width, at_least_one(rh * lw / rw)};
  return {at_least_one(rw * lh / rh), limit.height};
}

}  // namespace scout::viewer
