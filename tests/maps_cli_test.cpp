// Map worlds end to end: the bundled maps through the binary, and bad maps refused with one line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>

#include "support.h"

namespace scout {
namespace {

using testing::run_scout;
using testing::source_path;

TEST(MapsCli, BundledMapConfigsValidateInTheirFrames) {
  const auto tb3 = run_scout({"validate", source_path("configs/maps/tb3_sandbox.xml")});
  EXPECT_EQ(tb3.exit_code, 0) << tb3.err;
  EXPECT_NE(tb3.out.find("(map 384 × 384 pixels of 0.05 from (-10, -10))"), std::string::npos)
      << tb3.out;
  const auto office = run_scout({"validate", source_path("configs/maps/office.xml")});
  EXPECT_EQ(office.exit_code, 0) << office.err;
  EXPECT_NE(office.out.find("30 × 20 (map 600 × 400 pixels of 0.05 from (-15, -10)) with 2 "
                            "obstacles"),
            std::string::npos)
      << office.out;
}

TEST(MapsCli, ABadMapIsOneLineExitTwoAndWritesNothing) {
  testing::TempDir dir;
  testing::write_file(dir.file("m.pgm"), "P5\n4 4\n255\nabc");
  testing::write_file(dir.file("m.yaml"),
                      "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\n"
                      "free_thresh: 0.196\n");
  std::string config = testing::read_file(source_path("configs/maps/tb3_sandbox.xml"));
  const std::string from = "tb3_sandbox.yaml";
  config.replace(config.find(from), from.size(), "m.yaml");
  testing::write_file(dir.file("c.xml"), config);
  const std::string trace = dir.file("trace.jsonl");
  const auto o = run_scout({"run", "--headless", "--trace", trace, dir.file("c.xml")});
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "scout: error: " + dir.file("m.yaml") +
                       ":1: image: truncated PGM: 3 of 16 pixel bytes\n");
  EXPECT_FALSE(std::filesystem::exists(trace));
  EXPECT_FALSE(std::filesystem::exists(trace + ".0"));
}

/// Where a ray from `o` at `degrees` first touches the closed rectangle [lo, hi] (slab
/// method), or infinity.
double ray_to_box(std::array<double, 2> o, double degrees, std::array<double, 2> lo,
                  std::array<double, 2> hi) {
  const double a = degrees * std::acos(-1.0) / 180.0;
  const std::array<double, 2> d = {std::cos(a), std::sin(a)};
  double enter = 0, leave = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (o[k] < lo[k] || o[k] > hi[k]) return leave;
      continue;
    }
    double t0 = (lo[k] - o[k]) / d[k], t1 = (hi[k] - o[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  return enter <= leave ? enter : std::numeric_limits<double>::infinity();
}

/// The ray's exit from the extent [−10, 10]².
double ray_to_border(std::array<double, 2> o, double degrees) {
  const double a = degrees * std::acos(-1.0) / 180.0;
  const std::array<double, 2> d = {std::cos(a), std::sin(a)};
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2; ++k) {
    if (d[k] > 1e-15) t = std::min(t, (10 - o[k]) / d[k]);
    if (d[k] < -1e-15) t = std::min(t, (-10 - o[k]) / d[k]);
  }
  return t;
}

TEST(MapsCli, TheTraceIsInTheMapsFrame) {
  // The frame map's two obstacle pixels at their world positions, computed here from the image
  // layout (docs/config.md, "Map environments"): every range in the trace is the distance from
  // the traced pose to the nearer of them or the border, and the beam meets both of them.
  testing::TempDir dir;
  const std::string config = testing::write_frame_map(dir);
  const std::string trace = dir.file("trace.jsonl");
  const auto o = run_scout({"run", config, "--headless", "--trace", trace});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  std::istringstream lines(testing::read_file(trace));
  std::string line;
  ASSERT_TRUE(std::getline(lines, line));
  const auto header = nlohmann::json::parse(line);
  EXPECT_EQ(header["environment"]["origin"], nlohmann::json::parse("[-10,-10]"));
  EXPECT_EQ(header["environment"]["width"], 20);
  const std::array<double, 2> top_lo = {-7, 9}, top_hi = {-6, 10};
  const std::array<double, 2> right_lo = {5, -3}, right_hi = {6, -2};
  int steps = 0, top_hits = 0, right_hits = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    const std::array<double, 2> p = {j["pose"][0].get<double>(), j["pose"][1].get<double>()};
    const double angle = j["lidar"]["angle"].get<double>();
    const double range = j["lidar"]["range"].get<double>();
    const double top = ray_to_box(p, angle, top_lo, top_hi);
    const double right = ray_to_box(p, angle, right_lo, right_hi);
    const double expected = std::min({top, right, ray_to_border(p, angle)});
    ASSERT_NEAR(range, expected, 1e-6) << line;
    top_hits += top == expected;
    right_hits += right == expected;
    ++steps;
  }
  EXPECT_EQ(steps, 1200);
  EXPECT_GT(top_hits, 5);
  EXPECT_GT(right_hits, 5);
}

}  // namespace
}  // namespace scout
