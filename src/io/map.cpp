#include "io/map.h"

#include <algorithm>
#include <filesystem>
#include <utility>
#include <vector>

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

ExportWindow export_window(const OccupancyGrid& grid) {
  int i_lo = grid.i0() + grid.columns(), i_hi = grid.i0() - 1;
  int j_lo = grid.j0() + grid.rows(), j_hi = grid.j0() - 1;
  for (int j = grid.j0(); j < grid.j0() + grid.rows(); ++j) {
    for (int i = grid.i0(); i < grid.i0() + grid.columns(); ++i) {
      if (!grid.known(i, j)) continue;
      i_lo = std::min(i_lo, i);
      i_hi = std::max(i_hi, i);
      j_lo = std::min(j_lo, j);
      j_hi = std::max(j_hi, j);
    }
  }
  if (i_hi < i_lo) return {grid.i0(), grid.j0(), 1, 1};
  return {i_lo, j_lo, i_hi - i_lo + 1, j_hi - j_lo + 1};
}

std::string occupancy_pgm(const OccupancyGrid& grid) {
  const ExportWindow w = export_window(grid);
  std::string s = "P5\n# CREATOR: scout " + std::to_string(grid.cell_size()) + " m/pix\n" +
                  std::to_string(w.columns) + " " + std::to_string(w.rows) + "\n255\n";
  std::vector<CellClass> classes;
  grid.copy_classes(w.i0, w.j0, w.columns, w.rows, classes);
  const std::size_t header = s.size();
  s.resize(header + classes.size());
  const auto cols = static_cast<std::size_t>(w.columns);
  for (std::size_t r = 0; r < static_cast<std::size_t>(w.rows); ++r) {
    // Image row r is lattice row j0 + rows − 1 − r: the top row is the highest y.
    const CellClass* row = classes.data() + (static_cast<std::size_t>(w.rows) - 1 - r) * cols;
    for (std::size_t c = 0; c < cols; ++c) {
      const unsigned char v = row[c] == CellClass::occupied ? 0
                              : row[c] == CellClass::free   ? 254
                                                            : 205;
      s[header + r * cols + c] = static_cast<char>(v);
    }
  }
  return s;
}

std::string occupancy_yaml(const OccupancyGrid& grid, const std::string& image) {
  const ExportWindow w = export_window(grid);
  const Vec2 a = grid.anchor();
  std::string s = "image: " + image + "\nresolution: ";
  append_number(s, grid.cell_size());
  s += "\norigin: [";
  append_number(s, a.x + static_cast<double>(w.i0) * grid.cell_size());
  s += ", ";
  append_number(s, a.y + static_cast<double>(w.j0) * grid.cell_size());
  s += ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n\n";
  return s;
}

void write_map(const std::string& prefix, const Simulation& sim) {
  const OccupancyGrid& occupancy = sim.behaviour().occupancy();
  const std::string image = std::filesystem::path(prefix + ".pgm").filename().string();
  const std::pair<std::string, std::string> files[] = {
      {prefix + ".json", map_json(sim)},
      {prefix + ".pgm", occupancy_pgm(occupancy)},
      {prefix + ".yaml", occupancy_yaml(occupancy, image)},
  };
  for (const auto& [path, text] : files) {
    AtomicFile file(path);
    file.write(text);
    file.commit();
  }
}

}  // namespace scout::io
