#include "io/config.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>

#include "core/geometry/polygon.h"
#include "core/sim/parameters.h"
#include "core/sim/simulation.h"
#include "io/map_yaml.h"
#include "io/strategy_reader.h"
#include "io/values.h"
#include "io/xml.h"

namespace scout::io {

namespace {

namespace fs = std::filesystem;

// Limits beyond the model's own rules (the scenario parameters' are in core/sim/parameters.cpp).
// They keep every later computation bounded (no O(n²) polygon check on a million vertices);
// docs/config.md lists them.
constexpr std::int64_t kMaxPixels = 100'000;
constexpr std::size_t kMaxPolygonVertices = 10'000;
constexpr std::size_t kMaxTotalVertices = 100'000;
constexpr std::size_t kMaxEnvironmentDepth = 16;

/// One value as written: where it is, how messages call it, and its raw text.
struct Field {
  std::string file;
  long line = 0;
  std::string label;  ///< "<noise>" for an element, "<robot> width" for an attribute.
  std::string text;

  [[noreturn]] void fail(std::string_view expected) const {
    throw InputError(
        file, line,
        label + " must be " + std::string(expected) + ", got " + quote(trim_xml_space(text)));
  }
};

Field element_field(const std::string& file, const XmlElement& e) {
  return Field{file, e.line(), element_tag(e.name()), e.text()};
}

std::optional<Field> attribute_field(const std::string& file, const XmlElement& e,
                                     const char* name) {
  std::optional<std::string> value = e.attribute(name);
  if (!value) return std::nullopt;
  return Field{file, e.attribute_line(name), element_tag(e.name()) + " " + name, std::move(*value)};
}

/// The attribute the DTD requires (validation has already guaranteed it).
Field required_attribute(const std::string& file, const XmlElement& e, const char* name) {
  std::optional<Field> f = attribute_field(file, e, name);
  if (!f) throw InputError(file, e.line(), element_tag(e.name()) + " needs " + name);
  return std::move(*f);
}

/// The child the DTD requires.
XmlElement required_child(const std::string& file, const XmlElement& e, std::string_view name) {
  std::optional<XmlElement> c = e.child(name);
  if (!c) {
    throw InputError(file, e.line(), element_tag(e.name()) + " needs " + element_tag(name));
  }
  return *c;
}

/// A finite number in [lo, kMaxMagnitude] (`lo_open`: > lo), or in ±kMaxMagnitude (`any`).
enum class Sign { any, positive };

double number(const Field& f, Sign sign) {
  const double lo = sign == Sign::any ? -kMaxMagnitude : 0.0;
  const bool lo_open = sign == Sign::positive;
  const std::optional<double> v = parse_finite(f.text);
  if (!v || (lo_open ? !(*v > lo) : !(*v >= lo)) || *v > kMaxMagnitude) {
    f.fail(range_expectation(lo, lo_open, kMaxMagnitude));
  }
  return *v;
}

/// An integer in [lo, hi].
std::int64_t integer(const Field& f, std::int64_t lo, std::int64_t hi) {
  const std::optional<std::int64_t> v = parse_int64(f.text);
  if (!v || *v < lo || *v > hi) {
    f.fail("an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
  }
  return *v;
}

/// The identity of a file for cycle detection: its canonical path where it can be found.
std::string file_identity(const std::string& path) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  if (!ec) return canonical.string();
  return fs::absolute(path, ec).lexically_normal().string();
}

/// Reads <environment> elements, following file= references.
class EnvironmentReader {
 public:
  explicit EnvironmentReader(const std::string& config_path) {
    chain_.push_back({file_identity(config_path), config_path});
  }

  EnvironmentSpec read(const XmlElement& element, const std::string& file) {
    EnvironmentSpec spec;
    read_into(spec, element, file);
    return spec;
  }

  /// Where the environment's own start pose is written (empty file when it has none).
  const std::string& start_file() const { return start_file_; }
  long start_line() const { return start_line_; }

 private:
  struct Link {
    std::string identity;
    std::string shown;
  };

  void read_into(EnvironmentSpec& spec, const XmlElement& e, const std::string& file) {
    // The name nearest the config wins: a config may rename a shared environment file.
    if (const std::optional<Field> name = attribute_field(file, e, "name")) {
      const std::string_view trimmed = trim_xml_space(name->text);
      if (trimmed.empty()) name->fail("non-empty");
      check_name(trimmed, file, name->line, name->label);
      if (!named_) spec.name = std::string(trimmed);
      named_ = true;
    }
    read_start(spec, e, file);
    const std::optional<Field> target = attribute_field(file, e, "file");
    if (e.attribute("unknown") && !(target && is_map_file(target->text))) {
      throw InputError(file, e.attribute_line("unknown"),
                       "<environment> unknown is only allowed with file= naming a map's YAML");
    }
    if (target) {
      if (is_map_file(target->text)) {
        follow_map(spec, e, file, *target);
      } else {
        follow(spec, e, file, *target);
      }
      return;
    }
    const std::optional<Field> width = attribute_field(file, e, "width");
    const std::optional<Field> height = attribute_field(file, e, "height");
    if (!width || !height) {
      throw InputError(file, e.line(),
                       "<environment> needs width and height, or file= naming an environment "
                       "file");
    }
    spec.width = number(*width, Sign::positive);
    spec.height = number(*height, Sign::positive);
    if (!named_) name_after_file(spec, file, e.line());
    named_ = true;
    read_polygons(spec, e, file);
  }

  /// An environment without a name= is named after its file's stem (`named_file`), which must
  /// then be a name; `file`:`line` is where it is refused (named_file's own line by default).
  static void name_after_file(EnvironmentSpec& spec, const std::string& named_file, long line,
                              const std::string& file = {}) {
    spec.name = fs::path(named_file).stem().string();
    check_name(spec.name, file.empty() ? named_file : file, line,
               "the environment's name (its file's name; give it a name= instead)");
  }

  /// A map_server map is named by its YAML (the extension decides).
  static bool is_map_file(std::string_view name) {
    std::string ext = fs::path(trim_xml_space(name)).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".yaml" || ext == ".yml";
  }

  static bool has_polygons(const XmlElement& e) {
    for (const XmlElement& c : e.children()) {
      if (c.name() == "polygon") return true;
    }
    return false;
  }

  /// The environment's own start pose: `<start><vertex …/></start>` or start="x y θ" (θ in
  /// degrees). The one nearest the config wins, as for the name.
  void read_start(EnvironmentSpec& spec, const XmlElement& e, const std::string& file) {
    const std::optional<Field> attribute = attribute_field(file, e, "start");
    const std::optional<XmlElement> child = e.child("start");
    if (attribute && child) {
      throw InputError(file, child->line(),
                       "<environment> has both start= and <start>; give one of them");
    }
    if ((!attribute && !child) || start_found_) return;
    start_found_ = true;
    Pose pose;
    if (attribute) {
      std::istringstream words{std::string(trim_xml_space(attribute->text))};
      std::vector<std::string> parts;
      for (std::string w; words >> w;) parts.push_back(w);
      std::optional<double> v[3];
      for (std::size_t k = 0; k < parts.size() && k < 3; ++k) v[k] = parse_finite(parts[k]);
      if (parts.size() != 3 || !v[0] || !v[1] || !v[2] || std::abs(*v[0]) > kMaxMagnitude ||
          std::abs(*v[1]) > kMaxMagnitude || std::abs(*v[2]) > kMaxMagnitude) {
        attribute->fail("three finite numbers \"x y θ\" (θ in degrees)");
      }
      pose = {{*v[0], *v[1]}, wrap_two_pi(degrees_to_radians(*v[2]))};
      start_line_ = attribute->line;
    } else {
      const XmlElement vertex = required_child(file, *child, "vertex");
      pose.position = {number(required_attribute(file, vertex, "x"), Sign::any),
                       number(required_attribute(file, vertex, "y"), Sign::any)};
      if (const std::optional<Field> angle = attribute_field(file, vertex, "angle")) {
        pose.heading = wrap_two_pi(degrees_to_radians(number(*angle, Sign::any)));
      }
      start_line_ = vertex.line();
    }
    spec.start = pose;
    start_file_ = file;
  }

  void follow_map(EnvironmentSpec& spec, const XmlElement& e, const std::string& file,
                  const Field& target) {
    if (e.attribute("width") || e.attribute("height")) {
      throw InputError(file, e.line(),
                       "<environment file=…> takes its size from the map, so it must not have "
                       "width or height");
    }
    const std::string path = resolve_beside(file, trim_xml_space(target.text));
    UnknownPixels unknown = UnknownPixels::obstacle;
    if (e.attribute("unknown") == "free") unknown = UnknownPixels::free;
    ObstacleBitmap bitmap;
    try {
      bitmap = load_map(path, unknown);
    } catch (const UnreadableFile& unreadable) {
      throw InputError(file, target.line,
                       "map file " + path + ": " + std::string(unreadable.what()));
    }
    spec.origin = bitmap.origin;
    spec.width = bitmap.width();
    spec.height = bitmap.height();
    spec.map = std::make_shared<const ObstacleBitmap>(std::move(bitmap));
    spec.map_file = path;
    if (!named_) name_after_file(spec, path, target.line, file);
    named_ = true;
    // Polygons (beacons among them) added to the map, in the map's frame.
    read_polygons(spec, e, file);
  }

  void follow(EnvironmentSpec& spec, const XmlElement& e, const std::string& file,
              const Field& target) {
    if (has_polygons(e) || e.attribute("width") || e.attribute("height")) {
      throw InputError(file, e.line(),
                       "<environment file=…> takes its size and polygons from that file, so it "
                       "must not have width, height or polygons of its own");
    }
    const std::string_view name = trim_xml_space(target.text);
    if (name.empty()) target.fail("the path of an environment file");
    const std::string path = resolve_beside(file, name);
    const std::string identity = file_identity(path);
    for (const Link& link : chain_) {
      if (link.identity != identity) continue;
      std::string cycle;
      for (const Link& l : chain_) cycle += l.shown + " → ";
      throw InputError(file, target.line,
                       "environment files refer to each other in a cycle: " + cycle + path);
    }
    if (chain_.size() > kMaxEnvironmentDepth) {
      throw InputError(file, target.line,
                       "environment files are nested more than " +
                           std::to_string(kMaxEnvironmentDepth) + " deep");
    }
    std::string text;
    try {
      text = read_capped_file(path);
    } catch (const UnreadableFile& unreadable) {
      throw InputError(file, target.line,
                       "environment file " + path + ": " + std::string(unreadable.what()));
    }
    const XmlDocument doc = XmlDocument::parse(path, std::move(text), "environment");
    chain_.push_back({identity, path});
    read_into(spec, doc.root(), path);
    chain_.pop_back();
  }

  void read_polygons(EnvironmentSpec& spec, const XmlElement& e, const std::string& file) {
    std::size_t index = 0;
    for (const XmlElement& polygon : e.children()) {
      if (polygon.name() != "polygon") continue;
      ++index;
      const std::string what = "polygon " + std::to_string(index);
      const std::vector<XmlElement> vertices = polygon.children();
      if (vertices.size() > kMaxPolygonVertices) {
        throw InputError(file, polygon.line(),
                         what + " has " + std::to_string(vertices.size()) + " vertices; at most " +
                             std::to_string(kMaxPolygonVertices) + " are allowed");
      }
      total_vertices_ += vertices.size();
      if (total_vertices_ > kMaxTotalVertices) {
        throw InputError(file, polygon.line(),
                         "the environment has more than " + std::to_string(kMaxTotalVertices) +
                             " vertices in all");
      }
      ObstacleSpec obstacle;
      obstacle.beacon = polygon.attribute("beacon") == "true";
      obstacle.vertices.reserve(vertices.size());
      for (const XmlElement& v : vertices) {
        if (v.attribute("angle")) {
          throw InputError(file, v.attribute_line("angle"),
                           "angle is only allowed on the start vertex, not on " + what + "'s");
        }
        obstacle.vertices.push_back({number(required_attribute(file, v, "x"), Sign::any),
                                     number(required_attribute(file, v, "y"), Sign::any)});
      }
      if (const std::optional<std::string> defect = polygon_defect(obstacle.vertices)) {
        throw InputError(file, polygon.line(), what + ": " + *defect);
      }
      spec.obstacles.push_back(std::move(obstacle));
    }
  }

  std::vector<Link> chain_;  ///< The files being read, the config first.
  bool named_ = false;
  bool start_found_ = false;
  std::string start_file_;
  long start_line_ = 0;
  std::size_t total_vertices_ = 0;
};

/// The <results> file `target` of the config at `config_path`, which must lie inside the
/// config's folder once `..` and symlinks are resolved: a config from elsewhere cannot make a
/// run append outside its folder (docs/reliability.md). Another path is given with
/// `run --results`.
std::string results_inside_folder(const Field& f, const std::string& config_path,
                                  std::string_view target) {
  const std::string resolved = resolve_beside(config_path, target);
  std::error_code ec;
  fs::path folder = fs::path(config_path).parent_path();
  if (folder.empty()) folder = ".";
  const fs::path inside = fs::weakly_canonical(folder, ec);
  const fs::path file = ec ? fs::path() : fs::weakly_canonical(resolved, ec);
  bool ok = !ec && !file.empty();
  if (ok) {
    const auto [in, at] = std::mismatch(inside.begin(), inside.end(), file.begin(), file.end());
    ok = in == inside.end() && at != file.end();
  }
  if (!ok) {
    throw InputError(f.file, f.line,
                     "<results> must name a file inside the config's folder (" +
                         (inside.empty() ? folder.string() : inside.string()) + "), got " +
                         quote(target) + "; name another file with run --results FILE");
  }
  return resolved;
}

/// The strategy and its tunables from <behaviour>.
void read_strategy(ScenarioSpec& scenario, const XmlElement& behaviour, const std::string& file) {
  StrategyReader reader(required_child(file, behaviour, "strategy"), file);
  for (const XmlElement& p : behaviour.children()) {
    if (p.name() == "param") reader.add(p);
  }
  StrategyChoice choice = reader.finish();
  scenario.strategy = std::move(choice.name);
  scenario.strategy_params = std::move(choice.params);
}

/// Where each scenario parameter was read, for the messages of validate()'s defects.
using Locations = std::map<const Parameter*, Field, std::less<>>;

/// The field at a parameter's config location ("robot/start/vertex@x"), or nullopt when the
/// config does not give it. Throws when an element the parameter requires is missing.
std::optional<Field> locate(const Parameter& p, const XmlElement& root, const std::string& file) {
  const std::string_view location = p.location;
  const std::size_t at = location.find('@');
  const std::string_view path = location.substr(0, at);
  const bool required = !p.default_value && p.unset.empty();
  XmlElement e = root;
  std::size_t from = 0;
  while (from <= path.size()) {
    const std::size_t slash = std::min(path.find('/', from), path.size());
    const std::string_view name = path.substr(from, slash - from);
    from = slash + 1;
    std::optional<XmlElement> child = e.child(name);
    if (!child) {
      if (required) required_child(file, e, name);
      return std::nullopt;
    }
    e = *child;
  }
  if (at == std::string_view::npos) return element_field(file, e);
  const std::string attribute(location.substr(at + 1));
  if (required) return required_attribute(file, e, attribute.c_str());
  return attribute_field(file, e, attribute.c_str());
}

/// Every scenario parameter of the table from its config location, then the checks that tie
/// them together (core/sim/parameters.h). Needs the environment already read.
void read_parameters(ScenarioSpec& scenario, const XmlElement& root, const std::string& file,
                     const EnvironmentReader& environments) {
  // An environment's own start pose wins over the robot's <start>, which it makes optional.
  const std::optional<Pose>& own_start = scenario.environment.start;
  const auto is_start = [](const Parameter& p) { return p.name.starts_with("robot.start."); };
  if (!own_start) {
    const XmlElement robot = required_child(file, root, "robot");
    if (!robot.child("start")) {
      throw InputError(file, robot.line(),
                       "<robot> needs <start>, unless the environment has its own start pose");
    }
  }
  Locations where;
  for (const Parameter& p : parameters()) {
    if (own_start && is_start(p)) continue;
    const std::optional<Field> field = locate(p, root, file);
    if (!field) {
      if (p.default_value) p.set(scenario, *p.default_value);
      continue;
    }
    apply(scenario, p, parameter_value(p, field->text, file, field->line, field->label));
    where.emplace(&p, *field);
  }
  if (own_start) scenario.start = *own_start;
  const std::vector<ParameterDefect> defects = validate(scenario);
  if (defects.empty()) return;
  const ParameterDefect& d = defects.front();
  if (own_start && is_start(*d.parameter)) {
    throw InputError(
        environments.start_file(), environments.start_line(),
        "environment " + quote(scenario.environment.name) + ": " + d.describe(d.parameter->name));
  }
  const auto it = where.find(d.parameter);
  if (it == where.end()) throw InputError(file, root.line(), d.describe(d.parameter->name));
  throw InputError(file, it->second.line, d.describe(it->second.label));
}

}  // namespace

EnvironmentSpec read_environment(const XmlElement& element, const std::string& file) {
  EnvironmentReader reader(file);
  return reader.read(element, file);
}

Config load_config(const std::string& path) {
  const XmlDocument doc = XmlDocument::parse(path, read_capped_file(path), "root");
  const XmlElement root = doc.root();
  Config config;
  config.path = path;
  ScenarioSpec& scenario = config.scenario;

  config.tests = static_cast<int>(
      integer(element_field(path, required_child(path, root, "tests")), 1, kMaxTests));
  if (const std::optional<XmlElement> seed = root.child("seed")) {
    const Field f = element_field(path, *seed);
    const std::optional<std::uint64_t> v = parse_uint64(f.text);
    if (!v) {
      f.fail("an integer from 0 to " + std::to_string(std::numeric_limits<std::uint64_t>::max()));
    }
    scenario.base_seed = *v;
  } else {
    scenario.base_seed = 1;
  }
  EnvironmentReader environments(path);
  scenario.environment = environments.read(required_child(path, root, "environment"), path);
  read_parameters(scenario, root, path, environments);
  const XmlElement behaviour = required_child(path, root, "behaviour");
  read_strategy(scenario, behaviour, path);

  const XmlElement display = required_child(path, root, "display");
  config.display.width =
      static_cast<int>(integer(required_attribute(path, display, "width"), 1, kMaxPixels));
  config.display.height =
      static_cast<int>(integer(required_attribute(path, display, "height"), 1, kMaxPixels));
  for (const XmlElement& overlay : required_child(path, display, "default").children()) {
    config.display.overlays.emplace_back(overlay.name());
  }

  if (const std::optional<XmlElement> results = root.child("results")) {
    const Field f = element_field(path, *results);
    const std::string_view target = trim_xml_space(f.text);
    if (target.empty()) f.fail("the path of the results file");
    config.results_file = results_inside_folder(f, path, target);
  }
  return config;
}

}  // namespace scout::io
