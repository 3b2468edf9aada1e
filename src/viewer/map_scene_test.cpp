// Map worlds in the viewer: the bitmap drawn as rectangles in the map's frame.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "core/random/rng.h"
#include "core/world/environment.h"
#include "viewer/scene.h"
#include "viewer/view_math.h"

namespace scout::viewer {
namespace {

std::shared_ptr<const ObstacleBitmap> bitmap(int w, int h, double r, Vec2 origin,
                                             const std::vector<int>& obstacles_bottom_up) {
  ObstacleBitmap m;
  m.columns = w;
  m.rows = h;
  m.resolution = r;
  m.origin = origin;
  m.obstacle.assign(static_cast<std::size_t>(w * h), 0);
  for (int k : obstacles_bottom_up) m.obstacle[static_cast<std::size_t>(k)] = 1;
  return std::make_shared<const ObstacleBitmap>(std::move(m));
}

TEST(MapScene, RectanglesCoverExactlyTheObstaclePixels) {
  Rng rng(21, Stream::motion);
  for (int map = 0; map < 30; ++map) {
    const int w = 1 + static_cast<int>(rng.next_u32() % 40);
    const int h = 1 + static_cast<int>(rng.next_u32() % 40);
    std::vector<int> set;
    const double density = rng.uniform(0.05, 0.9);
    for (int k = 0; k < w * h; ++k) {
      if (rng.uniform(0, 1) < density) set.push_back(k);
    }
    const auto m = bitmap(w, h, 0.25, {-3, -5}, set);
    const Environment env(m->origin, m->width(), m->height(), {}, m);
    const SceneCache cache(env);
    double area = 0;
    for (const auto& r : cache.map_rects) {
      area += (r[1].x - r[0].x) * (r[1].y - r[0].y);
      // Every pixel of every rectangle is an obstacle pixel.
      for (double y = r[0].y + 0.125; y < r[1].y; y += 0.25) {
        for (double x = r[0].x + 0.125; x < r[1].x; x += 0.25) {
          ASSERT_TRUE(m->at(static_cast<int>((x + 3) / 0.25), static_cast<int>((y + 5) / 0.25)));
        }
      }
    }
    // Same area as the pixels and made only of them: no overlap, nothing missed.
    EXPECT_EQ(area, 0.0625 * static_cast<double>(set.size())) << "map " << map;
  }
}

TEST(MapScene, AKnownPixelIsDrawnAtItsWorldPosition) {
  // 20 × 20 pixels of 1 unit at (−10, −10); the image's top row, fourth column is bitmap pixel
  // (3, 19), which covers [−7, −6] × [9, 10].
  const auto m = bitmap(20, 20, 1.0, {-10, -10}, {19 * 20 + 3});
  const Environment env(m->origin, m->width(), m->height(), {}, m);
  const SceneCache cache(env);
  ASSERT_EQ(cache.map_rects.size(), 1u);
  EXPECT_EQ(cache.map_rects[0][0], (Vec2{-7, 9}));
  EXPECT_EQ(cache.map_rects[0][1], (Vec2{-6, 10}));
  // In a 200 × 200 viewport the map fills the view: its top-left corner (−10, 10) at pixel
  // (0, 0), the pixel's top-left corner (−7, 10) at (30, 0), the centre (0, 0) in the middle.
  const WorldToPixel to_pixel(PixelRect{0, 0, 200, 200}, 20, 20, Camera{}, {-10, -10});
  EXPECT_EQ(to_pixel.to_pixel({-10, 10}), (Vec2{0, 0}));
  EXPECT_EQ(to_pixel.to_pixel({-7, 10}), (Vec2{30, 0}));
  EXPECT_EQ(to_pixel.to_pixel({0, 0}), (Vec2{100, 100}));
}

}  // namespace
}  // namespace scout::viewer
