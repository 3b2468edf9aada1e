#include "io/map.h"

#include "io/atomic_file.h"
#include "io/json.h"

namespace scout::io {

std::string map_json(const Simulation& sim) {
  const GridModel& grid = sim.behaviour().grid();
  std::string s = R"({"format":"scout-grid","version":1,"origin":)";
  append_numbers(s, {grid.i0() * grid.cell_size(), grid.j0() * grid.cell_size()});
  s += R"(,"cell":)";
  append_number(s, grid.cell_size());
  s += R"(,"size":[)";
  append_number(s, static_cast<std::uint64_t>(grid.columns()));
  s += ',';
  append_number(s, static_cast<std::uint64_t>(grid.rows()));
  s += R"(],"p":[)";
  std::vector<double> values;
  grid.copy_values(values);
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k > 0) s += ',';
    append_number(s, values[k]);
  }
  s += R"(],"points":[)";
  // Points in id order, which is step order.
  const auto& steps = sim.behaviour().point_steps();
  const auto points = grid.points();
  for (std::size_t id = 0; id < points.size(); ++id) {
    const MappedPoint& p = points[id];
    if (id > 0) s += ',';
    append_numbers(s, {static_cast<double>(steps[id]), p.mean.x, p.mean.y, p.var_x, p.var_y});
  }
  s += R"(],"completeness":)";
  append_number(s, grid.completeness());
  s += R"(,"accuracy":)";
  append_number(s, grid.accuracy());
  s += "}\n";
  return s;
}

void write_map(const std::string& prefix, const Simulation& sim) {
  AtomicFile file(prefix + ".json");
  file.write(map_json(sim));
  file.commit();
}

}  // namespace scout::io
