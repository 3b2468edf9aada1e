#pragma once

#include "viewer/controls.h"
#include "viewer/overlays.h"
#include "viewer/view_math.h"

namespace scout::viewer {

/// Carries out a zoom, pan or reset on `camera` over a world of that size whose centre is
/// `centre`, as keys do (docs/viewer.md); false for any other action.
bool apply_camera(Action action, Camera& camera, double world_width, double world_height,
                  Vec2 centre);

/// The viewer's state between frames, apart from the window: the test being run, the overlays
/// on, the camera, and what the user asked of the window (a screenshot, to quit). Keys and menu
/// items act on it through apply().
class ViewerSession {
 public:
  /// A session over the world [lower_left, lower_left + (world_width, world_height)].
  ViewerSession(SimController controller, OverlaySet overlays, double world_width,
                double world_height, Vec2 lower_left = {});

  /// Carries out one action (docs/viewer.md's controls: pause, step, speed, restart, next test,
  /// overlay toggles, zoom, pan, screenshot, quit).
  void apply(const KeyBinding& binding);
  /// The action bound to `key`, if any (see binding_for_key).
  void press(int key);

  SimController& controller() { return controller_; }
  const SimController& controller() const { return controller_; }
  OverlaySet& overlays() { return overlays_; }
  const OverlaySet& overlays() const { return overlays_; }
  Camera& camera() { return camera_; }
  const Camera& camera() const { return camera_; }
  /// The world point at the centre of the whole world (what zoom keys zoom about, after pan).
  Vec2 world_centre() const {
    return {lower_left_.x + world_width_ / 2, lower_left_.y + world_height_ / 2};
  }

  bool quit_requested() const { return quit_; }
  /// Whether a screenshot was asked for since the last call.
  bool take_screenshot_request() {
    const bool r = screenshot_;
    screenshot_ = false;
    return r;
  }

  /// Whether a map export was asked for since the last call.
  bool take_map_export_request() {
    const bool r = map_export_;
    map_export_ = false;
    return r;
  }

  /// Zoom keys multiply the zoom by this (or divide); arrow keys pan by this fraction of the
  /// world's larger side, divided by the zoom.
  static constexpr double kZoomStep = 1.25;
  static constexpr double kPanStep = 0.1;

 private:
  SimController controller_;
  OverlaySet overlays_;
  Camera camera_;
  double world_width_;
  double world_height_;
  Vec2 lower_left_;
  bool quit_ = false;
  bool screenshot_ = false;
  bool map_export_ = false;
};

}  // namespace scout::viewer
