#include "core/sim/parameters.h"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include "core/sim/simulation.h"
#include "core/truth/truth_grid.h"

namespace scout {

namespace {

// Limits beyond the model's own rules. They keep every later computation finite and bounded (no
// overflow to infinity, no grid that cannot be allocated); docs/config.md lists them.
constexpr double kMaxStepRate = 1e5;    ///< Hz.
constexpr double kMaxSeconds = 1e9;     ///< Runtime and stuck time.
constexpr double kMaxGridCells = 1e7;   ///< Cells of size minGran over the environment.
constexpr double kMaxLidarBeams = 1e5;  ///< Beams per scan.
constexpr double kInfinity = std::numeric_limits<double>::infinity();

using Spec = ScenarioSpec;

// clang-format off
const std::array kParameters = {
    Parameter{"robot.width", "robot@width", "units", Conversion::none, 0, kMaxMagnitude, true,
              std::nullopt, "", "robot.width", true, "robot.width",
              [](const Spec& s) -> std::optional<double> { return s.robot.width; },
              [](Spec& s, double v) { s.robot.width = v; },
              "Footprint length along the heading."},
    Parameter{"robot.height", "robot@height", "units", Conversion::none, 0, kMaxMagnitude, true,
              std::nullopt, "", "robot.height", true, "robot.height",
              [](const Spec& s) -> std::optional<double> { return s.robot.height; },
              [](Spec& s, double v) { s.robot.height = v; },
              "Footprint width across the heading."},
    Parameter{"robot.moveRate", "robot/moveRate", "units/s", Conversion::none, 0, kMaxMagnitude,
              true, std::nullopt, "", "robot.move_rate", true, "",
              [](const Spec& s) -> std::optional<double> { return s.robot.move_rate; },
              [](Spec& s, double v) { s.robot.move_rate = v; },
              "Translation speed."},
    Parameter{"robot.turnRate", "robot/turnRate", "°/s", Conversion::degrees, 0, kMaxMagnitude,
              true, std::nullopt, "", "robot.turn_rate", true, "",
              [](const Spec& s) -> std::optional<double> { return s.robot.turn_rate; },
              [](Spec& s, double v) { s.robot.turn_rate = v; },
              "Turning speed."},
    Parameter{"robot.noise", "robot/noise", "", Conversion::none, 0, kMaxMagnitude, false,
              std::nullopt, "", "robot.noise", true, "robot.noise",
              [](const Spec& s) -> std::optional<double> { return s.robot.noise; },
              [](Spec& s, double v) { s.robot.noise = v; },
              "η of translations: a move of r goes N(r, η·r)."},
    Parameter{"robot.turnNoise", "robot/turnNoise", "", Conversion::none, 0, kMaxMagnitude,
              false, std::nullopt, "robot.noise", "robot.turn_noise", true, "robot.turn_noise",
              [](const Spec& s) -> std::optional<double> { return s.robot.turn_noise; },
              [](Spec& s, double v) { s.robot.turn_noise = v; },
              "η of turns (a turn of a degrees goes N(a, η·a)); follows robot.noise unless set."},
    Parameter{"robot.start.x", "robot/start/vertex@x", "units", Conversion::none, -kMaxMagnitude,
              kMaxMagnitude, false, std::nullopt, "", "start.x", true, "",
              [](const Spec& s) -> std::optional<double> { return s.start.position.x; },
              [](Spec& s, double v) { s.start.position.x = v; },
              "Start position, x."},
    Parameter{"robot.start.y", "robot/start/vertex@y", "units", Conversion::none, -kMaxMagnitude,
              kMaxMagnitude, false, std::nullopt, "", "start.y", true, "",
              [](const Spec& s) -> std::optional<double> { return s.start.position.y; },
              [](Spec& s, double v) { s.start.position.y = v; },
              "Start position, y."},
    Parameter{"robot.start.angle", "robot/start/vertex@angle", "°", Conversion::heading,
              -kMaxMagnitude, kMaxMagnitude, false, 0.0, "", "start.heading", true, "",
              [](const Spec& s) -> std::optional<double> { return s.start.heading; },
              [](Spec& s, double v) { s.start.heading = v; },
              "Start heading, counter-clockwise from +x."},
    Parameter{"robot.lidarRate", "robot/lidarRate", "°/s", Conversion::degrees, 0, kMaxMagnitude,
              true, std::nullopt, "", "detector.lidar_rate", true, "",
              [](const Spec& s) -> std::optional<double> { return s.detector.lidar_rate; },
              [](Spec& s, double v) { s.detector.lidar_rate = v; },
              "Rotation speed of the beam relative to the heading."},
    Parameter{"robot.detector.maxRange", "robot/detector@maxRange", "units", Conversion::none, 0,
              kMaxMagnitude, true, kInfinity, "", "detector.max_range", true, "",
              [](const Spec& s) -> std::optional<double> { return s.detector.max_range; },
              [](Spec& s, double v) { s.detector.max_range = v; },
              "No reading beyond this distance (default: no limit)."},
    Parameter{"robot.detector.rangeNoise", "robot/detector@rangeNoise", "units²", Conversion::none,
              0, kMaxMagnitude, false, 0.0, "", "detector.range_noise", true, "",
              [](const Spec& s) -> std::optional<double> { return s.detector.range_noise; },
              [](Spec& s, double v) { s.detector.range_noise = v; },
              "Variance of the Gaussian noise added to each range."},
    Parameter{"robot.lidar.beams", "robot/lidar@beams", "", Conversion::none, 1, kMaxLidarBeams,
              false, std::nullopt, "none (the rotating beam)", "lidar.beams", false, "",
              [](const Spec& s) { return s.lidar_beams; },
              [](Spec& s, double v) { s.lidar_beams = v; },
              "Beams per scan of the scanning lidar, a whole number; it replaces the rotating beam."},
    Parameter{"robot.lidar.fov", "robot/lidar@fov", "°", Conversion::degrees, 0, 360, true,
              2.0 * kPi, "", "lidar.fov", false, "",
              [](const Spec& s) -> std::optional<double> { return s.lidar.fov; },
              [](Spec& s, double v) { s.lidar.fov = v; },
              "The lidar's field of view, centred on the heading."},
    Parameter{"robot.lidar.rate", "robot/lidar@rate", "Hz", Conversion::none, 0, kMaxStepRate,
              true, 10.0, "", "lidar.rate", false, "",
              [](const Spec& s) -> std::optional<double> { return s.lidar.rate; },
              [](Spec& s, double v) { s.lidar.rate = v; },
              "Scans per simulated second (at most one a step)."},
    Parameter{"robot.lidar.maxRange", "robot/lidar@maxRange", "units", Conversion::none, 0,
              kMaxMagnitude, true, kInfinity, "", "lidar.max_range", false, "",
              [](const Spec& s) -> std::optional<double> { return s.lidar.max_range; },
              [](Spec& s, double v) { s.lidar.max_range = v; },
              "The lidar measures nothing beyond this distance."},
    Parameter{"robot.lidar.rangeNoise", "robot/lidar@rangeNoise", "units²", Conversion::none, 0,
              kMaxMagnitude, false, 0.0, "", "lidar.range_noise", false, "",
              [](const Spec& s) -> std::optional<double> { return s.lidar.range_noise; },
              [](Spec& s, double v) { s.lidar.range_noise = v; },
              "Variance of the Gaussian noise added to each lidar range."},
    Parameter{"behaviour.grid.startGran", "behaviour/grid/startGran", "units", Conversion::none, 0,
              kMaxMagnitude, true, std::nullopt, "", "grid.start_gran", true, "",
              [](const Spec& s) -> std::optional<double> { return s.grid.start_gran; },
              [](Spec& s, double v) { s.grid.start_gran = v; },
              "Initial cell size of the grid map."},
    Parameter{"behaviour.grid.minGran", "behaviour/grid/minGran", "units", Conversion::none, 0,
              kMaxMagnitude, true, std::nullopt, "", "grid.min_gran", true, "",
              [](const Spec& s) -> std::optional<double> { return s.grid.min_gran; },
              [](Spec& s, double v) { s.grid.min_gran = v; },
              "Smallest cell size; at most startGran, and at most 10⁷ cells over the environment."},
    Parameter{"behaviour.grid.split", "behaviour/grid/split", "", Conversion::none, 0, 1, true,
              std::nullopt, "", "grid.split", true, "",
              [](const Spec& s) -> std::optional<double> { return s.grid.split; },
              [](Spec& s, double v) { s.grid.split = v; },
              "Halve the cell size where a cell and a neighbour exceed this."},
    Parameter{"behaviour.occupancy.cell", "behaviour/occupancy@cell", "units", Conversion::none,
              0, kMaxMagnitude, true, std::nullopt, "behaviour.grid.minGran", "occupancy.cell",
              false, "",
              [](const Spec& s) { return s.occupancy_cell; },
              [](Spec& s, double v) { s.occupancy_cell = v; },
              "Cell size of the occupancy map; at most 10⁷ cells over the environment."},
    Parameter{"behaviour.collisionThreshold", "behaviour/collisionThreshold", "",
              Conversion::none, 0, 1, false, 0.0, "", "collision_threshold", true, "",
              [](const Spec& s) -> std::optional<double> { return s.collision_threshold; },
              [](Spec& s, double v) { s.collision_threshold = v; },
              "Strategies treat a move as blocked when the collision query exceeds this."},
    Parameter{"stepRate", "stepRate", "Hz", Conversion::none, 0, kMaxStepRate, true, 60.0, "",
              "step_rate", true, "step_rate",
              [](const Spec& s) -> std::optional<double> { return s.step_rate; },
              [](Spec& s, double v) { s.step_rate = v; },
              "Simulation steps per simulated second."},
    Parameter{"runtime", "display/runtime", "s", Conversion::none, 0, kMaxSeconds, true,
              std::nullopt, "", "runtime", true, "",
              [](const Spec& s) -> std::optional<double> { return s.runtime; },
              [](Spec& s, double v) { s.runtime = v; },
              "Simulated seconds per test."},
    Parameter{"stuckDistance", "stuckDistance", "units", Conversion::none, 0, kMaxMagnitude, true,
              std::nullopt, "robot.width", "stuck_distance", true, "",
              [](const Spec& s) { return s.stuck_distance; },
              [](Spec& s, double v) { s.stuck_distance = v; },
              "A test ends early once the robot stays within this distance for stuckTime."},
    Parameter{"stuckTime", "stuckTime", "s", Conversion::none, 0, kMaxSeconds, true, 10.0, "",
              "stuck_time", true, "",
              [](const Spec& s) -> std::optional<double> { return s.stuck_time; },
              [](Spec& s, double v) { s.stuck_time = v; },
              "How long the robot must stay within stuckDistance to end a test."},
    Parameter{"truthCell", "truthCell", "units", Conversion::none, 0, kMaxMagnitude, true,
              std::nullopt, "the map's resolution, else 0.1", "truth_cell", false, "",
              [](const Spec& s) { return s.truth_cell; },
              [](Spec& s, double v) { s.truth_cell = v; },
              "Cell side of the ground truth's grid (coverage); at most 2²⁴ cells."},
    Parameter{"mapThreshold", "mapThreshold", "", Conversion::none, 0, 1, false, 0.5, "",
              "map_threshold", false, "",
              [](const Spec& s) -> std::optional<double> { return s.map_threshold; },
              [](Spec& s, double v) { s.map_threshold = v; },
              "map_f1 counts a grid cell with p at least this as claimed occupied."},
};
// clang-format on

/// Whether an internal value lies within `p`'s bounds (converted to internal units: the
/// conversions are monotonic, so this agrees with within_bounds on the written value).
bool within_internal_bounds(const Parameter& p, double v) {
  if (!std::isfinite(v)) return false;
  switch (p.conversion) {
    case Conversion::none:
      return within_bounds(p, v);
    case Conversion::degrees:
      return (p.lo_open ? v > to_internal(p, p.lo) : v >= to_internal(p, p.lo)) &&
             v <= to_internal(p, p.hi);
    case Conversion::heading:
      return v >= 0.0 && v < 2.0 * kPi;
  }
  return false;
}

ParameterDefect defect(std::string_view name, std::string message, bool sentence = false,
                       bool environment = false) {
  return {find_parameter(name), std::move(message), sentence, environment};
}

}  // namespace

std::span<const Parameter> parameters() {
  return kParameters;
}

const Parameter* find_parameter(std::string_view name) {
  for (const Parameter& p : kParameters) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::string parameter_list() {
  std::string out;
  for (const Parameter& p : kParameters) {
    if (!out.empty()) out += ", ";
    out += p.name;
  }
  return out;
}

std::string format_number(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

std::string range_expectation(double lo, bool lo_open, double hi) {
  if (!lo_open && lo == -hi) {
    return "a finite number between " + format_number(lo) + " and " + format_number(hi);
  }
  return std::string("a finite number ") + (lo_open ? "> " : "≥ ") + format_number(lo) + " and ≤ " +
         format_number(hi);
}

std::string expectation(const Parameter& p) {
  return range_expectation(p.lo, p.lo_open, p.hi);
}

bool within_bounds(const Parameter& p, double user_value) {
  return std::isfinite(user_value) && (p.lo_open ? user_value > p.lo : user_value >= p.lo) &&
         user_value <= p.hi;
}

std::string bounds_message(const Parameter& p, std::string_view shown) {
  std::string out = "must be " + expectation(p) + ", got \"";
  out += shown;
  out += '"';
  return out;
}

double to_internal(const Parameter& p, double user_value) {
  switch (p.conversion) {
    case Conversion::none:
      return user_value;
    case Conversion::degrees:
      return degrees_to_radians(user_value);
    case Conversion::heading:
      return wrap_two_pi(degrees_to_radians(user_value));
  }
  return user_value;
}

double to_user(const Parameter& p, double internal_value) {
  return p.conversion == Conversion::none ? internal_value : radians_to_degrees(internal_value);
}

void apply(ScenarioSpec& spec, const Parameter& p, double user_value) {
  if (p.name == "robot.noise" && spec.robot.turn_noise == spec.robot.noise) {
    spec.robot.turn_noise = user_value;  // turnNoise follows noise unless set apart
  }
  p.set(spec, to_internal(p, user_value));
}

std::string ParameterDefect::describe(std::string_view label) const {
  if (sentence) return message;
  std::string out(label);
  out += ' ';
  out += message;
  return out;
}

std::vector<ParameterDefect> validate(const ScenarioSpec& spec, const Environment* built) {
  std::vector<ParameterDefect> out;
  for (const Parameter& p : kParameters) {
    const std::optional<double> v = p.get(spec);
    if (!v) continue;  // unset: its rule (p.unset) applies
    if (p.default_value && *v == *p.default_value) continue;
    if (!within_internal_bounds(p, *v)) {
      out.push_back({&p, bounds_message(p, format_number(to_user(p, *v)))});
    }
  }
  if (!out.empty()) return out;

  const GridParams& g = spec.grid;
  if (g.min_gran > g.start_gran) {
    out.push_back(defect("behaviour.grid.minGran", "must be ≤ behaviour.grid.startGran (" +
                                                       format_number(g.start_gran) + "), got \"" +
                                                       format_number(g.min_gran) + "\""));
  }
  const EnvironmentSpec& env = spec.environment;
  if (!(std::isfinite(env.width) && env.width > 0 && std::isfinite(env.height) && env.height > 0)) {
    return out;  // the environment's own reader refuses it
  }
  const double cells = std::ceil(env.width / g.min_gran) * std::ceil(env.height / g.min_gran);
  if (cells > kMaxGridCells) {
    out.push_back(defect("behaviour.grid.minGran",
                         "must be large enough that the grid over the " + format_number(env.width) +
                             " × " + format_number(env.height) + " environment has at most " +
                             format_number(kMaxGridCells) + " cells, got \"" +
                             format_number(g.min_gran) + "\"",
                         false, true));
  }
  if (spec.lidar_beams && *spec.lidar_beams != std::floor(*spec.lidar_beams)) {
    out.push_back(defect("robot.lidar.beams", "must be a whole number, got \"" +
                                                  format_number(*spec.lidar_beams) + "\""));
  }
  if (spec.occupancy_cell) {
    const double c = *spec.occupancy_cell;
    if (std::ceil(env.width / c) * std::ceil(env.height / c) > kMaxGridCells) {
      out.push_back(defect("behaviour.occupancy.cell",
                           "must be large enough that the occupancy map over the " +
                               format_number(env.width) + " × " + format_number(env.height) +
                               " environment has at most " + format_number(kMaxGridCells) +
                               " cells, got \"" + format_number(c) + "\"",
                           false, true));
    }
  }
  if (!TruthGrid::cell_count(env.width, env.height, truth_cell_of(spec))) {
    out.push_back(defect("truthCell",
                         "must be large enough that the ground truth's grid over the " +
                             format_number(env.width) + " × " + format_number(env.height) +
                             " environment has at most " + format_number(TruthGrid::kMaxCells) +
                             " cells, got \"" + format_number(truth_cell_of(spec)) + "\"",
                         false, true));
  }
  if (!out.empty()) return out;
  std::shared_ptr<const Environment> fresh;
  if (built == nullptr) {
    fresh = build_environment(env);
    built = fresh.get();
  }
  if (const std::optional<std::string> why = start_pose_defect(*built, spec.robot, spec.start)) {
    out.push_back(defect("robot.start.x", *why, true, true));
  }
  return out;
}

}  // namespace scout
