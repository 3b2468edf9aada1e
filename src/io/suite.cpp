#include "io/suite.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

#include "core/sim/simulation.h"
#include "io/config.h"
#include "io/values.h"
#include "io/xml.h"
#include "io/xml_text.h"

namespace scout::io {

namespace {

namespace fs = std::filesystem;

// The config loader's limits (docs/config.md), applied to the suite's own values.
constexpr double kMaxMagnitude = 1e6;
constexpr double kMaxStepRate = 1e5;
constexpr double kMaxRuntime = 1e9;
constexpr std::int64_t kMaxTests = 1'000'000'000;
constexpr double kMaxGridCells = 1e7;

/// A number as a message shows it: integers without a fraction, others in shortest form.
std::string shortest(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

/// `value` of an element or attribute, read as a finite number in [lo, hi] (`open_lo`: > lo).
double number_in(const std::string& file, long line, const std::string& label,
                 const std::string& text, double lo, double hi, bool open_lo) {
  const std::optional<double> v = parse_finite(text);
  if (!v || (open_lo ? !(*v > lo) : !(*v >= lo)) || *v > hi) {
    const std::string range =
        lo == -kMaxMagnitude
            ? "between " + shortest(lo) + " and " + shortest(hi)
            : std::string(open_lo ? "> " : "≥ ") + shortest(lo) + " and ≤ " + shortest(hi);
    throw InputError(
        file, line,
        label + " must be a finite number " + range + ", got " + quote(trim_xml_space(text)));
  }
  return *v;
}

/// One overridable value (`<set name=… value=…/>`): where it lives in the scenario, its range
/// and its unit conversion.
struct Override {
  std::string_view name;
  double lo;
  double hi;
  bool open_lo;
  std::function<void(ScenarioSpec&, double)> apply;
};

const std::vector<Override>& overrides() {
  static const std::vector<Override> table = {
      {"robot.width", 0, kMaxMagnitude, true, [](ScenarioSpec& s, double v) { s.robot.width = v; }},
      {"robot.height", 0, kMaxMagnitude, true,
       [](ScenarioSpec& s, double v) { s.robot.height = v; }},
      {"robot.start.x", -kMaxMagnitude, kMaxMagnitude, false,
       [](ScenarioSpec& s, double v) { s.start.position.x = v; }},
      {"robot.start.y", -kMaxMagnitude, kMaxMagnitude, false,
       [](ScenarioSpec& s, double v) { s.start.position.y = v; }},
      {"robot.start.angle", -kMaxMagnitude, kMaxMagnitude, false,
       [](ScenarioSpec& s, double v) { s.start.heading = wrap_two_pi(degrees_to_radians(v)); }},
      {"robot.moveRate", 0, kMaxMagnitude, true,
       [](ScenarioSpec& s, double v) { s.robot.move_rate = v; }},
      {"robot.turnRate", 0, kMaxMagnitude, true,
       [](ScenarioSpec& s, double v) { s.robot.turn_rate = degrees_to_radians(v); }},
      {"robot.lidarRate", 0, kMaxMagnitude, true,
       [](ScenarioSpec& s, double v) { s.detector.lidar_rate = degrees_to_radians(v); }},
      {"robot.noise", 0, kMaxMagnitude, false,
       [](ScenarioSpec& s, double v) {
         // turnNoise defaults to noise: it follows unless the base set it apart.
         if (s.robot.turn_noise == s.robot.noise) s.robot.turn_noise = v;
         s.robot.noise = v;
       }},
      {"robot.turnNoise", 0, kMaxMagnitude, false,
       [](ScenarioSpec& s, double v) { s.robot.turn_noise = v; }},
      {"robot.detector.maxRange", 0, kMaxMagnitude, true,
       [](ScenarioSpec& s, double v) { s.detector.max_range = v; }},
      {"robot.detector.rangeNoise", 0, kMaxMagnitude, false,
       [](ScenarioSpec& s, double v) { s.detector.range_noise = v; }},
      {"behaviour.grid.startGran", 0, kMaxMagnitude, true,
       [](ScenarioSpec& s, double v) { s.grid.start_gran = v; }},
      {"behaviour.grid.minGran", 0, kMaxMagnitude, true,
       [](ScenarioSpec& s, double v) { s.grid.min_gran = v; }},
      {"behaviour.grid.split", 0, 1, true, [](ScenarioSpec& s, double v) { s.grid.split = v; }},
      {"behaviour.collisionThreshold", 0, 1, false,
       [](ScenarioSpec& s, double v) { s.collision_threshold = v; }},
      {"stepRate", 0, kMaxStepRate, true, [](ScenarioSpec& s, double v) { s.step_rate = v; }},
      {"stuckDistance", 0, kMaxMagnitude, true,
       [](ScenarioSpec& s, double v) { s.stuck_distance = v; }},
      {"stuckTime", 0, kMaxRuntime, true, [](ScenarioSpec& s, double v) { s.stuck_time = v; }},
  };
  return table;
}

std::string override_names() {
  std::string out;
  for (const Override& o : overrides()) out += (out.empty() ? "" : ", ") + std::string(o.name);
  return out;
}

/// The strategies of <strategies>: each <strategy> followed by its <param>s.
std::vector<SuiteStrategy> read_strategies(const XmlElement& list, const std::string& file) {
  std::vector<SuiteStrategy> out;
  const StrategyInfo* info = nullptr;
  std::set<std::string, std::less<>> given;
  long last_line = 0;
  const auto finish = [&] {
    if (info == nullptr) return;
    if (info->check) {
      if (const std::optional<std::string> why = info->check(out.back().params)) {
        throw InputError(file, last_line, "strategy " + info->name + ": " + *why);
      }
    }
  };
  for (const XmlElement& e : list.children()) {
    if (e.name() == "strategy") {
      finish();
      const std::string text = e.text();
      const std::string_view key = trim_xml_space(text);
      info = find_strategy(key);
      if (info == nullptr) {
        throw InputError(
            file, e.line(),
            "unknown strategy " + quote(key) + "; known strategies: " + strategy_names());
      }
      for (const SuiteStrategy& s : out) {
        if (s.name == info->name) {
          throw InputError(file, e.line(), "strategy " + info->name + " is listed twice");
        }
      }
      out.push_back({info->name, default_params(*info)});
      given.clear();
      last_line = e.line();
      continue;
    }
    // A <param> (the DTD allows nothing else, and only after a <strategy>).
    const std::string name(trim_xml_space(e.attribute("name").value_or("")));
    const long name_line = e.attribute_line("name");
    const auto declared = std::find_if(info->params.begin(), info->params.end(),
                                       [&](const StrategyParam& d) { return d.name == name; });
    if (declared == info->params.end()) {
      const std::string names = parameter_names(*info);
      throw InputError(
          file, name_line,
          "strategy " + info->name + " has no parameter " + quote(name) +
              (names.empty() ? "; it has no parameters" : "; its parameters: " + names));
    }
    if (!given.insert(name).second) {
      throw InputError(file, name_line, "parameter " + name + " is given twice");
    }
    out.back().params[name] =
        number_in(file, e.attribute_line("value"), "parameter " + name,
                  e.attribute("value").value_or(""), declared->min, declared->max, false);
    last_line = e.line();
  }
  finish();
  return out;
}

/// The base config's path, resolved against the suite's folder.
std::string resolve_beside(const std::string& referring_file, std::string_view target) {
  return (fs::path(referring_file).parent_path() / fs::path(target)).lexically_normal().string();
}

/// The name of the document element of an XML text, or "" when it cannot be seen cheaply (the
/// full parse then reports what is wrong).
std::string document_element(std::string text, const std::string& path) {
  check_xml_text(text, path);
  blank_doctype(text, path);
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t lt = text.find('<', i);
    if (lt == std::string::npos) return "";
    if (text.compare(lt, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", lt + 4);
      if (end == std::string::npos) return "";
      i = end + 3;
    } else if (text.compare(lt, 2, "<?") == 0) {
      const std::size_t end = text.find("?>", lt + 2);
      if (end == std::string::npos) return "";
      i = end + 2;
    } else {
      std::size_t end = lt + 1;
      while (end < text.size() &&
             std::string_view(" \t\r\n/>").find(text[end]) == std::string_view::npos) {
        ++end;
      }
      return text.substr(lt + 1, end - lt - 1);
    }
  }
  return "";
}

}  // namespace

ScenarioSpec Suite::scenario(std::size_t environment, std::size_t strategy) const {
  ScenarioSpec s = base;
  s.environment = environments.at(environment);
  if (s.environment.start) s.start = *s.environment.start;  // the environment's own wins
  s.strategy = strategies.at(strategy).name;
  s.strategy_params = strategies.at(strategy).params;
  return s;
}

Suite load_suite(const std::string& path) {
  const XmlDocument doc = XmlDocument::parse(path, read_capped_file(path), "suite");
  const XmlElement root = doc.root();
  Suite suite;
  suite.path = path;
  suite.name = fs::path(path).stem().string();
  if (const std::optional<std::string> name = root.attribute("name")) {
    const std::string_view trimmed = trim_xml_space(*name);
    if (trimmed.empty()) {
      throw InputError(path, root.attribute_line("name"), "<suite> name must be non-empty");
    }
    suite.name = std::string(trimmed);
  }

  // The base config gives the robot, behaviour and defaults; its own errors keep their file.
  const XmlElement base = *root.child("base");
  const std::string base_text = base.attribute("file").value_or("");
  const std::string_view base_name = trim_xml_space(base_text);
  if (base_name.empty()) {
    throw InputError(path, base.attribute_line("file"),
                     "<base> file must be the path of a config, got \"\"");
  }
  const std::string base_path = resolve_beside(path, base_name);
  Config config;
  try {
    config = load_config(base_path);
  } catch (const UnreadableFile& unreadable) {
    throw InputError(path, base.attribute_line("file"),
                     "base config " + base_path + ": " + std::string(unreadable.what()));
  }
  suite.base = config.scenario;
  suite.tests = config.tests;

  if (const std::optional<XmlElement> tests = root.child("tests")) {
    const std::string text = tests->text();
    const std::optional<std::int64_t> v = parse_int64(text);
    if (!v || *v < 1 || *v > kMaxTests) {
      throw InputError(path, tests->line(),
                       "<tests> must be an integer from 1 to " + std::to_string(kMaxTests) +
                           ", got " + quote(trim_xml_space(text)));
    }
    suite.tests = static_cast<int>(*v);
  }
  if (const std::optional<XmlElement> runtime = root.child("runtime")) {
    suite.base.runtime =
        number_in(path, runtime->line(), "<runtime>", runtime->text(), 0, kMaxRuntime, true);
  }
  if (const std::optional<XmlElement> seed = root.child("seed")) {
    const std::string text = seed->text();
    const std::optional<std::uint64_t> v = parse_uint64(text);
    if (!v) {
      throw InputError(path, seed->line(),
                       "<seed> must be an integer from 0 to " +
                           std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got " +
                           quote(trim_xml_space(text)));
    }
    suite.base.base_seed = *v;
  }

  for (const XmlElement& e : root.child("environments")->children()) {
    EnvironmentSpec env = read_environment(e, path);
    for (const EnvironmentSpec& other : suite.environments) {
      if (other.name == env.name) {
        throw InputError(
            path, e.line(),
            "two environments are named " + quote(env.name) + "; give one a different name=");
      }
    }
    suite.environments.push_back(std::move(env));
  }
  suite.strategies = read_strategies(*root.child("strategies"), path);

  // Overrides, each once, then the checks that tie values together.
  std::set<std::string, std::less<>> set_names;
  long last_set_line = root.line();
  for (const XmlElement& e : root.children()) {
    if (e.name() != "set") continue;
    const std::string name(trim_xml_space(e.attribute("name").value_or("")));
    const auto o = std::find_if(overrides().begin(), overrides().end(),
                                [&](const Override& x) { return x.name == name; });
    if (o == overrides().end()) {
      throw InputError(path, e.attribute_line("name"),
                       "<set> cannot set " + quote(name) + "; it sets " + override_names());
    }
    if (!set_names.insert(name).second) {
      throw InputError(path, e.attribute_line("name"), name + " is set twice");
    }
    o->apply(suite.base, number_in(path, e.attribute_line("value"), name,
                                   e.attribute("value").value_or(""), o->lo, o->hi, o->open_lo));
    last_set_line = e.line();
  }
  const GridParams& g = suite.base.grid;
  if (g.min_gran > g.start_gran) {
    throw InputError(path, last_set_line,
                     "minGran (" + shortest(g.min_gran) + ") must be ≤ startGran (" +
                         shortest(g.start_gran) + ")");
  }
  const auto env_elements = root.child("environments")->children();
  for (std::size_t k = 0; k < suite.environments.size(); ++k) {
    const EnvironmentSpec& env = suite.environments[k];
    const long line = env_elements[k].line();
    const double cells = std::ceil(env.width / g.min_gran) * std::ceil(env.height / g.min_gran);
    if (cells > kMaxGridCells) {
      throw InputError(path, line,
                       "environment " + quote(env.name) + ": minGran " + shortest(g.min_gran) +
                           " gives more than " + shortest(kMaxGridCells) + " grid cells");
    }
    const auto built = build_environment(env);
    if (const std::optional<std::string> defect =
            start_pose_defect(*built, suite.base.robot, env.start.value_or(suite.base.start))) {
      throw InputError(path, line, "environment " + quote(env.name) + ": " + *defect);
    }
  }
  return suite;
}

Suite load_suite_or_config(const std::string& path) {
  std::string text = read_capped_file(path);
  if (document_element(std::move(text), path) == "suite") return load_suite(path);
  const Config config = load_config(path);
  Suite suite;
  suite.path = path;
  suite.name = fs::path(path).stem().string();
  suite.base = config.scenario;
  suite.tests = config.tests;
  suite.environments.push_back(config.scenario.environment);
  suite.strategies.push_back({config.scenario.strategy, config.scenario.strategy_params});
  return suite;
}

}  // namespace scout::io
