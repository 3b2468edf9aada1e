// The trace of docs/formats.md#trace, checked line by line against independent recomputation, and
// the determinism guarantees of docs/overview.md#seeds-and-determinism (byte-identical traces; a
// golden hash in every build type).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/random/rng.h"
#include "core/sim/simulation.h"
#include "core/world/environment.h"
#include "io/config.h"
#include "io/trace.h"
#include "oracle.h"
#include "support.h"

namespace scout {
namespace {

using nlohmann::json;

std::vector<json> parse_lines(const std::string& text) {
  std::vector<json> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(json::parse(line));
  return lines;
}

std::set<std::string> keys(const json& j) {
  std::set<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.insert(it.key());
  return k;
}

TEST(Trace, EveryLineMatchesTheSpecAndTheGeometry) {
  testing::TempDir dir;
  const std::string config_path = testing::source_path("configs/cluttered.xml");
  const auto r = testing::run_scout({"run", config_path, "--headless", "--runtime", "30", "--seed",
                                     "5", "--trace", dir.file("t.jsonl"), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<json> lines = parse_lines(testing::read_file(dir.file("t.jsonl")));
  const io::Config config = io::load_config(config_path);
  const ScenarioSpec& spec = config.scenario;
  // A line per step: 30 s at 60 Hz, or up to the early exit the summary reports.
  const json summary = json::parse(r.out);
  const std::uint64_t steps = summary["steps"];
  ASSERT_EQ(lines.size(), 1u + steps);
  if (summary["early_exit"]) {
    EXPECT_LT(steps, 30u * 60);
    EXPECT_DOUBLE_EQ(summary["exit_time"].get<double>(), lines.back()["t"].get<double>());
  } else {
    EXPECT_EQ(steps, 30u * 60);
    EXPECT_TRUE(summary["exit_time"].is_null());
  }

  const json& h = lines[0];
  EXPECT_EQ(keys(h), (std::set<std::string>{"format", "version", "seed", "step_rate", "robot",
                                            "environment"}));
  EXPECT_EQ(h["format"], "scout-trace");
  EXPECT_EQ(h["version"], 1);
  EXPECT_EQ(h["seed"].get<std::uint64_t>(), test_seed(5, spec.environment.name, spec.strategy, 0));
  EXPECT_EQ(h["step_rate"].get<double>(), 60.0);
  EXPECT_EQ(keys(h["robot"]), (std::set<std::string>{"width", "height", "noise", "turn_noise"}));
  EXPECT_EQ(h["robot"]["width"].get<double>(), spec.robot.width);
  EXPECT_EQ(h["environment"]["width"].get<double>(), spec.environment.width);

  std::vector<oracle::Ring> rings;
  for (const ObstacleSpec& o : spec.environment.obstacles) rings.push_back(o.vertices);
  for (const Polygon& w : wall_polygons(spec.environment.width, spec.environment.height)) {
    rings.push_back(w.vertices);
  }
  const std::set<std::string> step_keys{
      "step",  "t",      "pose", "cmd", "requested",    "actual",   "collided",
      "lidar", "belief", "var",  "fix", "completeness", "accuracy", "coverage"};
  double coverage = 0.0;
  double x = spec.start.position.x, y = spec.start.position.y;
  double heading = radians_to_degrees(spec.start.heading);
  int collided = 0;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const json& l = lines[k];
    ASSERT_EQ(keys(l), step_keys) << l;
    ASSERT_EQ(keys(l["lidar"]), (std::set<std::string>{"angle", "range", "beacon"}));
    EXPECT_EQ(l["step"].get<std::uint64_t>(), k);
    // Coverage only grows (cells once observed stay so) and is a fraction.
    EXPECT_GE(l["coverage"].get<double>(), coverage);
    coverage = l["coverage"].get<double>();
    EXPECT_LE(coverage, 1.0);
    EXPECT_DOUBLE_EQ(l["t"].get<double>(), static_cast<double>(k) / 60.0);
    const std::string cmd = l["cmd"];
    ASSERT_TRUE(cmd == "forward" || cmd == "backward" || cmd == "left" || cmd == "right" ||
                cmd == "none");
    const double req = l["requested"], act = l["actual"];
    EXPECT_GE(req, 0.0);
    const bool hit = l["collided"];
    collided += hit;
    // The pose moves by exactly the executed amount, or not at all when the move was undone.
    double ex = x, ey = y, eh = heading;
    if (!hit && (cmd == "forward" || cmd == "backward")) {
      const double s = cmd == "forward" ? act : -act;
      ex += s * std::cos(degrees_to_radians(heading));
      ey += s * std::sin(degrees_to_radians(heading));
      EXPECT_LE(req, spec.robot.move_rate / 60.0 * (1 + 1e-12));
    } else if (!hit && (cmd == "left" || cmd == "right")) {
      eh = std::fmod(heading + (cmd == "left" ? act : -act) + 720.0, 360.0);
      EXPECT_LE(req, radians_to_degrees(spec.robot.turn_rate) / 60.0 * (1 + 1e-12));
    }
    const json& p = l["pose"];
    EXPECT_NEAR(p[0].get<double>(), ex, 1e-9);
    EXPECT_NEAR(p[1].get<double>(), ey, 1e-9);
    EXPECT_NEAR(std::remainder(p[2].get<double>() - eh, 360.0), 0.0, 1e-9);
    x = p[0];
    y = p[1];
    heading = p[2];
    EXPECT_GE(heading, 0.0);
    EXPECT_LT(heading, 360.0);
    // The beam: its true absolute angle, measured from the pose, to the nearest edge.
    const double angle = l["lidar"]["angle"];
    EXPECT_GE(angle, 0.0);
    EXPECT_LT(angle, 360.0);
    const Vec2 d = direction(degrees_to_radians(angle));
    const auto want = oracle::brute_ray(rings, {x, y}, d);
    ASSERT_TRUE(want.has_value());
    ASSERT_TRUE(l["lidar"]["range"].is_number());
    const double range = l["lidar"]["range"];
    EXPECT_NEAR(range, static_cast<double>(*want), 1e-9 * std::max(1.0, range)) << l;
  }
  EXPECT_GT(collided, 0);
}

TEST(Trace, SameSeedGivesByteIdenticalTraces) {
  testing::TempDir dir;
  const std::string config = testing::source_path("configs/cluttered.xml");
  for (const char* name : {"a", "b"}) {
    const auto r = testing::run_scout(
        {"run", config, "--headless", "--runtime", "20", "--trace", dir.file(name)});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto r = testing::run_scout(
      {"run", config, "--headless", "--runtime", "20", "--seed", "2", "--trace", dir.file("c")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string a = testing::read_file(dir.file("a"));
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, testing::read_file(dir.file("b")));
  EXPECT_NE(a, testing::read_file(dir.file("c")));
}

// The trace as it was before the ground truth (docs/truth.md) added each step's "coverage" key
// (its last), so that the golden hashes below keep pinning the model's bits; the coverage itself
// is checked against an exact pass over the beams (src/core/sim/truth_run_test.cpp).
std::string without_coverage(const std::string& trace) {
  std::string out;
  std::istringstream in(trace);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t at = line.rfind(R"(,"coverage":)");
    if (at != std::string::npos && line.back() == '}') line = line.substr(0, at) + "}";
    out += line;
    out += '\n';
  }
  return out;
}

// A golden hash of a fixed scenario's trace: it pins the model's bits across builds. The Release
// and the Debug (sanitizer) builds of CI both run this test against the same constant. When a
// deliberate model change alters it, update the constant in the same commit and say why.
TEST(Trace, GoldenHashOfAFixedScenario) {
  testing::TempDir dir;
  const auto r = testing::run_scout({"run", testing::source_path("configs/cluttered.xml"),
                                     "--headless", "--runtime", "60", "--seed", "2011", "--test",
                                     "0", "--trace", dir.file("g")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string trace = without_coverage(testing::read_file(dir.file("g")));
  EXPECT_EQ(fnv1a64(trace), 0x5ab79ce2cbd66f40ULL) << std::hex << fnv1a64(trace);
}

// The same for each strategy (the thesis's four and frontier): 60 s in the example world, test 0,
// hashed over the trace lines written in-process. Pins their decisions (and every random draw
// they make) across builds and compilers; for frontier, every plan on the occupancy map too.
TEST(Trace, GoldenHashOfEachStrategy) {
  const io::Config config = io::load_config(testing::source_path("configs/example.xml"));
  const std::map<std::string, std::uint64_t> golden = {
      {"wall-following", 0x18bc7f173f6119f8ULL},   {"random-avoidance", 0x849cf88116ee81ffULL},
      {"direct-quadrants", 0xd3a0eb9a5122991aULL}, {"implied-quadrants", 0x181eb22f79bb0e59ULL},
      {"frontier", 0xb9b4efff0771b34fULL},
  };
  for (const auto& [name, want] : golden) {
    auto spec = std::make_shared<ScenarioSpec>(config.scenario);
    spec->strategy = name;
    spec->strategy_params = default_params(*find_strategy(name));
    spec->runtime = 60;
    const auto env = build_environment(spec->environment);
    Simulation sim(spec, env, test_seed(spec->base_seed, spec->environment.name, name, 0));
    std::uint64_t hash = fnv1a64(io::trace_header(*spec, sim.seed()));
    while (!sim.finished()) {
      const std::string line = without_coverage(io::trace_line(sim.step()) + "\n");
      hash = fnv1a64(line.substr(0, line.size() - 1), hash);
    }
    EXPECT_EQ(hash, want) << name << ": 0x" << std::hex << hash;
  }
}

// A lidar's scans in the trace (docs/formats.md#trace): on the steps the rate schedules, LaserScan
// angles relative to the true heading, every range against the brute-force cast from the pose,
// beacons listed by beam index.
TEST(Trace, LidarScansMatchTheSpecAndTheGeometry) {
  testing::TempDir dir;
  const std::string config_path = testing::source_path("configs/cluttered.xml");
  const auto r = testing::run_scout({"run", config_path, "--headless", "--runtime", "10", "--set",
                                     "robot.lidar.beams=36", "--set", "robot.lidar.maxRange=15",
                                     "--set", "robot.lidar.rate=10", "--trace", dir.file("t")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<json> lines = parse_lines(testing::read_file(dir.file("t")));
  const io::Config config = io::load_config(config_path);
  const ScenarioSpec& spec = config.scenario;
  std::vector<oracle::Ring> rings;
  for (const ObstacleSpec& o : spec.environment.obstacles) rings.push_back(o.vertices);
  for (const Polygon& w : wall_polygons(spec.environment.width, spec.environment.height)) {
    rings.push_back(w.vertices);
  }
  std::size_t scans = 0, ranges = 0, nulls = 0;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const json& l = lines[k];
    // 10 Hz at 60 Hz: steps 1, 7, 13, …
    ASSERT_EQ(l.contains("scan"), (k - 1) % 6 == 0) << k;
    if (!l.contains("scan")) continue;
    ++scans;
    const json& s = l["scan"];
    ASSERT_EQ(keys(s),
              (std::set<std::string>{"angle_min", "angle_increment", "ranges", "beacons"}));
    EXPECT_DOUBLE_EQ(s["angle_min"].get<double>(), -180.0);
    EXPECT_DOUBLE_EQ(s["angle_increment"].get<double>(), 10.0);
    ASSERT_EQ(s["ranges"].size(), 36u);
    const json& p = l["pose"];
    const Vec2 o{p[0].get<double>(), p[1].get<double>()};
    for (std::size_t b = 0; b < 36; ++b) {
      const double angle = p[2].get<double>() - 180.0 + 10.0 * static_cast<double>(b);
      const auto want = oracle::brute_ray(rings, o, direction(degrees_to_radians(angle)));
      ASSERT_TRUE(want.has_value());
      const json& got = s["ranges"][b];
      if (*want > 15.0L + 1e-9L) {
        EXPECT_TRUE(got.is_null()) << k << " beam " << b;
        ++nulls;
        continue;
      }
      ASSERT_TRUE(got.is_number()) << k << " beam " << b;
      EXPECT_NEAR(got.get<double>(), static_cast<double>(*want),
                  1e-9 * std::max(1.0, got.get<double>()));
      ++ranges;
    }
    for (const json& b : s["beacons"]) {
      ASSERT_LT(b.get<std::size_t>(), 36u);
      EXPECT_TRUE(s["ranges"][b.get<std::size_t>()].is_number());
    }
  }
  EXPECT_EQ(scans, (lines.size() - 1 + 5) / 6);
  EXPECT_GT(ranges, 100u);
  EXPECT_GT(nulls, 0u);
}

// A golden hash of a lidar run on a map world (configs/maps/office-lidar.xml, 20 s, test 0):
// pins the scan schedule, the fan's ranges, their noise and the mapping of every range.
// Changed on 2026-12-22 on purpose: the beams' directions became each bearing's unit vector
// turned by the heading's (Lidar::directions), which moved the ranges by at most 7·10⁻¹⁴ and
// left every pose of the 20 s the same.
TEST(Trace, GoldenHashOfALidarConfig) {
  const io::Config config = io::load_config(testing::source_path("configs/maps/office-lidar.xml"));
  auto spec = std::make_shared<ScenarioSpec>(config.scenario);
  spec->runtime = 20;
  const auto env = build_environment(spec->environment);
  Simulation sim(spec, env, test_seed(spec->base_seed, spec->environment.name, spec->strategy, 0));
  std::uint64_t hash = fnv1a64(io::trace_header(*spec, sim.seed()));
  while (!sim.finished()) {
    const std::string line = without_coverage(io::trace_line(sim.step()) + "\n");
    hash = fnv1a64(line.substr(0, line.size() - 1), hash);
  }
  EXPECT_EQ(hash, 0x2bbc2d9344cf739dULL) << "0x" << std::hex << hash;
}

}  // namespace
}  // namespace scout
