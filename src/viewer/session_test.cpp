#include "viewer/session.h"

#include <gtest/gtest.h>

#include "io/config.h"

namespace scout::viewer {
namespace {

class Session : public ::testing::Test {
 protected:
  Session() : config_(io::load_config(std::string(SCOUT_SOURCE_DIR) + "/configs/example.xml")) {
    spec_ = std::make_shared<const ScenarioSpec>(config_.scenario);
    env_ = build_environment(spec_->environment);
  }
  ViewerSession make() {
    return ViewerSession(SimController(spec_, env_, 0),
                         OverlaySet::from_config(config_.display.overlays), 50, 50);
  }
  io::Config config_;
  std::shared_ptr<const ScenarioSpec> spec_;
  std::shared_ptr<const Environment> env_;
};

TEST_F(Session, KeysControlTheRun) {
  ViewerSession s = make();
  s.press(kKeySpace);
  EXPECT_TRUE(s.controller().paused());
  s.press('S');
  s.press('S');
  EXPECT_EQ(s.controller().sim().metrics().steps, 2u);
  s.press('3');
  EXPECT_EQ(s.controller().speed(), Speed::x5);
  s.press('5');
  EXPECT_EQ(s.controller().speed(), Speed::max);
  s.press(kKeyF5);
  EXPECT_EQ(s.controller().sim().metrics().steps, 0u);
  EXPECT_TRUE(s.controller().paused());  // restart keeps the pause
  s.press('N');
  EXPECT_EQ(s.controller().test_index(), 1u);
  s.press(kKeySpace);
  EXPECT_FALSE(s.controller().paused());
  EXPECT_FALSE(s.quit_requested());
  s.press(kKeyEscape);
  EXPECT_TRUE(s.quit_requested());
}

TEST_F(Session, OverlayKeysToggleEvenWhilePaused) {
  ViewerSession s = make();
  s.press(kKeySpace);
  const bool robot = s.overlays().on(Overlay::robot);
  s.press('R');
  EXPECT_EQ(s.overlays().on(Overlay::robot), !robot);
  s.press('G');
  s.press('G');
  s.press('R');
  EXPECT_EQ(s.overlays(), OverlaySet::from_config(config_.display.overlays));
  s.press('7');  // unbound: nothing changes
  EXPECT_EQ(s.overlays(), OverlaySet::from_config(config_.display.overlays));
}

TEST_F(Session, ZoomPanResetAndScreenshot) {
  ViewerSession s = make();
  s.press('=');
  EXPECT_DOUBLE_EQ(s.camera().zoom, ViewerSession::kZoomStep);
  EXPECT_EQ(s.camera().pan, (Vec2{0, 0}));  // about the centre shown: it stays
  s.press(kKeyRight);
  s.press(kKeyUp);
  EXPECT_DOUBLE_EQ(s.camera().pan.x, 50 * ViewerSession::kPanStep / ViewerSession::kZoomStep);
  EXPECT_DOUBLE_EQ(s.camera().pan.y, 50 * ViewerSession::kPanStep / ViewerSession::kZoomStep);
  const Vec2 pan = s.camera().pan;
  s.press('-');
  EXPECT_DOUBLE_EQ(s.camera().zoom, 1.0);
  EXPECT_NEAR(s.camera().pan.x, pan.x, 1e-12);  // zooming about the shown centre keeps it
  s.press(kKeyLeft);
  s.press(kKeyDown);
  EXPECT_NEAR(s.camera().pan.x, pan.x - 5, 1e-12);
  s.press('0');
  EXPECT_EQ(s.camera().zoom, 1.0);
  EXPECT_EQ(s.camera().pan, (Vec2{0, 0}));
  EXPECT_FALSE(s.take_screenshot_request());
  s.press(kKeyF12);
  EXPECT_TRUE(s.take_screenshot_request());
  EXPECT_FALSE(s.take_screenshot_request());
  EXPECT_FALSE(s.take_map_export_request());
  s.press('X');
  EXPECT_TRUE(s.take_map_export_request());
  EXPECT_FALSE(s.take_map_export_request());
  EXPECT_FALSE(s.take_screenshot_request());
}

}  // namespace
}  // namespace scout::viewer
