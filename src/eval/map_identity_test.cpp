// A map world's part of a batch's configuration identity (docs/evaluation.md).
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "eval/batch.h"
#include "io/suite.h"

namespace scout {
namespace {

io::Suite suite_with(std::shared_ptr<const ObstacleBitmap> map) {
  io::Suite s;
  s.name = "maps";
  EnvironmentSpec e;
  e.name = "lab";
  if (map) {
    e.origin = map->origin;
    e.width = map->width();
    e.height = map->height();
    e.map = map;
  }
  s.environments.push_back(e);
  s.strategies.push_back({"random-walk", {}});
  return s;
}

std::shared_ptr<const ObstacleBitmap> bitmap(Vec2 origin, int obstacle_pixel) {
  ObstacleBitmap m;
  m.columns = m.rows = 4;
  m.resolution = 0.5;
  m.origin = origin;
  m.obstacle.assign(16, 0);
  m.obstacle[static_cast<std::size_t>(obstacle_pixel)] = 1;
  return std::make_shared<const ObstacleBitmap>(std::move(m));
}

TEST(MapIdentity, PixelsOriginAndStartEnterOnlyForMapWorlds) {
  const std::string polygon = eval::configuration_text(suite_with(nullptr));
  EXPECT_EQ(polygon.find(" map "), std::string::npos);
  EXPECT_EQ(polygon.find(" start "), std::string::npos);
  const std::string a = eval::configuration_text(suite_with(bitmap({-1, -1}, 5)));
  EXPECT_NE(a.find(" map 4x4 pixels 0.5 origin -1,-1 fnv1a "), std::string::npos) << a;
  EXPECT_NE(eval::configuration_text(suite_with(bitmap({-1, -1}, 6))), a);  // one pixel moved
  EXPECT_NE(eval::configuration_text(suite_with(bitmap({-1, 0}, 5))), a);   // the frame moved
  io::Suite with_start = suite_with(bitmap({-1, -1}, 5));
  with_start.environments[0].start = Pose{{0.25, 0.5}, 0.0};
  EXPECT_NE(eval::configuration_text(with_start).find(" start 0.25,0.5,0\n"), std::string::npos);
}

}  // namespace
}  // namespace scout
