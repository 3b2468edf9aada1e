#include "viewer/annotations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viewer/canvas.h"

namespace scout::viewer {

std::string title_text(const TitleInfo& i) {
  char tail[128];
  std::snprintf(tail, sizeof tail, "  |  seed %llu  |  test %llu  |  t = %.1f s",
                static_cast<unsigned long long>(i.base_seed),
                static_cast<unsigned long long>(i.test), i.time);
  return i.source + "  |  " + i.strategy + tail;
}

namespace {
Swatch swatch_of(DrawLayer::Mark mark) {
  switch (mark) {
    case DrawLayer::Mark::fill:
      return Swatch::fill;
    case DrawLayer::Mark::outline:
      return Swatch::outline;
    case DrawLayer::Mark::line:
      return Swatch::line;
    case DrawLayer::Mark::dot:
      return Swatch::dot;
  }
  return Swatch::none;
}
}  // namespace

std::vector<LegendEntry> legend_entries(const OverlaySet& on, std::span<const DrawLayer> layers) {
  std::vector<LegendEntry> out;
  for (const OverlayInfo& o : overlay_table()) {
    if (!on.on(o.overlay)) continue;
    switch (o.overlay) {
      case Overlay::robot:
        out.push_back({Swatch::fill, palette::kRobot, "true pose"});
        out.push_back({Swatch::outline, palette::kBelief, "believed pose"});
        break;
      case Overlay::lidar:
        out.push_back({Swatch::line, palette::kLidar, "beam"});
        break;
      case Overlay::obstacles:
        out.push_back({Swatch::fill, palette::kObstacle, "obstacle"});
        break;
      case Overlay::beacons:
        out.push_back({Swatch::fill, palette::kBeacon, "beacon"});
        break;
      case Overlay::overlay:
        out.push_back({Swatch::outline, palette::kOverlayCell, "cells under the robot"});
        break;
      case Overlay::collision:
        out.push_back({Swatch::fill, palette::kCollisionCell, "collision query cells"});
        break;
      case Overlay::detector:
        out.push_back({Swatch::dot, palette::kDetector, "beam hit"});
        break;
      case Overlay::ellipses:
        out.push_back({Swatch::outline, palette::kEllipse, "belief 1-sigma ellipse"});
        break;
      case Overlay::path:
        out.push_back({Swatch::line, palette::kTruePath, "true path"});
        out.push_back({Swatch::line, palette::kBeliefPath, "believed path"});
        break;
      case Overlay::grid:
        out.push_back({Swatch::fill, probability_shade(0.25), "grid p = 0.25"});
        out.push_back({Swatch::fill, probability_shade(1.0), "grid p = 1"});
        break;
      case Overlay::occupancy:
        out.push_back({Swatch::fill, palette::kFreeCell, "free (occupancy)"});
        out.push_back({Swatch::fill, palette::kOccupiedCell, "occupied (occupancy)"});
        break;
      case Overlay::truth:
        out.push_back({Swatch::fill, palette::kTruthCell, "observed (ground truth)"});
        break;
      case Overlay::mappings:
        out.push_back({Swatch::dot, palette::kMapping, "mapped point"});
        break;
      case Overlay::vertices:
        out.push_back({Swatch::dot, palette::kVertex, "obstacle vertex"});
        break;
      case Overlay::debug:
      case Overlay::graph:
      case Overlay::title:
      case Overlay::legend:
        break;
      default: {  // a strategy's layer: its own legend lines, or its label alone
        const auto l = std::find_if(layers.begin(), layers.end(),
                                    [&](const DrawLayer& d) { return d.name == o.name; });
        if (l == layers.end()) break;
        if (l->keys.empty()) out.push_back({Swatch::none, {}, o.label + " (strategy)"});
        for (const DrawLayer::Key& k : l->keys)
          out.push_back({swatch_of(k.mark), k.colour, k.label});
        break;
      }
    }
  }
  return out;
}

std::optional<ScaleBar> scale_bar(double pixels_per_unit, double max_pixels) {
  if (!(pixels_per_unit > 0) || !(max_pixels > 0) || !std::isfinite(pixels_per_unit) ||
      !std::isfinite(max_pixels))
    return std::nullopt;
  const double limit = max_pixels / pixels_per_unit;  // the longest bar, world units
  const double base = std::pow(10.0, std::floor(std::log10(limit)));
  double units = base;
  for (double m : {2.0, 5.0, 10.0}) {
    if (m * base <= limit * (1 + 1e-12)) units = m * base;
  }
  return ScaleBar{units, units * pixels_per_unit};
}

std::string scale_label(double units) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%g unit%s", units, units == 1.0 ? "" : "s");
  return buf;
}

std::optional<PixelRect> place_annotation(std::span<const PixelRect> candidates,
                                          const PixelRect& robot,
                                          std::span<const PixelRect> avoid) {
  std::optional<PixelRect> fallback;
  double least = 0;
  for (const PixelRect& c : candidates) {
    if (overlaps(c, robot)) continue;
    double covered = 0;
    for (const PixelRect& a : avoid) {
      const double w = std::min(c.x + c.width, a.x + a.width) - std::max(c.x, a.x);
      const double h = std::min(c.y + c.height, a.y + a.height) - std::max(c.y, a.y);
      if (w > 0 && h > 0) covered += w * h;
    }
    if (covered == 0) return c;
    if (!fallback || covered < least) {
      fallback = c;
      least = covered;
    }
  }
  return fallback;
}

std::vector<PixelRect> title_candidates(const PixelRect& viewport, double width, double height,
                                        double margin) {
  const double x = viewport.x + (viewport.width - width) / 2;
  return {{x, viewport.y + margin, width, height},
          {x, viewport.y + viewport.height - height - margin, width, height}};
}

std::vector<PixelRect> legend_candidates(double window_width, double window_height, double width,
                                         double height, double margin) {
  const double left = margin, right = window_width - width - margin;
  const double top = margin, bottom = window_height - height - margin;
  return {{right, bottom, width, height},
          {right, top, width, height},
          {left, top, width, height},
          {left, bottom, width, height}};
}

}  // namespace scout::viewer
