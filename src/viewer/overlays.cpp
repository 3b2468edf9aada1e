#include "viewer/overlays.h"

#include "core/check.h"
#include "core/strategy/strategy.h"

namespace scout::viewer {
namespace {

/// The table: the viewer's overlays around the registry's strategy layers.
std::vector<OverlayInfo> make_table() {
  std::vector<OverlayInfo> t = {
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
      {Overlay::occupancy, "occupancy", "Occupancy map (free, occupied)", 'F'},
      {Overlay::truth, "truth", "Observed truth cells", 'W'},
      {Overlay::mappings, "mappings", "Mapped points", 'M'},
      {Overlay::vertices, "vertices", "Obstacle vertices", 'V'},
  };
  int id = kStrategyOverlays;
  for (const DrawLayer& l : strategy_layers()) {
    SCOUT_CHECK(id < kMaxOverlays);
    t.push_back({static_cast<Overlay>(id++), l.name, l.label, l.key});
  }
  t.push_back({Overlay::title, "title", "Title strip", 'J'});
  t.push_back({Overlay::legend, "legend", "Legend and scale bar", 'Z'});
  t.push_back({Overlay::debug, "debug", "Debug panel", 'I'});
  t.push_back({Overlay::graph, "graph", "Graph window", 'H'});
  return t;
}

const std::vector<OverlayInfo>& table() {
  static const std::vector<OverlayInfo> t = make_table();
  return t;
}

}  // namespace

bool viewer_only(Overlay o) {
  return o == Overlay::graph || o == Overlay::truth || o == Overlay::title || o == Overlay::legend;
}

std::span<const OverlayInfo> overlay_table() {
  return table();
}

const OverlayInfo& info(Overlay o) {
  for (const OverlayInfo& i : table()) {
    if (i.overlay == o) return i;
  }
  SCOUT_CHECK(false);
  return table().front();
}

std::optional<Overlay> find_overlay(std::string_view name) {
  if (name.size() > 1 && name.back() == 'V') name.remove_suffix(1);
  for (const OverlayInfo& i : table()) {
    if (i.name == name) return i.overlay;
  }
  return std::nullopt;
}

std::optional<Overlay> overlay_for_key(char key) {
  for (const OverlayInfo& i : table()) {
    if (i.key == key) return i.overlay;
  }
  return std::nullopt;
}

std::string overlay_names() {
  std::string out;
  for (const OverlayInfo& i : table()) out += (out.empty() ? "" : ",") + i.name;
  return out;
}

OverlaySet OverlaySet::all() {
  OverlaySet s;
  for (const OverlayInfo& i : table()) s.set(i.overlay, true);
  return s;
}

OverlaySet OverlaySet::from_config(std::span<const std::string> element_names, bool graph) {
  OverlaySet s;
  for (const std::string& n : element_names) {
    if (const auto o = find_overlay(n); o && !viewer_only(*o)) s.set(*o, true);
  }
  s.set(Overlay::graph, graph);
  s.set(Overlay::title, graph);
  s.set(Overlay::legend, graph);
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
