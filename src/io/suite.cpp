#include "io/suite.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

#include "core/sim/parameters.h"
#include "core/sim/simulation.h"
#include "io/config.h"
#include "io/strategy_reader.h"
#include "io/values.h"
#include "io/xml.h"
#include "io/xml_text.h"

namespace scout::io {

namespace {

namespace fs = std::filesystem;

/// The strategies of <strategies>: each <strategy> followed by its <param>s.
std::vector<SuiteStrategy> read_strategies(const XmlElement& list, const std::string& file) {
  std::vector<SuiteStrategy> out;
  std::optional<StrategyReader> reader;
  const auto finish = [&] {
    if (!reader) return;
    StrategyChoice choice = reader->finish();
    out.push_back({std::move(choice.name), std::move(choice.params)});
  };
  for (const XmlElement& e : list.children()) {
    if (e.name() == "strategy") {
      finish();
      reader.emplace(e, file);
      for (const SuiteStrategy& s : out) {
        if (s.name == reader->info().name) {
          throw InputError(file, e.line(), "strategy " + s.name + " is listed twice");
        }
      }
    } else {
      reader->add(e);  // a <param>: the DTD allows nothing else, and only after a <strategy>
    }
  }
  finish();
  return out;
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

/// A swept value as a variant's name shows it: the shortest round-trip text, in fixed notation
/// for magnitudes from 1e-6 to 1e9 ("0.0005", not "5e-04").
std::string variant_value(double v) {
  char buf[64];
  const double magnitude = std::fabs(v);
  const bool fixed = magnitude == 0.0 || (magnitude >= 1e-6 && magnitude < 1e9);
  const auto r = fixed ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                       : std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::vector<Variant> Suite::variants() const {
  std::vector<Variant> out{Variant{}};
  for (const Sweep& sweep : sweeps) {
    std::vector<Variant> next;
    for (const Variant& v : out) {
      for (const double value : sweep.values) {
        Variant w = v;
        if (!w.name.empty()) w.name += ',';
        w.name += sweep.parameter->name;
        w.name += '=';
        w.name += variant_value(value);
        w.values.emplace_back(sweep.parameter, value);
        next.push_back(std::move(w));
      }
    }
    out = std::move(next);
  }
  return out;
}

ScenarioSpec Suite::scenario(const Variant& variant, std::size_t environment,
                             std::size_t strategy) const {
  ScenarioSpec s = scenario(environment, strategy);
  for (const auto& [parameter, value] : variant.values) apply(s, *parameter, value);
  return s;
}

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
    check_name(trimmed, path, root.attribute_line("name"), "<suite> name");
    suite.name = std::string(trimmed);
  } else {
    check_name(suite.name, path, root.line(),
               "the suite's name (its file's name; give it a name= instead)");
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
    const Parameter& p = *find_parameter("runtime");
    apply(suite.base, p, parameter_value(p, runtime->text(), path, runtime->line(), "<runtime>"));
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
  std::map<const Parameter*, long, std::less<>> set_lines;
  long last_set_line = root.line();
  for (const XmlElement& e : root.children()) {
    if (e.name() != "set") continue;
    const std::string name(trim_xml_space(e.attribute("name").value_or("")));
    const Parameter* p = find_parameter(name);
    if (p == nullptr) {
      throw InputError(path, e.attribute_line("name"),
                       "<set> cannot set " + quote(name) + "; it sets " + parameter_list());
    }
    if (!set_lines.emplace(p, e.attribute_line("value")).second) {
      throw InputError(path, e.attribute_line("name"), name + " is set twice");
    }
    apply(suite.base, *p,
          parameter_value(*p, e.attribute("value").value_or(""), path, e.attribute_line("value"),
                          name));
    last_set_line = e.line();
  }
  // Sweeps (docs/evaluation.md, "Sweeps"): each parameter once, not also <set>, distinct values.
  std::map<const Parameter*, long, std::less<>> sweep_lines;
  std::size_t variant_count = 1;
  for (const XmlElement& e : root.children()) {
    if (e.name() != "sweep") continue;
    const std::string name(trim_xml_space(e.attribute("name").value_or("")));
    const Parameter* p = find_parameter(name);
    if (p == nullptr) {
      throw InputError(path, e.attribute_line("name"),
                       "<sweep> cannot sweep " + quote(name) + "; it sweeps " + parameter_list());
    }
    if (set_lines.count(p)) {
      throw InputError(path, e.attribute_line("name"), name + " is both set and swept");
    }
    if (!sweep_lines.emplace(p, e.line()).second) {
      throw InputError(path, e.attribute_line("name"), name + " is swept twice");
    }
    Sweep sweep{p, {}};
    const std::string values = e.attribute("values").value_or("");
    const long line = e.attribute_line("values");
    std::size_t i = 0;
    while (i < values.size()) {
      if (std::string_view(" \t\r\n").find(values[i]) != std::string_view::npos) {
        ++i;
        continue;
      }
      std::size_t end = i;
      while (end < values.size() &&
             std::string_view(" \t\r\n").find(values[end]) == std::string_view::npos) {
        ++end;
      }
      const std::string text = values.substr(i, end - i);
      const double v = parameter_value(*p, text, path, line, "<sweep> " + name);
      if (std::find(sweep.values.begin(), sweep.values.end(), v) != sweep.values.end()) {
        throw InputError(path, line, "<sweep> " + name + " lists " + text + " twice");
      }
      sweep.values.push_back(v);
      i = end;
    }
    if (sweep.values.empty()) {
      throw InputError(path, line, "<sweep> " + name + " values must list at least one number");
    }
    variant_count *= sweep.values.size();
    if (variant_count > kMaxVariants) {
      throw InputError(path, line,
                       "the sweeps make more than " + std::to_string(kMaxVariants) + " variants");
    }
    suite.sweeps.push_back(std::move(sweep));
  }

  const auto env_elements = root.child("environments")->children();
  for (const Variant& variant : suite.variants()) {
    for (std::size_t k = 0; k < suite.environments.size(); ++k) {
      const ScenarioSpec scenario = suite.scenario(variant, k, 0);
      const std::vector<ParameterDefect> defects = validate(scenario);
      if (defects.empty()) continue;
      const ParameterDefect& d = defects.front();
      const std::string described = d.describe(d.parameter->name);
      // A variant's defect is reported at the first sweep of the variant, naming the variant.
      if (!variant.name.empty()) {
        const std::string where =
            "variant " + variant.name +
            (d.environment ? ", environment " + quote(suite.environments[k].name) : "");
        throw InputError(path, sweep_lines.at(variant.values.front().first),
                         where + ": " + described);
      }
      const auto set = set_lines.find(d.parameter);
      if (d.environment) {
        throw InputError(path, env_elements[k].line(),
                         "environment " + quote(suite.environments[k].name) + ": " + described);
      }
      throw InputError(path, set != set_lines.end() ? set->second : last_set_line, described);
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
  check_name(suite.name, path, 0, "the suite's name (the config's file name)");
  suite.base = config.scenario;
  suite.tests = config.tests;
  suite.environments.push_back(config.scenario.environment);
  suite.strategies.push_back({config.scenario.strategy, config.scenario.strategy_params});
  return suite;
}

}  // namespace scout::io

namespace scout::io {

namespace {

/// The first of `defects`' messages, labelled by the setting that gave the parameter (or by its
/// name) and, for a defect of the environment, prefixed with the environment's name.
[[noreturn]] void refuse(const ParameterDefect& d, const std::vector<Setting>& settings,
                         const std::string& environment) {
  std::string label(d.parameter->name);
  for (const Setting& s : settings) {
    if (s.parameter == d.parameter) label = s.label;
  }
  std::string message = d.describe(label);
  if (d.sentence && !settings.empty()) {
    std::string given;
    for (const Setting& s : settings) {
      given += given.empty() ? " (with " : ", ";
      given += s.label == "--runtime" ? s.label + " " + s.text : s.label + "=" + s.text;
    }
    message += given + ")";
  }
  if (d.environment && !environment.empty()) {
    message = "environment " + quote(environment) + ": " + message;
  }
  throw InputError("", 0, message);
}

}  // namespace

std::vector<Setting> parse_settings(const std::vector<std::string>& sets,
                                    const std::optional<std::string>& runtime) {
  std::vector<Setting> out;
  const auto add = [&](const Parameter& p, std::string label, const std::string& text) {
    for (const Setting& s : out) {
      if (s.parameter == &p) throw InputError("", 0, std::string(p.name) + " is set twice");
    }
    const double v = parameter_value(p, text, "", 0, label);
    out.push_back({&p, std::move(label), text, v});
  };
  if (runtime) add(*find_parameter("runtime"), "--runtime", *runtime);
  for (const std::string& set : sets) {
    const std::size_t eq = set.find('=');
    if (eq == std::string::npos) {
      throw InputError("", 0, "--set must be NAME=VALUE, got " + quote(set));
    }
    const std::string name = set.substr(0, eq);
    const Parameter* p = find_parameter(name);
    if (p == nullptr) {
      throw InputError("", 0, "--set cannot set " + quote(name) + "; it sets " + parameter_list());
    }
    add(*p, "--set " + name, set.substr(eq + 1));
  }
  return out;
}

void apply_settings(ScenarioSpec& scenario, const std::vector<Setting>& settings) {
  for (const Setting& s : settings) apply(scenario, *s.parameter, s.value);
  const std::vector<ParameterDefect> defects = validate(scenario);
  if (!defects.empty()) refuse(defects.front(), settings, "");
}

void apply_settings(Suite& suite, const std::vector<Setting>& settings) {
  for (const Setting& s : settings) {
    for (const Sweep& sweep : suite.sweeps) {
      if (sweep.parameter == s.parameter) {
        throw InputError("", 0, s.label + " sets a parameter the suite sweeps");
      }
    }
    apply(suite.base, *s.parameter, s.value);
  }
  for (const Variant& variant : suite.variants()) {
    for (std::size_t k = 0; k < suite.environments.size(); ++k) {
      // As the batch will run it: the environment's own start pose, the variant's values.
      const ScenarioSpec scenario = suite.scenario(variant, k, 0);
      const std::vector<ParameterDefect> defects = validate(scenario);
      if (!defects.empty()) {
        refuse(defects.front(), settings, suite.environments[k].name);
      }
    }
  }
}

std::string settings_arguments(const std::vector<Setting>& settings) {
  std::string out;
  for (const Setting& s : settings) {
    if (s.label == "--runtime") continue;
    out += " --set " + std::string(s.parameter->name) + "=" + format_number(s.value);
  }
  return out;
}

}  // namespace scout::io
