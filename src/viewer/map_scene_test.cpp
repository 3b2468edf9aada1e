// Map worlds in the viewer: the bitmap drawn as texture tiles in the map's frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/random/rng.h"
#include "core/world/environment.h"
#include "io/config.h"
#include "viewer/recording_canvas.h"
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

/// Checks that the tiles cover the map's extent exactly and that each tile pixel is opaque
/// exactly when the bitmap pixel under its centre, found from world coordinates, is an obstacle.
void expect_tiles_show_the_bitmap(const ObstacleBitmap& m, const SceneCache& cache) {
  double area = 0;
  std::size_t opaque = 0;
  for (const MapTile& t : cache.map_tiles) {
    ASSERT_LE(t.columns, kMapTileSide);
    ASSERT_LE(t.rows, kMapTileSide);
    ASSERT_EQ(t.rgba.size(), 4u * static_cast<std::size_t>(t.columns * t.rows));
    area += (t.hi.x - t.lo.x) * (t.hi.y - t.lo.y);
    const double px = (t.hi.x - t.lo.x) / t.columns, py = (t.hi.y - t.lo.y) / t.rows;
    for (int y = 0; y < t.rows; ++y) {
      for (int x = 0; x < t.columns; ++x) {
        // Image rows run top down: row y's centre is y + ½ pixels below the tile's top edge.
        const Vec2 centre{t.lo.x + (x + 0.5) * px, t.hi.y - (y + 0.5) * py};
        const bool obstacle =
            m.at(static_cast<int>(std::floor((centre.x - m.origin.x) / m.resolution)),
                 static_cast<int>(std::floor((centre.y - m.origin.y) / m.resolution)));
        const std::uint8_t* rgba = &t.rgba[4 * static_cast<std::size_t>(y * t.columns + x)];
        ASSERT_EQ(rgba[3], obstacle ? 255 : 0) << "tile pixel " << x << "," << y;
        ASSERT_EQ(rgba[0] & rgba[1] & rgba[2], 255);
        opaque += obstacle;
      }
    }
  }
  EXPECT_EQ(area, m.width() * m.height());
  EXPECT_EQ(opaque, m.obstacle_pixels());
}

TEST(MapScene, TilesShowExactlyTheObstaclePixels) {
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
    ASSERT_EQ(cache.map_tiles.size(), 1u);
    expect_tiles_show_the_bitmap(*m, cache);
    if (HasFailure()) return;
  }
}

TEST(MapScene, ALargeMapIsCutIntoTilesATextureCanHold) {
  // 4100 × 3 and 3 × 4100 pixels: two tiles each, the second 4 pixels wide (high).
  for (const bool wide : {true, false}) {
    const int w = wide ? kMapTileSide + 4 : 3, h = wide ? 3 : kMapTileSide + 4;
    const auto m = bitmap(w, h, 0.5, {-100, 7}, {0, 5, w * h - 1, w * h / 2});
    const Environment env(m->origin, m->width(), m->height(), {}, m);
    const SceneCache cache(env);
    ASSERT_EQ(cache.map_tiles.size(), 2u);
    EXPECT_EQ(wide ? cache.map_tiles[1].columns : cache.map_tiles[1].rows, 4);
    EXPECT_EQ(cache.map_tiles[0].lo, m->origin);
    expect_tiles_show_the_bitmap(*m, cache);
  }
}

TEST(MapScene, AKnownPixelIsDrawnAtItsWorldPosition) {
  // 20 × 20 pixels of 1 unit at (−10, −10); the image's top row, fourth column is bitmap pixel
  // (3, 19), which covers [−7, −6] × [9, 10].
  const auto m = bitmap(20, 20, 1.0, {-10, -10}, {19 * 20 + 3});
  const Environment env(m->origin, m->width(), m->height(), {}, m);
  const SceneCache cache(env);
  ASSERT_EQ(cache.map_tiles.size(), 1u);
  const MapTile& tile = cache.map_tiles[0];
  EXPECT_EQ(tile.lo, (Vec2{-10, -10}));
  EXPECT_EQ(tile.hi, (Vec2{10, 10}));
  // The tile's image, top row first, has the pixel where the map's image has it.
  for (int k = 0; k < 400; ++k) {
    EXPECT_EQ(tile.rgba[4 * static_cast<std::size_t>(k) + 3], k == 3 ? 255 : 0) << k;
  }
  // In a 200 × 200 viewport the map fills the view: its top-left corner (−10, 10) at pixel
  // (0, 0), the pixel's top-left corner (−7, 10) at (30, 0), the centre (0, 0) in the middle.
  const WorldToPixel to_pixel(PixelRect{0, 0, 200, 200}, 20, 20, Camera{}, {-10, -10});
  EXPECT_EQ(to_pixel.to_pixel({-10, 10}), (Vec2{0, 0}));
  EXPECT_EQ(to_pixel.to_pixel({-7, 10}), (Vec2{30, 0}));
  EXPECT_EQ(to_pixel.to_pixel({0, 0}), (Vec2{100, 100}));
}

TEST(MapScene, TheSceneDrawsTheMapAsItsTilesAndAddedPolygonsAsPolygons) {
  const io::Config config =
      io::load_config(std::string(SCOUT_SOURCE_DIR) + "/configs/maps/office.xml");
  const auto spec = std::make_shared<const ScenarioSpec>(config.scenario);
  const auto env = build_environment(spec->environment);
  ASSERT_NE(env->map(), nullptr);
  ASSERT_EQ(env->configured_obstacles(), 2u);  // the two beacons
  SimController c(spec, env, 0);
  const SceneCache cache(*env);
  OverlaySet on;
  on.set(Overlay::obstacles, true);
  on.set(Overlay::beacons, true);
  RecordingCanvas canvas;
  draw_world(c, on, cache, canvas);
  // One map shape over the extent, in the obstacle colour; the beacons as triangles; the walls
  // (the four polygons just outside) as triangles too; nothing else.
  const auto maps = std::count_if(canvas.shapes.begin(), canvas.shapes.end(),
                                  [](const auto& s) { return s.kind == "map"; });
  EXPECT_EQ(maps, 1);
  const RecordingCanvas::Shape& map = canvas.shapes.front();
  ASSERT_EQ(map.kind, "map");
  EXPECT_EQ(map.colour, palette::kObstacle);
  EXPECT_EQ(map.points[0], env->lower_left());
  EXPECT_EQ(map.points[1], env->upper_right());
  std::size_t beacon_triangles = 0, wall_triangles = 0;
  for (std::size_t k = 0; k < env->obstacles().size(); ++k) {
    (env->obstacles()[k].beacon ? beacon_triangles : wall_triangles) += cache.triangles[k].size();
  }
  EXPECT_EQ(canvas.count(palette::kBeacon), beacon_triangles);
  EXPECT_EQ(canvas.count(palette::kObstacle), 1 + wall_triangles);
  EXPECT_EQ(canvas.shapes.size(), 1 + beacon_triangles + wall_triangles);
}

}  // namespace
}  // namespace scout::viewer
