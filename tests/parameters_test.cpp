// The scenario parameter table end to end: each parameter's bounds are refused with the same
// message through a config, a suite's <set> and the command line (--set, --runtime), and --set
// gives the same run as a suite's <set>.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/sim/parameters.h"
#include "eval/db.h"
#include "io/config.h"
#include "io/suite.h"
#include "support.h"

namespace scout::testing {
namespace {

/// A config that gives every parameter of the table, each as {name}.
constexpr const char* kTemplate = R"(<?xml version="1.0"?>
<root>
  <tests>1</tests>
  <stepRate>{stepRate}</stepRate>
  <stuckDistance>{stuckDistance}</stuckDistance>
  <stuckTime>{stuckTime}</stuckTime>
  <truthCell>{truthCell}</truthCell>
  <mapThreshold>{mapThreshold}</mapThreshold>
  <environment width="50" height="50"/>
  <robot width="{robot.width}" height="{robot.height}">
    <start><vertex x="{robot.start.x}" y="{robot.start.y}" angle="{robot.start.angle}"/></start>
    <moveRate>{robot.moveRate}</moveRate>
    <turnRate>{robot.turnRate}</turnRate>
    <lidarRate>{robot.lidarRate}</lidarRate>
    <noise>{robot.noise}</noise>
    <turnNoise>{robot.turnNoise}</turnNoise>
    <detector maxRange="{robot.detector.maxRange}" rangeNoise="{robot.detector.rangeNoise}"/>
    <lidar beams="{robot.lidar.beams}" fov="{robot.lidar.fov}" rate="{robot.lidar.rate}" maxRange="{robot.lidar.maxRange}" rangeNoise="{robot.lidar.rangeNoise}"/>
  </robot>
  <behaviour>
    <grid><startGran>{behaviour.grid.startGran}</startGran><minGran>{behaviour.grid.minGran}</minGran><split>{behaviour.grid.split}</split></grid>
    <occupancy cell="{behaviour.occupancy.cell}"/>
    <collisionThreshold>{behaviour.collisionThreshold}</collisionThreshold>
    <strategy>random-walk</strategy>
  </behaviour>
  <display width="800" height="800"><default/><runtime>{runtime}</runtime></display>
</root>
)";

/// A valid value of each parameter, as written.
const std::map<std::string, std::string> kValid = {
    {"robot.width", "2"},
    {"robot.height", "1.5"},
    {"robot.moveRate", "2"},
    {"robot.turnRate", "90"},
    {"robot.noise", "0.05"},
    {"robot.turnNoise", "0.05"},
    {"robot.start.x", "5"},
    {"robot.start.y", "5"},
    {"robot.start.angle", "0"},
    {"robot.lidarRate", "360"},
    {"robot.detector.maxRange", "100"},
    {"robot.detector.rangeNoise", "0"},
    {"robot.lidar.beams", "12"},
    {"robot.lidar.fov", "270"},
    {"robot.lidar.rate", "10"},
    {"robot.lidar.maxRange", "30"},
    {"robot.lidar.rangeNoise", "0.01"},
    {"behaviour.grid.startGran", "2"},
    {"behaviour.grid.minGran", "0.5"},
    {"behaviour.grid.split", "0.5"},
    {"behaviour.occupancy.cell", "0.5"},
    {"behaviour.collisionThreshold", "0"},
    {"stepRate", "60"},
    {"runtime", "120"},
    {"stuckDistance", "2"},
    {"stuckTime", "10"},
    {"truthCell", "0.5"},
    {"mapThreshold", "0.6"},
};

/// Each parameter's bounds as docs/config.md states them: lower, lower open, upper.
struct Bounds {
  double lo;
  bool lo_open;
  double hi;
};
const std::map<std::string, Bounds> kDocumented = {
    {"robot.width", {0, true, 1e6}},
    {"robot.height", {0, true, 1e6}},
    {"robot.moveRate", {0, true, 1e6}},
    {"robot.turnRate", {0, true, 1e6}},
    {"robot.noise", {0, false, 1e6}},
    {"robot.turnNoise", {0, false, 1e6}},
    {"robot.start.x", {-1e6, false, 1e6}},
    {"robot.start.y", {-1e6, false, 1e6}},
    {"robot.start.angle", {-1e6, false, 1e6}},
    {"robot.lidarRate", {0, true, 1e6}},
    {"robot.detector.maxRange", {0, true, 1e6}},
    {"robot.detector.rangeNoise", {0, false, 1e6}},
    {"robot.lidar.beams", {1, false, 1e5}},
    {"robot.lidar.fov", {0, true, 360}},
    {"robot.lidar.rate", {0, true, 1e5}},
    {"robot.lidar.maxRange", {0, true, 1e6}},
    {"robot.lidar.rangeNoise", {0, false, 1e6}},
    {"behaviour.grid.startGran", {0, true, 1e6}},
    {"behaviour.grid.minGran", {0, true, 1e6}},
    {"behaviour.grid.split", {0, true, 1}},
    {"behaviour.occupancy.cell", {0, true, 1e6}},
    {"behaviour.collisionThreshold", {0, false, 1}},
    {"stepRate", {0, true, 1e5}},
    {"runtime", {0, true, 1e9}},
    {"stuckDistance", {0, true, 1e6}},
    {"stuckTime", {0, true, 1e9}},
    {"truthCell", {0, true, 1e6}},
    {"mapThreshold", {0, false, 1}},
};

/// "{name}", the placeholder of a parameter in kTemplate (appended, as GCC 12 warns falsely on
/// `"{" + name + "}"` at -O3).
std::string placeholder(std::string_view name) {
  std::string out;
  out.reserve(name.size() + 2);
  out += '{';
  out += name;
  out += '}';
  return out;
}

std::string fill(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [name, value] : values) {
    const std::string key = placeholder(name);
    const std::size_t at = text.find(key);
    if (at != std::string::npos) text.replace(at, key.size(), value);
  }
  return text;
}

/// The located message of loading `path` with `load`, or "" when it loads.
template <typename Load>
std::string error_of(Load load, const std::string& path) {
  try {
    load(path);
  } catch (const io::InputError& e) {
    return e.located();
  }
  return "";
}

/// The text after the first occurrence of `label` + " " in `message`, or "(no LABEL in …)".
std::string after(const std::string& message, const std::string& label) {
  const std::size_t at = message.find(label + " ");
  if (at == std::string::npos) return "(no " + label + " in " + message + ")";
  return message.substr(at + label.size() + 1);
}

TEST(ParameterTable, TheTestCoversEveryParameter) {
  ASSERT_EQ(kValid.size(), parameters().size());
  ASSERT_EQ(kDocumented.size(), parameters().size());
  for (const Parameter& p : parameters()) {
    EXPECT_TRUE(kValid.count(std::string(p.name))) << p.name;
    EXPECT_NE(std::string(kTemplate).find(placeholder(p.name)), std::string::npos) << p.name;
  }
}

TEST(ParameterTable, TheValidConfigLoads) {
  TempDir dir;
  write_file(dir.file("c.xml"), fill(kTemplate, kValid));
  EXPECT_EQ(error_of(io::load_config, dir.file("c.xml")), "");
}

TEST(ParameterTable, EachBoundIsRefusedWithOneMessageEverywhere) {
  TempDir dir;
  write_file(dir.file("base.xml"), fill(kTemplate, kValid));
  for (const auto& [name, b] : kDocumented) {
    const std::string range = b.lo == -b.hi
                                  ? "between " + format_number(b.lo) + " and " + format_number(b.hi)
                                  : std::string(b.lo_open ? "> " : "≥ ") + format_number(b.lo) +
                                        " and ≤ " + format_number(b.hi);
    for (const double outside : {b.lo_open ? b.lo : b.lo - 0.5, b.hi + 0.5}) {
      const std::string text = format_number(outside);
      const std::string want = "must be a finite number " + range + ", got \"" + text + "\"";
      SCOPED_TRACE(name + "=" + text);

      // A config, labelled by its XML location.
      std::map<std::string, std::string> values = kValid;
      values[name] = text;
      const std::string config = dir.file("config.xml");
      write_file(config, fill(kTemplate, values));
      const std::string from_config = error_of(io::load_config, config);
      EXPECT_EQ(from_config.rfind(config + ":", 0), 0u) << from_config;
      EXPECT_TRUE(from_config.ends_with(" " + want)) << from_config;
      const std::string config_tail = from_config.substr(from_config.find(" must be ") + 1);

      // A suite's <set>, labelled by the parameter's name.
      const std::string suite = dir.file("suite.xml");
      write_file(suite,
                 "<suite>\n<base file=\"base.xml\"/>\n<environments>\n"
                 "<environment name=\"e\" width=\"50\" height=\"50\"/>\n"
                 "</environments>\n<strategies><strategy>random-walk</strategy>"
                 "</strategies>\n<set name=\"" +
                     name + "\" value=\"" + text + "\"/>\n</suite>\n");
      const std::string from_suite = error_of(io::load_suite, suite);
      EXPECT_EQ(from_suite, suite + ":7: " + name + " " + want);

      // The command line.
      const Outcome set =
          run_scout({"run", dir.file("base.xml"), "--headless", "--set", name + "=" + text});
      EXPECT_EQ(set.exit_code, 2);
      EXPECT_EQ(set.err, "scout: error: --set " + name + " " + want + "\n");

      // All three say the same after their label.
      EXPECT_EQ(config_tail, want);
      EXPECT_EQ(after(from_suite, name), want);
      EXPECT_EQ(after(set.err.substr(0, set.err.size() - 1), "--set " + name), want);

      if (name == "runtime") {
        for (const char* command : {"run", "batch", "view", "slurm"}) {
          std::vector<std::string> args = {command, dir.file("base.xml"), "--runtime", text};
          if (std::string(command) == "batch") args.insert(args.end(), {"--db", dir.file("x.db")});
          if (std::string(command) == "slurm") {
            args.insert(args.end(), {"--array", "2", "--db-dir", dir.file("dbs")});
          }
          const Outcome r = run_scout(args);
          EXPECT_EQ(r.exit_code, 2) << command;
          EXPECT_EQ(r.err, "scout: error: --runtime " + want + "\n") << command;
        }
        write_file(suite, "<suite>\n<base file=\"base.xml\"/>\n<runtime>" + text +
                              "</runtime>\n<environments>\n"
                              "<environment name=\"e\" width=\"50\" height=\"50\"/>\n"
                              "</environments>\n<strategies><strategy>random-walk</strategy>"
                              "</strategies>\n</suite>\n");
        EXPECT_EQ(error_of(io::load_suite, suite), suite + ":3: <runtime> " + want);
      }
    }
  }
}

TEST(ParameterTable, SetRefusesUnknownNamesLikeTheSuite) {
  TempDir dir;
  write_file(dir.file("base.xml"), fill(kTemplate, kValid));
  const Outcome o = run_scout({"run", dir.file("base.xml"), "--set", "robot.speed=1"});
  EXPECT_EQ(o.exit_code, 2);
  const std::string names =
      "robot.width, robot.height, robot.moveRate, robot.turnRate, robot.noise, robot.turnNoise, "
      "robot.start.x, robot.start.y, robot.start.angle, robot.lidarRate, "
      "robot.detector.maxRange, robot.detector.rangeNoise, robot.lidar.beams, robot.lidar.fov, "
      "robot.lidar.rate, robot.lidar.maxRange, robot.lidar.rangeNoise, behaviour.grid.startGran, "
      "behaviour.grid.minGran, behaviour.grid.split, behaviour.occupancy.cell, "
      "behaviour.collisionThreshold, stepRate, "
      "runtime, stuckDistance, stuckTime, truthCell, mapThreshold";
  EXPECT_EQ(o.err, "scout: error: --set cannot set \"robot.speed\"; it sets " + names + "\n");
  const std::string suite = dir.file("suite.xml");
  write_file(suite,
             "<suite>\n<base file=\"base.xml\"/>\n<environments>\n"
             "<environment name=\"e\" width=\"50\" height=\"50\"/>\n</environments>\n"
             "<strategies><strategy>random-walk</strategy></strategies>\n"
             "<set name=\"robot.speed\" value=\"1\"/>\n</suite>\n");
  EXPECT_EQ(error_of(io::load_suite, suite),
            suite + ":7: <set> cannot set \"robot.speed\"; it sets " + names);
  const Outcome twice =
      run_scout({"batch", suite, "--db", dir.file("x.db"), "--set", "runtime=5", "--runtime", "5"});
  EXPECT_EQ(twice.err, "scout: error: runtime is set twice\n");
  const Outcome bare = run_scout({"run", dir.file("base.xml"), "--set", "robot.noise"});
  EXPECT_EQ(bare.err, "scout: error: --set must be NAME=VALUE, got \"robot.noise\"\n");
  const Outcome start =
      run_scout({"run", dir.file("base.xml"), "--set", "robot.start.x=0.5", "--runtime", "3"});
  EXPECT_EQ(start.err,
            "scout: error: the robot's footprint at the start pose leaves the environment (with "
            "--runtime 3, --set robot.start.x=0.5)\n");
  const Outcome relation =
      run_scout({"run", dir.file("base.xml"), "--set", "behaviour.grid.minGran=3"});
  EXPECT_EQ(relation.err,
            "scout: error: --set behaviour.grid.minGran must be ≤ behaviour.grid.startGran (2), "
            "got \"3\"\n");
}

/// The row docs/config.md gives a parameter, from the table.
std::string doc_row(const Parameter& p) {
  std::string range = expectation(p);
  range = range.substr(std::string("a finite number ").size());
  std::string fallback = "—";
  if (p.default_value) {
    fallback =
        std::isinf(*p.default_value) ? "no limit" : format_number(to_user(p, *p.default_value));
  } else if (!p.unset.empty()) {
    fallback = "`";
    fallback += p.unset;
    fallback += '`';
  }
  std::string row = "| `";
  for (const std::string_view cell :
       {p.name, std::string_view("` | `"), p.location, std::string_view("` | "), p.unit,
        std::string_view(" | "), std::string_view(range), std::string_view(" | "),
        std::string_view(fallback), std::string_view(" | "), p.doc, std::string_view(" |")}) {
    row += cell;
  }
  return row;
}

TEST(ParameterTable, DocsListEveryParameterAsTheCodeDoes) {
  const std::string docs = read_file(source_path("docs/config.md"));
  std::string missing;
  for (const Parameter& p : parameters()) {
    if (docs.find(doc_row(p) + "\n") == std::string::npos) missing += doc_row(p) + "\n";
  }
  EXPECT_EQ(missing, "") << "docs/config.md's table of scenario parameters should have these rows";
}

/// The example config's environment, inline and named "example", for a suite.
std::string example_environment() {
  const std::string text = read_file(source_path("configs/example.xml"));
  const std::size_t from = text.find("<environment width=");
  const std::size_t to = text.find("</environment>") + std::string("</environment>").size();
  std::string env = text.substr(from, to - from);
  env.insert(std::string("<environment").size(), " name=\"example\"");
  return env;
}

TEST(ParameterTable, SetGivesTheSameRunAsASuitesSet) {
  // Independent path: a suite's <set> of the same value, run by scout batch into a database.
  TempDir dir;
  const std::string config = dir.file("example.xml");
  std::string example = read_file(source_path("configs/example.xml"));
  example.replace(example.find("<tests>1</tests>"), 16, "<tests>2</tests>");
  write_file(config, example);
  const std::string suite = dir.file("suite.xml");
  write_file(suite,
             "<suite name=\"s\">\n<base "
             "file=\"example.xml\"/>\n<tests>2</tests>\n<runtime>20</runtime>\n<environments>\n" +
                 example_environment() +
                 "\n</environments>\n<strategies><strategy>random-walk</strategy>"
                 "</strategies>\n<set name=\"robot.noise\" value=\"0.2\"/>\n"
                 "<set name=\"behaviour.grid.split\" value=\"0.7\"/>\n</suite>\n");
  const Outcome batch = run_scout({"batch", suite, "--db", dir.file("s.db"), "--jobs", "1"});
  ASSERT_EQ(batch.exit_code, 0) << batch.err;
  eval::ResultsDb db(dir.file("s.db"), eval::ResultsDb::Mode::read_only);
  const std::vector<eval::RunRow> rows = db.rows();
  ASSERT_EQ(rows.size(), 2u);
  const Outcome plain = run_scout({"run", config, "--json", "--test", "0", "--runtime", "20"});
  for (const eval::RunRow& r : rows) {
    const Outcome run =
        run_scout({"run", config, "--json", "--test", std::to_string(r.test), "--runtime", "20",
                   "--set", "robot.noise=0.2", "--set", "behaviour.grid.split=0.7"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    EXPECT_EQ(j["seed"].get<std::uint64_t>(), r.seed);
    EXPECT_EQ(j["completeness"].get<double>(), r.completeness);
    EXPECT_EQ(j["accuracy"].get<double>(), r.accuracy);
    EXPECT_EQ(j["steps"].get<std::int64_t>(), r.steps);
    EXPECT_EQ(j["collisions"].get<std::int64_t>(), r.collisions);
    EXPECT_EQ(j["path_length"].get<double>(), r.path_length);
    if (r.test == 0) {
      EXPECT_NE(run.out, plain.out);  // the settings took effect
    }
  }
  // --set on the suite's batch gives the suite's <set> itself: resuming the database is allowed
  // and finds nothing to do.
  const std::string bare = dir.file("bare.xml");
  std::string text = read_file(suite);
  text.erase(text.find("<set name=\"robot.noise\""));
  write_file(bare, text + "</suite>\n");
  const Outcome resumed = run_scout({"batch", bare, "--db", dir.file("s.db"), "--set",
                                     "robot.noise=0.2", "--set", "behaviour.grid.split=0.7"});
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("2 already done, 0 run"), std::string::npos) << resumed.out;
}

}  // namespace
}  // namespace scout::testing
