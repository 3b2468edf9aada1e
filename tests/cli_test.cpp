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

}  // namespace
}  // namespace scout
