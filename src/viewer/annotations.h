#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/draw/draw.h"
#include "viewer/overlays.h"
#include "viewer/view_math.h"

namespace scout::viewer {

/// What the title strip names (docs/viewer.md#title-strip-legend-and-scale-bar).
struct TitleInfo {
  std::string source;    ///< The config's path, or "replay of TRACE" for a replay.
  std::string strategy;  ///< The strategy's name.
  std::uint64_t base_seed = 0;
  std::uint64_t test = 0;
  double time = 0.0;  ///< Simulated seconds.
};

/// The title strip's one line: "CONFIG  |  STRATEGY  |  seed N  |  test I  |  t = 12.3 s", naming
/// what `scout view CONFIG --seed N --test I` needs to show the same run again.
std::string title_text(const TitleInfo& info);

/// How a legend entry's swatch is drawn.
enum class Swatch {
  fill,     ///< a filled square
  outline,  ///< a square's outline
  line,     ///< a short horizontal line
  dot,      ///< a small disc
  none,     ///< no swatch: a layer drawn by the strategy in its own colours
};

/// One legend line: a swatch in `colour` and what it means.
struct LegendEntry {
  Swatch swatch = Swatch::fill;
  Rgba colour;
  std::string label;
};

/// The legend's lines for the overlays that are on (in the overlay table's order), with the
/// palette's colours: true and believed pose, obstacles, beacons, grid shading, and the rest.
/// The layers of `layers` (the running strategy's) that are on are named without a swatch: they
/// draw in their own colours; other strategies' layers are left out.
std::vector<LegendEntry> legend_entries(const OverlaySet& on,
                                        std::span<const DrawLayer> layers = {});

/// A scale bar: `units` world units (1, 2 or 5 × 10^k) drawn `pixels` long.
struct ScaleBar {
  double units = 0.0;
  double pixels = 0.0;
};
/// The longest 1, 2 or 5 × 10^k units that is at most `max_pixels` long at `pixels_per_unit`;
/// nullopt when either is not finite and positive.
std::optional<ScaleBar> scale_bar(double pixels_per_unit, double max_pixels);
/// "0.5 units", "1 unit", "20 units".
std::string scale_label(double units);

/// Where an annotation goes: the first of `candidates` that meets neither the robot's box nor
/// any of `avoid` (the panels, an annotation already placed); else, of those that do not meet the
/// robot, the first that covers the least area of `avoid`; nullopt when every one would cover
/// the robot, so the robot is never hidden.
std::optional<PixelRect> place_annotation(std::span<const PixelRect> candidates,
                                          const PixelRect& robot, std::span<const PixelRect> avoid);

/// The title strip's candidate places for a strip of `width` × `height` pixels: centred at the
/// top of the viewport, then at its bottom, `margin` pixels in.
std::vector<PixelRect> title_candidates(const PixelRect& viewport, double width, double height,
                                        double margin);
/// The legend's candidate places in a window of window_width × window_height: the bottom-right
/// corner, then top-right, top-left and bottom-left, `margin` pixels in.
std::vector<PixelRect> legend_candidates(double window_width, double window_height, double width,
                                         double height, double margin);

}  // namespace scout::viewer
