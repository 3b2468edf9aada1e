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

void ViewerSession::apply(const KeyBinding& b) {
  const double pan = kPanStep * std::max(world_width_, world_height_) / camera_.zoom;
  const Vec2 centre = world_centre();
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
      camera_.zoom_about(kZoomStep, centre + camera_.pan, centre);
      break;
    case Action::zoom_out:
      camera_.zoom_about(1 / kZoomStep, centre + camera_.pan, centre);
      break;
    case Action::pan_left:
      camera_.pan.x -= pan;
      break;
    case Action::pan_right:
      camera_.pan.x += pan;
      break;
    case Action::pan_up:
      camera_.pan.y += pan;
      break;
    case Action::pan_down:
      camera_.pan.y -= pan;
      break;
    case Action::reset_view:
      camera_ = Camera{};
      break;
    case Action::quit:
      quit_ = true;
      break;
  }
}

void ViewerSession::press(int key) {
  if (const auto b = binding_for_key(key)) apply(*b);
}

}  // namespace scout::viewer
