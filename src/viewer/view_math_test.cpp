#include "viewer/view_math.h"

#include <gtest/gtest.h>

namespace scout::viewer {
namespace {

TEST(FitAspect, WiderWindowGetsBarsLeftAndRight) {
  // A 50 × 50 world in 1000 × 600: the height limits, 600 × 600 centred, 200-pixel bars.
  EXPECT_EQ(fit_aspect(1000, 600, 50, 50), (PixelRect{200, 0, 600, 600}));
  // A 70 × 35 world (2:1) in 900 × 300: 600 × 300, bars of 150.
  EXPECT_EQ(fit_aspect(900, 300, 70, 35), (PixelRect{150, 0, 600, 300}));
}

TEST(FitAspect, TallerWindowGetsBarsTopAndBottom) {
  EXPECT_EQ(fit_aspect(600, 1000, 50, 50), (PixelRect{0, 200, 600, 600}));
  // A 2:1 world in 800 × 800: 800 × 400, bars of 200 above and below.
  EXPECT_EQ(fit_aspect(800, 800, 70, 35), (PixelRect{0, 200, 800, 400}));
}

TEST(FitAspect, EqualAspectFillsTheWindow) {
  EXPECT_EQ(fit_aspect(800, 800, 50, 50), (PixelRect{0, 0, 800, 800}));
  EXPECT_EQ(fit_aspect(1400, 700, 70, 35), (PixelRect{0, 0, 1400, 700}));
}

TEST(FitAspect, EmptyWindowGivesEmptyRect) {
  EXPECT_EQ(fit_aspect(0, 600, 50, 50), PixelRect{});
  EXPECT_EQ(fit_aspect(800, -1, 50, 50), PixelRect{});
}

TEST(WorldToPixel, CornersAndCentreWithoutCamera) {
  const WorldToPixel m(PixelRect{200, 0, 600, 600}, 50, 50);
  EXPECT_DOUBLE_EQ(m.scale(), 12.0);
  // World (0, 0) is the viewport's bottom-left corner, (50, 50) its top-right: y flips.
  EXPECT_EQ(m.to_pixel({0, 0}), (Vec2{200, 600}));
  EXPECT_EQ(m.to_pixel({50, 50}), (Vec2{800, 0}));
  EXPECT_EQ(m.to_pixel({25, 25}), (Vec2{500, 300}));
  EXPECT_EQ(m.to_pixel({10, 40}), (Vec2{320, 120}));
}

TEST(WorldToPixel, ToWorldInvertsToPixel) {
  Camera cam;
  cam.zoom = 2.5;
  cam.pan = {3, -4};
  const WorldToPixel m(PixelRect{0, 100, 700, 350}, 70, 35, cam);
  for (Vec2 w : {Vec2{0, 0}, Vec2{70, 35}, Vec2{12.5, 30.25}}) {
    const Vec2 back = m.to_world(m.to_pixel(w));
    EXPECT_NEAR(back.x, w.x, 1e-12);
    EXPECT_NEAR(back.y, w.y, 1e-12);
  }
}

TEST(WorldToPixel, ZoomAndPanMoveTheCentre) {
  Camera cam;
  cam.zoom = 2;
  cam.pan = {5, 5};  // the viewport's centre shows world (30, 30)
  const WorldToPixel m(PixelRect{0, 0, 500, 500}, 50, 50, cam);
  EXPECT_DOUBLE_EQ(m.scale(), 20.0);
  EXPECT_EQ(m.to_pixel({30, 30}), (Vec2{250, 250}));
  EXPECT_EQ(m.to_pixel({31, 29}), (Vec2{270, 270}));
}

TEST(Camera, ZoomAboutKeepsTheAnchorInPlace) {
  const PixelRect vp{0, 0, 400, 400};
  const Vec2 centre{25, 25}, anchor{10, 37};
  Camera cam;
  const Vec2 before = WorldToPixel(vp, 50, 50, cam).to_pixel(anchor);
  cam.zoom_about(3, anchor, centre);
  EXPECT_DOUBLE_EQ(cam.zoom, 3);
  const Vec2 after = WorldToPixel(vp, 50, 50, cam).to_pixel(anchor);
  EXPECT_NEAR(after.x, before.x, 1e-9);
  EXPECT_NEAR(after.y, before.y, 1e-9);
}

TEST(Camera, ZoomIsClamped) {
  Camera cam;
  cam.zoom_about(1e6, {25, 25}, {25, 25});
  EXPECT_EQ(cam.zoom, Camera::kMaxZoom);
  cam.zoom_about(1e-9, {25, 25}, {25, 25});
  EXPECT_EQ(cam.zoom, Camera::kMinZoom);
}

TEST(Panels, OverlapIsOfInteriors) {
  const PixelRect a{10, 10, 100, 50};
  EXPECT_TRUE(overlaps(a, {50, 30, 10, 10}));    // inside
  EXPECT_TRUE(overlaps(a, {0, 0, 11, 11}));      // one pixel's corner
  EXPECT_FALSE(overlaps(a, {110, 10, 10, 10}));  // touching the right edge
  EXPECT_FALSE(overlaps(a, {10, 60, 10, 10}));   // touching the bottom edge
  EXPECT_FALSE(overlaps(a, {50, 30, 0, 10}));    // empty
  // Brute force over a lattice of boxes: overlap iff some pixel centre lies in both.
  for (int x = 0; x < 130; x += 7) {
    for (int y = 0; y < 70; y += 5) {
      const PixelRect b{double(x), double(y), 9, 6};
      bool shared = false;
      for (int px = 0; px < 140 && !shared; ++px)
        for (int py = 0; py < 80 && !shared; ++py) {
          const double cx = px + 0.5, cy = py + 0.5;
          shared = cx > a.x && cx < a.x + a.width && cy > a.y && cy < a.y + a.height && cx > b.x &&
                   cx < b.x + b.width && cy > b.y && cy < b.y + b.height;
        }
      EXPECT_EQ(overlaps(a, b), shared) << x << "," << y;
      EXPECT_EQ(overlaps(b, a), shared);
    }
  }
}

TEST(Panels, MoveAsideOnlyWhenTheyHideTheRobotAndTheOtherSideWouldNot) {
  const PixelRect left{10, 10, 300, 200}, right{490, 10, 300, 200};
  const PixelRect robot_left{40, 70, 30, 30}, robot_right{600, 70, 30, 30},
      robot_middle{400, 400, 30, 30}, robot_both{300, 100, 200, 30};
  EXPECT_FALSE(panel_on_right(false, left, right, robot_middle));
  EXPECT_TRUE(panel_on_right(true, left, right, robot_middle));  // stays: no flicker back
  EXPECT_TRUE(panel_on_right(false, left, right, robot_left));
  EXPECT_TRUE(panel_on_right(true, left, right, robot_left));
  EXPECT_FALSE(panel_on_right(true, left, right, robot_right));
  EXPECT_FALSE(panel_on_right(false, left, right, robot_both));  // hidden either way: stays
  EXPECT_TRUE(panel_on_right(true, left, right, robot_both));
}

}  // namespace
}  // namespace scout::viewer

namespace scout::viewer {
namespace {

TEST(ClampWindow, FitsTheLimitKeepingTheAspectRatio) {
  // Within the limit (or with an unknown limit side): unchanged.
  EXPECT_EQ(clamp_window({800, 600}, {1280, 1024}), (WindowSize{800, 600}));
  EXPECT_EQ(clamp_window({1280, 1024}, {1280, 1024}), (WindowSize{1280, 1024}));
  EXPECT_EQ(clamp_window({20000, 500}, {0, 0}), (WindowSize{20000, 500}));
  // One factor for both sides, the tighter one: 1280 / 20000 = 0.064 here.
  EXPECT_EQ(clamp_window({20000, 10000}, {1280, 1024}), (WindowSize{1280, 640}));
  // 1024 / 20000 = 0.0512 is tighter than 1280 / 20000.
  EXPECT_EQ(clamp_window({20000, 20000}, {1280, 1024}), (WindowSize{1024, 1024}));
  // Only the height is too large: 1024 / 4096 = 0.25.
  EXPECT_EQ(clamp_window({1000, 4096}, {1280, 1024}), (WindowSize{250, 1024}));
  // A side never drops below one pixel.
  EXPECT_EQ(clamp_window({100000, 10}, {1000, 1000}), (WindowSize{1000, 1}));
  // The GL limit alone (the screen unknown).
  EXPECT_EQ(clamp_window({40000, 30000}, {16384, 0}), (WindowSize{16384, 12288}));
}

}  // namespace
}  // namespace scout::viewer
