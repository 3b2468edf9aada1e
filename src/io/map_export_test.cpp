// The occupancy map export (docs/formats.md#occupancy-map-export): the PGM's pixels and the YAML's
// origin and resolution against the grid, a round trip through Scout's own map loader, and a
// small map_server reader written here from the format's rules alone.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "core/sim/simulation.h"
#include "io/map.h"
#include "io/map_yaml.h"

namespace scout::io {
namespace {

namespace fs = std::filesystem;

/// A lidar run in a cluttered 12 × 9 world, long enough to see most of it.
std::unique_ptr<Simulation> lidar_run() {
  auto s = std::make_shared<ScenarioSpec>();
  s->environment.name = "export";
  s->environment.width = 12;
  s->environment.height = 9;
  s->environment.obstacles = {{{{3, 3}, {4.3, 3}, {4.3, 4.1}, {3, 4.1}}, true},
                              {{{7, 5}, {9.5, 6}, {7.5, 7.5}}, false}};
  s->start = {{1.5, 1.5}, 0.3};
  s->robot.width = 0.4;
  s->robot.height = 0.3;
  s->robot.move_rate = 1.0;
  s->robot.turn_rate = degrees_to_radians(90);
  s->robot.noise = 0.01;
  s->robot.turn_noise = 0.01;
  s->grid = {0.4, 0.2, 0.5};
  s->lidar_beams = 90;
  s->lidar.max_range = 5.0;
  s->occupancy_cell = 0.25;
  s->runtime = 20;
  s->stuck_time = 1e6;
  const auto env = build_environment(s->environment);
  auto sim = std::make_unique<Simulation>(s, env, 4);
  while (!sim->finished()) sim->step();
  return sim;
}

/// A P5 image: width, height, and the pixels top row first.
struct Pgm {
  int width = 0, height = 0;
  std::string pixels;
};

/// Reads a binary PGM the way the format defines it: magic, whitespace-separated width, height
/// and maxval with '#' comments to the end of a line, one whitespace byte, then the raster.
Pgm read_pgm(const std::string& bytes) {
  std::size_t at = 0;
  const auto skip = [&] {
    for (;;) {
      while (at < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
      if (at < bytes.size() && bytes[at] == '#') {
        while (at < bytes.size() && bytes[at] != '\n') ++at;
      } else {
        return;
      }
    }
  };
  const auto number = [&] {
    skip();
    int v = 0;
    while (at < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[at]))) {
      v = v * 10 + (bytes[at++] - '0');
    }
    return v;
  };
  Pgm p;
  EXPECT_EQ(bytes.substr(0, 2), "P5");
  at = 2;
  p.width = number();
  p.height = number();
  EXPECT_EQ(number(), 255);
  ++at;  // the single whitespace byte
  p.pixels = bytes.substr(at);
  EXPECT_EQ(p.pixels.size(), static_cast<std::size_t>(p.width) * p.height);
  return p;
}

TEST(MapExport, PixelsAndYamlMatchTheGrid) {
  const auto sim = lidar_run();
  const OccupancyGrid& g = sim->behaviour().occupancy();
  const ExportWindow w = export_window(g);
  const Pgm pgm = read_pgm(occupancy_pgm(g));
  ASSERT_EQ(pgm.width, w.columns);
  ASSERT_EQ(pgm.height, w.rows);
  int counts[3] = {0, 0, 0};
  for (int r = 0; r < pgm.height; ++r) {
    for (int c = 0; c < pgm.width; ++c) {
      const auto v =
          static_cast<unsigned char>(pgm.pixels[static_cast<std::size_t>(r) * pgm.width + c]);
      const CellClass k = g.classify(w.i0 + c, w.j0 + w.rows - 1 - r);
      const int want = k == CellClass::occupied ? 0 : k == CellClass::free ? 254 : 205;
      ASSERT_EQ(v, want) << r << "," << c;
      ++counts[static_cast<int>(k)];
    }
  }
  EXPECT_GT(counts[1], 500);  // free
  EXPECT_GT(counts[2], 100);  // occupied
  // The window is tight: every border row and column holds a known cell.
  bool left = false, right = false, bottom = false, top = false;
  for (int j = w.j0; j < w.j0 + w.rows; ++j) {
    left |= g.known(w.i0, j);
    right |= g.known(w.i0 + w.columns - 1, j);
  }
  for (int i = w.i0; i < w.i0 + w.columns; ++i) {
    bottom |= g.known(i, w.j0);
    top |= g.known(i, w.j0 + w.rows - 1);
  }
  EXPECT_TRUE(left && right && bottom && top);
  const std::string yaml = occupancy_yaml(g, "m.pgm");
  const double x0 = g.anchor().x + w.i0 * 0.25, y0 = g.anchor().y + w.j0 * 0.25;
  std::ostringstream want;
  want << "image: m.pgm\nresolution: 0.25\norigin: [" << x0 << ", " << y0
       << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n\n";
  // Anchored at the environment's extent grown by half: (−6, −4.5), so both are quarters.
  EXPECT_EQ(yaml, want.str());
}

class MapExportFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("scout-export-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(MapExportFiles, LoadsBackAsAnEnvironmentWithTheSamePixelClasses) {
  const auto sim = lidar_run();
  const OccupancyGrid& g = sim->behaviour().occupancy();
  const std::string prefix = (dir_ / "run").string();
  write_map(prefix, *sim);
  ASSERT_TRUE(fs::exists(prefix + ".json"));
  const ExportWindow w = export_window(g);
  for (const UnknownPixels unknown : {UnknownPixels::obstacle, UnknownPixels::free}) {
    const ObstacleBitmap m = load_map(prefix + ".yaml", unknown);
    ASSERT_EQ(m.columns, w.columns);
    ASSERT_EQ(m.rows, w.rows);
    EXPECT_EQ(m.resolution, 0.25);
    EXPECT_EQ(m.origin.x, g.anchor().x + w.i0 * 0.25);
    EXPECT_EQ(m.origin.y, g.anchor().y + w.j0 * 0.25);
    for (int b = 0; b < m.rows; ++b) {
      for (int i = 0; i < m.columns; ++i) {
        const CellClass k = g.classify(w.i0 + i, w.j0 + b);
        const bool obstacle = k == CellClass::occupied ||
                              (k == CellClass::unknown && unknown == UnknownPixels::obstacle);
        ASSERT_EQ(m.at(i, b), obstacle) << i << "," << b;
      }
    }
  }
}

TEST_F(MapExportFiles, AMapServerReaderAcceptsIt) {
  const auto sim = lidar_run();
  const OccupancyGrid& g = sim->behaviour().occupancy();
  const std::string prefix = (dir_ / "robot map").string();
  write_map(prefix, *sim);
  // map_server's YAML: "key: value" lines; image relative to the YAML's folder.
  std::ifstream in(prefix + ".yaml");
  std::map<std::string, std::string> keys;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const auto colon = line.find(": ");
    ASSERT_NE(colon, std::string::npos) << line;
    keys[line.substr(0, colon)] = line.substr(colon + 2);
  }
  for (const char* k :
       {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}) {
    ASSERT_TRUE(keys.count(k)) << k;
  }
  EXPECT_EQ(keys["image"], "robot map.pgm");
  EXPECT_EQ(keys["negate"], "0");
  const double occupied_thresh = std::stod(keys["occupied_thresh"]);
  const double free_thresh = std::stod(keys["free_thresh"]);
  const double resolution = std::stod(keys["resolution"]);
  double ox = 0, oy = 0, oyaw = 1;
  ASSERT_EQ(std::sscanf(keys["origin"].c_str(), "[%lf, %lf, %lf]", &ox, &oy, &oyaw), 3);
  EXPECT_EQ(oyaw, 0.0);
  std::ifstream image(dir_ / keys["image"], std::ios::binary);
  ASSERT_TRUE(image.good());
  const Pgm pgm = read_pgm(std::string(std::istreambuf_iterator<char>(image), {}));
  const ExportWindow w = export_window(g);
  EXPECT_EQ(resolution, g.cell_size());
  EXPECT_NEAR(ox, g.anchor().x + w.i0 * g.cell_size(), 1e-12);
  EXPECT_NEAR(oy, g.anchor().y + w.j0 * g.cell_size(), 1e-12);
  // Trinary: p = (255 − v)/255; occupied above occupied_thresh, free below free_thresh. The
  // image's bottom row is at the origin.
  for (int r = 0; r < pgm.height; ++r) {
    for (int c = 0; c < pgm.width; ++c) {
      const double v =
          static_cast<unsigned char>(pgm.pixels[static_cast<std::size_t>(r) * pgm.width + c]);
      const double p = (255.0 - v) / 255.0;
      const CellClass seen = p > occupied_thresh ? CellClass::occupied
                             : p < free_thresh   ? CellClass::free
                                                 : CellClass::unknown;
      ASSERT_EQ(seen, g.classify(w.i0 + c, w.j0 + pgm.height - 1 - r)) << r << "," << c;
    }
  }
}

}  // namespace
}  // namespace scout::io
