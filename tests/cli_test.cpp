// The command line of docs/cli.md: exit codes, the one-line error format, --json, --test and the
// all-or-nothing trace file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "core/random/rng.h"
#include "io/config.h"
#include "support.h"

namespace scout {
namespace {

using testing::run_scout;
using testing::source_path;

/// stderr is exactly one line `scout: error: …` containing `fragment`.
void expect_one_error_line(const testing::Outcome& o, const std::string& fragment) {
  EXPECT_EQ(o.err.rfind("scout: error: ", 0), 0u) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_NE(o.err.find(fragment), std::string::npos) << o.err;
}

TEST(Cli, HelpAndVersionSucceed) {
  const auto help = run_scout({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("run"), std::string::npos);
  EXPECT_NE(help.out.find("validate"), std::string::npos);
  const auto run_help = run_scout({"run", "--help"});
  EXPECT_EQ(run_help.exit_code, 0);
  EXPECT_NE(run_help.out.find("--trace"), std::string::npos);
  const auto version = run_scout({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_TRUE(std::regex_search(version.out, std::regex(R"(^scout \d+\.\d+\.\d+)")));
}

TEST(Cli, UsageErrorsExitTwoWithOneLine) {
  const auto none = run_scout({});
  EXPECT_EQ(none.exit_code, 2);
  expect_one_error_line(none, "subcommand");
  const auto flag = run_scout({"run", source_path("configs/example.xml"), "--no-such-flag"});
  EXPECT_EQ(flag.exit_code, 2);
  expect_one_error_line(flag, "--no-such-flag");
  const auto unknown = run_scout({"frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2);
  const auto bad_number = run_scout({"run", source_path("configs/example.xml"), "--seed", "x"});
  EXPECT_EQ(bad_number.exit_code, 2);
  expect_one_error_line(bad_number, "--seed");
  for (const char* rt : {"0", "-5", "nan", "inf"}) {
    const auto o = run_scout({"run", source_path("configs/example.xml"), "--runtime", rt});
    EXPECT_EQ(o.exit_code, 2) << rt;
    expect_one_error_line(o, "--runtime");
  }
  const auto test = run_scout({"run", source_path("configs/example.xml"), "--test", "5"});
  EXPECT_EQ(test.exit_code, 2);
  expect_one_error_line(test, "--test 5 is out of range");
}

TEST(Cli, MissingOrBrokenConfigExitsTwoWithFileAndLine) {
  const auto missing = run_scout({"validate", "/nonexistent/scout.xml"});
  EXPECT_EQ(missing.exit_code, 2);
  expect_one_error_line(missing, "/nonexistent/scout.xml");

  testing::TempDir dir;
  const std::string bad = dir.file("bad.xml");
  testing::write_file(bad, "<root>\n  <tests>3</tests>\n  <oops/>\n</root>\n");
  for (const char* cmd : {"validate", "run"}) {
    const auto o = run_scout({cmd, bad});
    EXPECT_EQ(o.exit_code, 2) << cmd;
    EXPECT_TRUE(std::regex_search(o.err, std::regex("^scout: error: " + bad + ":[0-9]+: ")))
        << o.err;
    expect_one_error_line(o, bad);
  }
  testing::write_file(bad, std::string("\x89PNG\r\n\x1a\n\0\0\0binary", 17));
  const auto binary = run_scout({"validate", bad});
  EXPECT_EQ(binary.exit_code, 2);
  EXPECT_TRUE(std::regex_search(binary.err, std::regex("^scout: error: " + bad + ":[0-9]+: ")))
      << binary.err;
}

TEST(Cli, ValidateAcceptsTheBundledConfigs) {
  for (const char* c : {"configs/example.xml", "configs/referenced.xml", "configs/cluttered.xml"}) {
    const auto o = run_scout({"validate", source_path(c)});
    EXPECT_EQ(o.exit_code, 0) << c << ": " << o.err;
    EXPECT_NE(o.out.find("ok"), std::string::npos);
    EXPECT_TRUE(o.err.empty());
  }
}

TEST(Cli, JsonPrintsOneObjectPerTest) {
  testing::TempDir dir;
  std::string text = testing::read_file(source_path("configs/example.xml"));
  const auto at = text.find("<tests>");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find("</tests>") - at, "<tests>3");
  const std::string path = dir.file("three.xml");
  testing::write_file(path, text);
  const io::Config cfg = io::load_config(path);

  const auto o = run_scout({"run", path, "--headless", "--runtime", "5", "--json"});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  std::istringstream lines(o.out);
  std::string line;
  std::uint64_t test = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["seed"].get<std::uint64_t>(),
              test_seed(cfg.scenario.base_seed, cfg.scenario.environment.name,
                        cfg.scenario.strategy, test));
    EXPECT_EQ(j["steps"].get<std::uint64_t>(), 300u);
    EXPECT_DOUBLE_EQ(j["sim_time"].get<double>(), 5.0);
    EXPECT_GE(j["path_length"].get<double>(), 0.0);
    EXPECT_GE(j["collisions"].get<std::uint64_t>(), 0u);
    ++test;
  }
  EXPECT_EQ(test, 3u);
  // --test picks one, and it is the same run as in the full sequence.
  const auto one =
      run_scout({"run", path, "--headless", "--runtime", "5", "--json", "--test", "2"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, o.out.substr(o.out.find('\n', o.out.find('\n') + 1) + 1));
}

TEST(Cli, UnwritableTraceLeavesNothingBehind) {
  testing::TempDir dir;
  const std::string trace = dir.file("no/such/dir/t.jsonl");
  const auto o =
      run_scout({"run", source_path("configs/example.xml"), "--headless", "--trace", trace});
  EXPECT_EQ(o.exit_code, 2);
  expect_one_error_line(o, trace);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(Cli, TheSeedsAutomationAppendsALinePerTestToTheResultsFile) {
  testing::TempDir dir;
  std::string text = testing::read_file(source_path("configs/example.xml"));
  text.replace(text.find("<tests>"), text.find("</tests>") - text.find("<tests>"), "<tests>4");
  // Early exits after 1 s of staying within 1e6 units: every test exits at exactly 1 s.
  text.insert(text.find("<environment"),
              "<stuckDistance>1e6</stuckDistance><stuckTime>1</stuckTime>");
  text.insert(text.find("</root>"), "<results>results.txt</results>\n");
  const std::string path = dir.file("auto.xml");
  testing::write_file(path, text);
  for (int run = 0; run < 2; ++run) {  // appends: the second run adds four more lines
    const auto o = run_scout({"run", path, "--headless", "--json"});
    ASSERT_EQ(o.exit_code, 0) << o.err;
    std::istringstream summaries(o.out), results(testing::read_file(dir.file("results.txt")));
    std::string line;
    std::vector<std::string> lines;
    while (std::getline(results, line)) lines.push_back(line);
    ASSERT_EQ(lines.size(), 4u * (run + 1));
    for (int t = 0; t < 4; ++t) {
      ASSERT_TRUE(std::getline(summaries, line));
      const auto j = nlohmann::json::parse(line);
      std::istringstream fields(lines[4 * run + t]);
      double c = -1, a = -1, e = -1;
      fields >> c >> a >> e;
      EXPECT_EQ(c, j["completeness"].get<double>());  // exact: shortest round-trip form
      EXPECT_EQ(a, j["accuracy"].get<double>());
      ASSERT_TRUE(j["early_exit"].get<bool>());
      EXPECT_EQ(e, 1.0);
      EXPECT_EQ(j["exit_time"].get<double>(), 1.0);
      EXPECT_EQ(j["steps"].get<int>(), 60);
    }
  }
  // One test on its own (--test) does not append.
  ASSERT_EQ(run_scout({"run", path, "--headless", "--test", "1"}).exit_code, 0);
  std::istringstream results(testing::read_file(dir.file("results.txt")));
  EXPECT_EQ(std::count(std::istreambuf_iterator<char>(results), {}, '\n'), 8);
}

/// Each message of docs/cli.md's table of usage and input errors, word for word: the whole of
/// stderr and the exit code, for the command that provokes it.
TEST(Cli, MessagesWordForWord) {
  testing::TempDir dir;
  const std::string config = source_path("configs/example.xml");
  const std::string latin1 = dir.file("latin1.xml");
  testing::write_file(latin1, "<root>\n<!-- caf\xe9 -->\n</root>\n");
  const std::string utf16le = dir.file("le.xml");
  testing::write_file(utf16le, std::string("\xff\xfe<\0r\0/\0>\0", 10));
  const std::string utf16be = dir.file("be.xml");
  testing::write_file(utf16be, std::string("\0<\0r\0/\0>", 8));
  const std::string junk = dir.file("junk.db");
  testing::write_file(junk, std::string(200, 'x'));
  const std::string file = dir.file("file");
  testing::write_file(file, "x");
  const std::string db = dir.file("ok.db");
  ASSERT_EQ(run_scout({"batch", config, "--db", db, "--runtime", "1"}).exit_code, 0);
  std::filesystem::create_directory(dir.file("maps"));
  const std::string maps = dir.file("maps");

  const struct {
    std::vector<std::string> args;
    int exit_code;
    std::string err;
  } cases[] = {
      {{"runn", config}, 2, "unknown command \"runn\"; did you mean \"run\"?"},
      {{"valdate", config}, 2, "unknown command \"valdate\"; did you mean \"validate\"?"},
      {{"frobnicate"},
       2,
       "unknown command \"frobnicate\"; the commands are run, validate, view, batch, merge, "
       "slurm, report, rank (scout --help)"},
      {{"run", config, "--headless", "--tests", "3"},
       2,
       "The following arguments were not expected: --tests 3"},
      {{"run", config, "extra"}, 2, "The following argument was not expected: extra"},
      {{"run", source_path("configs/seed-suite.xml")},
       2,
       source_path("configs/seed-suite.xml") +
           ":8: the document element must be <root>, found <suite>: a suite runs with scout "
           "batch SUITE --db FILE"},
      {{"run", source_path("configs/environments/seed-one.xml")},
       2,
       source_path("configs/environments/seed-one.xml") +
           ":8: the document element must be <root>, found <environment>: an environment file "
           "is named by a config's <environment file=\"…\"/>"},
      {{"validate", latin1},
       2,
       latin1 + ":2: not UTF-8 (byte 0xE9); Scout reads UTF-8 only, whatever an encoding "
                "declaration says"},
      {{"validate", utf16le},
       2,
       utf16le + ":1: the file is UTF-16 (little-endian); Scout reads UTF-8 only (convert it, "
                 "e.g. with iconv -t UTF-8)"},
      {{"run", utf16be},
       2,
       utf16be + ":1: the file is UTF-16 (big-endian); Scout reads UTF-8 only (convert it, e.g. "
                 "with iconv -t UTF-8)"},
      {{"batch", config, "--db", junk},
       2,
       junk + ": not a Scout results database (the file is not SQLite)"},
      {{"report", junk}, 2, junk + ": not a Scout results database (the file is not SQLite)"},
      {{"report", db, "--out", file},
       2,
       file + ": cannot create the output folder: it is a file, not a folder"},
      {{"report", db, "--out", file + "/sub"},
       2,
       file + "/sub: cannot create the output folder: \"" + file + "\" is a file, not a folder"},
      {{"run", config, "--map-out", maps},
       2,
       "--map-out needs a file prefix, not a folder: \"" + maps + "\" would write \"" + maps +
           ".json\"; give e.g. --map-out " + maps + "/map for map.json, map.pgm and map.yaml"},
      {{"run", config, "--map-out", "out/"},
       2,
       "--map-out needs a file prefix, not a folder: \"out/\" would write \"out/.json\"; give "
       "e.g. --map-out out/map for map.json, map.pgm and map.yaml"},
      {{"run", config, "--map-out", ""},
       2,
       "--map-out needs a file prefix, not a folder: \"\" would write \".json\"; give e.g. "
       "--map-out map for map.json, map.pgm and map.yaml"},
      {{"run", config, "--trace", ""}, 2, "--trace needs a file name"},
      {{"run", config, "--map-out", maps + "/no/map"},
       2,
       "--map-out \"" + maps + "/no/map\": no folder \"" + maps + "/no\" to write into"},
  };
  for (const auto& c : cases) {
    const auto o = run_scout(c.args);
    EXPECT_EQ(o.exit_code, c.exit_code) << c.args.front() << " " << c.args.back();
    EXPECT_EQ(o.err, "scout: error: " + c.err + "\n");
    EXPECT_EQ(o.out, "");
  }
  // A refused --map-out writes nothing: no "maps.json" beside the folder, nothing in it.
  EXPECT_FALSE(std::filesystem::exists(maps + ".json"));
  EXPECT_TRUE(std::filesystem::is_empty(maps));
}

TEST(Cli, SingularAndPluralCounts) {
  testing::TempDir dir;
  const std::string config = source_path("configs/example.xml");
  // example.xml has 1 test, 5 obstacles: one of each noun in the singular, one in the plural.
  const auto v = run_scout({"validate", config});
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_EQ(v.out.substr(0, v.out.find('\n')),
            config +
                ": ok: environment \"example\" 50 × 50 with 5 obstacles, strategy "
                "random-walk, 1 test × 120 s");
  const std::string db = dir.file("one.db");
  const auto b = run_scout({"batch", config, "--db", db, "--runtime", "1", "--jobs", "1"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(b.err.substr(0, b.err.find('\n')),
            "batch: suite \"example\": 1 environment × 1 strategy × 1 test × 1 s, shard 0/1, 1 "
            "job, into " +
                db);
  EXPECT_EQ(b.out.rfind(db + ": 1 test in this shard: 0 already done, 1 run in ", 0), 0u) << b.out;
  const auto m = run_scout({"merge", dir.file("merged.db"), db});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(m.out, dir.file("merged.db") + ": 1 row from 1 database\n");
}

TEST(Cli, RunPrintsItsHeaderFirstAndQuietPrintsNothing) {
  testing::TempDir dir;
  std::string text = testing::read_file(source_path("configs/example.xml"));
  text.replace(text.find("<tests>"), text.find("</tests>") - text.find("<tests>"), "<tests>2");
  text.insert(text.find("</root>"), "<results>results.txt</results>\n");
  const std::string path = dir.file("two.xml");
  testing::write_file(path, text);
  const auto o = run_scout({"run", path, "--headless", "--runtime", "1"});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out.substr(0, o.out.find('\n')),
            path + ": random-walk in \"two\" (50 × 50), 2 tests × 1 s at 60 Hz, appending to " +
                dir.file("results.txt"));
  EXPECT_EQ(std::count(o.out.begin(), o.out.end(), '\n'), 3);
  EXPECT_EQ(o.err, "");  // progress only on a terminal
  // --quiet: nothing on stdout or stderr, the results still appended (two more lines).
  const auto quiet = run_scout({"run", path, "--quiet", "--runtime", "1"});
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.out, "");
  EXPECT_EQ(quiet.err, "");
  const std::string results = testing::read_file(dir.file("results.txt"));
  EXPECT_EQ(std::count(results.begin(), results.end(), '\n'), 4);
  // --json is still printed under --quiet.
  const auto json = run_scout({"run", path, "--quiet", "--json", "--runtime", "1", "--test", "1"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_EQ(nlohmann::json::parse(json.out)["steps"].get<int>(), 60);
}

TEST(Cli, ValidateSaysWhatASuiteOrAMapWouldDo) {
  const std::string suite = source_path("configs/seed-suite.xml");
  const auto s = run_scout({"validate", suite});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  // The seed protocol: 3 environments × 4 strategies × 100 tests of 120 s at 60 Hz.
  EXPECT_EQ(s.out, suite +
                       ": ok: suite \"seed\": 3 environments (seed-one, seed-two, "
                       "seed-three) × 4 strategies (wall-following, random-avoidance, "
                       "direct-quadrants, implied-quadrants) × 100 tests × 120 s\n"
                       "batch: 1200 tests, each 120 s (7200 steps at 60 Hz) unless stuck, "
                       "seeds from base seed 1; scout batch " +
                       suite +
                       " --db FILE adds a row per test to the SQLite database FILE, skipping "
                       "those already there\n");
  testing::TempDir dir;
  testing::write_frame_map(dir);  // 20 × 20 pixels of 1 from (−10, −10), 2 obstacle pixels
  const std::string yaml = dir.file("frame.yaml");
  const auto m = run_scout({"validate", yaml});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(m.out, yaml +
                       ": ok: map 20 × 20 pixels of 1 from (-10, -10), 20 × 20 units, 2 "
                       "obstacle pixels (unknown pixels counted as obstacles), image " +
                       dir.file("frame.pgm") +
                       "\nrun: a config names it as <environment file=\"frame.yaml\" "
                       "start=\"X Y YAW\"/> (docs/config.md#map-environments)\n");
  const auto c = run_scout({"validate", source_path("configs/example.xml")});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(c.out.find("\nrun: 1 test in sequence, each 120 s (7200 steps at 60 Hz) unless "
                       "stuck, seeds from base seed 1; "),
            std::string::npos)
      << c.out;
}

}  // namespace
}  // namespace scout
