// `scout rank`: the thesis's Tables 5.1–5.3 must give its Table 5.5 and eqs. 5.3–5.6 exactly;
// bad statistics tables and weights get the one-line error and exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support.h"

namespace scout {
namespace {

using testing::run_scout;
using testing::source_path;

const std::vector<std::string> kStrategies = {"wall-following", "random-avoidance",
                                              "direct-quadrants", "implied-quadrants"};
const std::vector<std::string> kCriteria = {"c_mean", "c_var",  "a_mean",
                                            "a_var",  "e_mean", "e_frac"};

void expect_one_error_line(const testing::Outcome& o, const std::string& fragment) {
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(o.err.rfind("scout: error: ", 0), 0u) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_NE(o.err.find(fragment), std::string::npos) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;
}

TEST(Rank, ThesisTablesReproduceTable55AndEquations53To56) {
  const auto o = run_scout({"rank", "--stats", source_path("tests/data/thesis-tables.csv"),
                            "--application", "path-finding", "--json"});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["criteria"], nlohmann::json(kCriteria));
  EXPECT_EQ(j["environments"], nlohmann::json({"one", "two", "three"}));
  // Table 5.5, transcribed row by row (criteria) over the columns (strategies) of the thesis.
  const int table55[6][4] = {{9, 8, 6, 6}, {8, 4, 9, 9},  {5, 8, 10, 7},
                             {7, 6, 8, 8}, {12, 6, 7, 5}, {8, 7, 10, 4}};
  for (int c = 0; c < 6; ++c) {
    for (int s = 0; s < 4; ++s) {
      EXPECT_EQ(j["ranks"][kStrategies[s]][kCriteria[c]], table55[c][s])
          << kStrategies[s] << " " << kCriteria[c];
    }
  }
  // The left-hand sides of eqs. 5.3–5.6, exactly as printed.
  const std::map<std::string, std::vector<double>> equations = {
      {"path-finding", {8.3, 6.4, 8.5, 6.1}},         // eq. 5.3
      {"hazardous-materials", {6.8, 6.9, 8.9, 6.9}},  // eq. 5.4
      {"cleaning", {8.1, 6.7, 9, 5.5}},               // eq. 5.5
      {"safety-critical", {7, 5.6, 8.8, 8.2}},        // eq. 5.6
  };
  ASSERT_EQ(j["applications"].size(), 4u);
  for (const auto& [name, expected] : equations) {
    for (int s = 0; s < 4; ++s) {
      EXPECT_EQ(j["applications"][name][kStrategies[s]].get<double>(), expected[s])
          << name << " " << kStrategies[s];
    }
  }
  for (int s = 0; s < 4; ++s) {
    EXPECT_EQ(j["scores"][kStrategies[s]].get<double>(), equations.at("path-finding")[s]);
  }
  // Without a selection there is no "scores" member.
  const auto plain =
      run_scout({"rank", "--stats", source_path("tests/data/thesis-tables.csv"), "--json"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("scores"));
}

TEST(Rank, TextShowsTheTableAndTheWinners) {
  const auto o = run_scout({"rank", "--stats", source_path("tests/data/thesis-tables.csv")});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find(
                "e_mean                 12                 6                 7                  5"),
            std::string::npos)
      << o.out;
  // The thesis's conclusions per application (5.5.2).
  EXPECT_NE(o.out.find("6.1  implied-quadrants"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("6.9     wall-following"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("8.2   random-avoidance"), std::string::npos) << o.out;
}

TEST(Rank, CustomWeights) {
  // Weight 1 on c_mean alone: the scores are the c_mean rank sums; 0.5 on e_frac adds half its.
  const auto o = run_scout({"rank", "--stats", source_path("tests/data/thesis-tables.csv"),
                            "--weights", "1,0,0,0,0,0.5", "--json"});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["scores"]["wall-following"].get<double>(), 9 + 4);
  EXPECT_EQ(j["scores"]["random-avoidance"].get<double>(), 8 + 3.5);
  EXPECT_EQ(j["scores"]["direct-quadrants"].get<double>(), 6 + 5);
  EXPECT_EQ(j["scores"]["implied-quadrants"].get<double>(), 6 + 2);
  const auto text = run_scout({"rank", "--stats", source_path("tests/data/thesis-tables.csv"),
                               "--weights", "1,0,0,0,0,0.5"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("custom (1,0,0,0,0,0.5)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("custom: best implied-quadrants"), std::string::npos) << text.out;
}

/// A statistics table of version 2 (docs/statistics.md#files): the thesis's columns, then
/// coverage, t50, t90, t99 (Kaplan–Meier median, low, high, fraction), ate, ates and f1.
std::string truth_csv() {
  const std::string header =
      "environment,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac,coverage_mean,coverage_var,"
      "t50_median,t50_low,t50_high,t50_frac,t90_median,t90_low,t90_high,t90_frac,t99_median,"
      "t99_low,t99_high,t99_frac,ate_mean,ate_var,ates_mean,ates_var,f1_mean,f1_var\n";
  // Per row: coverage, t90 (median or empty, fraction), ate, f1; the thesis's columns equal.
  const auto row = [](const std::string& env, const std::string& strategy, const char* coverage,
                      const char* t90, const char* t90_frac, const char* ate, const char* f1) {
    return env + "," + strategy + ",10,0.3,0.01,0.2,0.01,,0," + coverage + ",0.01,20,10,30,1," +
           t90 + ",,," + t90_frac + ",,,,0," + ate + ",0.01,0.3,0.01," + f1 + ",0.01\n";
  };
  // Environment a: coverage ranks x 1, y 2; t90 x 100 (frac 0.6) vs y 80 (0.7): y 1, x 2; ate
  // x 0.5, y 0.4: y 1, x 2; f1 x 0.3, y 0.2: x 1, y 2. Environment b: coverage tie (1, 1);
  // t90 neither reached, x reached more (0.4 vs 0.1): x 1, y 2; ate tie; f1 y 1, x 2.
  return header + row("a", "x", "0.9", "100", "0.6", "0.5", "0.3") +
         row("a", "y", "0.8", "80", "0.7", "0.4", "0.2") +
         row("b", "x", "0.5", "", "0.4", "0.6", "0.1") +
         row("b", "y", "0.5", "", "0.1", "0.6", "0.4");
}

TEST(Rank, GroundTruthCriteriaAndNamedWeights) {
  testing::TempDir dir;
  const std::string csv = dir.file("truth.csv");
  testing::write_file(csv, truth_csv());
  const auto o = run_scout(
      {"rank", "--stats", csv, "--weights", "coverage=0.5,t90=0.25,map_f1=0.25", "--json"});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  std::vector<std::string> criteria = kCriteria;
  criteria.insert(criteria.end(), {"coverage", "t90", "ate", "map_f1"});
  EXPECT_EQ(j["criteria"], nlohmann::json(criteria));
  const nlohmann::json& r = j["ranks"];
  EXPECT_EQ(r["x"]["coverage"], 1 + 1);
  EXPECT_EQ(r["y"]["coverage"], 2 + 1);
  EXPECT_EQ(r["x"]["t90"], 2 + 1);
  EXPECT_EQ(r["y"]["t90"], 1 + 2);
  EXPECT_EQ(r["x"]["ate"], 2 + 1);
  EXPECT_EQ(r["y"]["ate"], 1 + 1);
  EXPECT_EQ(r["x"]["map_f1"], 1 + 2);
  EXPECT_EQ(r["y"]["map_f1"], 2 + 1);
  // 0.5 · coverage + 0.25 · t90 + 0.25 · map_f1.
  EXPECT_EQ(j["scores"]["x"].get<double>(), 0.5 * 2 + 0.25 * 3 + 0.25 * 3);
  EXPECT_EQ(j["scores"]["y"].get<double>(), 0.5 * 3 + 0.25 * 3 + 0.25 * 3);
  // The thesis's applications are unchanged by the extra criteria: c_… all tie.
  EXPECT_EQ(j["applications"]["cleaning"]["x"].get<double>(),
            j["applications"]["cleaning"]["y"].get<double>());
  const auto text = run_scout({"rank", "--stats", csv, "--weights", "ate=1"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("custom (ate=1)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("custom: best y"), std::string::npos) << text.out;
  // A thesis table has no ground truth to weigh.
  expect_one_error_line(run_scout({"rank", "--stats", source_path("tests/data/thesis-tables.csv"),
                                   "--weights", "t90=1"}),
                        "t90 is not in this statistics table");
}

TEST(Rank, TiesAndMissingExitTimeFromCsv) {
  testing::TempDir dir;
  const std::string csv = dir.file("s.csv");
  // Two environments; in "a" x and y tie on c_mean (1, 1, 3) and z never exits early (best
  // e_mean); in "b" all three tie on everything.
  testing::write_file(csv,
                      "environment,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac\n"
                      "a,x,10,0.5,0.1,0.7,0.01,30,0.2\n"
                      "a,y,10,0.5,0.2,0.8,0.02,40,0.3\n"
                      "a,z,10,0.4,0.3,0.9,0.03,,0\n"
                      "\n"
                      "b,x,10,0.1,0.1,0.1,0.1,10,0.1\r\n"
                      "b,y,10,0.1,0.1,0.1,0.1,10,0.1\n"
                      "b,z,10,0.1,0.1,0.1,0.1,10,0.1\n");
  const auto o = run_scout({"rank", "--stats", csv, "--json"});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const nlohmann::json r = nlohmann::json::parse(o.out)["ranks"];
  EXPECT_EQ(r["x"]["c_mean"], 1 + 1);
  EXPECT_EQ(r["y"]["c_mean"], 1 + 1);
  EXPECT_EQ(r["z"]["c_mean"], 3 + 1);
  EXPECT_EQ(r["z"]["e_mean"], 1 + 1);
  EXPECT_EQ(r["y"]["e_mean"], 2 + 1);
  EXPECT_EQ(r["x"]["e_mean"], 3 + 1);
  EXPECT_EQ(r["z"]["e_frac"], 1 + 1);
  EXPECT_EQ(r["x"]["a_mean"], 3 + 1);
}

TEST(Rank, MalformedCsvIsOneLineErrorWithItsLine) {
  testing::TempDir dir;
  const std::string header = "environment,strategy,n,c_mean,c_var,a_mean,a_var,e_mean,e_frac\n";
  const std::string good = "a,x,10,0.5,0.1,0.7,0.01,30,0.2\n";
  struct Case {
    std::string text;
    std::string fragment;
  };
  const Case cases[] = {
      {"", ":1: empty file"},
      {"environment,strategy\n" + good, ":1: expected the header"},
      {header + "a,x,10,0.5\n", ":2: expected 9 fields, found 4"},
      {header + good + "a,y,10,nan,0.1,0.7,0.01,30,0.2\n", ":3: c_mean must be a finite number"},
      {header + "a,x,10,0.5,0.1,0.7,inf,30,0.2\n", ":2: a_var must be a finite number"},
      {header + "a,x,10,0.5x,0.1,0.7,0.01,30,0.2\n", ":2: c_mean must be a finite number"},
      {header + "a,x,0,0.5,0.1,0.7,0.01,30,0.2\n", ":2: n must be a positive integer"},
      {header + "a,x,2.5,0.5,0.1,0.7,0.01,30,0.2\n", ":2: n must be a positive integer"},
      {header + "a,x,10,0.5,-0.1,0.7,0.01,30,0.2\n", ":2: a variance is negative"},
      {header + "a,x,10,0.5,0.1,0.7,0.01,30,10\n", ":2: e_frac must be a fraction"},
      {header + "a,x,10,0.5,0.1,0.7,0.01,,0.2\n", ":2: e_mean is empty but e_frac is not 0"},
      {header + "a,x,10,0.5,0.1,0.7,0.01,30,0\n", ":2: e_mean is set but e_frac is 0"},
      {header + good + good, ":3: a second row for (a, x)"},
      {header + "\"a,x,10,0.5,0.1,0.7,0.01,30,0.2\n", ":2: unterminated quoted field"},
      {header, ":1: no statistics rows"},
      {header + good + "b,y,10,0.5,0.1,0.7,0.01,30,0.2\n",
       ": incomplete table: environment a has no row for strategy y"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const std::string path = dir.file("bad" + std::to_string(k++) + ".csv");
    testing::write_file(path, c.text);
    SCOPED_TRACE(c.fragment);
    const auto o = run_scout({"rank", "--stats", path});
    expect_one_error_line(o, path + c.fragment);
  }
  expect_one_error_line(run_scout({"rank", "--stats", dir.file("missing.csv")}), "no such file");
  expect_one_error_line(run_scout({"rank", "--stats", dir.path().string()}), "no such file");
}

TEST(Rank, BadWeightsAndUsage) {
  const std::string csv = source_path("tests/data/thesis-tables.csv");
  expect_one_error_line(run_scout({"rank", "--stats", csv, "--weights", "1,2,3"}),
                        "--weights needs 6 numbers");
  expect_one_error_line(run_scout({"rank", "--stats", csv, "--weights", "1,2,3,4,5,6,7"}), "got 7");
  expect_one_error_line(run_scout({"rank", "--stats", csv, "--weights", "1,2,3,4,5,nan"}),
                        "\"nan\" is not a finite");
  expect_one_error_line(run_scout({"rank", "--stats", csv, "--weights", "1,2,3,4,inf,0"}),
                        "\"inf\" is not a finite");
  expect_one_error_line(run_scout({"rank", "--stats", csv, "--weights", "1,2,,4,5,6"}),
                        "\"\" is not a finite");
  expect_one_error_line(run_scout({"rank", "--stats", csv, "--weights", "1,-2,3,4,5,6"}),
                        "\"-2\" is not a finite non-negative");
  expect_one_error_line(run_scout({"rank", "--stats", csv, "--weights", "coverage=1,speed=2"}),
                        "unknown criterion \"speed\"");
  expect_one_error_line(run_scout({"rank", "--stats", csv, "--weights", "ate=1,ate=2"}),
                        "ate given twice");
  expect_one_error_line(run_scout({"rank", "--stats", csv, "--weights", "ate=-1"}),
                        "\"-1\" is not a finite non-negative");
  expect_one_error_line(run_scout({"rank", "--stats", csv, "--weights", "ate=1,0.5"}),
                        "\"0.5\" is not NAME=W");
  expect_one_error_line(run_scout({"rank", "--stats", csv, "--application", "mowing"}),
                        "unknown \"mowing\"");
  expect_one_error_line(
      run_scout({"rank", "--stats", csv, "--application", "cleaning", "--weights", "1,1,1,1,1,1"}),
      "excludes");
  expect_one_error_line(run_scout({"rank"}), "--stats");
  const auto help = run_scout({"rank", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--weights"), std::string::npos);
  EXPECT_NE(help.out.find("safety-critical"), std::string::npos);
}

}  // namespace
}  // namespace scout
