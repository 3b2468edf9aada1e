// The map export of docs/formats.md#map-export, checked against an independent from-scratch build
// of its own points, and the trace's behaviour fields (docs/formats.md#trace) against dead
// reckoning.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "io/config.h"
#include "support.h"

namespace scout {
namespace {

using nlohmann::json;

/// p of cell (i, j) at granularity g from every point, per cell with std::erfc: the plain
/// definition of docs/overview.md#grid, independent of the production code's separable evaluation.
double reference_cell(const json& points, double g, long i, long j) {
  const auto factor = [&](double mu, double var, long c) {
    const double lo = static_cast<double>(c) * g, hi = static_cast<double>(c + 1) * g;
    if (var == 0.0) return std::floor(mu / g) == static_cast<double>(c) ? 1.0 : 0.0;
    const double s = std::sqrt(var);
    if (hi < mu - 3 * s || lo > mu + 3 * s) return 0.0;
    const auto cdf = [&](double x) { return 0.5 * std::erfc(-(x - mu) / (s * std::sqrt(2.0))); };
    return cdf(hi) - cdf(lo);
  };
  double p = 0.0;
  for (const json& pt : points) {
    const double fx = factor(pt[1].get<double>(), pt[3].get<double>(), i);
    if (fx == 0.0) continue;
    p = std::max(p, fx * factor(pt[2].get<double>(), pt[4].get<double>(), j));
  }
  return p;
}

TEST(MapExport, GridEqualsAFromScratchBuildOfItsPoints) {
  testing::TempDir dir;
  const auto r =
      testing::run_scout({"run", testing::source_path("configs/example.xml"), "--headless",
                          "--runtime", "20", "--map-out", dir.file("m"), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = json::parse(testing::read_file(dir.file("m.json")));
  std::set<std::string> keys;
  for (auto it = m.begin(); it != m.end(); ++it) keys.insert(it.key());
  EXPECT_EQ(keys, (std::set<std::string>{"format", "version", "origin", "cell", "size", "p",
                                         "points", "completeness", "accuracy"}));
  EXPECT_EQ(m["format"], "scout-grid");
  EXPECT_EQ(m["version"], 1);
  const double g = m["cell"];
  const long nx = m["size"][0], ny = m["size"][1];
  ASSERT_EQ(m["p"].size(), static_cast<std::size_t>(nx * ny));
  const long i0 = std::lround(m["origin"][0].get<double>() / g);
  const long j0 = std::lround(m["origin"][1].get<double>() / g);
  const json& points = m["points"];
  ASSERT_GT(points.size(), 100u);
  for (std::size_t k = 1; k < points.size(); ++k) {
    EXPECT_LT(points[k - 1][0].get<long>(), points[k][0].get<long>());  // step order
  }
  long nonzero = 0;
  double sum = 0;
  for (long j = 0; j < ny; ++j) {
    for (long i = 0; i < nx; ++i) {
      const double p = m["p"][static_cast<std::size_t>(j * nx + i)];
      ASSERT_NEAR(p, reference_cell(points, g, i0 + i, j0 + j), 1e-12) << i << "," << j;
      nonzero += p > 0;
      sum += p > 0 ? p : 0;
    }
  }
  EXPECT_NEAR(m["completeness"].get<double>(),
              static_cast<double>(nonzero) / static_cast<double>(nx * ny), 1e-12);
  EXPECT_NEAR(m["accuracy"].get<double>(), sum / static_cast<double>(nonzero), 1e-9);
  // The run's summary reports the same feedback.
  const json summary = json::parse(r.out);
  EXPECT_DOUBLE_EQ(summary["completeness"].get<double>(), m["completeness"].get<double>());
  EXPECT_DOUBLE_EQ(summary["accuracy"].get<double>(), m["accuracy"].get<double>());
}

TEST(TraceBehaviour, BeliefFollowsDeadReckoningAndFixesAreExact) {
  testing::TempDir dir;
  const auto r = testing::run_scout({"run", testing::source_path("configs/example.xml"),
                                     "--headless", "--runtime", "60", "--trace", dir.file("t")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::Config config = io::load_config(testing::source_path("configs/example.xml"));
  const double eta = config.scenario.robot.noise;
  std::istringstream in(testing::read_file(dir.file("t")));
  std::string line;
  std::getline(in, line);  // header
  double bx = config.scenario.start.position.x, by = config.scenario.start.position.y;
  double bh = radians_to_degrees(config.scenario.start.heading), var = 0;
  int fixes = 0, lines = 0;
  while (std::getline(in, line)) {
    const json l = json::parse(line);
    ++lines;
    const std::string cmd = l["cmd"];
    const bool collided = l["collided"];
    const double req = l["requested"];
    if (!collided && (cmd == "forward" || cmd == "backward")) {
      const double s = cmd == "forward" ? req : -req;
      bx += s * std::cos(degrees_to_radians(bh));
      by += s * std::sin(degrees_to_radians(bh));
      var += eta * req;
    } else if (!collided && (cmd == "left" || cmd == "right")) {
      bh = std::fmod(bh + (cmd == "left" ? req : -req) + 720.0, 360.0);
    }
    const json& b = l["belief"];
    const json& v = l["var"];
    if (l["fix"].get<bool>()) {
      ++fixes;
      EXPECT_TRUE(l["lidar"]["beacon"].get<bool>());
      EXPECT_EQ(b, l["pose"]);  // a beacon sighting localises perfectly
      EXPECT_EQ(v[0].get<double>(), 0.0);
      EXPECT_EQ(v[1].get<double>(), 0.0);
      bx = b[0];
      by = b[1];
      bh = b[2];
      var = 0;
      continue;
    }
    EXPECT_FALSE(l["lidar"]["beacon"].get<bool>());
    EXPECT_NEAR(b[0].get<double>(), bx, 1e-9);
    EXPECT_NEAR(b[1].get<double>(), by, 1e-9);
    EXPECT_NEAR(std::remainder(b[2].get<double>() - bh, 360.0), 0.0, 1e-9);
    EXPECT_NEAR(v[0].get<double>(), var, 1e-12);
    EXPECT_EQ(v[0], v[1]);
    const double c = l["completeness"], a = l["accuracy"];
    EXPECT_GE(c, 0.0);
    EXPECT_LE(c, 1.0);
    EXPECT_GE(a, 0.0);
    EXPECT_LE(a, 1.0);
  }
  EXPECT_EQ(lines, 3600);
  EXPECT_GT(fixes, 0);  // the example world's central beacon is seen
}

}  // namespace
}  // namespace scout
