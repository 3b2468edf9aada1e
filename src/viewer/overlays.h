#pragma once

#include <bitset>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace scout::viewer {

/// Everything the viewer can draw, each switched on and off by the user (the config's <default>
/// names them with a trailing "V": robotV, lidarV, …). The named ones are the viewer's own; the
/// strategies' layers (StrategyInfo::layers: tracker, quadrants, seek, …) follow as the values
/// from kStrategyOverlays on, in strategy_layers() order. `graph` is the viewer's own addition:
/// the graph window of thesis 3.5, which the seed's DTD cannot name; so are `truth` (the ground
/// truth's observed cells), `title` (the title strip) and `legend` (the legend and scale bar).
enum class Overlay : int {
  robot,
  lidar,
  obstacles,
  beacons,
  overlay,
  collision,
  detector,
  ellipses,
  path,
  grid,
  occupancy,
  mappings,
  vertices,
  debug,
  graph,
  truth,
  title,
  legend,
};
/// The first strategy layer's value.
inline constexpr int kStrategyOverlays = 18;
/// How many overlays a set can hold, the viewer's and the strategies' together.
inline constexpr int kMaxOverlays = 64;

/// How an overlay is named, described and toggled.
struct OverlayInfo {
  Overlay overlay;
  std::string name;   ///< e.g. "robot"; the config element is name + "V".
  std::string label;  ///< For the context menu.
  char key;           ///< Its keyboard shortcut (an upper-case letter).
};

/// Whether the config's <default> cannot name `o` (the seed's DTD has no element for it): graph,
/// truth, title and legend.
bool viewer_only(Overlay o);

/// Every overlay in menu order: the viewer's world overlays (robot … vertices), the registered
/// strategies' layers, then the debug panel and the graph window.
std::span<const OverlayInfo> overlay_table();
const OverlayInfo& info(Overlay o);
/// The overlay named `name` ("robot" or "robotV"), or nullopt.
std::optional<Overlay> find_overlay(std::string_view name);
/// The overlay toggled by `key` (an upper-case letter), or nullopt.
std::optional<Overlay> overlay_for_key(char key);
/// "robot,lidar,…,graph": every overlay's name, in menu order, for help texts.
std::string overlay_names();

/// Which overlays are on.
class OverlaySet {
 public:
  bool on(Overlay o) const { return bits_[static_cast<std::size_t>(o)]; }
  void set(Overlay o, bool value) { bits_[static_cast<std::size_t>(o)] = value; }
  void toggle(Overlay o) { bits_.flip(static_cast<std::size_t>(o)); }
  /// Every overlay in the table.
  static OverlaySet all();
  friend bool operator==(const OverlaySet&, const OverlaySet&) = default;

  /// The config's <default> list (element names such as "robotV", as io::DisplayConfig holds
  /// them), plus the graph window, the title strip and the legend, which are on unless `graph`
  /// is false. Unknown names are ignored: the config's DTD has already checked them.
  static OverlaySet from_config(std::span<const std::string> element_names, bool graph = true);
  /// A user's comma-separated list ("robot,lidarV,grid", "all" or "none"): exactly those on.
  /// Returns nullopt and sets `bad` to the first unknown name.
  static std::optional<OverlaySet> parse(std::string_view list, std::string& bad);

 private:
  std::bitset<kMaxOverlays> bits_;
};

}  // namespace scout::viewer
