#include "io/suite.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <tuple>

#include "core/geometry/vec2.h"
#include "io/config.h"

namespace scout::io {
namespace {

namespace fs = std::filesystem;

const fs::path kConfigs = fs::path(SCOUT_SOURCE_DIR) / "configs";

/// A folder with a suite file, removed at the end of the test.
class SuiteFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("scout-suite-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes `name` in the folder and returns its path.
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  /// A suite whose body lines come after the <base>; line 3 is the first of `body`.
  std::string suite(const std::string& body) {
    return write("s.xml", "<suite name=\"t\">\n<base file=\"" +
                              (kConfigs / "example.xml").string() + "\"/>\n" + body + "</suite>\n");
  }

  /// The error message loading `path` gives ("FILE:LINE: message").
  static std::string error_of(const std::string& path) {
    try {
      load_suite_or_config(path);
    } catch (const InputError& e) {
      return e.located();
    }
    return "no error";
  }

  fs::path dir_;
};

const std::string kEnvs = "<environments><environment file=\"" +
                          (kConfigs / "environments/seed-one.xml").string() +
                          "\"/></environments>\n";
const std::string kRw = "<strategies><strategy>random-walk</strategy></strategies>\n";

TEST(SeedSuite, IsTheSeedProtocol) {
  const Suite s = load_suite((kConfigs / "seed-suite.xml").string());
  EXPECT_EQ(s.name, "seed");
  EXPECT_EQ(s.tests, 100);
  EXPECT_EQ(s.base.runtime, 120.0);
  EXPECT_EQ(s.base.base_seed, 1u);
  ASSERT_EQ(s.environments.size(), 3u);
  EXPECT_EQ(s.environments[2].width, 70.0);
  ASSERT_EQ(s.strategies.size(), 4u);
  EXPECT_EQ(s.strategies[0].name, "wall-following");
  EXPECT_EQ(s.strategies[3].name, "implied-quadrants");
  EXPECT_EQ(s.total_tests(), 1200u);
}

// The map suite gives tb3_sandbox its own start pose (the office base's is outside that map):
// settings are checked against the scenario the batch runs, the environment's start included.
TEST(MapSuite, SettingsAreCheckedWithEachEnvironmentsOwnStart) {
  Suite s = load_suite((kConfigs / "maps/suite.xml").string());
  ASSERT_EQ(s.environments.size(), 2u);
  ASSERT_TRUE(s.environments[1].start.has_value());
  EXPECT_NO_THROW(apply_settings(s, {}));
  EXPECT_NO_THROW(apply_settings(s, parse_settings({"robot.noise=0.01"}, std::nullopt)));
  EXPECT_EQ(s.base.robot.noise, 0.01);
  // Without its own start, the base's pose leaves tb3_sandbox: refused, naming it.
  s.environments[1].start.reset();
  try {
    apply_settings(s, {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("environment \"tb3_sandbox\""), std::string::npos)
        << e.what();
  }
}

TEST(SeedEnvironments, MatchTheThesisDescriptions) {
  // Thesis 5.1: one and two are 50 × 50 with one beacon, three is 70 × 70 with two beacons near
  // the centre; two is far more occluded than one.
  const Config base = load_config((kConfigs / "example.xml").string());
  for (const auto& [name, size, beacons] :
       {std::tuple{"seed-one", 50.0, 1}, {"seed-two", 50.0, 1}, {"seed-three", 70.0, 2}}) {
    const std::string path = (kConfigs / "environments" / (std::string(name) + ".xml")).string();
    const std::string suite_path =
        (fs::temp_directory_path() / ("scout-env-" + std::to_string(::getpid()) + ".xml")).string();
    std::ofstream(suite_path) << "<suite><base file=\"" << (kConfigs / "example.xml").string()
                              << "\"/><environments><environment file=\"" << path
                              << "\"/></environments>" << kRw << "</suite>";
    const Suite s = load_suite(suite_path);
    fs::remove(suite_path);
    const EnvironmentSpec& e = s.environments.at(0);
    EXPECT_EQ(e.name, name);
    EXPECT_EQ(e.width, size);
    EXPECT_EQ(e.height, size);
    int count = 0;
    for (const ObstacleSpec& o : e.obstacles) {
      if (!o.beacon) continue;
      ++count;
      Vec2 c{0, 0};
      for (const Vec2& v : o.vertices) c = c + (1.0 / double(o.vertices.size())) * v;
      EXPECT_LT(std::abs(c.x - size / 2), size * 0.15) << name;
      EXPECT_LT(std::abs(c.y - size / 2), size * 0.15) << name;
    }
    EXPECT_EQ(count, beacons) << name;
  }
  EXPECT_EQ(base.scenario.robot.width, 2.0);
}

TEST(SuiteDtd, TheDocsShowIt) {
  std::ifstream in(fs::path(SCOUT_SOURCE_DIR) / "docs/evaluation.md");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t open = text.find("```dtd\n");
  ASSERT_NE(open, std::string::npos);
  const std::size_t body = open + std::string("```dtd\n").size();
  EXPECT_EQ(text.substr(body, text.find("```", body) - body), suite_dtd());
}

TEST_F(SuiteFiles, ResolvesBaseDefaultsAndOverrides) {
  const Suite s = load_suite(suite(
      "<tests>7</tests>\n<runtime>30</runtime>\n<seed>42</seed>\n" + kEnvs +
      "<strategies><strategy>random-walk</strategy><param name=\"minTurn\" value=\"100\"/>"
      "</strategies>\n<set name=\"robot.noise\" value=\"0.1\"/>\n"
      "<set name=\"robot.turnRate\" value=\"180\"/>\n<set name=\"stuckTime\" value=\"5\"/>\n"));
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.tests, 7);
  EXPECT_EQ(s.base.runtime, 30.0);
  EXPECT_EQ(s.base.base_seed, 42u);
  EXPECT_EQ(s.base.robot.noise, 0.1);
  EXPECT_EQ(s.base.robot.turn_noise, 0.1);  // follows noise: example.xml has no turnNoise
  EXPECT_DOUBLE_EQ(s.base.robot.turn_rate, kPi);
  EXPECT_EQ(s.base.stuck_time, 5.0);
  EXPECT_EQ(s.base.robot.move_rate, 2.0);  // from the base
  ASSERT_EQ(s.strategies.size(), 1u);
  EXPECT_EQ(s.strategies[0].params.at("minTurn"), 100.0);
  EXPECT_EQ(s.strategies[0].params.at("maxTurn"), 270.0);  // the default
  const ScenarioSpec sc = s.scenario(0, 0);
  EXPECT_EQ(sc.environment.name, "seed-one");
  EXPECT_EQ(sc.strategy, "random-walk");
}

TEST_F(SuiteFiles, SweepsMakeTheCartesianProductOfVariants) {
  const Suite s =
      load_suite(suite(kEnvs + kRw +
                       "<sweep name=\"robot.noise\" values=\" 0.0005\n0.05 \"/>\n"
                       "<sweep name=\"behaviour.grid.minGran\" values=\"0.25 0.5 1\"/>\n"));
  ASSERT_EQ(s.sweeps.size(), 2u);
  const std::vector<Variant> v = s.variants();
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(s.total_tests(), 6u * s.environments.size() * s.strategies.size() * s.tests);
  // The first sweep changes slowest; values in shortest fixed form.
  EXPECT_EQ(v[0].name, "robot.noise=0.0005,behaviour.grid.minGran=0.25");
  EXPECT_EQ(v[2].name, "robot.noise=0.0005,behaviour.grid.minGran=1");
  EXPECT_EQ(v[5].name, "robot.noise=0.05,behaviour.grid.minGran=1");
  const ScenarioSpec sc = s.scenario(v[4], 0, 0);
  EXPECT_EQ(sc.robot.noise, 0.05);
  EXPECT_EQ(sc.robot.turn_noise, 0.05);  // follows noise, as a <set> would
  EXPECT_EQ(sc.grid.min_gran, 0.5);
  EXPECT_EQ(s.scenario(0, 0).robot.noise, s.base.robot.noise);  // the base is untouched
  // Without sweeps: one variant named "".
  const Suite plain = load_suite(suite(kEnvs + kRw));
  ASSERT_EQ(plain.variants().size(), 1u);
  EXPECT_EQ(plain.variants()[0].name, "");
}

TEST_F(SuiteFiles, ABadSweepIsOneLineWithItsLine) {
  const std::string start = kEnvs + kRw;
  EXPECT_NE(error_of(suite(start + "<sweep name=\"robot.nois\" values=\"1\"/>\n"))
                .find("<sweep> cannot sweep \"robot.nois\""),
            std::string::npos);
  EXPECT_NE(error_of(suite(start + "<sweep name=\"robot.noise\" values=\"0.1 -1\"/>\n"))
                .find("<sweep> robot.noise must be"),
            std::string::npos);
  EXPECT_NE(error_of(suite(start + "<sweep name=\"robot.noise\" values=\"0.1 0.10\"/>\n"))
                .find("lists 0.10 twice"),
            std::string::npos);
  EXPECT_NE(error_of(suite(start + "<sweep name=\"robot.noise\" values=\" \"/>\n"))
                .find("at least one number"),
            std::string::npos);
  EXPECT_NE(error_of(suite(start + "<set name=\"robot.noise\" value=\"0.1\"/>\n"
                                   "<sweep name=\"robot.noise\" values=\"0.2\"/>\n"))
                .find("robot.noise is both set and swept"),
            std::string::npos);
  EXPECT_NE(error_of(suite(start + "<sweep name=\"robot.noise\" values=\"0.1\"/>\n"
                                   "<sweep name=\"robot.noise\" values=\"0.2\"/>\n"))
                .find("robot.noise is swept twice"),
            std::string::npos);
  // A variant that breaks a relation (minGran ≤ startGran; example.xml's startGran is 2).
  const std::string bad =
      error_of(suite(start + "<sweep name=\"behaviour.grid.minGran\" values=\"1 4\"/>\n"));
  EXPECT_NE(bad.find("variant behaviour.grid.minGran=4"), std::string::npos) << bad;
}

TEST_F(SuiteFiles, WithoutTestsRuntimeOrSeedTakesTheBases) {
  const Suite s = load_suite(suite(kEnvs + kRw));
  EXPECT_EQ(s.tests, 1);  // example.xml's
  EXPECT_EQ(s.base.runtime, 120.0);
  EXPECT_EQ(s.base.base_seed, 1u);
  EXPECT_EQ(s.name, "t");
}

TEST_F(SuiteFiles, AConfigIsASuiteOfOnePair) {
  const Suite s = load_suite_or_config((kConfigs / "example.xml").string());
  EXPECT_EQ(s.name, "example");
  ASSERT_EQ(s.environments.size(), 1u);
  EXPECT_EQ(s.environments[0].name, "example");
  ASSERT_EQ(s.strategies.size(), 1u);
  EXPECT_EQ(s.strategies[0].name, "random-walk");
}

TEST_F(SuiteFiles, EachBadSuiteIsOneLocatedError) {
  const std::string missing =
      suite("<environments>\n<environment file=\"nowhere.xml\"/></environments>\n" + kRw);
  EXPECT_EQ(error_of(missing), missing + ":4: environment file " + (dir_ / "nowhere.xml").string() +
                                   ": cannot open: No such file or directory");

  const std::string unknown =
      suite(kEnvs + "<strategies>\n<strategy>teleport</strategy></strategies>\n");
  EXPECT_EQ(error_of(unknown).rfind(unknown + ":5: unknown strategy \"teleport\"; known", 0), 0u)
      << error_of(unknown);

  const std::string zero = suite("<tests>0</tests>\n" + kEnvs + kRw);
  EXPECT_EQ(error_of(zero),
            zero + ":3: <tests> must be an integer from 1 to 1000000000, got \"0\"");

  const std::string nan = suite("<runtime>nan</runtime>\n" + kEnvs + kRw);
  EXPECT_EQ(error_of(nan), nan +
                               ":3: <runtime> must be a finite number > 0 and ≤ 1000000000, got "
                               "\"nan\"");

  const std::string negative = suite(kEnvs + kRw + "<set name=\"robot.noise\" value=\"-1\"/>\n");
  EXPECT_EQ(error_of(negative),
            negative + ":5: robot.noise must be a finite number ≥ 0 and ≤ 1000000, got \"-1\"");

  const std::string bad_set = suite(kEnvs + kRw + "<set name=\"robot.colour\" value=\"1\"/>\n");
  EXPECT_EQ(error_of(bad_set).rfind(bad_set + ":5: <set> cannot set \"robot.colour\"", 0), 0u)
      << error_of(bad_set);

  const std::string twice = suite(kEnvs + kRw + "<set name=\"stuckTime\" value=\"1\"/>\n" +
                                  "<set name=\"stuckTime\" value=\"2\"/>\n");
  EXPECT_EQ(error_of(twice), twice + ":6: stuckTime is set twice");

  const std::string param =
      suite(kEnvs +
            "<strategies><strategy>random-walk</strategy>\n<param name=\"minTurn\" "
            "value=\"400\"/></strategies>\n");
  EXPECT_EQ(error_of(param),
            param + ":5: parameter minTurn must be a finite number ≥ 0 and ≤ 360, got \"400\"");

  const std::string dup =
      suite("<environments><environment file=\"" +
            (kConfigs / "environments/seed-one.xml").string() + "\"/>\n<environment file=\"" +
            (kConfigs / "environments/seed-one.xml").string() + "\"/></environments>\n" + kRw);
  EXPECT_EQ(error_of(dup).rfind(dup + ":4: two environments are named \"seed-one\"", 0), 0u)
      << error_of(dup);

  const std::string blocked = suite(kEnvs + kRw + "<set name=\"robot.start.x\" value=\"25\"/>\n" +
                                    "<set name=\"robot.start.y\" value=\"25\"/>\n");
  EXPECT_EQ(error_of(blocked).rfind(blocked + ":3: environment \"seed-one\": ", 0), 0u)
      << error_of(blocked);

  const std::string no_base =
      write("n.xml", "<suite>\n<base file=\"missing.xml\"/>\n" + kEnvs + kRw + "</suite>\n");
  EXPECT_EQ(error_of(no_base), no_base + ":2: base config " + (dir_ / "missing.xml").string() +
                                   ": cannot open: No such file or directory");

  const std::string structure = write("x.xml", "<suite>\n" + kEnvs + kRw + "</suite>\n");
  EXPECT_EQ(error_of(structure).rfind(structure + ":1: ", 0), 0u) << error_of(structure);

  const std::string grid =
      suite(kEnvs + kRw + "<set name=\"behaviour.grid.minGran\" value=\"3\"/>\n");
  EXPECT_EQ(error_of(grid),
            grid + ":5: behaviour.grid.minGran must be ≤ behaviour.grid.startGran (2), got \"3\"");
}

}  // namespace
}  // namespace scout::io
