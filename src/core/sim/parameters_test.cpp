#include "core/sim/parameters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

namespace scout {
namespace {

/// The limits docs/config.md states, written out by hand: the table must agree with them.
struct Documented {
  const char* name;
  double lo;
  bool lo_open;
  double hi;
};
constexpr Documented kDocumented[] = {
    {"robot.width", 0, true, 1e6},
    {"robot.height", 0, true, 1e6},
    {"robot.moveRate", 0, true, 1e6},
    {"robot.turnRate", 0, true, 1e6},
    {"robot.noise", 0, false, 1e6},
    {"robot.turnNoise", 0, false, 1e6},
    {"robot.start.x", -1e6, false, 1e6},
    {"robot.start.y", -1e6, false, 1e6},
    {"robot.start.angle", -1e6, false, 1e6},
    {"robot.lidarRate", 0, true, 1e6},
    {"robot.detector.maxRange", 0, true, 1e6},
    {"robot.detector.rangeNoise", 0, false, 1e6},
    {"robot.lidar.beams", 1, false, 1e5},
    {"robot.lidar.fov", 0, true, 360},
    {"robot.lidar.rate", 0, true, 1e5},
    {"robot.lidar.maxRange", 0, true, 1e6},
    {"robot.lidar.rangeNoise", 0, false, 1e6},
    {"behaviour.grid.startGran", 0, true, 1e6},
    {"behaviour.grid.minGran", 0, true, 1e6},
    {"behaviour.grid.split", 0, true, 1},
    {"behaviour.occupancy.cell", 0, true, 1e6},
    {"behaviour.collisionThreshold", 0, false, 1},
    {"stepRate", 0, true, 1e5},
    {"runtime", 0, true, 1e9},
    {"stuckDistance", 0, true, 1e6},
    {"stuckTime", 0, true, 1e9},
    {"truthCell", 0, true, 1e6},
    {"mapThreshold", 0, false, 1},
};

/// The example config's scenario (configs/example.xml), written out by hand.
ScenarioSpec example() {
  ScenarioSpec s;
  s.environment.width = 50;
  s.environment.height = 50;
  s.environment.obstacles = {{{{23, 23}, {27, 23}, {27, 27}, {23, 27}}, true},
                             {{{8, 30}, {16, 30}, {16, 34}, {8, 34}}, false}};
  s.start = {{5, 5}, 0.0};
  s.runtime = 120;
  return s;
}

TEST(Parameters, TheTableHasTheDocumentedNamesAndBounds) {
  std::set<std::string> names;
  for (const Parameter& p : parameters()) names.insert(std::string(p.name));
  ASSERT_EQ(names.size(), parameters().size()) << "a name is listed twice";
  ASSERT_EQ(parameters().size(), std::size(kDocumented));
  for (const Documented& d : kDocumented) {
    const Parameter* p = find_parameter(d.name);
    ASSERT_NE(p, nullptr) << d.name;
    EXPECT_EQ(p->lo, d.lo) << d.name;
    EXPECT_EQ(p->lo_open, d.lo_open) << d.name;
    EXPECT_EQ(p->hi, d.hi) << d.name;
  }
  EXPECT_EQ(find_parameter("robot.speed"), nullptr);
}

TEST(Parameters, TheExampleIsValid) {
  EXPECT_TRUE(validate(example()).empty());
}

TEST(Parameters, ValidateRefusesJustOutsideEachBoundWithTheOneMessage) {
  for (const Documented& d : kDocumented) {
    const Parameter& p = *find_parameter(d.name);
    const std::string range = d.lo == -d.hi
                                  ? "between " + format_number(d.lo) + " and " + format_number(d.hi)
                                  : std::string(d.lo_open ? "> " : "≥ ") + format_number(d.lo) +
                                        " and ≤ " + format_number(d.hi);
    for (const double outside : {d.lo_open ? d.lo : d.lo - 0.5, d.hi + 0.5}) {
      const std::string shown = format_number(outside);
      const std::string want = "must be a finite number " + range + ", got \"" + shown + "\"";
      EXPECT_FALSE(within_bounds(p, outside)) << d.name << " " << shown;
      EXPECT_EQ(bounds_message(p, shown), want);
      if (p.conversion == Conversion::heading) continue;  // stored wrapped: always in range
      ScenarioSpec s = example();
      p.set(s, to_internal(p, outside));
      const std::vector<ParameterDefect> defects = validate(s);
      ASSERT_FALSE(defects.empty()) << d.name << " " << shown;
      EXPECT_EQ(defects.front().parameter, &p);
      EXPECT_EQ(defects.front().describe(p.name), std::string(d.name) + " " + want);
    }
    // The bounds themselves (where closed) are accepted.
    EXPECT_TRUE(within_bounds(p, d.hi)) << d.name;
    EXPECT_EQ(within_bounds(p, d.lo), !d.lo_open) << d.name;
    EXPECT_FALSE(within_bounds(p, std::nan(""))) << d.name;
  }
}

TEST(Parameters, DegreesAtTheUpperBoundStayValidInRadians) {
  for (const char* name : {"robot.turnRate", "robot.lidarRate"}) {
    const Parameter& p = *find_parameter(name);
    ScenarioSpec s = example();
    apply(s, p, 1e6);
    EXPECT_TRUE(validate(s).empty()) << name;
    EXPECT_DOUBLE_EQ(*p.get(s), 1e6 * 3.141592653589793 / 180);
  }
}

TEST(Parameters, RelationsNameTheParameter) {
  ScenarioSpec s = example();
  s.grid.min_gran = 3;  // startGran is 2
  std::vector<ParameterDefect> d = validate(s);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].describe("<minGran>"),
            "<minGran> must be ≤ behaviour.grid.startGran (2), got \"3\"");

  s = example();
  s.grid.min_gran = 0.01;  // 5000 × 5000 cells
  d = validate(s);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(d[0].environment);
  EXPECT_EQ(d[0].describe("m"),
            "m must be large enough that the grid over the 50 × 50 environment has at most "
            "10000000 cells, got \"0.01\"");
  s.grid.min_gran = 0.016;  // 3125 × 3125 = 9765625 cells
  EXPECT_TRUE(validate(s).empty());

  s = example();
  s.start.position = {25, 25};  // inside the beacon
  d = validate(s);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(d[0].sentence);
  EXPECT_EQ(d[0].describe("ignored"),
            "the robot's footprint at the start pose overlaps obstacle 1");
  s.start.position = {0.5, 25};  // the footprint leaves the environment
  EXPECT_EQ(validate(s).at(0).message,
            "the robot's footprint at the start pose leaves the environment");
}

TEST(Parameters, TurnNoiseFollowsNoiseUnlessSetApart) {
  const Parameter& noise = *find_parameter("robot.noise");
  const Parameter& turn = *find_parameter("robot.turnNoise");
  ScenarioSpec s = example();
  apply(s, noise, 0.2);
  EXPECT_EQ(s.robot.turn_noise, 0.2);
  apply(s, turn, 0.3);
  apply(s, noise, 0.1);
  EXPECT_EQ(s.robot.noise, 0.1);
  EXPECT_EQ(s.robot.turn_noise, 0.3);
}

TEST(Parameters, DegreesAreStoredInRadians) {
  ScenarioSpec s = example();
  apply(s, *find_parameter("robot.start.angle"), -90);
  EXPECT_DOUBLE_EQ(s.start.heading, 1.5 * 3.141592653589793);
  apply(s, *find_parameter("robot.turnRate"), 180);
  EXPECT_DOUBLE_EQ(s.robot.turn_rate, 3.141592653589793);
}

TEST(Parameters, NumbersAreShownShortest) {
  EXPECT_EQ(format_number(1e9), "1000000000");
  EXPECT_EQ(format_number(-0.5), "-0.5");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1e300), "1e+300");
}

}  // namespace
}  // namespace scout
