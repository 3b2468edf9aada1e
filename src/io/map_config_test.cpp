// Map environments in configs and suites (docs/config.md, "Map environments").
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "core/sim/simulation.h"
#include "io/config.h"
#include "io/suite.h"
#include "io/trace.h"

namespace scout::io {
namespace {

namespace fs = std::filesystem;

/// A config whose environment element is `environment` (line 3) and whose robot, 1 × 1, starts
/// at `start` (line 5).
std::string config_text(const std::string& environment,
                        const std::string& start = "<start><vertex x=\"-8\" y=\"-8\"/></start>") {
  return "<root>\n<tests>1</tests>\n" + environment + "\n<robot width=\"1\" height=\"1\">\n" +
         start +
         "\n<moveRate>2</moveRate><turnRate>90</turnRate><lidarRate>360</lidarRate>"
         "<noise>0.05</noise>\n</robot>\n<behaviour><grid><startGran>2</startGran><minGran>0.5"
         "</minGran><split>0.5</split></grid><strategy>random-walk</strategy></behaviour>\n"
         "<display width=\"800\" height=\"800\"><default><robotV/></default><runtime>120"
         "</runtime></display>\n</root>\n";
}

class MapConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("scout-mapcfg-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // 20 × 20 pixels of 1 unit at (−10, −10): free, with one occupied pixel in the image's top
    // row, fourth column — [−7, −6] × [9, 10] — and one unknown pixel below it, [−7, −6] × [8, 9].
    std::string pixels(400, static_cast<char>(254));
    pixels[3] = 0;
    pixels[23] = static_cast<char>(205);
    write("room.pgm", "P5\n20 20\n255\n" + pixels);
    write("room.yaml",
          "image: room.pgm\nresolution: 1.0\norigin: [-10.0, -10.0, 0.0]\nnegate: 0\n"
          "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  /// The located message of the InputError loading the config `text` throws.
  std::string refusal(const std::string& text) const {
    const std::string path = write("config.xml", text);
    try {
      load_config(path);
    } catch (const InputError& e) {
      return e.located();
    }
    return "loaded";
  }

  fs::path dir_;
};

TEST_F(MapConfigTest, AMapEnvironmentSpansTheImageAtItsOrigin) {
  const Config c =
      load_config(write("config.xml", config_text("<environment file=\"room.yaml\"/>")));
  const EnvironmentSpec& e = c.scenario.environment;
  EXPECT_EQ(e.name, "room");
  EXPECT_EQ(e.origin, (Vec2{-10, -10}));
  EXPECT_EQ(e.width, 20.0);
  EXPECT_EQ(e.height, 20.0);
  ASSERT_NE(e.map, nullptr);
  EXPECT_EQ(e.map->obstacle_pixels(), 2u);  // the unknown pixel is an obstacle by default
  EXPECT_EQ(e.map_file, (dir_ / "room.yaml").string());
  // The ray straight up from (−6.5, −9.5) meets the unknown pixel's bottom face at y = 8.
  const auto env = build_environment(e);
  EXPECT_EQ(env->cast({-6.5, -9.5}, {0, 1})->distance, 17.5);

  const Config f = load_config(
      write("config.xml", config_text("<environment file=\"room.yaml\" unknown=\"free\"/>")));
  EXPECT_EQ(f.scenario.environment.map->obstacle_pixels(), 1u);
  EXPECT_EQ(build_environment(f.scenario.environment)->cast({-6.5, -9.5}, {0, 1})->distance, 18.5);
}

TEST_F(MapConfigTest, PolygonsAndBeaconsAddedInTheMapFrame) {
  const Config c = load_config(write(
      "config.xml",
      config_text("<environment file=\"room.yaml\" name=\"lab\"><polygon beacon=\"true\"><vertex "
                  "x=\"2\" y=\"-2\"/><vertex x=\"3\" y=\"-2\"/><vertex x=\"3\" y=\"-1\"/></polygon>"
                  "</environment>")));
  EXPECT_EQ(c.scenario.environment.name, "lab");
  ASSERT_EQ(c.scenario.environment.obstacles.size(), 1u);
  const auto env = build_environment(c.scenario.environment);
  const auto hit = env->cast({-5, -2}, {1, 0});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->distance, 7.0);
  EXPECT_TRUE(hit->beacon);
}

TEST_F(MapConfigTest, TheEnvironmentsStartWins) {
  const Config a = load_config(
      write("config.xml", config_text("<environment file=\"room.yaml\" start=\"5 -5 90\"/>")));
  EXPECT_EQ(a.scenario.start.position, (Vec2{5, -5}));
  EXPECT_DOUBLE_EQ(a.scenario.start.heading, kPi / 2);
  const Config b = load_config(write(
      "config.xml",
      config_text("<environment file=\"room.yaml\"><start><vertex x=\"1\" y=\"2\" angle=\"180\"/>"
                  "</start></environment>",
                  "")));
  EXPECT_EQ(b.scenario.start.position, (Vec2{1, 2}));
  EXPECT_DOUBLE_EQ(b.scenario.start.heading, kPi);
}

TEST_F(MapConfigTest, BadStartsAndReferencesAreRefused) {
  const std::string config = (dir_ / "config.xml").string();
  // On the occupied pixel [−7, −6] × [9, 10], naming the environment at its start.
  EXPECT_EQ(refusal(config_text("<environment file=\"room.yaml\" start=\"-6.5 9.4 0\"/>")),
            config +
                ":3: environment \"room\": the robot's footprint at the start pose overlaps "
                "the map's obstacles");
  // Outside the map (the config's own start, in the map's frame, is refused at its line).
  EXPECT_EQ(refusal(config_text("<environment file=\"room.yaml\"/>",
                                "<start><vertex x=\"10\" y=\"0\"/></start>")),
            config + ":5: the robot's footprint at the start pose leaves the environment");
  EXPECT_EQ(refusal(config_text("<environment file=\"room.yaml\" start=\"1 2\"/>")),
            config +
                ":3: <environment> start must be three finite numbers \"x y θ\" (θ in "
                "degrees), got \"1 2\"");
  EXPECT_EQ(refusal(config_text("<environment width=\"5\" height=\"5\" unknown=\"free\"/>")),
            config + ":3: <environment> unknown is only allowed with file= naming a map's YAML");
  EXPECT_EQ(refusal(config_text("<environment file=\"none.yaml\"/>")),
            config + ":3: map file " + (dir_ / "none.yaml").string() +
                ": cannot open: No such file or directory");
  EXPECT_EQ(refusal(config_text("<environment file=\"room.yaml\" width=\"3\"/>")),
            config +
                ":3: <environment file=…> takes its size from the map, so it must not have "
                "width or height");
  EXPECT_EQ(refusal(config_text("<environment file=\"room.yaml\"/>", "")),
            config + ":4: <robot> needs <start>, unless the environment has its own start pose");
  // The map's own errors name the YAML.
  write("room.yaml",
        "image: room.pgm\nresolution: 0\norigin: [0, 0, 0]\noccupied_thresh: 0.6\n"
        "free_thresh: 0.2\n");
  EXPECT_EQ(refusal(config_text("<environment file=\"room.yaml\"/>")),
            (dir_ / "room.yaml").string() +
                ":2: resolution: must be a finite number > 0 and at most 1000000, got \"0\"");
}

TEST_F(MapConfigTest, ASuiteMixesWorldsEachWithItsStart) {
  write("base.xml", config_text("<environment width=\"20\" height=\"20\"/>",
                                "<start><vertex x=\"2\" y=\"2\"/></start>"));
  const std::string suite_path = write(
      "suite.xml",
      "<suite>\n<base file=\"base.xml\"/>\n<environments>\n"
      "<environment width=\"30\" height=\"30\" name=\"open\"/>\n"
      "<environment file=\"room.yaml\" start=\"-5 -5 0\"/>\n"
      "</environments>\n<strategies><strategy>random-walk</strategy></strategies>\n</suite>\n");
  const Suite suite = load_suite(suite_path);
  ASSERT_EQ(suite.environments.size(), 2u);
  EXPECT_EQ(suite.scenario(0, 0).start.position, (Vec2{2, 2}));
  EXPECT_EQ(suite.scenario(1, 0).start.position, (Vec2{-5, -5}));
  EXPECT_EQ(suite.scenario(1, 0).environment.origin, (Vec2{-10, -10}));
  // Without its own start the map would start at the base's (2, 2): free there too. At
  // (−6.5, 9.5), on the occupied pixel, the suite refuses it naming the environment.
  write("suite.xml",
        "<suite>\n<base file=\"base.xml\"/>\n<environments>\n"
        "<environment file=\"room.yaml\" start=\"-6.5 9.5 0\"/>\n"
        "</environments>\n<strategies><strategy>random-walk</strategy></strategies>\n</suite>\n");
  try {
    load_suite(suite_path);
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.located(), suite_path +
                               ":4: environment \"room\": the robot's footprint at the "
                               "start pose overlaps the map's obstacles");
  }
}

/// The number after `key` in a trace line, and the ones following it when it is a list.
std::vector<double> trace_numbers(const std::string& line, const std::string& key, int count) {
  std::size_t at = line.find(key);
  EXPECT_NE(at, std::string::npos) << key;
  at += key.size();
  std::vector<double> out;
  for (int k = 0; k < count; ++k) {
    std::size_t used = 0;
    out.push_back(std::stod(line.substr(at), &used));
    at += used + 1;
  }
  return out;
}

TEST_F(MapConfigTest, TraceHitsLieOnTheMapsPixelsInItsFrame) {
  // A 4 × 4 block in the image's rows 2–5, columns 12–15 covers [2, 6] × [4, 8] in the frame of
  // a 20 × 20 map at (−10, −10).
  std::string pixels(400, static_cast<char>(254));
  for (int j = 2; j < 6; ++j) {
    for (int i = 12; i < 16; ++i) pixels[static_cast<std::size_t>(j * 20 + i)] = 0;
  }
  write("room.pgm", "P5\n20 20\n255\n" + pixels);
  const Config c = load_config(
      write("config.xml", config_text("<environment file=\"room.yaml\"/>",
                                      "<start><vertex x=\"0\" y=\"0\" angle=\"30\"/></start>")));
  const auto spec = std::make_shared<const ScenarioSpec>(c.scenario);
  EXPECT_NE(trace_header(*spec, 1).find(R"("origin":[-10,-10])"), std::string::npos);
  Simulation sim(spec, build_environment(spec->environment), 1);
  int block_hits = 0, border_hits = 0;
  for (int step = 0; step < 2000; ++step) {
    const std::string line = trace_line(sim.step());
    if (line.find(R"("range":null)") != std::string::npos) continue;
    const std::vector<double> pose = trace_numbers(line, R"("pose":[)", 2);
    const double angle = degrees_to_radians(trace_numbers(line, R"("angle":)", 1)[0]);
    const double range = trace_numbers(line, R"("range":)", 1)[0];
    const Vec2 hit{pose[0] + range * std::cos(angle), pose[1] + range * std::sin(angle)};
    const double eps = 1e-6;  // the trace prints shortest round-trip numbers
    const bool on_block = hit.x > 2 - eps && hit.x < 6 + eps && hit.y > 4 - eps &&
                          hit.y < 8 + eps &&
                          (std::abs(hit.x - 2) < eps || std::abs(hit.x - 6) < eps ||
                           std::abs(hit.y - 4) < eps || std::abs(hit.y - 8) < eps);
    const bool on_border =
        std::abs(std::abs(hit.x) - 10) < eps || std::abs(std::abs(hit.y) - 10) < eps;
    ASSERT_TRUE(on_block || on_border) << line;
    block_hits += on_block;
    border_hits += on_border;
  }
  EXPECT_GT(block_hits, 20);
  EXPECT_GT(border_hits, 20);
}

TEST(ShippedMaps, ConfigsAndSuiteLoad) {
  const fs::path maps = fs::path(SCOUT_SOURCE_DIR) / "configs/maps";
  const Config tb3 = load_config((maps / "tb3_sandbox.xml").string());
  EXPECT_EQ(tb3.scenario.environment.origin, (Vec2{-10, -10}));
  EXPECT_EQ(tb3.scenario.environment.map->columns, 384);
  const Config office = load_config((maps / "office.xml").string());
  EXPECT_EQ(office.scenario.environment.origin, (Vec2{-15, -10}));
  EXPECT_EQ(office.scenario.environment.obstacles.size(), 2u);
  EXPECT_EQ(office.scenario.start.position, (Vec2{-12, 0}));
  const Suite suite = load_suite((maps / "suite.xml").string());
  EXPECT_EQ(suite.environments.size(), 2u);
  EXPECT_EQ(suite.scenario(1, 0).start.position, (Vec2{-2, -0.5}));
}

}  // namespace
}  // namespace scout::io
