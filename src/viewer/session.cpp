#include "viewer/session.h"

#include <algorithm>

namespace scout::viewer {

ViewerSession::ViewerSession(SimController controller, OverlaySet overlays, double world_width,
                             double world_height, Vec2 lower_left)
    : controller_(std::move(controller)),
      overlays_(overlays),
      world_width_(world_width),
      world_height_(world_height),
      lower_left_(lower_left) {}

bool apply_camera(Action action, Camera& camera, double world_width, double world_height,
                  Vec2 centre) {
  const double pan = ViewerSession::kPanStep * std::max(world_width, world_height) / camera.zoom;
  switch (action) {
    case Action::zoom_in:
      camera.zoom_about(ViewerSession::kZoomStep, centre + camera.pan, centre);
      return true;
    case Action::zoom_out:
      camera.zoom_about(1 / ViewerSession::kZoomStep, centre + camera.pan, centre);
      return true;
    case Action::pan_left:
      camera.pan.x -= pan;
      return true;
    case Action::pan_right:
      camera.pan.x += pan;
      return true;
    case Action::pan_up:
      camera.pan.y += pan;
      return true;
    case Action::pan_down:
      camera.pan.y -= pan;
      return true;
    case Action::reset_view:
      camera = Camera{};
      return true;
    default:
      return false;
  }
}

void ViewerSession::apply(const KeyBinding& b) {
  if (apply_camera(b.action, camera_, world_width_, world_height_, world_centre())) return;
  switch (b.action) {
    case Action::toggle_pause:
      controller_.toggle_pause();
      break;
    case Action::single_step:
      controller_.single_step();
      break;
    case Action::restart:
      controller_.restart();
      break;
    case Action::next_test:
      controller_.next_test();
      break;
    case Action::set_speed:
      controller_.set_speed(b.speed);
      break;
    case Action::toggle_overlay:
      overlays_.toggle(b.overlay);
      break;
    case Action::screenshot:
      screenshot_ = true;
      break;
    case Action::export_map:
      map_export_ = true;
      break;
    case Action::zoom_in:
    case Action::zoom_out:
    case Action::pan_left:
    case Action::pan_right:
    case Action::pan_up:
    case Action::pan_down:
    case Action::reset_view:
      break;  // apply_camera's
    case Action::quit:
      quit_ = true;
      break;
  }
}

void ViewerSession::press(int key) {
  if (const auto b = binding_for_key(key)) apply(*b);
}

}  // namespace scout::viewer
