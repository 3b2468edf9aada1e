#include "viewer/replay.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "core/random/rng.h"
#include "io/error.h"

namespace scout::viewer {
namespace {

using nlohmann::json;

/// Reads the fields of one trace line, throwing io::InputError at its line.
class Fields {
 public:
  Fields(const std::string& path, long line, const json& j) : path_(path), line_(line), j_(j) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw io::InputError(path_, line_, what);
  }
  const json& at(const json& in, const char* key) const {
    if (!in.is_object() || !in.contains(key)) fail(std::string("no \"") + key + "\"");
    return in[key];
  }
  double number(const json& v, const char* key) const {
    if (!v.is_number()) fail(std::string("\"") + key + "\" is not a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(std::string("\"") + key + "\" is not finite");
    return d;
  }
  double number(const char* key) const { return number(at(j_, key), key); }
  double number_in(const char* object, const char* key) const {
    return number(at(at(j_, object), key), key);
  }
  std::optional<double> range(const json& v, const char* key) const {
    if (v.is_null()) return std::nullopt;
    return number(v, key);
  }
  bool boolean(const json& v, const char* key) const {
    if (!v.is_boolean()) fail(std::string("\"") + key + "\" is not true or false");
    return v.get<bool>();
  }
  std::uint64_t unsigned_number(const json& v, const char* key) const {
    if (!v.is_number_unsigned()) fail(std::string("\"") + key + "\" is not an unsigned integer");
    return v.get<std::uint64_t>();
  }
  /// A JSON array of `n` numbers.
  std::vector<double> numbers(const char* key, std::size_t n) const {
    const json& v = at(j_, key);
    if (!v.is_array() || v.size() != n)
      fail(std::string("\"") + key + "\" is not an array of " + std::to_string(n) + " numbers");
    std::vector<double> out;
    for (const json& x : v) out.push_back(number(x, key));
    return out;
  }
  Pose pose(const char* key) const {
    const auto v = numbers(key, 3);
    return {{v[0], v[1]}, degrees_to_radians(v[2])};
  }
  const json& root() const { return j_; }

 private:
  const std::string& path_;
  long line_;
  const json& j_;
};

std::optional<CommandKind> command_of(const std::string& name) {
  for (CommandKind k : {CommandKind::none, CommandKind::forward, CommandKind::backward,
                        CommandKind::left, CommandKind::right}) {
    if (command_name(k) == name) return k;
  }
  return std::nullopt;
}

TraceStep read_step(const Fields& f, std::uint64_t expected, std::size_t max_beams) {
  TraceStep s;
  s.step = f.unsigned_number(f.at(f.root(), "step"), "step");
  if (s.step != expected)
    f.fail("step " + std::to_string(s.step) + " where step " + std::to_string(expected) +
           " was due (steps run 1, 2, … in order)");
  s.time = f.number("t");
  s.pose = f.pose("pose");
  const json& cmd = f.at(f.root(), "cmd");
  const auto kind = cmd.is_string() ? command_of(cmd.get<std::string>()) : std::nullopt;
  if (!kind) f.fail("\"cmd\" is not forward, backward, left, right or none");
  s.command = *kind;
  const bool turn = s.command == CommandKind::left || s.command == CommandKind::right;
  const auto amount = [&](double v) { return turn ? degrees_to_radians(v) : v; };
  s.motion.requested = amount(f.number("requested"));
  s.motion.actual = amount(f.number("actual"));
  s.motion.collided = f.boolean(f.at(f.root(), "collided"), "collided");
  const json& lidar = f.at(f.root(), "lidar");
  Beam beam;
  beam.origin = s.pose.position;
  beam.angle = degrees_to_radians(f.number(f.at(lidar, "angle"), "angle"));
  beam.bearing = wrap_two_pi(beam.angle - s.pose.heading);
  beam.range = f.range(f.at(lidar, "range"), "range");
  beam.beacon = f.boolean(f.at(lidar, "beacon"), "beacon");
  if (f.root().contains("scan")) {
    const json& scan = f.root()["scan"];
    const double angle_min = degrees_to_radians(f.number(f.at(scan, "angle_min"), "angle_min"));
    const double increment =
        degrees_to_radians(f.number(f.at(scan, "angle_increment"), "angle_increment"));
    const json& ranges = f.at(scan, "ranges");
    const json& beacons = f.at(scan, "beacons");
    if (!ranges.is_array() || !beacons.is_array())
      f.fail("\"scan\" has no arrays \"ranges\" and \"beacons\"");
    if (ranges.size() > max_beams)
      f.fail("\"ranges\" holds " + std::to_string(ranges.size()) + " beams, more than the " +
             "config's " + std::to_string(max_beams));
    s.scan = true;
    for (std::size_t k = 0; k < ranges.size(); ++k) {
      Beam b;
      b.origin = s.pose.position;
      b.bearing = wrap_two_pi(angle_min + static_cast<double>(k) * increment);
      b.angle = wrap_two_pi(s.pose.heading + b.bearing);
      b.range = f.range(ranges[k], "ranges");
      s.beams.push_back(b);
    }
    for (const json& k : beacons) {
      const std::uint64_t index = f.unsigned_number(k, "beacons");
      if (index >= s.beams.size()) f.fail("\"beacons\" names beam " + std::to_string(index));
      s.beams[index].beacon = true;
    }
  } else {
    s.beams.push_back(beam);
  }
  s.belief = f.pose("belief");
  const auto var = f.numbers("var", 2);
  s.var_x = var[0];
  s.var_y = var[1];
  s.fix = f.boolean(f.at(f.root(), "fix"), "fix");
  s.completeness = f.number("completeness");
  s.accuracy = f.number("accuracy");
  s.coverage = f.number("coverage");
  return s;
}

/// Reads one line (without its '\n') into `out` through `buffer`, whose size bounds the line:
/// false at the end of the input or on a read error (the stream's state says which). A line that
/// does not fit sets `too_long`; nothing past it is read.
bool read_line(std::istream& in, std::vector<char>& buffer, std::string& out, bool& too_long) {
  too_long = false;
  in.getline(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  const std::streamsize n = in.gcount();
  if (in.bad() || (n == 0 && in.eof())) return false;
  // getline fails without reaching the end when it filled the buffer before any '\n'.
  if (in.fail() && !in.eof()) {
    too_long = true;
    return true;
  }
  // n counts the '\n' when one was read: always, except on a last line without one.
  out.assign(buffer.data(), static_cast<std::size_t>(in.eof() ? n : n - 1));
  return true;
}

}  // namespace

TraceLimits TraceLimits::of(const ScenarioSpec& spec) {
  TraceLimits l;
  // As the simulation counts its steps (docs/overview.md#the-step-loop).
  l.steps = static_cast<std::uint64_t>(
      std::clamp(std::round(spec.runtime * spec.step_rate), 1.0, 0x1p53));
  l.beams = spec.lidar_beams ? static_cast<std::size_t>(*spec.lidar_beams) : 1;
  return l;
}

Trace read_trace(const std::string& path, const TraceLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw io::InputError(path, 0, "cannot read the trace: " + std::string(std::strerror(errno)));
  Trace t;
  t.path = path;
  std::string text;
  long line = 0;
  // getline stores at most size − 1 bytes and a terminating zero, and fails when a line has
  // more (a '\n' right after the last stored byte still ends the line).
  std::vector<char> buffer(limits.max_line_bytes() + 1);
  bool too_long = false;
  while (read_line(in, buffer, text, too_long)) {
    ++line;
    if (too_long)
      throw io::InputError(path, line,
                           "longer than " + std::to_string(limits.max_line_bytes()) +
                               " bytes, the most a step line of " + std::to_string(limits.beams) +
                               (limits.beams == 1 ? " beam" : " beams") + " can take");
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) throw io::InputError(path, line, "not a JSON object");
    const Fields f(path, line, j);
    if (line == 1) {
      const json& format = f.at(j, "format");
      if (!format.is_string() || format.get<std::string>() != "scout-trace" ||
          f.unsigned_number(f.at(j, "version"), "version") != 1)
        f.fail("not a Scout trace (format \"scout-trace\", version 1)");
      t.seed = f.unsigned_number(f.at(j, "seed"), "seed");
      t.step_rate = f.number("step_rate");
      t.robot_width = f.number_in("robot", "width");
      t.robot_height = f.number_in("robot", "height");
      t.noise = f.number_in("robot", "noise");
      t.environment_width = f.number_in("environment", "width");
      t.environment_height = f.number_in("environment", "height");
      const json& env = f.at(j, "environment");
      if (env.contains("origin")) {
        const json& o = env["origin"];
        if (!o.is_array() || o.size() != 2) f.fail("\"origin\" is not an array of 2 numbers");
        t.origin = {f.number(o[0], "origin"), f.number(o[1], "origin")};
      }
      continue;
    }
    if (t.steps.size() == limits.steps)
      f.fail("more steps than the config's runtime holds (" + std::to_string(limits.steps) +
             "): give the --runtime the trace was recorded with");
    t.steps.push_back(read_step(f, t.steps.size() + 1, limits.beams));
  }
  if (in.bad())
    throw io::InputError(path, line, "cannot read the trace: " + std::string(std::strerror(errno)));
  if (line == 0) throw io::InputError(path, 0, "empty: not a Scout trace");
  if (t.steps.empty()) throw io::InputError(path, line, "the trace has no step lines");
  return t;
}

std::uint64_t match_trace(const Trace& trace, const ScenarioSpec& spec, std::uint64_t tests) {
  const auto differs = [&](const char* what, double in_trace, double in_config) {
    if (in_trace == in_config) return;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "the trace's %s is %.17g but the config's is %.17g: it was recorded with "
                  "another config",
                  what, in_trace, in_config);
    throw io::InputError(trace.path, 1, buf);
  };
  differs("step_rate", trace.step_rate, spec.step_rate);
  differs("robot width", trace.robot_width, spec.robot.width);
  differs("robot height", trace.robot_height, spec.robot.height);
  differs("robot noise", trace.noise, spec.robot.noise);
  differs("environment width", trace.environment_width, spec.environment.width);
  differs("environment height", trace.environment_height, spec.environment.height);
  const Vec2 origin = spec.environment.map ? spec.environment.origin : Vec2{};
  differs("environment origin x", trace.origin.x, origin.x);
  differs("environment origin y", trace.origin.y, origin.y);
  for (std::uint64_t i = 0; i < tests; ++i) {
    if (test_seed(spec.base_seed, spec.environment.name, spec.strategy, i) == trace.seed) return i;
  }
  throw io::InputError(trace.path, 1,
                       "seed " + std::to_string(trace.seed) + " is no test's of the config (base " +
                           "seed " + std::to_string(spec.base_seed) + ", " + std::to_string(tests) +
                           " tests, strategy " + spec.strategy +
                           "): give the config and --seed it was recorded with");
}

ReplayController::ReplayController(std::shared_ptr<const Trace> trace, const ScenarioSpec& spec)
    : trace_(std::move(trace)),
      start_(spec.start),
      eta_(spec.robot.noise),
      lidar_(spec.lidar_beams.has_value()),
      localisation_(spec.start, spec.robot.noise),
      clock_(1.0 / trace_->step_rate) {
  positions_.reserve(trace_->steps.size() + 1);
  positions_.push_back(start_.position);
  for (const TraceStep& s : trace_->steps) positions_.push_back(s.pose.position);
  // The samples Simulation takes: each step that enters a new whole second.
  const double dt = 1.0 / trace_->step_rate;
  const auto second = [&](std::uint64_t k) {
    return static_cast<std::uint64_t>(std::floor(static_cast<double>(k) * dt + 1e-9));
  };
  for (const TraceStep& s : trace_->steps) {
    if (const std::uint64_t now = second(s.step); now > second(s.step - 1)) {
      samples_.push_back({static_cast<double>(now), s.completeness, s.accuracy, s.coverage});
      sample_step_.push_back(s.step);
    }
  }
}

Pose ReplayController::belief() const {
  const BeliefRecord& r = localisation_.current();
  return {r.position, r.heading};
}

void ReplayController::advance_to(std::uint64_t k) {
  k = std::min(k, last());
  if (k < at_) {
    localisation_ = Localisation(start_, eta_);
    at_ = 0;
  }
  for (; at_ < k; ++at_) {
    // As Behaviour::update records a step: dead reckoning, the bounded history, a fix.
    const TraceStep& s = trace_->steps[at_];
    const bool single = s.beams.size() == 1 && !s.scan;
    localisation_.step(s.step, Command{s.command, s.motion.requested}, s.motion,
                       single ? s.beams[0].range : std::nullopt, single ? s.beams[0].bearing : 0.0);
    localisation_.trim();
    if (s.fix) localisation_.fix(s.pose);
  }
}

void ReplayController::seek(std::uint64_t k) {
  advance_to(k);
}

void ReplayController::single_step() {
  if (paused_) advance_to(at_ + 1);
}

std::int64_t ReplayController::frame(double real_seconds) {
  const std::uint64_t before = at_;
  if (!paused_ && at_ < last()) {
    const double m = speed_ == Speed::max ? kMaxSpeed : multiplier(speed_);
    const auto cap = static_cast<std::int64_t>(std::ceil(m * trace_->step_rate * 0.25));
    const std::int64_t due = clock_.advance(real_seconds, m, std::max<std::int64_t>(cap, 1));
    advance_to(at_ + static_cast<std::uint64_t>(due));
  }
  const std::int64_t ran = static_cast<std::int64_t>(at_ - before);
  rates_.add(real_seconds, static_cast<double>(ran) / trace_->step_rate);
  return ran;
}

std::span<const Beam> ReplayController::shown_beams() const {
  if (!lidar_) {
    const TraceStep* s = current();
    return s ? std::span<const Beam>(s->beams) : std::span<const Beam>();
  }
  for (std::uint64_t k = at_; k > 0; --k) {
    const TraceStep& s = trace_->steps[k - 1];
    if (s.scan) return s.beams;
  }
  return {};
}

std::span<const MapSample> ReplayController::samples() const {
  const auto n =
      std::upper_bound(sample_step_.begin(), sample_step_.end(), at_) - sample_step_.begin();
  return {samples_.data(), static_cast<std::size_t>(n)};
}

}  // namespace scout::viewer
