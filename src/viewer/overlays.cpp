#include "viewer/overlays.h"

namespace scout::viewer {
namespace {

constexpr std::array<OverlayInfo, kOverlayCount> kTable = {{
    {Overlay::robot, "robot", "Robot", 'R'},
    {Overlay::lidar, "lidar", "Lidar beam", 'L'},
    {Overlay::obstacles, "obstacles", "Obstacles", 'O'},
    {Overlay::beacons, "beacons", "Beacons", 'B'},
    {Overlay::overlay, "overlay", "Cells under the robot", 'U'},
    {Overlay::collision, "collision", "Collision query cells", 'C'},
    {Overlay::detector, "detector", "Detector hit", 'D'},
    {Overlay::ellipses, "ellipses", "Belief ellipses", 'E'},
    {Overlay::path, "path", "Paths (true, believed)", 'P'},
    {Overlay::grid, "grid", "Grid probabilities", 'G'},
    {Overlay::mappings, "mappings", "Mapped points", 'M'},
    {Overlay::vertices, "vertices", "Obstacle vertices", 'V'},
    {Overlay::tracker, "tracker", "Wall tracker cells", 'T'},
    {Overlay::quadrants, "quadrants", "Quadrants", 'Q'},
    {Overlay::seek, "seek", "Seek vector", 'K'},
    {Overlay::debug, "debug", "Debug panel", 'I'},
    {Overlay::graph, "graph", "Graph window", 'H'},
}};

}  // namespace

std::span<const OverlayInfo> overlay_table() {
  return kTable;
}

const OverlayInfo& info(Overlay o) {
  return kTable[static_cast<std::size_t>(o)];
}

std::optional<Overlay> find_overlay(std::string_view name) {
  if (name.size() > 1 && name.back() == 'V') name.remove_suffix(1);
  for (const OverlayInfo& i : kTable) {
    if (i.name == name) return i.overlay;
  }
  return std::nullopt;
}

std::optional<Overlay> overlay_for_key(char key) {
  for (const OverlayInfo& i : kTable) {
    if (i.key == key) return i.overlay;
  }
  return std::nullopt;
}

OverlaySet OverlaySet::all() {
  OverlaySet s;
  s.bits_.set();
  return s;
}

OverlaySet OverlaySet::from_config(std::span<const std::string> element_names, bool graph) {
  OverlaySet s;
  for (const std::string& n : element_names) {
    if (const auto o = find_overlay(n); o && *o != Overlay::graph) s.set(*o, true);
  }
  s.set(Overlay::graph, graph);
  return s;
}

std::optional<OverlaySet> OverlaySet::parse(std::string_view list, std::string& bad) {
  if (list == "all") return all();
  OverlaySet s;
  if (list == "none" || list.empty()) return s;
  while (true) {
    const auto comma = list.find(',');
    const std::string_view name = list.substr(0, comma);
    const auto o = find_overlay(name);
    if (!o) {
      bad = std::string(name);
      return std::nullopt;
    }
    s.set(*o, true);
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return s;
}

}  // namespace scout::viewer
