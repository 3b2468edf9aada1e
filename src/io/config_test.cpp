#include "io/config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/geometry/vec2.h"

namespace scout::io {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = SCOUT_SOURCE_DIR;
const fs::path kTestdata = kSource / "src/io/testdata";
const fs::path kConfigs = kSource / "configs";

std::string testdata(const std::string& name) {
  return (kTestdata / name).string();
}
std::string config_file(const std::string& name) {
  return (kConfigs / name).string();
}

// The minimal seed-style file of docs/config.md, one element per line so each has its own line
// number.
constexpr std::string_view kBase = R"(<root>
  <tests>100</tests>
  <environment width="50" height="50">
    <polygon beacon="true">
      <vertex x="23" y="23"/><vertex x="27" y="23"/><vertex x="27" y="27"/><vertex x="23" y="27"/>
    </polygon>
  </environment>
  <robot width="2" height="1.5">
    <start><vertex x="5" y="5"/></start>
    <moveRate>2</moveRate>
    <turnRate>90</turnRate>
    <lidarRate>360</lidarRate>
    <noise>0.05</noise>
  </robot>
  <behaviour>
    <grid>
      <startGran>2</startGran>
      <minGran>0.5</minGran>
      <split>0.5</split>
    </grid>
    <strategy>random-walk</strategy>
  </behaviour>
  <display width="800" height="800">
    <default><robotV/><lidarV/><obstaclesV/><beaconsV/><pathV/><gridV/></default>
    <runtime>120</runtime>
  </display>
</root>
)";

/// kBase with its line `line` (1-based) replaced by `replacement` (which may hold newlines).
std::string replace_line(std::string_view text, int line, std::string_view replacement) {
  std::string out;
  std::istringstream in{std::string(text)};
  std::string current;
  for (int n = 1; std::getline(in, current); ++n) {
    out += n == line ? std::string(replacement) : current;
    out += '\n';
  }
  return out;
}

/// A fresh folder for files a test writes, removed afterwards.
class ConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("scout-io-" + std::to_string(::getpid()) + "-" +
                                        info->test_suite_name() + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, std::string_view text) const {
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  /// Writes kBase with one line replaced and returns its path.
  std::string variant(int line, std::string_view replacement) const {
    return write("config.xml", replace_line(kBase, line, replacement));
  }
  /// Writes kBase with its inline environment (lines 3 to 7) replaced by `element`, keeping the
  /// line numbers of what follows, and returns its path.
  std::string env_variant(std::string_view element) const {
    std::string text(kBase);
    for (int line = 4; line <= 7; ++line) text = replace_line(text, line, "");
    return write("config.xml", replace_line(text, 3, element));
  }

  fs::path dir_;
};

/// The InputError that loading `path` throws.
::testing::AssertionResult fails_with(const std::string& path, const std::string& file, long line,
                                      const std::string& fragment) {
  try {
    load_config(path);
  } catch (const InputError& e) {
    if (e.file() == file && e.line() == line &&
        std::string(e.what()).find(fragment) != std::string::npos &&
        std::string(e.what()).find('\n') == std::string::npos) {
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "got " << e.located() << "\nwanted " << file << ":"
                                         << line << ": …" << fragment << "…";
  }
  return ::testing::AssertionFailure() << path << " loaded without an error";
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- The shipped configs --------------------------------------------------------------------

TEST(ShippedConfigs, ExampleHasExactValues) {
  const Config c = load_config(config_file("example.xml"));
  EXPECT_EQ(c.path, config_file("example.xml"));
  EXPECT_EQ(c.tests, 1);
  const ScenarioSpec& s = c.scenario;
  EXPECT_EQ(s.environment.name, "example");
  EXPECT_EQ(s.environment.width, 50.0);
  EXPECT_EQ(s.environment.height, 50.0);
  ASSERT_EQ(s.environment.obstacles.size(), 5u);
  EXPECT_TRUE(s.environment.obstacles[0].beacon);
  EXPECT_FALSE(s.environment.obstacles[1].beacon);
  const std::vector<Vec2> beacon = {{23, 23}, {27, 23}, {27, 27}, {23, 27}};
  EXPECT_EQ(s.environment.obstacles[0].vertices, beacon);
  EXPECT_EQ(s.environment.obstacles[3].vertices.size(), 6u);
  EXPECT_EQ(s.robot.width, 2.0);
  EXPECT_EQ(s.robot.height, 1.5);
  EXPECT_EQ(s.robot.move_rate, 2.0);
  EXPECT_DOUBLE_EQ(s.robot.turn_rate, kPi / 2);
  EXPECT_DOUBLE_EQ(s.detector.lidar_rate, 2 * kPi);
  EXPECT_EQ(s.robot.noise, 0.05);
  EXPECT_EQ(s.robot.turn_noise, 0.05);
  EXPECT_EQ(s.detector.max_range, kInf);
  EXPECT_EQ(s.detector.range_noise, 0.0);
  EXPECT_EQ(s.start, (Pose{{5, 5}, 0.0}));
  EXPECT_EQ(s.grid.start_gran, 2.0);
  EXPECT_EQ(s.grid.min_gran, 0.5);
  EXPECT_EQ(s.grid.split, 0.5);
  EXPECT_EQ(s.strategy, "random-walk");
  EXPECT_EQ(s.strategy_params, (StrategyParams{{"maxTurn", 270.0}, {"minTurn", 90.0}}));
  EXPECT_EQ(s.step_rate, 60.0);
  EXPECT_EQ(s.runtime, 120.0);
  EXPECT_EQ(s.base_seed, 1u);
  EXPECT_EQ(c.display.width, 800);
  EXPECT_EQ(c.display.height, 800);
  EXPECT_EQ(c.display.overlays, (std::vector<std::string>{"robotV", "lidarV", "obstaclesV",
                                                          "beaconsV", "pathV", "gridV"}));
  EXPECT_EQ(c.results_file, "");
}

TEST(ShippedConfigs, ExampleCarriesTheBuiltInDtd) {
  // The example's inline DOCTYPE documents the structure; it must be exactly the DTD Scout
  // validates against (the loader itself ignores it).
  std::ifstream in(config_file("example.xml"));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::size_t open = text.find("<!DOCTYPE root [\n");
  const std::size_t close = text.find("]>");
  ASSERT_NE(open, std::string::npos);
  ASSERT_NE(close, std::string::npos);
  const std::size_t body = open + std::string("<!DOCTYPE root [\n").size();
  EXPECT_EQ(text.substr(body, close - body), config_dtd());
}

TEST(ShippedConfigs, TheDocsShowTheBuiltInDtd) {
  std::ifstream in(kSource / "docs/config.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::size_t open = text.find("```dtd\n");
  ASSERT_NE(open, std::string::npos);
  const std::size_t body = open + std::string("```dtd\n").size();
  EXPECT_EQ(text.substr(body, text.find("```", body) - body), config_dtd());
}

TEST(ShippedConfigs, ReferencedLoadsItsEnvironmentFile) {
  const Config c = load_config(config_file("referenced.xml"));
  const ScenarioSpec& s = c.scenario;
  EXPECT_EQ(c.tests, 3);
  EXPECT_EQ(s.base_seed, 7u);
  EXPECT_EQ(s.environment.name, "open");
  EXPECT_EQ(s.environment.width, 50.0);
  EXPECT_EQ(s.environment.height, 50.0);
  ASSERT_EQ(s.environment.obstacles.size(), 1u);
  EXPECT_TRUE(s.environment.obstacles[0].beacon);
  EXPECT_EQ(s.start.position, (Vec2{10, 10}));
  EXPECT_DOUBLE_EQ(s.start.heading, kPi / 4);
  EXPECT_EQ(s.robot.noise, 0.05);
  EXPECT_EQ(s.robot.turn_noise, 0.02);
  EXPECT_EQ(s.detector.max_range, 30.0);
  EXPECT_EQ(s.strategy_params, (StrategyParams{{"maxTurn", 270.0}, {"minTurn", 120.0}}));
  EXPECT_EQ(s.runtime, 60.0);
  EXPECT_EQ(c.display.width, 640);
  EXPECT_EQ(c.display.overlays,
            (std::vector<std::string>{"robotV", "obstaclesV", "beaconsV", "pathV"}));
}

TEST(ShippedConfigs, ClutteredHasTheShapesThePropertyTestsNeed) {
  const Config c = load_config(config_file("cluttered.xml"));
  const EnvironmentSpec& env = c.scenario.environment;
  EXPECT_EQ(env.name, "cluttered");
  EXPECT_EQ(env.width, 50.0);
  EXPECT_EQ(env.height, 50.0);
  EXPECT_GE(env.obstacles.size(), 15u);
  EXPECT_LE(env.obstacles.size(), 25u);
  int beacons = 0, out_of_bounds = 0, concave = 0, slivers = 0;
  for (const ObstacleSpec& o : env.obstacles) {
    beacons += o.beacon;
    bool out = false;
    double min_x = kInf, max_x = -kInf, min_y = kInf, max_y = -kInf;
    for (Vec2 v : o.vertices) {
      out = out || v.x < 0 || v.x > env.width || v.y < 0 || v.y > env.height;
      min_x = std::min(min_x, v.x), max_x = std::max(max_x, v.x);
      min_y = std::min(min_y, v.y), max_y = std::max(max_y, v.y);
    }
    out_of_bounds += out;
    slivers += std::min(max_x - min_x, max_y - min_y) <= 0.05 + 1e-12;
    // Concave: the cross products of consecutive edges do not all share a sign.
    int pos = 0, neg = 0;
    const std::size_t n = o.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double z = orient(o.vertices[i], o.vertices[(i + 1) % n], o.vertices[(i + 2) % n]);
      pos += z > 0, neg += z < 0;
    }
    concave += pos > 0 && neg > 0;
  }
  EXPECT_GE(beacons, 1);
  EXPECT_GE(out_of_bounds, 2);
  EXPECT_GE(concave, 3);
  EXPECT_GE(slivers, 2);
}

TEST(ShippedConfigs, EveryConfigLoads) {
  int loaded = 0;
  for (const auto& entry : fs::directory_iterator(kConfigs)) {
    if (entry.path().extension() != ".xml") continue;
    if (entry.path().stem().string().ends_with("-suite")) continue;  // suites: suite_test.cpp
    EXPECT_NO_THROW(load_config(entry.path().string())) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 3);
}

TEST(ShippedConfigs, LoadInParallel) {
  // Thread-safe enough for a parallel batch: libxml2 is initialised once, errors are collected
  // per thread, and each load parses its own copy of the DTD.
  std::vector<std::thread> threads;
  std::vector<int> ok(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < 10; ++k) {
        ok[t] += load_config(config_file("cluttered.xml")).scenario.environment.name == "cluttered";
        try {
          load_config(testdata("xxe.xml"));
        } catch (const InputError&) {
          ++ok[t];
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(ok, (std::vector<int>{20, 20, 20, 20}));
}

// ---- Seed-style files and DOCTYPEs ----------------------------------------------------------

TEST_F(ConfigTest, SeedFileWithoutDoctypeLoads) {
  const Config c = load_config(write("plain.xml", kBase));
  EXPECT_EQ(c.tests, 100);
  EXPECT_EQ(c.scenario.environment.name, "plain");
  EXPECT_EQ(c.scenario.strategy, "random-walk");
}

TEST(Doctype, SeedListingOneLoadsAlthoughItIsNotAValidDtd) {
  const Config c = load_config(testdata("seed_listing1.xml"));
  EXPECT_EQ(c.tests, 100);
  EXPECT_EQ(c.scenario.environment.name, "seed_listing1");
  EXPECT_EQ(c.scenario.environment.obstacles.size(), 1u);
}

TEST(Doctype, RemoteDtdIsNeitherFetchedNorUsed) {
  const Config c = load_config(testdata("doctype_system.xml"));
  EXPECT_EQ(c.tests, 100);
}

TEST_F(ConfigTest, LinesStayTrueAfterTheDoctypeIsBlanked) {
  const std::string text =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE root [\n<!-- ]> 'quoted' -->\n<!ATTLIST x y CDATA "
      "\"]>\">\n]>\n" +
      replace_line(kBase, 13, "    <noise>-1</noise>");
  // kBase's line 13 is now line 18.
  EXPECT_TRUE(fails_with(write("c.xml", text), (dir_ / "c.xml").string(), 18, "<noise>"));
}

TEST_F(ConfigTest, CrLfLineEndsCountAsOneLine) {
  std::string text;
  for (char ch : replace_line(kBase, 13, "    <noise>-1</noise>")) {
    if (ch == '\n') text += '\r';
    text += ch;
  }
  const std::string path = write("crlf.xml", text);
  EXPECT_TRUE(fails_with(path, path, 13, "<noise> must be a finite number ≥ 0"));
}

TEST_F(ConfigTest, StructureErrorsNameTheStartTagsFirstLine) {
  // libxml2 itself reports an element at the line where its start tag ends.
  std::string text = replace_line(kBase, 8, "  <robot width=\"2\"\n         height=\"1.5\">");
  text = replace_line(text, 14, "");  // kBase's line 13, <noise>
  const std::string path = write("c.xml", text);
  EXPECT_TRUE(fails_with(path, path, 8, "Element robot content does not follow the DTD"));
}

TEST_F(ConfigTest, EncodingDeclarationIsIgnoredAndUtf8Required) {
  const std::string ascii =
      write("ascii.xml", "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n" + std::string(kBase));
  EXPECT_EQ(load_config(ascii).tests, 100);
  const std::string latin1 =
      write("latin1.xml", "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n" +
                              replace_line(kBase, 21, "    <strategy>caf\xe9</strategy>"));
  EXPECT_TRUE(fails_with(latin1, latin1, 22,
                         "not UTF-8 (byte 0xE9); Scout reads UTF-8 only, whatever an encoding "
                         "declaration says"));
}

// ---- Not XML, malformed XML ---------------------------------------------------------------

TEST_F(ConfigTest, BinaryJunk) {
  std::string junk =
      "\x7f"
      "ELF\x02\x01\x01";
  junk += std::string("\n\n\0\0\x3e", 5);
  const std::string path = write("junk.xml", junk);
  EXPECT_TRUE(fails_with(path, path, 3, "NUL byte"));
  const std::string high = write("high.xml", "<\xff\xfe\x80\x81\n");
  EXPECT_TRUE(fails_with(high, high, 1, "UTF-8"));
}

TEST(NotXml, PlainText) {
  EXPECT_TRUE(fails_with(testdata("plain.txt"), testdata("plain.txt"), 1, "not an XML file"));
}

TEST_F(ConfigTest, EmptyFile) {
  const std::string path = write("empty.xml", "\n\n");
  EXPECT_TRUE(fails_with(path, path, 3, "empty"));
}

TEST_F(ConfigTest, Utf16) {
  const std::string path = write("u16.xml", std::string("\xff\xfe<\0r\0/\0>\0", 10));
  EXPECT_TRUE(fails_with(path, path, 1,
                         "the file is UTF-16 (little-endian); Scout reads UTF-8 only (convert it, "
                         "e.g. with iconv -t UTF-8)"));
  const std::string bom = write("bom.xml", "\xfe\xff<r/>");
  EXPECT_TRUE(fails_with(bom, bom, 1, "the file is UTF-16 (big-endian)"));
  // Without a byte-order mark, by the NUL bytes around the first '<'.
  const std::string le = write("le.xml", std::string("<\0r\0/\0>\0", 8));
  EXPECT_TRUE(fails_with(le, le, 1, "the file is UTF-16 (little-endian)"));
  const std::string be = write("be.xml", std::string("\0<\0r\0/\0>", 8));
  EXPECT_TRUE(fails_with(be, be, 1, "the file is UTF-16 (big-endian)"));
  const std::string u32 = write("u32.xml", std::string("<\0\0\0r\0\0\0", 8));
  EXPECT_TRUE(fails_with(u32, u32, 1, "the file is UTF-32 (little-endian)"));
}

TEST(NotXml, Truncated) {
  EXPECT_TRUE(
      fails_with(testdata("truncated.xml"), testdata("truncated.xml"), 6, "Premature end of data"));
}

TEST_F(ConfigTest, MismatchedTags) {
  const std::string path = variant(10, "    <moveRate>2</moverate>");
  EXPECT_TRUE(fails_with(path, path, 10, "mismatch"));
}

TEST_F(ConfigTest, UndeclaredEntityReference) {
  const std::string path = variant(2, "  <tests>&xxe;</tests>");
  EXPECT_TRUE(fails_with(path, path, 2, "Entity 'xxe' not defined"));
}

TEST_F(ConfigTest, MissingFile) {
  const std::string path = (dir_ / "nowhere.xml").string();
  EXPECT_TRUE(fails_with(path, path, 0, "No such file"));
  EXPECT_TRUE(fails_with(dir_.string(), dir_.string(), 0, "directory"));
}

TEST_F(ConfigTest, FileLargerThanTheCap) {
  std::string text{kBase};
  text += "<!--" + std::string((16u << 20) - text.size(), 'x') + "-->\n";
  const std::string path = write("huge.xml", text);
  EXPECT_TRUE(fails_with(path, path, 0, "larger than 16 MiB"));
}

// ---- DTD violations -------------------------------------------------------------------------

TEST_F(ConfigTest, MissingRequiredElement) {
  const std::string path = variant(13, "");
  EXPECT_TRUE(fails_with(path, path, 8, "Element robot content does not follow the DTD"));
}

TEST_F(ConfigTest, UnknownElement) {
  const std::string path = variant(12, "    <lidarRat>360</lidarRat>");
  EXPECT_TRUE(fails_with(path, path, 12, "No declaration for element lidarRat"));
}

TEST_F(ConfigTest, ElementsOutOfOrder) {
  const std::string text = replace_line(replace_line(kBase, 10, "    <turnRate>90</turnRate>"), 11,
                                        "    <moveRate>2</moveRate>");
  const std::string swapped = write("swapped.xml", text);
  EXPECT_TRUE(fails_with(swapped, swapped, 8, "expecting (start? , moveRate , turnRate"));
}

TEST_F(ConfigTest, MissingRequiredAttribute) {
  const std::string path = variant(8, "  <robot width=\"2\">");
  EXPECT_TRUE(fails_with(path, path, 8, "does not carry attribute height"));
}

TEST_F(ConfigTest, BeaconMustBeTrueOrFalse) {
  const std::string path = variant(4, "    <polygon beacon=\"yes\">");
  EXPECT_TRUE(fails_with(path, path, 4, "not among the enumerated set"));
}

TEST_F(ConfigTest, WrongDocumentElement) {
  std::string text = replace_line(kBase, 1, "<config>");
  text = replace_line(text, 27, "</config>");
  const std::string path = write("c.xml", text);
  EXPECT_TRUE(fails_with(path, path, 1, "the document element must be <root>, found <config>"));
}

TEST_F(ConfigTest, EveryOverlayOfTheSeedListIsAccepted) {
  const Config c =
      load_config(variant(24, "<default><trackerV/><quadrantsV/><seekV/><debugV/></default>"));
  EXPECT_EQ(c.display.overlays,
            (std::vector<std::string>{"trackerV", "quadrantsV", "seekV", "debugV"}));
  const Config none = load_config(variant(24, "<default/>"));
  EXPECT_TRUE(none.display.overlays.empty());
}

// ---- Invalid values -------------------------------------------------------------------------

TEST_F(ConfigTest, TestsMustBeAPositiveInteger) {
  for (const char* bad : {"0", "1.5", "abc", "-3", "", "1000000001"}) {
    const std::string path = variant(2, std::string("  <tests>") + bad + "</tests>");
    EXPECT_TRUE(fails_with(
        path, path, 2,
        "<tests> must be an integer from 1 to 1000000000, got \"" + std::string(bad) + "\""));
  }
  EXPECT_EQ(load_config(variant(2, "  <tests> 7\n</tests>")).tests, 7);
}

TEST_F(ConfigTest, NumbersMustBeFinite) {
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity", "1e999", "0x10", "1,5", "2 m"}) {
    const std::string path = variant(13, std::string("    <noise>") + bad + "</noise>");
    EXPECT_TRUE(fails_with(
        path, path, 13,
        "<noise> must be a finite number ≥ 0 and ≤ 1000000, got \"" + std::string(bad) + "\""));
  }
}

TEST_F(ConfigTest, NoiseMustNotBeNegative) {
  const std::string path = variant(13, "    <noise>-0.01</noise>");
  EXPECT_TRUE(fails_with(path, path, 13,
                         "<noise> must be a finite number ≥ 0 and ≤ 1000000, got \"-0.01\""));
  EXPECT_EQ(load_config(variant(13, "    <noise>0</noise>")).scenario.robot.noise, 0.0);
}

TEST_F(ConfigTest, TurnNoiseMustNotBeNegative) {
  const std::string path = variant(13, "    <noise>0.05</noise><turnNoise>-1</turnNoise>");
  EXPECT_TRUE(fails_with(path, path, 13, "<turnNoise> must be a finite number ≥ 0"));
}

TEST_F(ConfigTest, SplitMustBeInZeroOne) {
  for (const char* bad : {"0", "1.5", "-0.5"}) {
    const std::string path = variant(19, std::string("      <split>") + bad + "</split>");
    EXPECT_TRUE(fails_with(path, path, 19, "<split> must be a finite number > 0 and ≤ 1"));
  }
  EXPECT_EQ(load_config(variant(19, "      <split>1</split>")).scenario.grid.split, 1.0);
}

TEST_F(ConfigTest, MinGranMustNotExceedStartGran) {
  const std::string path = variant(18, "      <minGran>3</minGran>");
  EXPECT_TRUE(
      fails_with(path, path, 18, "<minGran> must be ≤ behaviour.grid.startGran (2), got \"3\""));
  const std::string zero = variant(18, "      <minGran>0</minGran>");
  EXPECT_TRUE(fails_with(zero, zero, 18, "<minGran> must be a finite number > 0"));
  EXPECT_EQ(load_config(variant(18, "      <minGran>2</minGran>")).scenario.grid.min_gran, 2.0);
}

TEST_F(ConfigTest, MinGranMustKeepTheGridAllocatable) {
  const std::string path = variant(18, "      <minGran>0.001</minGran>");
  EXPECT_TRUE(fails_with(path, path, 18, "at most 10000000 cells"));
}

TEST_F(ConfigTest, RuntimeMustBePositive) {
  const std::string path = variant(25, "    <runtime>0</runtime>");
  EXPECT_TRUE(fails_with(path, path, 25,
                         "<runtime> must be a finite number > 0 and ≤ 1000000000, got \"0\""));
}

TEST_F(ConfigTest, RatesMustBePositive) {
  struct Case {
    int line;
    const char* text;
    const char* message;
  };
  for (const Case& c : {
           Case{10, "    <moveRate>0</moveRate>", "<moveRate> must be a finite number > 0"},
           Case{11, "    <turnRate>-90</turnRate>", "<turnRate> must be a finite number > 0"},
           Case{12, "    <lidarRate>0</lidarRate>", "<lidarRate> must be a finite number > 0"},
       }) {
    const std::string path = variant(c.line, c.text);
    EXPECT_TRUE(fails_with(path, path, c.line, c.message));
  }
}

TEST_F(ConfigTest, SizesMustBePositive) {
  struct Case {
    int line;
    const char* text;
    const char* message;
  };
  for (const Case& c : {
           Case{3, "  <environment width=\"0\" height=\"50\">",
                "<environment> width must be a finite number > 0 and ≤ 1000000, got \"0\""},
           Case{3, "  <environment width=\"50\" height=\"-50\">",
                "<environment> height must be a finite number > 0"},
           Case{8, "  <robot width=\"0\" height=\"1.5\">",
                "<robot> width must be a finite number > 0"},
           Case{8, "  <robot width=\"2\" height=\"nan\">",
                "<robot> height must be a finite number > 0"},
           Case{23, "  <display width=\"0\" height=\"800\">",
                "<display> width must be an integer from 1 to 100000, got \"0\""},
           Case{23, "  <display width=\"800\" height=\"800.5\">",
                "<display> height must be an integer from 1 to 100000"},
       }) {
    const std::string path = variant(c.line, c.text);
    EXPECT_TRUE(fails_with(path, path, c.line, c.message));
  }
}

TEST_F(ConfigTest, MagnitudesAreBounded) {
  const std::string path = variant(10, "    <moveRate>1e300</moveRate>");
  EXPECT_TRUE(fails_with(path, path, 10,
                         "<moveRate> must be a finite number > 0 and ≤ 1000000, got \"1e300\""));
  const std::string vertex = variant(9, "    <start><vertex x=\"-1e7\" y=\"5\"/></start>");
  EXPECT_TRUE(fails_with(vertex, vertex, 9,
                         "<vertex> x must be a finite number between -1000000 and 1000000"));
}

TEST_F(ConfigTest, AttributeErrorsNameTheAttributesLine) {
  const std::string path = variant(8, "  <robot width=\"2\"\n         height=\"0\">");
  EXPECT_TRUE(fails_with(path, path, 9, "<robot> height must be"));
}

TEST_F(ConfigTest, UnknownStrategy) {
  const std::string path = variant(21, "    <strategy>spiral</strategy>");
  EXPECT_TRUE(
      fails_with(path, path, 21,
                 "unknown strategy \"spiral\"; known strategies: wall-following (1), "
                 "random-avoidance (2), direct-quadrants (3), implied-quadrants (4), random-walk"));
  const std::string empty = variant(21, "    <strategy> </strategy>");
  EXPECT_TRUE(fails_with(empty, empty, 21, "unknown strategy \"\""));
}

TEST_F(ConfigTest, StrategyNameIsTrimmedAndStoredCanonically) {
  const Config c = load_config(variant(21, "    <strategy>\n      random-walk\n    </strategy>"));
  EXPECT_EQ(c.scenario.strategy, "random-walk");
  for (const StrategyInfo& s : strategies()) {
    if (s.number <= 0) continue;
    std::string line = "<strategy> ";  // (appended: GCC 12 warns falsely on "…" + to_string)
    line += std::to_string(s.number);
    line += " </strategy>";
    EXPECT_EQ(load_config(variant(21, line)).scenario.strategy, s.name);
  }
}

TEST_F(ConfigTest, StrategyParameters) {
  const Config c = load_config(
      variant(21, "<strategy>random-walk</strategy><param name=\"maxTurn\" value=\" 180 \"/>"));
  EXPECT_EQ(c.scenario.strategy_params, (StrategyParams{{"maxTurn", 180.0}, {"minTurn", 90.0}}));
}

TEST_F(ConfigTest, UnknownParameter) {
  const std::string path =
      variant(21, "<strategy>random-walk</strategy>\n<param name=\"speed\" value=\"3\"/>");
  EXPECT_TRUE(fails_with(path, path, 22,
                         "strategy random-walk has no parameter \"speed\"; its parameters: "
                         "minTurn, maxTurn"));
}

TEST_F(ConfigTest, ParameterOutOfRange) {
  for (const char* bad : {"400", "-1", "nan", "ninety"}) {
    const std::string path =
        variant(21, "<strategy>random-walk</strategy>\n<param name=\"minTurn\" value=\"" +
                        std::string(bad) + "\"/>");
    EXPECT_TRUE(fails_with(path, path, 22,
                           "parameter minTurn must be a finite number ≥ 0 and ≤ 360, got \"" +
                               std::string(bad) + "\""));
  }
}

TEST_F(ConfigTest, ParameterGivenTwice) {
  const std::string path = variant(21,
                                   "<strategy>random-walk</strategy><param name=\"minTurn\" "
                                   "value=\"10\"/>\n<param name=\"minTurn\" value=\"20\"/>");
  EXPECT_TRUE(fails_with(path, path, 22, "parameter minTurn is given twice"));
}

TEST_F(ConfigTest, StrategyCheckRejectsMinTurnAboveMaxTurn) {
  const std::string path = variant(21,
                                   "<strategy>random-walk</strategy>\n<param name=\"minTurn\" "
                                   "value=\"200\"/>\n<param name=\"maxTurn\" value=\"100\"/>");
  EXPECT_TRUE(fails_with(path, path, 23, "strategy random-walk: minTurn must not exceed maxTurn"));
}

TEST_F(ConfigTest, Extensions) {
  std::string text = replace_line(kBase, 2,
                                  "  <tests>2</tests><seed>18446744073709551615</seed>"
                                  "<stepRate>120</stepRate>");
  text = replace_line(text, 9, "    <start><vertex x=\"5\" y=\"5\" angle=\"-90\"/></start>");
  text = replace_line(text, 13,
                      "    <noise>0.1</noise><turnNoise>0</turnNoise>"
                      "<detector maxRange=\"12.5\" rangeNoise=\"0.01\"/>");
  text = replace_line(text, 26, "  </display><results>out/results.txt</results>");
  const Config c = load_config(write("ext.xml", text));
  EXPECT_EQ(c.tests, 2);
  EXPECT_EQ(c.scenario.base_seed, 18446744073709551615u);
  EXPECT_EQ(c.scenario.step_rate, 120.0);
  EXPECT_DOUBLE_EQ(c.scenario.start.heading, 1.5 * kPi);
  EXPECT_EQ(c.scenario.robot.noise, 0.1);
  EXPECT_EQ(c.scenario.robot.turn_noise, 0.0);
  EXPECT_EQ(c.scenario.detector.max_range, 12.5);
  EXPECT_EQ(c.scenario.detector.range_noise, 0.01);
  EXPECT_EQ(c.results_file, (dir_ / "out/results.txt").string());
}

TEST_F(ConfigTest, ExtensionValuesAreChecked) {
  struct Case {
    int line;
    const char* text;
    const char* message;
  };
  for (const Case& c : {
           Case{2, "<tests>1</tests><seed>-1</seed>",
                "<seed> must be an integer from 0 to 18446744073709551615, got \"-1\""},
           Case{2, "<tests>1</tests><seed>18446744073709551616</seed>",
                "<seed> must be an integer"},
           Case{2, "<tests>1</tests><stepRate>0</stepRate>",
                "<stepRate> must be a finite number > 0"},
           Case{2, "<tests>1</tests><stepRate>1e6</stepRate>",
                "<stepRate> must be a finite number > 0 and ≤ 100000"},
           Case{13, "<noise>0</noise><detector maxRange=\"0\"/>",
                "<detector> maxRange must be a finite number > 0"},
           Case{13, "<noise>0</noise><detector maxRange=\"inf\"/>",
                "<detector> maxRange must be a finite number > 0"},
           Case{13, "<noise>0</noise><detector rangeNoise=\"-1\"/>",
                "<detector> rangeNoise must be a finite number ≥ 0"},
           Case{26, "</display><results> </results>",
                "<results> must be the path of the results file"},
           Case{9, "<start><vertex x=\"5\" y=\"5\" angle=\"east\"/></start>",
                "<vertex> angle must be a finite number"},
       }) {
    const std::string path = variant(c.line, c.text);
    EXPECT_TRUE(fails_with(path, path, c.line, c.message));
  }
}

// ---- Polygons and the start pose ------------------------------------------------------------

TEST_F(ConfigTest, InvalidPolygons) {
  struct Case {
    const char* vertices;
    const char* message;
  };
  for (const Case& c : {
           Case{"<vertex x=\"1\" y=\"1\"/><vertex x=\"3\" y=\"1\"/>",
                "polygon 2: a polygon needs at least 3 vertices, found 2"},
           Case{"<vertex x=\"1\" y=\"1\"/><vertex x=\"2\" y=\"2\"/><vertex x=\"3\" y=\"3\"/>",
                "polygon 2: the polygon has zero area"},
           Case{"<vertex x=\"10\" y=\"10\"/><vertex x=\"20\" y=\"20\"/><vertex x=\"20\" y=\"10\"/>"
                "<vertex x=\"10\" y=\"16\"/>",
                "polygon 2: edges 1 and 3 intersect: the polygon is not simple"},
           Case{"<vertex x=\"10\" y=\"10\"/><vertex x=\"12\" y=\"10\"/><vertex x=\"12\" y=\"10\"/>"
                "<vertex x=\"12\" y=\"12\"/>",
                "polygon 2: vertices 2 and 3 coincide"},
       }) {
    const std::string path = variant(
        6, std::string("    </polygon>\n    <polygon>\n      ") + c.vertices + "\n    </polygon>");
    EXPECT_TRUE(fails_with(path, path, 7, c.message));
  }
}

TEST(Polygons, InvalidPolygonInAnEnvironmentFileNamesThatFile) {
  EXPECT_TRUE(fails_with(testdata("bad_polygon_config.xml"), testdata("env_bad_polygon.xml"), 5,
                         "polygon 2: edges 1 and 3 intersect"));
}

TEST_F(ConfigTest, AngleOnlyOnTheStartVertex) {
  const std::string path =
      variant(5,
              "      <vertex x=\"23\" y=\"23\"/><vertex x=\"27\" y=\"23\" angle=\"90\"/>"
              "<vertex x=\"27\" y=\"27\"/><vertex x=\"23\" y=\"27\"/>");
  EXPECT_TRUE(fails_with(path, path, 5, "angle is only allowed on the start vertex"));
}

TEST_F(ConfigTest, StartPoseInsideAnObstacle) {
  const std::string path = variant(9, "    <start><vertex x=\"25\" y=\"25\"/></start>");
  EXPECT_TRUE(
      fails_with(path, path, 9, "the robot's footprint at the start pose overlaps obstacle 1"));
  // Touching is not overlapping: the footprint's front edge on the beacon's left edge.
  EXPECT_NO_THROW(load_config(variant(9, "    <start><vertex x=\"22\" y=\"25\"/></start>")));
}

TEST_F(ConfigTest, StartFootprintLeavingTheEnvironment) {
  const std::string path = variant(9, "    <start><vertex x=\"0.5\" y=\"5\"/></start>");
  EXPECT_TRUE(
      fails_with(path, path, 9, "the robot's footprint at the start pose leaves the environment"));
  // Turned by 90°, the 2-unit length lies along y and 1.5 along x: x = 0.8 fits.
  const Config c =
      load_config(variant(9, "    <start><vertex x=\"0.8\" y=\"5\" angle=\"90\"/></start>"));
  EXPECT_DOUBLE_EQ(c.scenario.start.heading, kPi / 2);
}

// ---- Environment files ----------------------------------------------------------------------

TEST(EnvironmentFiles, ChainsAreFollowedAndTheNameIsTheStemOfThePolygonsFile) {
  const Config c = load_config(testdata("chain_config.xml"));
  const EnvironmentSpec& env = c.scenario.environment;
  EXPECT_EQ(env.name, "env_chain_2");
  EXPECT_EQ(env.width, 40.0);
  EXPECT_EQ(env.height, 30.0);
  ASSERT_EQ(env.obstacles.size(), 2u);
  EXPECT_FALSE(env.obstacles[0].beacon);
  EXPECT_TRUE(env.obstacles[1].beacon);
}

TEST_F(ConfigTest, NameAttributeWinsAndTheNearestToTheConfigFirst) {
  write("envs/inner.xml", "<environment name=\"inner-name\" width=\"50\" height=\"50\"/>");
  write("envs/outer.xml", "<environment file=\"inner.xml\"/>");
  EXPECT_EQ(
      load_config(env_variant("<environment file=\"envs/outer.xml\"/>")).scenario.environment.name,
      "inner-name");
  EXPECT_EQ(load_config(env_variant("<environment name=\"mine\" file=\"envs/outer.xml\"/>"))
                .scenario.environment.name,
            "mine");
  const std::string text =
      replace_line(kBase, 3, "  <environment name=\"room 1\" width=\"50\" height=\"50\">");
  EXPECT_EQ(load_config(write("named.xml", text)).scenario.environment.name, "room 1");
  const std::string empty = variant(3, "  <environment name=\" \" width=\"50\" height=\"50\">");
  EXPECT_TRUE(fails_with(empty, empty, 3, "<environment> name must be non-empty, got \"\""));
}

TEST_F(ConfigTest, EnvironmentWithBothFileAndPolygons) {
  const std::string path = variant(3, "  <environment file=\"envs/x.xml\">");
  EXPECT_TRUE(fails_with(path, path, 3, "must not have width, height or polygons of its own"));
  const std::string sized = env_variant("<environment file=\"x.xml\" width=\"5\"/>");
  EXPECT_TRUE(fails_with(sized, sized, 3, "must not have width, height or polygons of its own"));
}

TEST_F(ConfigTest, EnvironmentNeedsASize) {
  const std::string path = variant(3, "  <environment width=\"50\">");
  EXPECT_TRUE(fails_with(path, path, 3, "<environment> needs width and height, or file="));
}

TEST_F(ConfigTest, MissingEnvironmentFile) {
  const std::string path = env_variant("<environment file=\"envs/none.xml\"/>");
  EXPECT_TRUE(fails_with(path, path, 3,
                         "environment file " + (dir_ / "envs/none.xml").string() +
                             ": cannot open: No such file or directory"));
}

TEST(EnvironmentFiles, CycleIsReportedWhereItCloses) {
  EXPECT_TRUE(fails_with(testdata("cycle_config.xml"), testdata("cycle_b.xml"), 4,
                         "environment files refer to each other in a cycle: " +
                             testdata("cycle_config.xml") + " → " + testdata("cycle_a.xml") +
                             " → " + testdata("cycle_b.xml") + " → " + testdata("cycle_a.xml")));
}

TEST_F(ConfigTest, SelfReferenceIsACycle) {
  const std::string self = write("self.xml", "<environment\n file=\"self.xml\"/>");
  const std::string path = env_variant("<environment file=\"self.xml\"/>");
  EXPECT_TRUE(fails_with(path, self, 2, "cycle"));
}

TEST_F(ConfigTest, ChainsAreLimitedInDepth) {
  for (int k = 0; k < 20; ++k) {
    std::string name = "e", next = "<environment file=\"e";
    name += std::to_string(k);
    next += std::to_string(k + 1);
    write(name + ".xml", next + ".xml\"/>");
  }
  const std::string path = env_variant("<environment file=\"e0.xml\"/>");
  EXPECT_TRUE(fails_with(path, (dir_ / "e15.xml").string(), 1, "nested more than 16 deep"));
}

TEST(EnvironmentFiles, DocumentElementMustBeEnvironment) {
  EXPECT_TRUE(fails_with(testdata("wrong_root_config.xml"), testdata("env_wrong_root.xml"), 2,
                         "the document element must be <environment>, found <root>"));
}

// ---- Hostile input --------------------------------------------------------------------------

TEST(Hostile, ExternalEntityIsRefused) {
  EXPECT_TRUE(fails_with(testdata("xxe.xml"), testdata("xxe.xml"), 4,
                         "entity declarations are not allowed in a Scout config"));
}

TEST(Hostile, EntityExpansionIsRefused) {
  EXPECT_TRUE(fails_with(testdata("billion_laughs.xml"), testdata("billion_laughs.xml"), 4,
                         "entity declarations are not allowed in a Scout config"));
}

TEST_F(ConfigTest, EntityInAnEnvironmentFileIsRefused) {
  write("envs/evil.xml",
        "<!DOCTYPE environment [\n<!ENTITY w \"50\">\n]>\n<environment width=\"&w;\" "
        "height=\"50\"/>");
  const std::string path = env_variant("<environment file=\"envs/evil.xml\"/>");
  EXPECT_TRUE(fails_with(path, (dir_ / "envs/evil.xml").string(), 2, "entity declarations"));
}

TEST_F(ConfigTest, SecondDoctypeIsRefused) {
  const std::string path = write(
      "two.xml", "<!DOCTYPE root>\n<!DOCTYPE root [<!ENTITY x \"y\">]>\n" + std::string(kBase));
  EXPECT_TRUE(fails_with(path, path, 2, "only one <!DOCTYPE"));
}

TEST_F(ConfigTest, XIncludeIsNotProcessed) {
  const std::string path =
      variant(2,
              "  <tests xmlns:xi=\"http://www.w3.org/2001/XInclude\"><xi:include "
              "href=\"/etc/passwd\" parse=\"text\"/></tests>");
  EXPECT_TRUE(fails_with(path, path, 2, "No declaration for element include"));
}

}  // namespace
}  // namespace scout::io
