#include "io/trace.h"

#include "core/sim/parameters.h"
#include "io/json.h"

namespace scout::io {

std::string trace_header(const ScenarioSpec& spec, std::uint64_t seed) {
  std::string s = R"({"format":"scout-trace","version":1,"seed":)";
  append_number(s, seed);
  // The table's parameters with a trace key (internal units): top-level keys first, then the
  // robot's, as the format lists them (docs/config.md).
  const auto keys = [&](bool robot) {
    for (const Parameter& p : parameters()) {
      if (p.trace.empty() || p.trace.starts_with("robot.") != robot) continue;
      const std::string_view key = robot ? p.trace.substr(6) : p.trace;
      s += s.back() == '{' ? "\"" : ",\"";
      s += key;
      s += "\":";
      append_number(s, p.get(spec));
    }
  };
  keys(false);
  s += R"(,"robot":{)";
  keys(true);
  s += R"(},"environment":{"width":)";
  append_number(s, spec.environment.width);
  s += R"(,"height":)";
  append_number(s, spec.environment.height);
  if (spec.environment.map) {
    // A map world's extent starts at the map's origin (polygon worlds: at (0, 0), not written).
    s += R"(,"origin":)";
    append_numbers(s, {spec.environment.origin.x, spec.environment.origin.y});
  }
  s += "}}";
  return s;
}

std::string trace_line(const StepRecord& r) {
  const bool turn = r.command.kind == CommandKind::left || r.command.kind == CommandKind::right;
  const auto amount = [&](double v) { return turn ? radians_to_degrees(v) : v; };
  std::string s;
  s.reserve(256);
  s += R"({"step":)";
  append_number(s, r.step);
  s += R"(,"t":)";
  append_number(s, r.time);
  s += R"(,"pose":)";
  append_numbers(s, {r.pose.position.x, r.pose.position.y, radians_to_degrees(r.pose.heading)});
  s += R"(,"cmd":)";
  append_string(s, command_name(r.command.kind));
  s += R"(,"requested":)";
  append_number(s, amount(r.motion.requested));
  s += R"(,"actual":)";
  append_number(s, amount(r.motion.actual));
  s += R"(,"collided":)";
  append_bool(s, r.motion.collided);
  s += R"(,"lidar":{"angle":)";
  append_number(s, radians_to_degrees(r.lidar.angle));
  s += R"(,"range":)";
  append_number(s, r.lidar.range);
  s += R"(,"beacon":)";
  append_bool(s, r.lidar.beacon);
  s += '}';
  if (!r.scan.empty()) {
    s += R"(,"scan":{"angle_min":)";
    append_number(s, radians_to_degrees(r.scan_geometry.angle_min));
    s += R"(,"angle_increment":)";
    append_number(s, radians_to_degrees(r.scan_geometry.angle_increment));
    s += R"(,"ranges":[)";
    for (std::size_t k = 0; k < r.scan.size(); ++k) {
      if (k > 0) s += ',';
      append_number(s, r.scan[k].range);
    }
    s += R"(],"beacons":[)";
    bool comma = false;
    for (std::size_t k = 0; k < r.scan.size(); ++k) {
      if (!r.scan[k].beacon || !r.scan[k].range) continue;
      if (comma) s += ',';
      comma = true;
      append_number(s, static_cast<std::uint64_t>(k));
    }
    s += "]}";
  }
  s += R"(,"belief":)";
  append_numbers(s,
                 {r.belief.position.x, r.belief.position.y, radians_to_degrees(r.belief.heading)});
  s += R"(,"var":)";
  append_numbers(s, {r.var_x, r.var_y});
  s += R"(,"fix":)";
  append_bool(s, r.fix);
  s += R"(,"completeness":)";
  append_number(s, r.completeness);
  s += R"(,"accuracy":)";
  append_number(s, r.accuracy);
  s += R"(,"coverage":)";
  append_number(s, r.coverage);
  s += '}';
  return s;
}

}  // namespace scout::io
